// `dronebee experiment perception`: detector, depth-to-3-D and the fruit instance map on a
// scripted pass over the rig in the simulator, scored against its ground truth (issue 5).
#include <iostream>
#include <string>

#include "apps/command_registry.hpp"

#ifdef DRONEBEE_HAVE_PERCEPTION_EXPERIMENT
#include "perception/experiment/perception_experiment.hpp"
#include "perception/experiment/perception_report.hpp"
#endif

namespace dronebee::apps {
namespace {

int runExperimentPerception(const CliArgs& args) {
  args.declare({"world", "json", "seed", "speed", "pose", "vehicle", "sensors", "occupancy-every"},
               {"no-depth-noise"});
  if (!args.positionals().empty()) {
    throw CliError("unexpected argument '" + args.positionals().front() + "'");
  }
#ifdef DRONEBEE_HAVE_PERCEPTION_EXPERIMENT
  perception::PerceptionExperimentOptions o;
  std::string world = args.valueOr("world", "nominal");
  // A bare name means one of the shipped worlds; anything with a slash or .yaml is a path.
  if (world.find('/') == std::string::npos && world.find(".yaml") == std::string::npos) {
    world = "configs/worlds/" + world + ".yaml";
  }
  o.world_yaml = world;
  o.vehicle_yaml = args.valueOr("vehicle", o.vehicle_yaml);
  o.sensors_yaml = args.valueOr("sensors", o.sensors_yaml);
  o.seed = static_cast<std::uint64_t>(args.integer("seed", 1));
  o.speed = args.number("speed", o.speed);
  o.occupancy_every = static_cast<int>(args.integer("occupancy-every", o.occupancy_every));
  o.depth_noise = !args.flag("no-depth-noise");
  const std::string pose = args.valueOr("pose", "sensor");
  if (pose != "sensor" && pose != "truth") throw CliError("--pose must be 'sensor' or 'truth'");
  o.pose_from_sensor = pose == "sensor";
  if (!(o.speed > 0.0 && o.speed <= 2.0)) throw CliError("--speed must be in (0, 2] m/s");
  const perception::PerceptionExperimentResult r = perception::runPerceptionExperiment(o);
  perception::printPerceptionReport(r, std::cout);
  if (const auto json = args.value("json")) {
    perception::writePerceptionJson(r, o, *json);
    std::cout << "figures written to " << *json << "\n";
  }
  return 0;
#else
  std::cerr << args.commandName() << ": this build has no simulator or instance map\n";
  return 2;
#endif
}

}  // namespace

DRONEBEE_REGISTER_COMMAND(Command{
    {"experiment", "perception"},
    "[--world nominal|crowded|edges|sparse|FILE.yaml] [--json FILE] [--seed N] [--speed M/S] "
    "[--pose sensor|truth] [--no-depth-noise] [--occupancy-every N] [--vehicle|--sensors YAML]",
    "colour detector, depth-to-3-D and the fruit instance map on a scripted pass over the rig: "
    "precision/recall/AP by size, centroid error vs depth, map error and count, stage timings",
    &runExperimentPerception});

}  // namespace dronebee::apps
