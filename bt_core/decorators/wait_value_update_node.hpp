#pragma once
#include "bt_core/decorators/entry_updated_decorator.hpp"

namespace dronebee::bt {

/// RUNNING until `entry` is written (again, after the first time it was seen), then ticks the
/// child. As BT.CPP's WaitValueUpdate (see EntryUpdatedDecorator).
class WaitValueUpdateNode final : public EntryUpdatedDecorator {
 public:
  WaitValueUpdateNode(std::string name, NodeConfig config)
      : EntryUpdatedDecorator(std::move(name), std::move(config), NodeStatus::RUNNING) {}
};

}  // namespace dronebee::bt
