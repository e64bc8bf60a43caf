#pragma once
#include <string>

#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Switch2 ... Switch6: N cases plus a default child (the last). Ticks the child whose case_K
/// equals `variable` (as strings, as numbers, or as registered enum names); else the default.
/// A change of case halts the child that was running.
class SwitchNodeBase : public ControlNode {
 public:
  SwitchNodeBase(std::string name, NodeConfig config, int cases)
      : ControlNode(std::move(name), std::move(config)), cases_(cases) {}
  static PortsList portsFor(int cases);

 protected:
  NodeStatus tick() override;
  void halt() override {
    running_ = -1;
    ControlNode::halt();
  }

 private:
  bool matches(const std::string& variable, const std::string& value) const;
  int cases_;
  int running_ = -1;
};

template <int N>
class SwitchNode final : public SwitchNodeBase {
 public:
  SwitchNode(std::string name, NodeConfig config) : SwitchNodeBase(std::move(name), std::move(config), N) {}
  static PortsList providedPorts() { return portsFor(N); }
};

}  // namespace dronebee::bt
