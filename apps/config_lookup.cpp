#include "apps/config_lookup.hpp"

#include "apps/cli_common.hpp"
#include "runtime/data_files.hpp"

namespace dronebee::apps {

std::string findConfig(const std::string& given, const std::string& folder, const std::string& what) {
  if (auto found = runtime::tryFindDataFile(given)) return *found;
  auto candidates = runtime::dataFileCandidates(given);
  const bool bare =
      given.find('/') == std::string::npos && (given.size() < 5 || given.compare(given.size() - 5, 5, ".yaml") != 0);
  if (bare && !given.empty()) {
    const std::string by_name = "configs/" + folder + "/" + given + ".yaml";
    if (auto found = runtime::tryFindDataFile(by_name)) return *found;
    const auto more = runtime::dataFileCandidates(by_name);
    candidates.insert(candidates.end(), more.begin(), more.end());
  }
  throw CliError(what + " '" + given + "': no such file; " + runtime::describeCandidates(candidates));
}

}  // namespace dronebee::apps
