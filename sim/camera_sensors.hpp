#pragma once
// The rendering sensors: the stereo pair (grey, global shutter, distortion from calibration,
// optional capture skew) and the RGB-D camera (colour, registered depth with the D435i-like error
// model, and ground-truth apple boxes/masks). Each camera renders an undistorted pinhole canvas
// large enough to cover its distorted field of view, then resamples it through the lens model.
#include <cstdint>
#include <memory>
#include <vector>

#include "description/sensor_params.hpp"
#include "description/vehicle_params.hpp"
#include "services/camera_frames.hpp"
#include "services/geometry.hpp"
#include "sim/labelled_frame.hpp"
#include "sim/random.hpp"
#include "sim/renderer.hpp"
#include "sim/world.hpp"

namespace dronebee::sim {

class CameraSensors {
 public:
  CameraSensors(const description::SensorParams& params, const World& world, std::uint64_t seed);
  ~CameraSensors();

  /// One grey image from `mount` at the body pose (stereo cameras).
  services::Image renderGrey(int camera_index, const services::Pose& body, bt::Nanoseconds stamp);
  /// Colour + depth (+ labels) from the RGB-D camera at the body pose.
  LabelledRgbdFrame renderRgbd(const services::Pose& body, bt::Nanoseconds stamp, bool labels);
  /// Noise-free optical-axis depth (m) of the RGB-D camera, for tests (same geometry as frames).
  std::vector<float> renderTrueDepth(const services::Pose& body);
  /// The vehicle's own visible parts (arm, jaw) in the body frame; drawn by the cameras whose
  /// draw_vehicle is set, at the body pose of each frame. Empty = none.
  void setVehicleParts(std::vector<PaintedBox> body_frame_parts);

 private:
  struct Channel;
  const Renderer& renderer() const { return *renderer_; }
  std::unique_ptr<Renderer> renderer_;
  std::vector<std::unique_ptr<Channel>> channels_;  // 0 = cam0, 1 = cam1, 2 = RGB-D colour
  description::SensorParams params_;
  const World& world_;
  PixelNoise depth_noise_;
  std::vector<PaintedBox> vehicle_parts_;  // body frame
  std::vector<PaintedBox> parts_world_;    // scratch: at the current frame's pose
  const std::vector<PaintedBox>& partsAt(const services::Pose& body, bool draw);
};

/// The arm and jaw as boxes in the body frame, from the jaw parameters and the current fingertip
/// circle radius: a 25 mm square carbon tube along body x from the frame to the jaw hub, the hub,
/// and three fingers (at 90, 210, 330 deg about the jaw axis) spanning the jaw's grasp length
/// just outside the fingertip circle, each with a spoke back to the hub.
std::vector<PaintedBox> vehicleParts(const description::GripperParams& jaw, double jaw_radius);

}  // namespace dronebee::sim
