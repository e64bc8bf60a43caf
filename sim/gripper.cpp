#include "sim/gripper.hpp"

#include <algorithm>
#include <cmath>

#include "services/segment_geometry.hpp"

namespace dronebee::sim {

namespace {
constexpr double kGravity = 9.80665;
using services::AppleStatus;
using services::GraspKind;
}  // namespace

Eigen::Vector3d closestOnSecondSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                       const Eigen::Vector3d& q1) {
  return services::closestPointsOfSegments(p0, p1, q0, q1).second;
}

Gripper::Gripper(const description::GripperParams& params, double detach_force, std::uint64_t seed)
    : p_(params), detach_force_(detach_force), rng_(seed, "gripper") {}

void Gripper::setTarget(double stroke) {
  target_ = std::clamp(stroke, 0.0, p_.stroke_max);
}

double Gripper::jawRadius(double stroke) const {
  return p_.jaw_open_radius - (p_.jaw_open_radius - p_.jaw_closed_radius) * stroke / p_.stroke_max;
}

double Gripper::strokeForRadius(double radius) const {
  const double s = (p_.jaw_open_radius - radius) / (p_.jaw_open_radius - p_.jaw_closed_radius) * p_.stroke_max;
  return std::clamp(s, 0.0, p_.stroke_max);
}

Eigen::Vector3d Gripper::jawWorld(const BodyState& s) const {
  return s.position + s.orientation * p_.jaw_center;
}

void Gripper::update(double dt, const BodyState& s, World& world) {
  payload_changed_ = false;
  const double prev = stroke_;
  const double step = p_.speed * dt;
  stroke_ += std::clamp(target_ - stroke_, -step, step);
  const bool holding = grasp_ != GraspKind::kNone;
  if (holding) {
    if (stroke_ > contact_stroke_) stroke_ = contact_stroke_;  // stalled on the object
    // Opening frees the object; so does a full-open command when the object was caught at the
    // open end of the stroke (contact at stroke 0: the stroke cannot drop below the contact).
    const bool caught_at_open_end = contact_stroke_ <= p_.release_margin;
    if (stroke_ < contact_stroke_ - p_.release_margin || (caught_at_open_end && target_ <= 0.0)) release(s, world);
  } else if (stroke_ > prev) {
    // Fingers closing: find the first object they touch (largest contact radius) this step.
    const double r_prev = jawRadius(prev), r_now = jawRadius(stroke_);
    const Eigen::Vector3d jaw = jawWorld(s);
    const Eigen::Vector3d axis = s.orientation * Eigen::Vector3d::UnitX();
    const double half = 0.5 * p_.finger_length;
    double best_r = -1.0;
    GraspKind best_kind = GraspKind::kNone;
    int best_apple = -1;
    for (const Apple& a : world.apples()) {
      if (a.status != AppleStatus::kOnStem) continue;
      const Eigen::Vector3d d = a.center - jaw;
      const double along = d.dot(axis);
      const double rho = (d - along * axis).norm();
      if (std::abs(along) > half || rho >= r_prev) continue;
      const double section = std::sqrt(std::max(a.radius * a.radius - along * along, 0.09 * a.radius * a.radius));
      const double r_contact = std::max(rho + section, p_.jaw_closed_radius);
      if (r_now <= r_contact && r_contact > best_r) {
        best_r = r_contact;
        best_apple = a.id;
        best_kind = (rho <= p_.full_capture_offset && std::abs(along) <= p_.full_capture_offset) ? GraspKind::kFull
                                                                                                 : GraspKind::kPartial;
      }
    }
    for (const Batten& b : world.battens()) {
      // Wood counts when it crosses the fingers' axial span inside the fingertip circle.
      const Eigen::Vector3d q = closestOnSecondSegment(jaw - half * axis, jaw + half * axis, b.a, b.b);
      const double along = (q - jaw).dot(axis);
      const double rho = ((q - jaw) - along * axis).norm();
      if (std::abs(along) > half + b.half_thickness || rho >= r_prev) continue;
      const double r_contact = std::max(rho + b.half_thickness, p_.jaw_closed_radius);
      if (r_now <= r_contact && r_contact > best_r) {
        best_r = r_contact;
        best_kind = GraspKind::kTrellis;
        best_apple = -1;
      }
    }
    if (best_kind != GraspKind::kNone) {
      grasp_ = best_kind;
      contact_stroke_ = strokeForRadius(best_r);
      stroke_ = std::min(stroke_, contact_stroke_);
      if (best_kind == GraspKind::kTrellis) {
        anchor_ = jaw;
      } else {
        Apple& a = world.apples()[static_cast<std::size_t>(best_apple)];
        apple_id_ = best_apple;
        apple_offset_ = s.orientation.conjugate() * (a.center - s.position);
        a.status = AppleStatus::kGripped;
        a.velocity.setZero();
        payload_changed_ = true;
      }
    }
  }
  if (apple_id_ < 0) return;
  // A held apple moves with the jaw; while on its stem the stem force decides detach or slip.
  Apple& a = world.apples()[static_cast<std::size_t>(apple_id_)];
  a.center = s.position + s.orientation * apple_offset_;
  a.velocity = s.velocity + s.orientation * s.angular_velocity.cross(apple_offset_);
  if (a.status == AppleStatus::kGripped) {
    const double pull = stemForce(s, world).norm();
    const double hold = grasp_ == GraspKind::kFull ? p_.grip_force_full : p_.grip_force_partial;
    if (pull > detach_force_) {
      a.status = AppleStatus::kHarvested;
    } else if (pull > hold) {
      release(s, world);  // slipped out of the fingers, back on its stem
    }
  }
}

