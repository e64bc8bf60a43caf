#pragma once
// Stand-ins built in place of real nodes: MockNode plays a MockRule's script; UnimplementedNode
// marks a node known only from <TreeNodesModel> (validation only: it refuses to tick).
#include "bt_core/leaf_nodes.hpp"
#include "bt_core/mocks.hpp"

namespace dronebee::bt {

class MockNode final : public ActionNodeBase {
 public:
  MockNode(std::string name, NodeConfig config, MockBehaviour behaviour);

 protected:
  NodeStatus tick() override;
  void halt() override {}

 private:
  NodeStatus complete(NodeStatus result);
  MockBehaviour behaviour_;
  std::shared_ptr<const Script> script_;
  std::size_t sequence_index_ = 0;
  int ticks_in_activation_ = 0;
  Nanoseconds activation_start_ = 0;
  Nanoseconds first_tick_ = -1;
};

class UnimplementedNode final : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;

 protected:
  NodeStatus tick() override;
};

}  // namespace dronebee::bt
