#pragma once
// LoopInt / LoopDouble / LoopString / LoopBool: pop one value of `queue` per iteration into
// `value` and tick the child with it; when the queue is empty, return `if_empty`. The queue is a
// ';'-separated literal ("1;2;3", copied afresh at each start) or a blackboard entry holding a
// SharedQueue<T>, consumed in place.
#include <deque>
#include <memory>
#include <string>

#include "bt_core/control_node.hpp"

namespace dronebee::bt {

template <class T>
using SharedQueue = std::shared_ptr<std::deque<T>>;

template <class T>
class LoopNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<SharedQueue<T>>("queue", "values to loop over (';'-separated or a shared queue)"),
            InputPort<NodeStatus>("if_empty", NodeStatus::SUCCESS, "status when the queue is empty"),
            OutputPort<T>("value", "the current value")};
  }

 protected:
  NodeStatus tick() override {
    if (status() != NodeStatus::RUNNING) {
      child_running_ = false;
      const SharedQueue<T> q = getInput<SharedQueue<T>>("queue").value();
      // A literal queue is parsed once at build time: loop over a fresh copy at each start.
      const bool shared = binding("queue")->entry != nullptr;
      queue_ = shared || !q ? q : std::make_shared<std::deque<T>>(*q);
    }
    if (!child_running_) {
      if (!queue_ || queue_->empty()) return getInput<NodeStatus>("if_empty").value();
      T v = std::move(queue_->front());
      queue_->pop_front();
      if (auto r = setOutput<T>("value", v); !r) throw RuntimeError(r.error());
    }
    setStatus(NodeStatus::RUNNING);
    const NodeStatus s = child_->executeTick();
    child_running_ = s == NodeStatus::RUNNING;
    if (isCompleted(s)) resetChild();
    return s == NodeStatus::FAILURE ? NodeStatus::FAILURE : NodeStatus::RUNNING;
  }
  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }

 private:
  SharedQueue<T> queue_;
  bool child_running_ = false;
};

}  // namespace dronebee::bt
