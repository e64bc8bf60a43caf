#include "estimation/ekf_localization.hpp"

#include <cmath>

namespace dronebee::estimation {

services::LocalizationEstimate EkfLocalization::estimate() const {
  services::LocalizationEstimate out;
  if (!ekf_.initialized()) return out;
  out.state = ekf_.state();
  switch (ekf_.health(clock_.now())) {
    case estimation::EkfHealth::kUninitialized:
      out.health = services::LocalizationHealth::kUninitialized;
      break;
    case estimation::EkfHealth::kOk:
      out.health = services::LocalizationHealth::kOk;
      break;
    case estimation::EkfHealth::kStalePose:
      out.health = services::LocalizationHealth::kStale;
      break;
    case estimation::EkfHealth::kDiverged:
      out.health = services::LocalizationHealth::kDiverged;
      break;
  }
  // Position block of the error-state covariance: its largest diagonal term.
  const auto& P = ekf_.covariance();
  out.position_sigma = std::sqrt(std::max({P(0, 0), P(1, 1), P(2, 2)}));
  return out;
}

}  // namespace dronebee::estimation
