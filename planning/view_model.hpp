#pragma once
// Which world points the RGB-D camera sees with the vehicle at a given pose. A simplified model,
// named as one: a pinhole frustum shrunk by a margin (an apple must lie wholly inside the image
// to be detected), a range band (the detector's useful depth), and the own arm (a thin tube to a
// wide jaw) that hides what lies behind it. Leaves in front of an apple are not
// modelled: the search plans on what the camera could see, the fruit map records what it did.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "services/geometry.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::planning {

struct ViewModelParams {
  services::CameraIntrinsics intrinsics;                               // colour camera
  Eigen::Vector3d camera_body = Eigen::Vector3d(0.20, 0.0, -0.02);     // m, body
  Eigen::Quaterniond body_to_camera = Eigen::Quaterniond::Identity();  // body -> optical (x right, y down, z fwd)
  double margin_px = 12.0;                                             // kept free at the image border
  double min_range = 0.3, max_range = 2.5;                             // m, along the optical axis
  // The arm, body frame: a tube from arm_root to the jaw centre arm_tip (a capsule of tube_radius)
  // and the jaw around its centre (a sphere of jaw_radius: the open fingertip circle).
  Eigen::Vector3d arm_root = Eigen::Vector3d(0.10, 0.0, -0.05);
  Eigen::Vector3d arm_tip = Eigen::Vector3d(0.84, 0.0, -0.05);
  double tube_radius = 0.02;  // m, the carbon tube (25 mm) and a margin
  double jaw_radius = 0.10;   // m
};

/// The optical frame looking along body +x with image y down (the convention of the sensor
/// descriptions), pitched down by `pitch_down` (rad).
Eigen::Quaterniond forwardLookingCamera(double pitch_down);

class ViewModel {
 public:
  explicit ViewModel(ViewModelParams params);
  /// True when `point` (world) projects inside the shrunk image, lies in the range band and the
  /// line of sight misses the arm, with the vehicle at `vehicle`.
  bool sees(const services::Pose& vehicle, const Eigen::Vector3d& point) const;
  const ViewModelParams& params() const { return p_; }

 private:
  ViewModelParams p_;
};

/// The shortest distance between segments [a0, a1] and [b0, b1].
double segmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                       const Eigen::Vector3d& b1);

}  // namespace dronebee::planning
