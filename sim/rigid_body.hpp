#pragma once
// 6-DoF rigid body, Newton-Euler about the airframe origin O (not the CoM, which moves when a
// payload attaches), integrated with classical RK4.
//
// With c the CoM offset from O (body), I_O the inertia about O, a the acceleration of O and alpha
// the angular acceleration (both in body axes), the equations are
//   m a - m [c]x alpha     = F - m w x (w x c)
//   m [c]x a + I_O alpha   = tau_O - w x (I_O w)
// i.e. the 6x6 spatial inertia times [a; alpha]. F and tau_O include gravity (acting at the CoM).
#include <functional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/mass_properties.hpp"

namespace dronebee::sim {

struct BodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // of O, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               // of O, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // body
};

/// External wrench in body axes, torque about O. Gravity is added by the body itself.
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

struct BodyAcceleration {
  Eigen::Vector3d linear_world = Eigen::Vector3d::Zero();  // of O, world, includes gravity
  Eigen::Vector3d angular_body = Eigen::Vector3d::Zero();
};

class RigidBody {
 public:
  using WrenchFn = std::function<Wrench(const BodyState&)>;
  static constexpr double kGravity = 9.80665;

  void setMassProperties(const MassProperties& mp);
  const MassProperties& massProperties() const { return mp_; }
  BodyState& state() { return state_; }
  const BodyState& state() const { return state_; }

  /// Accelerations at `s` under the external wrench `w` (plus gravity).
  BodyAcceleration accelerations(const BodyState& s, const Wrench& w) const;
  /// One RK4 step of length dt; the wrench is re-evaluated at every stage.
  void step(double dt, const WrenchFn& wrench);

 private:
  MassProperties mp_;
  Eigen::Matrix<double, 6, 6> spatial_inverse_ = Eigen::Matrix<double, 6, 6>::Identity();
  BodyState state_;
};

}  // namespace dronebee::sim
