#include "sim/autopilot.hpp"

#include <algorithm>
#include <cmath>

namespace dronebee::sim {

namespace {

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return Eigen::Vector3d(m(2, 1), m(0, 2), m(1, 0));
}

double wrapAngle(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

}  // namespace

Autopilot::Autopilot(const description::AutopilotParams& params, const Rotors& rotors,
                     const Eigen::Matrix3d& nominal_inertia)
    : p_(params), rotors_(rotors), inertia_(nominal_inertia), duty_(rotors.count(), 0.0) {
  const description::RotorParams& rp = rotors.params();
  const std::size_t n = rotors.count();
  Eigen::MatrixXd a(4, n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& r = rp.positions[i];
    a(0, i) = 1.0;
    a(1, i) = r.y();
    a(2, i) = -r.x();
    a(3, i) = -rp.spin[i] * rp.torque_coeff / rp.thrust_coeff;
  }
  allocation_inverse_ = a.completeOrthogonalDecomposition().pseudoInverse();
}

void Autopilot::setCommand(const services::AttitudeCommand& command) {
  if (command.yaw_mode == services::YawMode::kRate && command_.yaw_mode != services::YawMode::kRate) {
    yaw_initialised_ = false;  // re-anchor the integrated yaw at the current heading
  }
  command_ = command;
  command_.roll = std::clamp(command.roll, -p_.max_tilt, p_.max_tilt);
  command_.pitch = std::clamp(command.pitch, -p_.max_tilt, p_.max_tilt);
  if (command.yaw_mode == services::YawMode::kRate) {
    command_.yaw = std::clamp(command.yaw, -p_.max_yaw_rate, p_.max_yaw_rate);
  }
  command_.thrust_percent = std::clamp(command.thrust_percent, 0.0, 100.0);
}

void Autopilot::reset() {
  integral_.setZero();
  yaw_initialised_ = false;
}

double Autopilot::thrustForPercent(double percent) const {
  return percent / 100.0 * rotors_.maxThrust() * static_cast<double>(rotors_.count());
}

const std::vector<double>& Autopilot::update(double dt, const Eigen::Quaterniond& attitude,
                                             const Eigen::Vector3d& body_rate) {
  const Eigen::Matrix3d r = attitude.toRotationMatrix();
  const double yaw_now = std::atan2(r(1, 0), r(0, 0));
  if (!yaw_initialised_) {
    yaw_setpoint_ = yaw_now;
    yaw_initialised_ = true;
  }
  Eigen::Vector3d rate_ff = Eigen::Vector3d::Zero();
  if (command_.yaw_mode == services::YawMode::kAngle) {
    yaw_setpoint_ = command_.yaw;
  } else {
    // Integrate the commanded rate, but never lead the actual heading by more than 0.2 rad, so a
    // yaw-rate command the airframe cannot follow does not wind up a heading error.
    yaw_setpoint_ = wrapAngle(yaw_setpoint_ + command_.yaw * dt);
    const double lead = wrapAngle(yaw_setpoint_ - yaw_now);
    yaw_setpoint_ = wrapAngle(yaw_now + std::clamp(lead, -0.2, 0.2));
    rate_ff = r.transpose() * Eigen::Vector3d(0, 0, command_.yaw);
  }
  const Eigen::Matrix3d rd = (Eigen::AngleAxisd(yaw_setpoint_, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(command_.pitch, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(command_.roll, Eigen::Vector3d::UnitX()))
                                 .toRotationMatrix();
  // Geometric attitude error (Lee et al. 2010), then P to a rate setpoint.
  const Eigen::Vector3d e_r = 0.5 * vee(rd.transpose() * r - r.transpose() * rd);
  Eigen::Vector3d rate_sp = -p_.attitude_kp.cwiseProduct(e_r) + rate_ff;
  rate_sp.z() = std::clamp(rate_sp.z(), -p_.max_yaw_rate, p_.max_yaw_rate);

  const Eigen::Vector3d e_w = rate_sp - body_rate;
  const bool on_ground_idle = command_.thrust_percent < 5.0;
  if (on_ground_idle) {
    integral_.setZero();  // like the DJI FC, no integrator wind-up while idling on the ground
  } else {
    // Anti-windup: axes the mixer had to cut back last period do not integrate.
    Eigen::Vector3d de = e_w * dt;
    if (saturated_rp_) de.head<2>().setZero();
    if (saturated_yaw_) de.z() = 0;
    integral_ = (integral_ + de)
                    .cwiseMax(-Eigen::Vector3d::Constant(p_.integrator_limit))
                    .cwiseMin(Eigen::Vector3d::Constant(p_.integrator_limit));
  }
  const Eigen::Vector3d rate_dot = dt > 0 ? ((body_rate - last_rate_) / dt).eval() : Eigen::Vector3d::Zero().eval();
  last_rate_ = body_rate;
  const Eigen::Vector3d ang_acc =
      p_.rate_kp.cwiseProduct(e_w) + p_.rate_ki.cwiseProduct(integral_) - p_.rate_kd.cwiseProduct(rate_dot);
  const Eigen::Vector3d torque = inertia_ * ang_acc + body_rate.cross(inertia_ * body_rate);

  // Mixer: collective first; torques scaled back (yaw first, then roll/pitch) until no motor
  // leaves [0, max thrust], so attitude authority is kept at the cost of yaw.
  const std::size_t n = rotors_.count();
  const double t_max = rotors_.maxThrust();
  const double collective = std::min(thrustForPercent(command_.thrust_percent), t_max * n);
  const Eigen::VectorXd base = allocation_inverse_.col(0) * collective;
  const Eigen::VectorXd rp = allocation_inverse_.col(1) * torque.x() + allocation_inverse_.col(2) * torque.y();
  const Eigen::VectorXd yw = allocation_inverse_.col(3) * torque.z();
  auto largestScale = [&](const Eigen::VectorXd& fixed, const Eigen::VectorXd& part) {
    double s = 1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double f = fixed(i), d = part(i);
      if (f + d > t_max && d > 0) s = std::min(s, std::max(0.0, (t_max - f) / d));
      if (f + d < 0 && d < 0) s = std::min(s, std::max(0.0, -f / d));
    }
    return s;
  };
  const double s_rp = largestScale(base, rp);
  const Eigen::VectorXd with_rp = base + s_rp * rp;
  const double s_y = largestScale(with_rp, yw);
  const Eigen::VectorXd thrusts = with_rp + s_y * yw;
  saturated_rp_ = s_rp < 1.0;
  saturated_yaw_ = s_y < 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = std::clamp(thrusts(i), 0.0, t_max);
    duty_[i] = std::sqrt(t / t_max);  // nominal (reference-voltage) thrust curve inverted
  }
  return duty_;
}

}  // namespace dronebee::sim
