#pragma once
#include "bt_core/decorators/entry_updated_decorator.hpp"

namespace dronebee::bt {

/// Ticks the child only when `entry` was written since the last check; SKIPPED otherwise.
/// As BT.CPP's SkipUnlessUpdated (see EntryUpdatedDecorator).
class SkipUnlessUpdatedNode final : public EntryUpdatedDecorator {
 public:
  SkipUnlessUpdatedNode(std::string name, NodeConfig config)
      : EntryUpdatedDecorator(std::move(name), std::move(config), NodeStatus::SKIPPED) {}
};

}  // namespace dronebee::bt
