#include "sim/rigid_body.hpp"

namespace dronebee::sim {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

struct Derivative {
  Eigen::Vector3d dp, dv;
  Eigen::Vector4d dq;  // (x, y, z, w) coefficient order, as Eigen stores them
  Eigen::Vector3d dw;
};

BodyState advance(const BodyState& s, const Derivative& d, double h) {
  BodyState out;
  out.position = s.position + h * d.dp;
  out.velocity = s.velocity + h * d.dv;
  out.orientation.coeffs() = s.orientation.coeffs() + h * d.dq;
  out.orientation.normalize();
  out.angular_velocity = s.angular_velocity + h * d.dw;
  return out;
}

}  // namespace

void RigidBody::setMassProperties(const MassProperties& mp) {
  mp_ = mp;
  Eigen::Matrix<double, 6, 6> m;
  const Eigen::Matrix3d cx = skew(mp.com);
  m.topLeftCorner<3, 3>() = mp.mass * Eigen::Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -mp.mass * cx;
  m.bottomLeftCorner<3, 3>() = mp.mass * cx;
  m.bottomRightCorner<3, 3>() = mp.inertia_origin;
  spatial_inverse_ = m.inverse();  // symmetric positive definite; computed once per mass change
}

BodyAcceleration RigidBody::accelerations(const BodyState& s, const Wrench& w) const {
  const Eigen::Matrix3d r = s.orientation.toRotationMatrix();
  const Eigen::Vector3d& om = s.angular_velocity;
  const Eigen::Vector3d gravity_body = r.transpose() * Eigen::Vector3d(0, 0, -kGravity * mp_.mass);
  Eigen::Matrix<double, 6, 1> rhs;
  rhs.head<3>() = w.force + gravity_body - mp_.mass * om.cross(om.cross(mp_.com));
  rhs.tail<3>() = w.torque + mp_.com.cross(gravity_body) - om.cross(mp_.inertia_origin * om);
  const Eigen::Matrix<double, 6, 1> acc = spatial_inverse_ * rhs;
  BodyAcceleration out;
  out.linear_world = r * acc.head<3>();
  out.angular_body = acc.tail<3>();
  return out;
}

void RigidBody::step(double dt, const WrenchFn& wrench) {
  auto derive = [&](const BodyState& s) {
    const BodyAcceleration a = accelerations(s, wrench(s));
    Derivative d;
    d.dp = s.velocity;
    d.dv = a.linear_world;
    const Eigen::Quaterniond omega(0, s.angular_velocity.x(), s.angular_velocity.y(), s.angular_velocity.z());
    d.dq = 0.5 * (s.orientation * omega).coeffs();
    d.dw = a.angular_body;
    return d;
  };
  const BodyState& s0 = state_;
  const Derivative k1 = derive(s0);
  const Derivative k2 = derive(advance(s0, k1, 0.5 * dt));
  const Derivative k3 = derive(advance(s0, k2, 0.5 * dt));
  const Derivative k4 = derive(advance(s0, k3, dt));
  Derivative sum;
  sum.dp = (k1.dp + 2 * k2.dp + 2 * k3.dp + k4.dp) / 6.0;
  sum.dv = (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv) / 6.0;
  sum.dq = (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq) / 6.0;
  sum.dw = (k1.dw + 2 * k2.dw + 2 * k3.dw + k4.dw) / 6.0;
  state_ = advance(s0, sum, dt);
}

}  // namespace dronebee::sim
