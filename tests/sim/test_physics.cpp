// Vehicle physics: hover equilibrium, free fall, the off-centre apple's pitch torque, payload CoM
// shift, and battery sag.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sim/battery.hpp"
#include "sim/mass_properties.hpp"
#include "sim/rigid_body.hpp"
#include "sim/rotors.hpp"
#include "sim_test_util.hpp"

namespace dronebee::sim {
namespace {

using testing::defaultConfig;
using testing::run;
constexpr double kG = RigidBody::kGravity;

TEST(SimPhysics, HoverCommandHoldsTheVehicle) {
  SimulatorConfig c = defaultConfig();
  c.start_height = 1.5;
  Simulator sim(c, 1);
  services::AttitudeCommand cmd;
  cmd.thrust_percent = sim.hoverThrustPercent();
  EXPECT_GT(cmd.thrust_percent, 20.0);  // a plausible DJI hover throttle for 3.4 kg on 92 N
  EXPECT_LT(cmd.thrust_percent, 60.0);
  sim.setCommand(cmd);
  run(sim, 2.0);
  const double weight = sim.massProperties().mass * kG;
  EXPECT_NEAR(sim.massProperties().mass, 3.4, 1e-9);
  EXPECT_NEAR(sim.totalThrust(), weight, 2e-3 * weight);
  const services::VehicleState s = sim.groundTruth();
  EXPECT_NEAR(s.acceleration.z(), 0.0, 0.02);
  EXPECT_NEAR(s.velocity.norm(), 0.0, 0.05);
  EXPECT_NEAR(s.pose.position.z(), 1.5, 0.05);
}

TEST(SimPhysics, FreeFallFollowsGravity) {
  SimulatorConfig c = defaultConfig();
  c.start_height = 20.0;
  c.vehicle.aero.drag_area.setZero();
  c.vehicle.rotors.rotor_drag_coeff = 0.0;
  c.sensors.imu.accel_noise_density = 0.0;
  c.sensors.imu.accel_random_walk = 0.0;
  c.sensors.imu.accel_turn_on_bias = 0.0;
  c.sensors.imu.vibration_accel = 0.0;
  Simulator sim(c, 1);
  sim.setArmed(false);
  run(sim, 1.0);  // rotors spin down (tau_down = 60 ms: e^-16 of hover thrust left)
  sim.takeImu();
  const services::VehicleState a = sim.groundTruth();
  run(sim, 1.0);
  const services::VehicleState b = sim.groundTruth();
  const double t = 1.0;
  EXPECT_NEAR(b.pose.position.z(), a.pose.position.z() + a.velocity.z() * t - 0.5 * kG * t * t, 1e-4);
  EXPECT_NEAR(b.velocity.z(), a.velocity.z() - kG * t, 1e-4);
  EXPECT_NEAR(b.acceleration.z(), -kG, 1e-4);
  for (const services::ImuSample& s : sim.takeImu()) EXPECT_LT(s.accel.norm(), 1e-3);  // weightless
}

TEST(SimPhysics, AppleAtTheJawPitchesWithTwoPointFourSevenNewtonMetres) {
  const SimulatorConfig c = defaultConfig();
  const MassProperties empty = combine({c.vehicle.airframe, c.vehicle.gripper});
  const description::RigidPart apple = solidSphere(0.300, 0.04, Eigen::Vector3d(0.84, 0, 0));
  const MassProperties loaded = combine({c.vehicle.airframe, c.vehicle.gripper, apple});
  // Gravity torque about the origin is (sum m_i c_i) x g; only the apple's share changes.
  const Eigen::Vector3d g(0, 0, -kG);
  const Eigen::Vector3d tau = (loaded.mass * loaded.com - empty.mass * empty.com).cross(g);
  EXPECT_NEAR(tau.y(), 0.300 * kG * 0.84, 1e-9);
  EXPECT_NEAR(tau.y(), 2.47, 0.005);
  EXPECT_NEAR((empty.mass * empty.com).cross(g).norm(), 0.0, 1e-9);  // empty vehicle balanced
  // The Newton-Euler solver about the (non-CoM) origin agrees: lift = weight plus a counter-torque
  // of exactly -2.47 N m give zero linear and angular acceleration.
  RigidBody body;
  body.setMassProperties(loaded);
  Wrench w;
  w.force = Eigen::Vector3d(0, 0, loaded.mass * kG);
  w.torque = Eigen::Vector3d(0, -0.300 * kG * 0.84, 0);
  const BodyAcceleration acc = body.accelerations(BodyState{}, w);
  EXPECT_NEAR(acc.linear_world.norm(), 0.0, 1e-9);
  EXPECT_NEAR(acc.angular_body.norm(), 0.0, 1e-9);
}

TEST(SimPhysics, AttachPayloadUpdatesTheCompositeLikeAGraspAndPitchesWithTwoPointFourSevenNewtonMetres) {
  SimulatorConfig c = defaultConfig();
  c.start_height = 1.2;
  c.enable_pose_sensor = false;
  Simulator sim(c, 3);
  const MassTruth empty = sim.massProperties();
  EXPECT_FALSE(sim.hasPayload());
  const double hover_empty = sim.hoverThrustPercent();
  // A 300 g apple (4 cm radius) at the gripper tip: 0.84 m along the roll axis.
  const Eigen::Vector3d tip(0.84, 0.0, 0.0);
  sim.attachPayload(0.300, tip, 0.04);
  EXPECT_TRUE(sim.hasPayload());
  const MassTruth loaded = sim.massProperties();
  // Exactly what the grasp path computes for an apple held at that offset.
  const MassProperties grasp = combine({c.vehicle.airframe, c.vehicle.gripper, solidSphere(0.300, 0.04, tip)});
  EXPECT_NEAR(loaded.mass, grasp.mass, 1e-12);
  EXPECT_NEAR(loaded.mass, empty.mass + 0.3, 1e-12);
  EXPECT_NEAR((loaded.com - grasp.com).norm(), 0.0, 1e-12);
  EXPECT_NEAR((loaded.inertia - grasp.inertia_origin).norm(), 0.0, 1e-12);
  EXPECT_NEAR(loaded.com.x(), 0.3 * 0.84 / 3.7, 1e-9);
  // Gravity torque about the origin: 0.3 kg x g x 0.84 m = 2.47 N m, nose down (+y in FLU).
  const Eigen::Vector3d g(0, 0, -kG);
  const Eigen::Vector3d tau = (loaded.mass * loaded.com - empty.mass * empty.com).cross(g);
  EXPECT_NEAR(tau.y(), 0.300 * kG * 0.84, 1e-9);
  EXPECT_NEAR(tau.y(), 2.47, 0.005);
  EXPECT_NEAR(tau.x(), 0.0, 1e-12);
  EXPECT_NEAR(tau.z(), 0.0, 1e-12);
  // The hover command grows with the weight, and the untold flight controller gets kicked nose down.
  EXPECT_GT(sim.hoverThrustPercent(), hover_empty);
  services::AttitudeCommand level;
  level.thrust_percent = hover_empty;
  sim.setCommand(level);
  run(sim, 0.05);
  EXPECT_GT(sim.groundTruth().angular_velocity.y(), 0.05);
  // Detaching restores the empty vehicle exactly.
  sim.detachPayload();
  EXPECT_FALSE(sim.hasPayload());
  const MassTruth again = sim.massProperties();
  EXPECT_NEAR(again.mass, empty.mass, 1e-12);
  EXPECT_NEAR((again.com - empty.com).norm(), 0.0, 1e-12);
  EXPECT_NEAR((again.inertia - empty.inertia).norm(), 0.0, 1e-12);
  EXPECT_THROW(sim.attachPayload(-1.0, tip), std::invalid_argument);
}

TEST(SimPhysics, EmptyVehicleIsBalancedAndPayloadShiftsTheCentreOfMass) {
  const SimulatorConfig c = defaultConfig();
  const MassProperties empty = combine({c.vehicle.airframe, c.vehicle.gripper});
  EXPECT_NEAR(empty.mass, 3.4, 1e-12);
  EXPECT_NEAR(empty.com.x(), 0.0, 1e-9);
  const MassProperties loaded =
      combine({c.vehicle.airframe, c.vehicle.gripper, solidSphere(0.3, 0.04, c.vehicle.jaw.jaw_center)});
  EXPECT_NEAR(loaded.com.x(), 0.3 * 0.84 / 3.7, 1e-9);
  EXPECT_GT(loaded.inertia_origin(1, 1), empty.inertia_origin(1, 1) + 0.3 * 0.84 * 0.84 - 1e-9);
}

TEST(SimPhysics, HalfChargedBatteryGivesVisiblyLessThrustForTheSameCommand) {
  auto thrustAt = [](double soc, double* volts) {
    SimulatorConfig c = defaultConfig();
    c.start_height = 10.0;
    c.vehicle.battery.initial_soc = soc;
    Simulator sim(c, 1);
    services::AttitudeCommand cmd;
    cmd.thrust_percent = 40.0;
    sim.setCommand(cmd);
    run(sim, 0.5);  // rotors settle (several tau)
    *volts = sim.battery().voltage;
    return sim.totalThrust();
  };
  double v_full = 0, v_half = 0;
  const double full = thrustAt(1.0, &v_full);
  const double half = thrustAt(0.5, &v_half);
  const double ratio = half / full;
  EXPECT_LT(ratio, 0.90);  // visibly less: ~16 % lower
  EXPECT_GT(ratio, 0.75);
  // Open-loop ESC: speed ~ duty x voltage, thrust ~ speed^2.
  EXPECT_NEAR(ratio, (v_half / v_full) * (v_half / v_full), 0.01);
}

TEST(SimPhysics, BatteryFollowsTheOcvCurveAndSagsUnderLoad) {
  const SimulatorConfig c = defaultConfig();
  description::BatteryParams p = c.vehicle.battery;
  Battery b(p);
  EXPECT_NEAR(b.openCircuitVoltage(), 6 * 4.20, 1e-9);
  b.setStateOfCharge(0.5);
  EXPECT_NEAR(b.openCircuitVoltage(), 6 * 3.84, 1e-9);
  const double soc0 = b.stateOfCharge();
  b.update(60.0, 600.0);  // one minute at 600 W shaft power
  EXPECT_LT(b.terminalVoltage(), b.openCircuitVoltage());
  const double current = (600.0 / p.powertrain_efficiency + p.avionics_power) / b.terminalVoltage();
  EXPECT_NEAR(b.current(), current, 1e-9);
  EXPECT_NEAR(soc0 - b.stateOfCharge(), current * 60.0 / 3600.0 / p.capacity_ah, 1e-9);
}

TEST(SimPhysics, RotorsLagWithSeparateUpAndDownConstants) {
  description::RotorParams p = defaultConfig().vehicle.rotors;
  Rotors r(p);
  const std::vector<double> full(4, 1.0), none(4, 0.0);
  r.update(p.tau_up, full, p.reference_voltage, true);  // one time constant from rest
  EXPECT_NEAR(r.speeds()[0], p.max_speed * (1 - std::exp(-1.0)), 1e-6);
  r.setSpeeds(std::vector<double>(4, p.max_speed));
  r.update(p.tau_down, none, p.reference_voltage, false);
  EXPECT_NEAR(r.speeds()[0], p.max_speed * std::exp(-1.0), 1e-6);
  r.setSpeeds(std::vector<double>(4, p.max_speed));
  EXPECT_NEAR(r.thrust(0), p.thrust_coeff * p.max_speed * p.max_speed, 1e-12);
  // "1.2 kg at 70 % motor spin" (paper): 4 rotors at 0.7 max speed lift 3.4 + 1.2 kg.
  EXPECT_NEAR(4 * p.thrust_coeff * std::pow(0.7 * p.max_speed, 2), 4.6 * kG, 0.05);
}

TEST(SimPhysics, AttitudeLoopTracksRollPitchAndYawRate) {
  SimulatorConfig c = defaultConfig();
  c.start_height = 5.0;
  Simulator sim(c, 1);
  services::AttitudeCommand cmd;
  cmd.thrust_percent = sim.hoverThrustPercent() * 1.05;
  cmd.roll = 10.0 * M_PI / 180;
  cmd.pitch = -5.0 * M_PI / 180;
  cmd.yaw = 30.0 * M_PI / 180;
  sim.setCommand(cmd);
  run(sim, 5.0);
  Eigen::Vector3d ypr = sim.groundTruth().pose.orientation.toRotationMatrix().eulerAngles(2, 1, 0);
  EXPECT_NEAR(ypr(0), cmd.yaw, 0.01);
  EXPECT_NEAR(ypr(1), cmd.pitch, 0.01);
  EXPECT_NEAR(ypr(2), cmd.roll, 0.01);
  cmd.yaw_mode = services::YawMode::kRate;
  cmd.yaw = 300.0 * M_PI / 180;  // clamped to 150 deg/s
  cmd.roll = cmd.pitch = 0;
  sim.setCommand(cmd);
  run(sim, 6.0);  // weak yaw authority (drag torque only): slow spin-up, like a big DJI frame
  const Eigen::Vector3d w_world = sim.groundTruth().pose.orientation * sim.groundTruth().angular_velocity;
  EXPECT_NEAR(w_world.z(), 150.0 * M_PI / 180, 0.05);
}

TEST(SimPhysics, RestsOnTheFloorWhenDisarmedAndTakesOff) {
  SimulatorConfig c = defaultConfig();
  Simulator sim(c, 1);
  run(sim, 1.0);
  const double z0 = sim.groundTruth().pose.position.z();
  EXPECT_NEAR(sim.groundTruth().velocity.norm(), 0.0, 1e-3);
  sim.setArmed(true);
  services::AttitudeCommand cmd;
  cmd.thrust_percent = sim.hoverThrustPercent() * 1.2;
  sim.setCommand(cmd);
  run(sim, 2.0);
  EXPECT_GT(sim.groundTruth().pose.position.z(), z0 + 0.5);
}

TEST(SimPhysics, ForcePulseOfFifteenNewtonsPushesTheVehicle) {
  SimulatorConfig c = defaultConfig();
  c.start_height = 3.0;
  c.vehicle.aero.drag_area.setZero();
  c.vehicle.rotors.rotor_drag_coeff = 0.0;
  Simulator sim(c, 1);
  ForcePulse p;
  p.start = bt::fromSeconds(0.1);
  p.duration = 0.2;
  p.direction = Eigen::Vector3d(0, 1, 0);
  sim.addForcePulse(p);  // 15 N default, rectangle
  run(sim, 0.2);
  EXPECT_NEAR(sim.groundTruth().acceleration.y(), 15.0 / 3.4, 0.05);
  run(sim, 0.2);
  // Impulse 15 N x 0.2 s on 3.4 kg (the level attitude loop does not resist translation).
  EXPECT_NEAR(sim.groundTruth().velocity.y(), 3.0 / 3.4, 0.03);
  EXPECT_NEAR(
      pulseForce(ForcePulse{0, 1.0, 15.0, Eigen::Vector3d::UnitX(), PulseShape::kHalfSine}, bt::fromSeconds(0.5)).x(),
      15.0, 1e-9);
  EXPECT_NEAR(
      pulseForce(ForcePulse{0, 1.0, 15.0, Eigen::Vector3d::UnitX(), PulseShape::kTriangle}, bt::fromSeconds(0.25)).x(),
      7.5, 1e-9);
}

}  // namespace
}  // namespace dronebee::sim
