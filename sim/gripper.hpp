#pragma once
// The off-centre gripper: an Actuonix P16-P class linear actuator (finite speed, potentiometer
// feedback read by an ADC) driving a three-finger jaw whose fingertip circle shrinks linearly with
// the stroke. Grasping is geometric: fingers close around the jaw axis (body x) over +-finger/2;
// the first object they touch stops the stroke and is held.
//  - An apple whose centre lies in the fingertip circle is gripped: fully if its centre is within
//    full_capture_offset of the jaw centre (inside the cavity), otherwise partially (fingertips).
//  - Trellis wood inside the fingers is gripped instead if touched first: the vehicle is then
//    tethered to the rig by a spring-damper (the paper's failure mode).
// A gripped apple is rigid with the vehicle (its mass joins the composite) and its stem pulls back
// with a spring-damper until the stem force passes the detach force; a grasp slips if that force
// passes the grip's holding force first. Opening past the contact stroke lets go.
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "description/vehicle_params.hpp"
#include "services/gripper_feedback.hpp"
#include "services/ground_truth.hpp"
#include "sim/random.hpp"
#include "sim/rigid_body.hpp"
#include "sim/world.hpp"

namespace dronebee::sim {

/// Closest points between segments p0-p1 and q0-q1: returns the point on q0-q1.
Eigen::Vector3d closestOnSecondSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                       const Eigen::Vector3d& q1);

class Gripper {
 public:
  Gripper(const description::GripperParams& params, double detach_force, std::uint64_t seed);

  void setTarget(double stroke);
  double target() const { return target_; }
  double stroke() const { return stroke_; }
  double jawRadius(double stroke) const;
  double jawRadius() const { return jawRadius(stroke_); }
  services::GraspKind grasp() const { return grasp_; }
  int appleId() const { return apple_id_; }
  /// Held apple's centre in body axes (valid while an apple is held).
  const Eigen::Vector3d& appleOffset() const { return apple_offset_; }
  /// True when the payload changed in the last update (mass properties must be recomputed).
  bool payloadChanged() const { return payload_changed_; }

  /// Moves the actuator by dt and resolves contacts with the world at the vehicle state `s`.
  void update(double dt, const BodyState& s, World& world);
  /// Force of the stem or the trellis tether on the vehicle, at state `s` (body axes, about O).
  Wrench contactWrench(const BodyState& s, const World& world) const;
  /// Stem force on the held apple (world, N), zero if none is held on its stem.
  Eigen::Vector3d stemForce(const BodyState& s, const World& world) const;
  services::GripperFeedback feedback(bt::Nanoseconds stamp);

 private:
  double strokeForRadius(double radius) const;
  void release(const BodyState& s, World& world);
  Eigen::Vector3d jawWorld(const BodyState& s) const;

  description::GripperParams p_;
  double detach_force_;
  Rng rng_;
  double stroke_ = 0.0;
  double target_ = 0.0;
  services::GraspKind grasp_ = services::GraspKind::kNone;
  int apple_id_ = -1;
  double contact_stroke_ = 0.0;
  Eigen::Vector3d apple_offset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d anchor_ = Eigen::Vector3d::Zero();  // trellis tether anchor, world
  bool payload_changed_ = false;
};

}  // namespace dronebee::sim
