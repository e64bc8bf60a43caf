#pragma once
// services::Localization on the error-state EKF: IMU samples and poses (the SLAM-like pose
// sensor in simulation, visual SLAM later) go in, the fused estimate comes out.
#include "estimation/error_state_ekf.hpp"
#include "services/localization.hpp"

namespace dronebee::estimation {

class EkfLocalization final : public services::Localization {
 public:
  EkfLocalization(const estimation::EkfConfig& config, const bt::Clock& clock) : ekf_(config), clock_(clock) {}

  void addImu(const services::ImuSample& s) { ekf_.addImu(s); }
  void addPose(const services::PoseStamped& p) { ekf_.addPose(p); }

  services::LocalizationEstimate estimate() const override;
  const estimation::ErrorStateEkf& ekf() const { return ekf_; }

 private:
  estimation::ErrorStateEkf ekf_;
  const bt::Clock& clock_;
};

}  // namespace dronebee::estimation
