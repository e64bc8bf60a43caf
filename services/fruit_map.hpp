#pragma once
// The fruit instance map contract: every apple seen so far, in the world frame, with its
// uncertainty and its place in the harvest (seen -> targeted -> grasped -> delivered, or failed).
// Perception feeds it 3-D observations; the mission leaves query it, pick a target with a named
// policy, check the approach for clearance and mark what happened. VisualServo reads the target's
// fused position from here when the colour track is lost.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "services/geometry.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::services {

enum class FruitState { kSeen, kTargeted, kGrasped, kFailed, kDelivered };

/// One apple's centre measured in one frame (perception/depth_centroid.hpp makes these).
struct FruitObservation {
  Nanoseconds stamp = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // m, world, sphere centre
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 1e-4;  // m^2, world
  double radius = 0.0;                                              // m, estimated sphere radius
  double radius_sigma = 0.01;                                       // m
  double confidence = 1.0;                                          // the detector's, 0..1
  int depth_pixels = 0;                                             // depth samples behind the estimate
};

struct FruitInstance {
  int id = 0;                                                       // stable, never reused
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // m, world, fused
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 1e-4;  // m^2, world, fused
  double radius = 0.0;                                              // m, fused
  int observations = 0;
  Nanoseconds first_seen = 0;
  Nanoseconds last_seen = 0;
  FruitState state = FruitState::kSeen;
  bool confirmed = false;  // seen often enough to be trusted (see FruitMapParams)
};

/// What "reachable" and "in line of sight" mean for one target choice.
struct TargetQuery {
  std::string policy = "nearest";                       // "nearest" (the paper), "lowest_first", "left_to_right"
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();  // m, world: the camera (line of sight)
  Eigen::Vector3d vehicle = Eigen::Vector3d::Zero();    // m, world: airframe origin (reach)
  double yaw = 0.0;                                     // rad, vehicle heading; "left to right" is seen from it
  double max_range = 2.5;                               // m, vehicle to apple
  double min_height = 0.3;                              // m, world z of the apple centre
  double max_height = 2.5;
  bool require_line_of_sight = true;  // needs the occupancy map; ignored when it is empty
  double approach_clearance = 0.0;    // m, > 0: also require a clear approach of this radius
  /// The occupancy map is built from the same noisy depth: voxels within 2 sigma_z = 2 k d^2 of
  /// the apple (d: viewpoint to apple) may be the apple itself smeared forward, not an obstacle.
  double depth_noise_coeff = 0.03;  // 1/m, k of sigma_z = k z^2
};

class FruitMap {
 public:
  virtual ~FruitMap() = default;

  /// Folds one frame's observations in: associates each with an instance (gated), fuses, starts
  /// new instances for the rest, then drops instances that were never confirmed in time. Returns,
  /// per observation, the id of the instance it went to.
  virtual std::vector<int> update(const std::vector<FruitObservation>& observations, Nanoseconds stamp) = 0;
  /// Adds one registered depth image to the occupancy of the rig (for clearance and sight).
  /// `camera` is the optical frame (x right, y down, z forward) -> world.
  virtual void integrateDepth(const DepthImage& depth, const CameraIntrinsics& intrinsics, const Pose& camera) = 0;

  /// Confirmed instances only unless `include_unconfirmed`.
  virtual std::vector<FruitInstance> instances(bool include_unconfirmed = false) const = 0;
  virtual std::optional<FruitInstance> instance(int id) const = 0;

  /// The best unharvested (state seen) confirmed apple under `query`, or none. Throws
  /// std::invalid_argument for an unknown policy name.
  virtual std::optional<int> selectTarget(const TargetQuery& query) const = 0;
  /// True when a sphere of `clearance` radius can move from `from` to apple `id` without touching
  /// occupied space other than the apple itself. False for an unknown id.
  virtual bool isApproachClear(int id, const Eigen::Vector3d& from, double clearance) const = 0;
  /// Records what happened to an apple. False for an unknown id.
  virtual bool markState(int id, FruitState state) = 0;
};

inline const char* toString(FruitState s) {
  switch (s) {
    case FruitState::kSeen:
      return "seen";
    case FruitState::kTargeted:
      return "targeted";
    case FruitState::kGrasped:
      return "grasped";
    case FruitState::kFailed:
      return "failed";
    case FruitState::kDelivered:
      return "delivered";
  }
  return "?";
}

/// Inverse of toString; false for an unknown name.
inline bool fruitStateFromString(const std::string& name, FruitState& out) {
  for (FruitState s :
       {FruitState::kSeen, FruitState::kTargeted, FruitState::kGrasped, FruitState::kFailed, FruitState::kDelivered}) {
    if (name == toString(s)) {
      out = s;
      return true;
    }
  }
  return false;
}

}  // namespace dronebee::services