void Gripper::release(const BodyState& s, World& world) {
  if (apple_id_ >= 0) {
    Apple& a = world.apples()[static_cast<std::size_t>(apple_id_)];
    // A held apple is where the jaw holds it now (the world copy is refreshed only after each
    // physics step, so it can lag a teleport or a release in the same step).
    if (a.status != AppleStatus::kGripped) a.center = s.position + s.orientation * apple_offset_;
    if (a.status == AppleStatus::kGripped) {
      a.status = AppleStatus::kOnStem;  // still attached: swings back
      a.velocity.setZero();
    } else {
      const WorldParams& w = world.params();
      const Eigen::Vector2d off = (a.center - w.delivery).head<2>();
      a.status = off.norm() <= w.delivery_radius ? AppleStatus::kDelivered : AppleStatus::kDropped;
      a.center.z() = a.radius;  // falls straight down onto the floor (or into the basket)
      a.velocity.setZero();
    }
    payload_changed_ = true;
  }
  grasp_ = GraspKind::kNone;
  apple_id_ = -1;
}

Eigen::Vector3d Gripper::stemForce(const BodyState& s, const World& world) const {
  if (apple_id_ < 0) return Eigen::Vector3d::Zero();
  const Apple& a = world.apples()[static_cast<std::size_t>(apple_id_)];
  if (a.status != AppleStatus::kGripped) return Eigen::Vector3d::Zero();
  const AppleLayoutParams& ap = world.params().apples;
  const Eigen::Vector3d p = s.position + s.orientation * apple_offset_;
  const Eigen::Vector3d v = s.velocity + s.orientation * s.angular_velocity.cross(apple_offset_);
  const double c = 2.0 * ap.stem_damping_ratio * std::sqrt(ap.stem_stiffness * a.mass);
  // At rest the stem carries the apple's weight; displacement adds an elastic pull.
  return Eigen::Vector3d(0, 0, a.mass * kGravity) - ap.stem_stiffness * (p - a.rest_center) - c * v;
}

Wrench Gripper::contactWrench(const BodyState& s, const World& world) const {
  Wrench w;
  Eigen::Vector3d f_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  if (grasp_ == GraspKind::kTrellis) {
    point = p_.jaw_center;
    const Eigen::Vector3d j = s.position + s.orientation * point;
    const Eigen::Vector3d v = s.velocity + s.orientation * s.angular_velocity.cross(point);
    f_world = -p_.trellis_stiffness * (j - anchor_) - p_.trellis_damping * v;
  } else if (apple_id_ >= 0) {
    point = apple_offset_;
    f_world = stemForce(s, world);
  } else {
    return w;
  }
  w.force = s.orientation.conjugate() * f_world;
  w.torque = point.cross(w.force);
  return w;
}

services::GripperFeedback Gripper::feedback(bt::Nanoseconds stamp) {
  services::GripperFeedback fb;
  fb.stamp = stamp;
  const double span = p_.feedback_v_max - p_.feedback_v_min;
  double volts = p_.feedback_v_min + span * stroke_ / p_.stroke_max + p_.feedback_noise * rng_.gaussian();
  const double lsb = p_.feedback_v_max / static_cast<double>(1 << p_.adc_bits);
  volts = std::clamp(std::round(volts / lsb) * lsb, std::min(0.0, p_.feedback_v_min), p_.feedback_v_max);
  fb.feedback_volts = volts;
  fb.stroke = std::clamp((volts - p_.feedback_v_min) / span * p_.stroke_max, 0.0, p_.stroke_max);
  return fb;
}

}  // namespace dronebee::sim
