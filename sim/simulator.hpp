#pragma once
// The embedded simulator of the Drone-Bee quadrotor, its gripper and the harvesting rig.
//
// Use:
//   auto config = sim::SimulatorConfig::fromFiles("configs/vehicle/drone_bee.yaml",
//                                                 "configs/worlds/nominal.yaml",
//                                                 "configs/sensors/default.yaml");
//   config.enable_cameras = false;              // control experiments: IMU + pose sensor only
//   sim::Simulator sim(config, /*seed=*/42);
//   sim.setArmed(true);
//   loop {
//     sim.setCommand(cmd);                      // services::AttitudeCommand, as a DJI FC takes it
//     sim.step(bt::fromMillis(10));             // advances physics at 1 kHz, lockstep with clock()
//     for (auto& s : sim.takeImu()) ekf.predict(s);        // samples that became due, in order
//     for (auto& p : sim.takePoses()) ekf.update(p);       // delayed, noisy, with drop-outs
//   }
//
// Time: physics runs in fixed 1 ms steps at multiples of 1 ms. step(dt) advances the clock by dt
// and runs every physics step whose end time is <= the new clock time. A sensor sample stamped t
// is emitted once physics has reached t (IMU samples between physics steps are interpolated), and
// the pose sensor's outputs only when their latency has elapsed; every take*() returns them in
// stamp (delivery) order and clears its queue. Nothing reads the wall clock; the seed fixes every
// random process, so the same config, seed and command sequence give identical outputs.
//
// Frames: world ENU fixed at take-off (z up, origin on the floor at the take-off point), body FLU
// about the airframe origin (the rotor centroid). Units SI.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bt_core/clock.hpp"
#include "description/sensor_params.hpp"
#include "description/vehicle_params.hpp"
#include "services/attitude_command.hpp"
#include "services/battery_state.hpp"
#include "services/camera_frames.hpp"
#include "services/geometry.hpp"
#include "services/gripper_feedback.hpp"
#include "services/ground_truth.hpp"
#include "services/sensor_data.hpp"
#include "sim/disturbances.hpp"
#include "sim/labelled_frame.hpp"
#include "sim/stick_motion.hpp"
#include "sim/world_params.hpp"

namespace dronebee::sim {

/// Physics step (1 kHz).
constexpr bt::Nanoseconds kPhysicsStep = 1'000'000;

struct SimulatorConfig {
  description::VehicleParams vehicle;
  WorldParams world;
  description::SensorParams sensors;
  bool enable_imu = true;
  bool enable_pose_sensor = true;
  bool enable_gripper_feedback = true;
  /// Stereo and RGB-D rendering (also switchable one by one in sensors.stereo/rgbd.enabled).
  bool enable_cameras = true;
  bool enable_labels = true;  // ground-truth boxes and masks with each RGB-D frame
  /// Start in the air, hovering at this height above the take-off point (armed, rotors at hover
  /// speed). Negative: start landed on the take-off point, disarmed.
  double start_height = -1.0;

