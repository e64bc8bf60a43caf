#include "bt_core/tree_node.hpp"

#include "bt_core/script/script.hpp"

namespace dronebee::bt {

const PortInfo* NodeManifest::findPort(std::string_view port) const {
  for (const auto& p : ports)
    if (p.name == port) return &p;
  return nullptr;
}

TreeNode::TreeNode(std::string name, NodeConfig config) : name_(std::move(name)), config_(std::move(config)) {
  if (const auto& c = config_.conditions) {
    for (const auto& s : c->pre) has_pre_ |= static_cast<bool>(s);
    for (const auto& s : c->post) has_post_ |= static_cast<bool>(s);
  }
}

TreeNode::~TreeNode() = default;

const PortBinding* TreeNode::binding(std::string_view port) const {
  for (const auto& b : config_.ports)
    if (b.name.size() == port.size() && b.name == port) return &b;
  return nullptr;
}

std::string TreeNode::refusal(const PortBinding& b, const std::string& value_text) const {
  const std::string source = b.entry ? " reads {" + b.entry->key() + "} = " : " = ";
  return path() + ": port '" + b.name + "'" + source + value_text + ", which is not valid: it takes " +
         b.info->limits.describe();
}

void TreeNode::runScript(const Script& script) {
  script.evaluate();
}

bool TreeNode::checkPreConditions(NodeStatus& out) {
  auto script = [this](PreCondition c) -> const Script* {
    return config_.conditions->pre[static_cast<std::size_t>(c)].get();
  };
  if (status_ == NodeStatus::IDLE) {
    if (auto* s = script(PreCondition::FailureIf); s && s->evaluateBool()) {
      out = NodeStatus::FAILURE;
      return true;
    }
    if (auto* s = script(PreCondition::SuccessIf); s && s->evaluateBool()) {
      out = NodeStatus::SUCCESS;
      return true;
    }
    if (auto* s = script(PreCondition::SkipIf); s && s->evaluateBool()) {
      out = NodeStatus::SKIPPED;
      return true;
    }
    if (auto* s = script(PreCondition::While); s && !s->evaluateBool()) {
      out = NodeStatus::SKIPPED;
      return true;
    }
  } else if (status_ == NodeStatus::RUNNING) {
    if (auto* s = script(PreCondition::While); s && !s->evaluateBool()) {
      haltNode();
      out = NodeStatus::SKIPPED;
      return true;
    }
  }
  return false;
}

void TreeNode::runPostConditions(NodeStatus s) {
  auto run = [this](PostCondition c) {
    if (const auto& script = config_.conditions->post[static_cast<std::size_t>(c)]) runScript(*script);
  };
  if (s == NodeStatus::SUCCESS)
    run(PostCondition::OnSuccess);
  else if (s == NodeStatus::FAILURE)
    run(PostCondition::OnFailure);
  if (isCompleted(s)) run(PostCondition::Post);
}

NodeStatus TreeNode::executeTick() {
  NodeStatus result;
  try {
    if (has_pre_ && checkPreConditions(result)) {
      // a pre-condition decided: tick() is not called
    } else {
      result = tick();
    }
    if (has_post_) runPostConditions(result);
  } catch (const NodeError&) {
    throw;
  } catch (...) {
    rethrowWithPath();
  }
  if (result == NodeStatus::IDLE) throw NodeError(path(), "tick() returned IDLE, which is not a result");
  // SKIPPED is reported to the parent, while the node itself stays IDLE.
  setStatus(result == NodeStatus::SKIPPED ? NodeStatus::IDLE : result);
  return result;
}

void TreeNode::haltNode() {
  if (status_ == NodeStatus::RUNNING) {
    try {
      halt();
      if (has_post_)
        if (const auto& s = config_.conditions->post[static_cast<std::size_t>(PostCondition::OnHalted)]) runScript(*s);
    } catch (const NodeError&) {
      throw;
    } catch (...) {
      rethrowWithPath();
    }
  }
  setStatus(NodeStatus::IDLE);
}

void TreeNode::notify(NodeStatus previous, NodeStatus current) {
  const StatusChange change{config_.context->tick_time, config_.context->tick_count, *this, previous, current};
  for (TreeObserver* o : config_.context->observers) o->onStatusChange(change);
}

void TreeNode::rethrowWithPath() {
  try {
    throw;
  } catch (const std::exception& e) {
    throw NodeError(path(), e.what());
  } catch (...) {
    throw NodeError(path(), "unknown exception");
  }
}

}  // namespace dronebee::bt
