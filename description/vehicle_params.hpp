#pragma once
// The Drone-Bee vehicle's description, one struct per physical part: what the simulator models
// and what the onboard stack knows of its own airframe (the jaw). Values come from
// configs/vehicle/*.yaml (each documented there with its source or marked as an assumption); the
// defaults here only make a default-constructed struct well formed.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace dronebee::description {

/// A rigid part of the vehicle: mass, centre of mass and inertia about its own CoM (body FLU).
struct RigidPart {
  std::string name;
  double mass = 0.0;                                  // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // m, body, from the airframe origin
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, about the part's CoM
};

struct RotorParams {
  std::vector<Eigen::Vector3d> positions;  // m, body; hub centres, thrust along +z body
  std::vector<int> spin;                   // +1 CCW seen from above (reaction torque -z), -1 CW
  double thrust_coeff = 0.0;               // N / (rad/s)^2
  double torque_coeff = 0.0;               // N m / (rad/s)^2
  double max_speed = 0.0;                  // rad/s at full duty and the reference voltage
  double idle_speed = 0.0;                 // rad/s when armed at zero thrust
  double tau_up = 0.03;                    // s, first-order lag when speeding up
  double tau_down = 0.05;                  // s, when slowing down (no active braking)
  double rotor_drag_coeff = 0.0;           // N s/m per rad/s: F = -c * omega * v_perp (hub)
  double reference_voltage = 25.2;         // V at which max_speed holds (speed ~ duty * voltage)
};

struct BatteryParams {
  int cells = 6;
  double capacity_ah = 5.0;
  double internal_resistance = 0.02;    // ohm, whole pack incl. wiring
  std::vector<double> soc_table;        // 0..1, ascending
  std::vector<double> ocv_per_cell;     // V per cell at soc_table
  double initial_soc = 1.0;             // 0..1 (the paper's "50 % battery" case: 0.5)
  double powertrain_efficiency = 0.75;  // shaft power / electrical power (motor x ESC)
  double avionics_power = 15.0;         // W, constant load (FC, computer, cameras)
};

struct AeroParams {
  double air_density = 1.2;                                    // kg/m^3
  Eigen::Vector3d drag_area = Eigen::Vector3d(0.1, 0.1, 0.2);  // m^2, Cd*A per body axis
};

/// The emulated DJI-style flight controller: attitude P loop -> rate PI(D) loop -> mixer.
struct AutopilotParams {
  double max_tilt = 0.6109;                                // rad (35 deg), roll and pitch command limit
  double max_yaw_rate = 2.618;                             // rad/s (150 deg/s)
  Eigen::Vector3d attitude_kp = Eigen::Vector3d(5, 5, 3);  // 1/s
  Eigen::Vector3d rate_kp = Eigen::Vector3d(14, 14, 6);    // 1/s (angular accel per rate error)
  Eigen::Vector3d rate_ki = Eigen::Vector3d(10, 10, 2);    // 1/s^2
  Eigen::Vector3d rate_kd = Eigen::Vector3d(0, 0, 0);      // -
  double integrator_limit = 3.0;                           // rad/s * s, per axis
  /// Inertia the FC's rate loop assumes (about the origin); it does not know about payloads.
  Eigen::Matrix3d nominal_inertia = Eigen::Matrix3d::Identity() * 0.1;
};

/// Actuonix P16-P class linear actuator driving a three-finger jaw at the end of the arm.
struct GripperParams {
  Eigen::Vector3d jaw_center = Eigen::Vector3d(0.84, 0, 0);  // m, body: cavity centre
  double stroke_max = 0.10;                                  // m
  double speed = 0.04;                                       // m/s, stroke rate (loaded)
  double feedback_v_min = 0.0;                               // V at stroke 0
  double feedback_v_max = 3.3;                               // V at stroke_max
  int adc_bits = 10;
  double feedback_noise = 0.005;  // V RMS on the wiper
  double feedback_rate_hz = 50.0;
  double jaw_open_radius = 0.09;      // m, fingertip circle radius at stroke 0
  double jaw_closed_radius = 0.012;   // m, at stroke_max
  double finger_length = 0.08;        // m, fingers reach +-finger_length/2 along the jaw axis (body x)
  double full_capture_offset = 0.03;  // m: apple centre this close to the jaw centre -> full grasp
  double grip_force_full = 40.0;      // N, pull a full grasp holds before it slips
  double grip_force_partial = 12.0;   // N, pull a fingertip grasp holds
  double release_margin = 0.005;      // m of stroke retraction past contact that lets go
  double trellis_stiffness = 3000;    // N/m, tether when the jaw holds trellis wood
  double trellis_damping = 60;        // N s/m
};

/// Landing-gear contact with the floor (spring-damper feet, Coulomb-limited viscous friction).
struct GroundContactParams {
  std::vector<Eigen::Vector3d> feet;  // m, body
  double stiffness = 20000;           // N/m per foot
  double damping = 300;               // N s/m per foot
  double friction = 0.6;              // Coulomb coefficient
  double friction_damping = 200;      // N s/m, tangential (regularised Coulomb)
};

struct VehicleParams {
  std::string source;  // file it came from, for messages
  RigidPart airframe;  // includes battery, computer, cameras
  RigidPart gripper;   // arm, actuator, jaw
  RotorParams rotors;
  BatteryParams battery;
  AeroParams aero;
  AutopilotParams autopilot;
  GripperParams jaw;
  GroundContactParams ground;
  Eigen::Vector3d imu_position = Eigen::Vector3d::Zero();  // m, body
};

}  // namespace dronebee::description
