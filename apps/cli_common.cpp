#include "apps/cli_common.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace dronebee::apps {

std::string exitCodesHelp() {
  return "Exit codes:\n"
         "  0  success\n"
         "  1  the mission did not succeed (run: FAILURE, time limit, kill switch) or the tree ended in\n"
         "     FAILURE, or the tree ended before the rig search it began (run), or a check failed\n"
         "     (tree validate found errors, a servo trial was not measured), or detect could not\n"
         "     read an image (the others were run and written)\n"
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

void writeFileAtomically(const std::string& path, const std::string& text) {
  // Beside the target (a rename is atomic within one file system), named by the process so that
  // two runs writing one path do not share a temporary file.
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw CliError("cannot write " + path + ": cannot create " + tmp + ": " + std::strerror(errno));
    out << text;
    out.close();
    if (out.fail()) {
      std::remove(tmp.c_str());
      throw CliError("cannot write " + path + " (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw CliError("cannot write " + path + ": " + ec.message());
  }
}

}  // namespace dronebee::apps
