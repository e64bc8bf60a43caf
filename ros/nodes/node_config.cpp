#include "ros/nodes/node_config.hpp"

#include <stdexcept>

#include "runtime/data_files.hpp"

namespace dronebee::ros {
namespace {

// The CLI's search ($DRONEBEE_CONFIG_DIR, then the source tree), so a node finds its configs from
// wherever roslaunch starts it, as `dronebee run` does.
std::string locate(const std::string& path) {
  if (path.empty()) return path;
  runtime::setSourceTreeDir(DRONEBEE_SOURCE_DIR);
  return runtime::findDataFile(path);
}

}  // namespace

NodeMission loadNodeMission(const ::ros::NodeHandle& nh) {
  NodeMission n;
  std::string config = "configs/missions/harvest_sim.yaml";
  nh.getParam("config", config);
  n.config = runtime::loadMissionConfig(locate(config));
  runtime::MissionConfig& c = n.config;
  std::string s;
  if (nh.getParam("world", s)) c.world = runtime::resolveConfigPath(locate(s), c.source, "~world");
  if (nh.getParam("tree", s) && !s.empty()) n.tree_override = runtime::resolveConfigPath(locate(s), c.source, "~tree");
  int i = 0;
  if (nh.getParam("seed", i)) c.seed = static_cast<std::uint64_t>(i);
  if (nh.getParam("apples", i)) c.apple_count = i;
  double d = 0;
  if (nh.getParam("battery", d)) c.battery_soc = d;
  if (nh.getParam("time_limit", d)) c.time_limit_s = d;
  if (nh.getParam("kill_switch_at", d)) c.kill_switch_at_s = d;
  nh.getParam("step_timeout", n.step_timeout_s);
  nh.getParam("lockstep", n.lockstep);
  nh.getParam("rate", n.rate);
  if (!(n.rate >= 0)) throw std::runtime_error("~rate must be >= 0 (0: as fast as possible)");
  return n;
}

}  // namespace dronebee::ros
