#pragma once
// services::FruitPerception: the chain detector -> depth centroid -> instance map, run on every
// RGB-D frame while mapping is on, plus the colour tracker for the apple being servoed to. The
// servo target is always read from the instance map (the fused estimate beats one noisy depth
// reading); the track keeps the target's identity and says whether this frame saw it.
#include <memory>
#include <vector>

#include "perception/depth_centroid.hpp"
#include "services/fruit_detector.hpp"
#include "services/fruit_map.hpp"
#include "services/fruit_perception.hpp"
#include "services/fruit_tracker.hpp"

namespace dronebee::perception {

struct PerceptionPipelineParams {
  double min_confidence = 0.5;
  int occupancy_every = 10;     // integrate every Nth mapped frame into the occupancy map
  double acquire_gate_px = 30;  // a detection this close to the projected target starts the track
  /// Our own payload: an apple in (or next to) the jaw is seen at every frame and must not enter
  /// the map as a new instance that follows the vehicle around.
  Eigen::Vector3d jaw_center_body = Eigen::Vector3d(0.84, 0.0, -0.05);  // m, body
  double jaw_exclusion_radius = 0.12;                                   // m
};

class PerceptionPipeline final : public services::FruitPerception {
 public:
  PerceptionPipeline(services::FruitDetector& detector, services::FruitTracker& tracker,
                     perception::DepthCentroid centroid, services::FruitMap& map, PerceptionPipelineParams params = {});

  /// One frame, with the vehicle pose (and its covariance) at the frame's capture time.
  void onFrame(const services::RgbdFrame& frame, const services::Pose& body,
               const Eigen::Matrix<double, 6, 6>& pose_covariance);
  /// Whether frames are wanted at all (the runtime may skip rendering otherwise).
  bool active() const { return mapping_ || tracked_id_ >= 0; }

  // services::FruitPerception
  void setMapping(bool on) override;
  void setMinConfidence(double c) override { params_.min_confidence = c; }
  services::PerceptionStatus status() const override { return status_; }
  bool track(int id) override;
  void stopTracking() override;
  services::TargetEstimate target() const override;

 private:
  bool projectTarget(const services::Pose& body, double& u, double& v) const;
  void startTrackIfVisible(const services::RgbdFrame& frame, const services::Pose& body,
                           const std::vector<services::FruitDetection>& detections);

  services::FruitDetector& detector_;
  services::FruitTracker& tracker_;
  perception::DepthCentroid centroid_;
  services::FruitMap& map_;
  PerceptionPipelineParams params_;
  bool mapping_ = false;
  services::PerceptionStatus status_;
  int tracked_id_ = -1;
  bool track_started_ = false;
  bool seen_this_frame_ = false;
  int frames_lost_ = 0;
};

}  // namespace dronebee::perception
