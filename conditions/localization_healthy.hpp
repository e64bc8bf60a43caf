#pragma once
#include "conditions/service_leaf.hpp"

namespace dronebee::conditions {

/// SUCCESS while the estimator reports LocalizationHealth::kOk (initialised, poses arriving and
/// accepted) and its position uncertainty is at most `max_sigma`.
class LocalizationHealthy final : public ServiceCondition<LocalizationHealthy> {
 public:
  static constexpr const char* kDescription = "the estimator is converged and its pose is fresh";
  static constexpr ServiceSet kServices = kNeedLocalization;
  using ServiceLeaf::ServiceLeaf;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace dronebee::conditions
