#include "apps/cli_common.hpp"

namespace dronebee::apps {

std::string exitCodesHelp() {
  return "Exit codes:\n"
         "  0  success\n"
         "  1  the mission did not succeed (run: FAILURE, time limit, kill switch) or the tree ended in\n"
         "     FAILURE, or the tree ended before the rig search it began (run), or a check failed\n"
         "     (tree validate found errors, a servo trial was not measured)\n"
         "  2  usage or configuration error: unknown or bad option, missing file, an output path that\n"
         "     cannot be written, a config key unknown, duplicated, missing or out of bounds, fewer\n"
         "     apples fit than asked, a tree that does not build, a node error, a tree still RUNNING\n"
         "     at --max-ticks\n"
         "  3  ROS: the peer node never came or was lost (dronebee_mission, dronebee_sim)\n"
         "  4  review: the bag was damaged (unindexed or cut short); reviewed as far as it goes\n";
}

std::ofstream openOutputFile(const std::string& path, bool append) {
  std::ofstream out(path, append ? std::ios::app : std::ios::trunc);
  if (!out) throw CliError("cannot write " + path);
  return out;
}

}  // namespace dronebee::apps
