#pragma once
// The localization contract: the fused state estimate (visual SLAM or the SLAM-like pose sensor,
// fused with the IMU by the EKF) and whether it can be trusted.
#include "services/geometry.hpp"

namespace dronebee::services {

enum class LocalizationHealth {
  kUninitialized,  // no pose received yet
  kOk,
  kStale,     // poses stopped arriving: the estimate is IMU-only and drifting
  kDiverged,  // poses are being rejected: the estimate is not trusted
};

struct LocalizationEstimate {
  VehicleState state;  // pose, velocity, body rates, gravity-free acceleration
  LocalizationHealth health = LocalizationHealth::kUninitialized;
  double position_sigma = 0.0;  // m, sqrt of the largest position variance
};

class Localization {
 public:
  virtual ~Localization() = default;
  virtual LocalizationEstimate estimate() const = 0;
};

inline const char* toString(LocalizationHealth h) {
  switch (h) {
    case LocalizationHealth::kUninitialized:
      return "uninitialized";
    case LocalizationHealth::kOk:
      return "ok";
    case LocalizationHealth::kStale:
      return "stale";
    case LocalizationHealth::kDiverged:
      return "diverged";
  }
  return "?";
}

}  // namespace dronebee::services
