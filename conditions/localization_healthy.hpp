#pragma once
#include "leaf_support/sync_service_leaf.hpp"

namespace dronebee::conditions {

/// SUCCESS while the estimator reports LocalizationHealth::kOk (initialised, poses arriving and
/// accepted) and its position uncertainty is at most `max_sigma`. A loss shorter than `grace`
/// (clock time since it began) is ridden out on the IMU: visual SLAM drops frames now and then,
/// and aborting a harvest for a quarter-second gap would be worse than a few millimetres of drift.
class LocalizationHealthy final : public leaf_support::ServiceCondition<LocalizationHealthy> {
 public:
  static constexpr const char* kDescription = "the estimator is converged and its pose is fresh";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedLocalization;
  using ServiceLeaf::ServiceLeaf;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus tick() override;

 private:
  bt::Nanoseconds unhealthy_since_ = -1;  // < 0 while healthy
};

}  // namespace dronebee::conditions
