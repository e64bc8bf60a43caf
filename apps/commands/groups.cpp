// The command groups: `dronebee GROUP` lists its commands (exit 2), `dronebee GROUP --help` too (exit 0).
#include "apps/command_registry.hpp"

namespace dronebee::apps {
namespace {

DRONEBEE_REGISTER_COMMAND(Command{{"tree"}, "mission trees without a drone: validate, run, print, models, record", {}});
DRONEBEE_REGISTER_COMMAND(Command{{"sim"}, "the simulated world: camera images, recorded datasets", {}});
DRONEBEE_REGISTER_COMMAND(Command{{"slam"}, "the stereo visual SLAM on recorded datasets: run, eval", {}});
DRONEBEE_REGISTER_COMMAND(Command{
    {"experiment"}, "the experiments of the paper and the campaigns, in the simulator", {}});

}  // namespace
}  // namespace dronebee::apps
