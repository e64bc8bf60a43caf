#pragma once
// Ground truth the simulator hands out on request: apples and what each camera frame shows of them
// (boxes and an instance mask), i.e. what a fruit detector is trained and scored on. Plain buffers,
// no OpenCV, so any layer may include it.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "bt_core/clock.hpp"

namespace dronebee::services {

/// Where an apple is in its life on the rig.
enum class AppleStatus {
  kOnStem,     // hanging, free
  kGripped,    // in the jaw, still attached to its stem (a pull will detach it)
  kHarvested,  // in the jaw and off the stem: its weight loads the vehicle
  kDelivered,  // released inside the delivery spot
  kDropped,    // released (or slipped) anywhere else
};

/// What the jaw holds, in the paper's terms.
enum class GraspKind {
  kNone,
  kFull,     // apple inside the finger cavity
  kPartial,  // apple held by the fingertips only (centre outside the cavity)
  kTrellis,  // the jaw closed on trellis wood: the paper's failure mode, the vehicle is tethered
};

struct AppleTruth {
  int id = 0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // m, world (ENU), includes sway
  double radius = 0.0;                               // m
  double mass = 0.0;                                 // kg
  AppleStatus status = AppleStatus::kOnStem;
  double visibility = 1.0;  // 0..1, the fraction left unoccluded by leaves placed in front (by seed)
};

/// One apple as seen in one frame (pixel bounds inclusive; only apples with visible pixels listed).
struct AppleBox {
  int id = 0;
  int x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  int visible_pixels = 0;
  double visible_fraction = 0.0;  // visible pixels / pixels it would cover without occluders
  double center_depth = 0.0;      // m, optical-axis depth of the apple centre
};

struct FrameLabels {
  bt::Nanoseconds stamp = 0;
  std::vector<AppleBox> boxes;
  int width = 0;
  int height = 0;
  /// Row-major, one value per pixel: 0 = not an apple, otherwise apple id + 1.
  std::vector<std::uint16_t> instance_mask;
};

}  // namespace dronebee::services
