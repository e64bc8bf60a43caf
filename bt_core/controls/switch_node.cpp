#include "bt_core/controls/switch_node.hpp"

#include <cstdlib>

namespace dronebee::bt {

PortsList SwitchNodeBase::portsFor(int cases) {
  PortsList ports{InputPort<std::string>("variable", "the value to switch on")};
  for (int i = 1; i <= cases; ++i)
    ports.push_back(InputPort<std::string>("case_" + std::to_string(i), "value of case " + std::to_string(i)));
  return ports;
}

bool SwitchNodeBase::matches(const std::string& variable, const std::string& value) const {
  if (variable == value) return true;
  const EnumTable& enums = config().context->enums;
  auto numeric = [&enums](const std::string& s, double& out) {
    if (auto it = enums.find(s); it != enums.end()) {
      out = static_cast<double>(it->second);
      return true;
    }
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return !s.empty() && end == s.c_str() + s.size();
  };
  double a = 0, b = 0;
  return numeric(variable, a) && numeric(value, b) && a == b;
}

NodeStatus SwitchNodeBase::tick() {
  int match = cases_;  // the default child
  if (auto variable = getInput<std::string>("variable")) {
    for (int i = 0; i < cases_; ++i) {
      auto value = getInput<std::string>("case_" + std::to_string(i + 1));
      if (value && matches(*variable, *value)) {
        match = i;
        break;
      }
    }
  }
  if (running_ != -1 && running_ != match) haltChild(static_cast<std::size_t>(running_));
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = children_[static_cast<std::size_t>(match)]->executeTick();
  if (s == NodeStatus::SKIPPED) {
    running_ = -1;
  } else if (s == NodeStatus::RUNNING) {
    running_ = match;
  } else {
    resetChildren();
    running_ = -1;
  }
  return s;
}

}  // namespace dronebee::bt
