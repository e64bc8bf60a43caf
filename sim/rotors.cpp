#include "sim/rotors.hpp"

#include <algorithm>
#include <cmath>

namespace dronebee::sim {

Rotors::Rotors(const description::RotorParams& params) : p_(params), speeds_(params.positions.size(), 0.0) {}

void Rotors::update(double dt, const std::vector<double>& duty, double voltage, bool armed) {
  const double up = 1.0 - std::exp(-dt / p_.tau_up);
  const double down = 1.0 - std::exp(-dt / p_.tau_down);
  const double volts = std::max(0.0, voltage / p_.reference_voltage);
  for (std::size_t i = 0; i < speeds_.size(); ++i) {
    double target = 0.0;
    if (armed) {
      target = std::clamp(duty[i], 0.0, 1.0) * p_.max_speed * volts;
      target = std::max(target, p_.idle_speed);
    }
    // Exact solution of the first-order lag over dt with the input held.
    speeds_[i] += (target - speeds_[i]) * (target > speeds_[i] ? up : down);
  }
}

double Rotors::thrust(std::size_t i) const {
  return p_.thrust_coeff * speeds_[i] * speeds_[i];
}

double Rotors::shaftPower() const {
  double p = 0.0;
  for (double w : speeds_) p += p_.torque_coeff * w * w * w;
  return p;
}

Wrench Rotors::wrench(const BodyState& s, const Eigen::Vector3d& air_velocity_world) const {
  Wrench out;
  const Eigen::Vector3d v_air_body = s.orientation.conjugate() * (s.velocity - air_velocity_world);
  for (std::size_t i = 0; i < speeds_.size(); ++i) {
    const double w = speeds_[i];
    const Eigen::Vector3d& r = p_.positions[i];
    const Eigen::Vector3d v_hub = v_air_body + s.angular_velocity.cross(r);
    Eigen::Vector3d f(-p_.rotor_drag_coeff * w * v_hub.x(), -p_.rotor_drag_coeff * w * v_hub.y(),
                      p_.thrust_coeff * w * w);
    out.force += f;
    out.torque += r.cross(f);
    // A CCW rotor (spin +1) drags the air CCW, so the air torques the body CW (about -z).
    out.torque.z() -= p_.spin[i] * p_.torque_coeff * w * w;
  }
  return out;
}

double Rotors::maxThrust() const {
  return p_.thrust_coeff * p_.max_speed * p_.max_speed;
}

double Rotors::speedForThrust(double thrust) const {
  return std::sqrt(std::max(0.0, thrust) / p_.thrust_coeff);
}

}  // namespace dronebee::sim