  /// Loads the three YAML files; throws config::ConfigError naming the file and the offending key.
  static SimulatorConfig fromFiles(const std::string& vehicle_yaml, const std::string& world_yaml,
                                   const std::string& sensors_yaml);
};

/// Ground-truth mass properties of the vehicle right now (changes with payload).
struct MassTruth {
  double mass = 0.0;                                  // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // m, body
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, about the airframe origin
};

/// An apple held on a stick (visual-servoing experiments): no stem, no sway; the stick (a thin
/// box under the apple, drawn like a stem) holds it at `center` until a StickMotion moves it.
struct StickApple {
  Eigen::Vector3d center = Eigen::Vector3d(1.5, 0.0, 1.0);      // m, world, rest position
  double radius = 0.04;                                         // m
  double mass = 0.3;                                            // kg
  Eigen::Vector3f color = Eigen::Vector3f(0.7f, 0.08f, 0.05f);  // linear RGB 0..1
  double stick_length = 0.6;                                    // m, below the apple
};

struct GripperTruth {
  double stroke = 0.0;                                   // m, true actuator position
  double target = 0.0;                                   // m
  double jaw_radius = 0.0;                               // m, current fingertip circle radius
  Eigen::Vector3d jaw_center = Eigen::Vector3d::Zero();  // m, world
  services::GraspKind grasp = services::GraspKind::kNone;
  int apple_id = -1;  // apple in the jaw, -1 if none
};

class Simulator {
 public:
  /// `clock`, when given, is advanced by step() (it must read the same time as the simulator's
  /// start, 0 unless set); otherwise the simulator keeps its own.
  Simulator(SimulatorConfig config, std::uint64_t seed, bt::SimClock* clock = nullptr);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // ---- Inputs ----------------------------------------------------------------------------------
  /// What the emulated DJI flight controller accepts; roll/pitch are clamped to +-35 deg, yaw rate
  /// to +-150 deg/s, thrust to 0..100 %. Held until the next call.
  void setCommand(const services::AttitudeCommand& command);
  /// Motors off (disarmed) or idling/flying (armed).
  void setArmed(bool armed);
  /// Gripper actuator stroke target, m (0 = jaw open, stroke_max = closed); clamped.
  void setGripperTarget(double stroke);
  void openGripper();
  void closeGripper();
  /// External force pulse (world frame, at the CoM); adds to the world's scheduled pulses.
  void addForcePulse(const ForcePulse& pulse);
  /// Attaches a payload rigidly to the vehicle, as a grasp does, without any apple or contact:
  /// a solid sphere of `mass` kg and `radius` m (0 = point mass) centred at `body_position` (m,
  /// body FLU about the airframe origin), e.g. 0.3 kg at the jaw, config().vehicle.jaw.jaw_center.
  /// The composite mass, CoM and inertia (massProperties()) change at once, exactly as when the
  /// jaw grips an apple (both payloads add if an apple is held too); the emulated flight
  /// controller is not told, like the real one. Replaces an earlier attachPayload(). For control
  /// experiments: step changes in payload without flying a grasp.
  void attachPayload(double mass, const Eigen::Vector3d& body_position, double radius = 0.0);
  /// Removes the attachPayload() payload (no-op if none).
  void detachPayload();
  bool hasPayload() const;
  /// Adds an apple on a stick to the world (seen by the cameras from the next frame) and returns
  /// its id (apples()[id]). It rests at `apple.center` until setStickMotion() moves it. Adding
  /// one draws rotor-wash noise for it too, so runs with and without it differ from then on.
  int addAppleOnStick(const StickApple& apple);
  /// Moves stick apple `id` as `motion` says, from its rest position (replaces an earlier
  /// motion; offsets apply from the next physics step). Throws std::invalid_argument for an id
  /// that is not an apple on a stick.
  void setStickMotion(int id, const StickMotion& motion);
  /// Teleports the vehicle (tests, experiment set-up). Rotors keep their speeds.
  void setVehicleState(const services::VehicleState& state);

  // ---- Time ------------------------------------------------------------------------------------
  /// Advances time by dt >= 0 (any size; physics in 1 ms steps, see the header comment).
  void step(bt::Nanoseconds dt);
  bt::Nanoseconds now() const;
  const bt::Clock& clock() const;

  // ---- Sensor outputs that became due (each call drains its queue) ------------------------------
  std::vector<services::ImuSample> takeImu();
  /// The SLAM-like pose sensor (description::PoseSensorParams): stamp = capture time, delivered late.
  std::vector<services::PoseStamped> takePoses();
  std::vector<services::StereoFrame> takeStereo();
  /// RGB-D frames with their ground-truth labels (when enable_labels): slice to
  /// services::RgbdFrame before anything onboard sees them.
  std::vector<LabelledRgbdFrame> takeRgbd();
  std::vector<services::GripperFeedback> takeGripperFeedback();
  services::BatteryState battery() const;

  // ---- Ground truth --------------------------------------------------------------------------
  /// Pose/velocity of the airframe origin; acceleration is world-frame and gravity-free.
  services::VehicleState groundTruth() const;
  std::vector<services::AppleTruth> apples() const;
  GripperTruth gripper() const;
  MassTruth massProperties() const;
  /// Thrust of each rotor now (N) and their sum along body z.
  std::vector<double> rotorThrusts() const;
  double totalThrust() const;
  /// The thrust command (%) that holds the current mass in hover at the current battery voltage.
  double hoverThrustPercent() const;
  /// True IMU biases now (accelerometer m/s^2, gyro rad/s), for datasets' ground truth.
  Eigen::Vector3d imuAccelBias() const;
  Eigen::Vector3d imuGyroBias() const;
  /// Wind (mean + turbulence) at the vehicle, world, m/s.
  Eigen::Vector3d windAtVehicle() const;
  const SimulatorConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dronebee::sim
