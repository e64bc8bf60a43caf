#pragma once
// A small vehicle model for closed-loop controller tests: point mass with thrust along body z,
// attitude following the command with a first-order lag (an ideal autopilot), thrust following
// the percent command with a motor lag. Exact, deterministic, no noise. The simulator in sim/ is
// the real test bed; this keeps the control tests independent of it.
#include <Eigen/Geometry>

#include "services/attitude_command.hpp"
#include "services/geometry.hpp"

namespace dronebee::control::testing {

struct PointMassPlant {
  double mass = 3.4;                                         // kg
  double newtons_per_percent = 0.7;                          // N/%
  double attitude_tau = 0.05;                                // s
  double thrust_tau = 0.03;                                  // s
  Eigen::Vector3d external_force = Eigen::Vector3d::Zero();  // N, world
  double ground_z = 0.0;

  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  double thrust = 0.0;  // N
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  bt::Nanoseconds stamp = 0;

  Eigen::Quaterniond orientation() const {
    return Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
  }

  void step(const services::AttitudeCommand& cmd, double dt) {
    const double ka = 1.0 - std::exp(-dt / attitude_tau);
    const double kt = 1.0 - std::exp(-dt / thrust_tau);
    rpy += ka * (Eigen::Vector3d(cmd.roll, cmd.pitch, cmd.yaw) - rpy);
    thrust += kt * (cmd.thrust_percent * newtons_per_percent - thrust);
    const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
    acceleration = orientation() * Eigen::Vector3d(0, 0, thrust / mass) + gravity + external_force / mass;
    bool on_ground = position.z() <= ground_z + 1e-9 && acceleration.z() <= 0.0;
    if (on_ground) {
      acceleration.setZero();
      velocity.setZero();
      position.z() = ground_z;
    }
    velocity += acceleration * dt;
    position += velocity * dt;
    stamp += bt::fromSeconds(dt);
  }

  services::VehicleState state() const {
    services::VehicleState s;
    s.stamp = stamp;
    s.pose.position = position;
    s.pose.orientation = orientation();
    s.velocity = velocity;
    s.acceleration = acceleration;
    return s;
  }
};

}  // namespace dronebee::control::testing
