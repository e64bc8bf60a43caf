#pragma once
// Base of the synchronous harvesting leaves (conditions, and actions that finish in their tick):
// the node type NodeBase plus the services Derived declares it needs, checked when the node is
// built. Derived declares `static constexpr ServiceSet kServices` and inherits the constructor:
//   class IsGrasped final : public ServiceCondition<IsGrasped> {
//    public:
//     using ServiceLeaf::ServiceLeaf;
//     ...
#include <string>
#include <utility>

#include "bt_core/leaf_nodes.hpp"
#include "leaf_support/logged_services.hpp"

namespace dronebee::leaf_support {

template <class Derived, class NodeBase>
class ServiceLeaf : public NodeBase {
 public:
  ServiceLeaf(const std::string& name, bt::NodeConfig config, const services::MissionServices& services)
      : NodeBase(name, std::move(config)), services_(services, *this, Derived::kServices) {}

 protected:
  LoggedServices& srv() { return services_; }
  static bt::NodeStatus result(bool ok) { return ok ? bt::NodeStatus::SUCCESS : bt::NodeStatus::FAILURE; }

 private:
  LoggedServices services_;
};

template <class Derived>
using ServiceCondition = ServiceLeaf<Derived, bt::ConditionNode>;

}  // namespace dronebee::leaf_support
