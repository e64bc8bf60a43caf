#include "bt_core/loggers/transition_recorder.hpp"

#include <algorithm>

namespace dronebee::bt {

std::vector<std::string> TransitionRecorder::compact(const std::vector<std::string>& names) const {
  std::vector<std::string> out;
  for (const auto& t : transitions_) {
    const std::string name = t.path.substr(t.path.rfind('/') + 1);
    if (!names.empty() && std::find(names.begin(), names.end(), name) == names.end()) continue;
    out.push_back(name + ":" + std::string(toString(t.current)));
  }
  return out;
}

}  // namespace dronebee::bt
