// Every config loader (mission, vehicle, sensors, world, controller, estimator) through the one
// YAML reader: the shipped files load, and a file that cannot be what its author meant is an
// error naming the file, the line and the key: an empty or non-mapping file, a misspelt key (with
// the nearest valid one), a duplicate key (both lines), a missing required part, a value out of
// its bounds or not finite, a physical parameter that cannot fly.
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "config/config_error.hpp"
#include "control/flight_controller_config.hpp"
#include "description/description_files.hpp"
#include "estimation/ekf_config.hpp"
#include "estimation/slam/slam_params.hpp"
#include "runtime/data_files.hpp"
#include "runtime/mission_config.hpp"
#include "sim/config_loader.hpp"

namespace dronebee::runtime {
namespace {

namespace fs = std::filesystem;

const std::string kSrc = DRONEBEE_SOURCE_DIR;

/// The files a mission names are found in the source tree, as `dronebee` finds them.
class ConfigFiles : public ::testing::Test {
 protected:
  void SetUp() override { setSourceTreeDir(kSrc); }
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A copy of a shipped config under configs/ of a temporary tree (so that a mission's paths
/// resolve through the source tree), with `from` replaced by `to` (which must be there).
std::string variant(const std::string& shipped, const std::string& from, const std::string& to) {
  std::string text = readFile(kSrc + "/" + shipped);
  if (!from.empty()) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from << " not in " << shipped;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const fs::path path = fs::path(::testing::TempDir()) / "config_variants" / shipped;
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path.string();
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path path = fs::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string errorOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const config::ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a ConfigError: ") + e.what();
  }
  return "";
}

#define EXPECT_ERROR(load, pattern)                                                   \
  do {                                                                                \
    const std::string what_ = errorOf([&] { load; });                                 \
    EXPECT_TRUE(std::regex_search(what_, std::regex(pattern))) << "error: " << what_; \
  } while (0)

// ---- the shipped files are the test that the keys the loaders accept are complete -------------

TEST_F(ConfigFiles, EveryShippedConfigLoads) {
  for (const auto& e : fs::directory_iterator(kSrc + "/configs/missions"))
    EXPECT_EQ(errorOf([&] { loadMissionConfig(e.path().string()); }), "") << e.path();
  for (const auto& e : fs::directory_iterator(kSrc + "/configs/vehicle"))
    EXPECT_EQ(errorOf([&] { description::loadVehicleParams(e.path().string()); }), "") << e.path();
  for (const auto& e : fs::directory_iterator(kSrc + "/configs/sensors"))
    EXPECT_EQ(errorOf([&] { description::loadSensorParams(e.path().string()); }), "") << e.path();
  for (const auto& e : fs::directory_iterator(kSrc + "/configs/worlds"))
    EXPECT_EQ(errorOf([&] { sim::loadWorldParams(e.path().string()); }), "") << e.path();
  for (const auto& e : fs::directory_iterator(kSrc + "/configs/control"))
    EXPECT_EQ(errorOf([&] { control::loadFlightControllerConfig(e.path().string()); }), "") << e.path();
  // configs/estimation holds the EKF's files and the stereo SLAM's (slam*.yaml), each read by its own loader.
  for (const auto& e : fs::directory_iterator(kSrc + "/configs/estimation")) {
    if (e.path().filename().string().rfind("slam", 0) == 0) {
      EXPECT_EQ(errorOf([&] { estimation::slam::loadSlamParams(e.path().string()); }), "") << e.path();
    } else {
      EXPECT_EQ(errorOf([&] { estimation::loadEkfConfig(e.path().string()); }), "") << e.path();
    }
  }
}

TEST_F(ConfigFiles, ShippedMissionValues) {
  const MissionConfig c = loadMissionConfig(kSrc + "/configs/missions/harvest_sim.yaml");
  EXPECT_EQ(c.seed, 1u);
  EXPECT_DOUBLE_EQ(c.battery_soc, 1.0);
  EXPECT_DOUBLE_EQ(c.kill_switch_at_s, -1.0);
  EXPECT_EQ(c.apple_count, -1);
}

// ---- the file as a whole -----------------------------------------------------------------------

TEST_F(ConfigFiles, EmptyOrNonMappingFilesAreErrors) {
  const std::string empty = writeTemp("empty.yaml", "");
  const std::string comments = writeTemp("comments.yaml", "# nothing but a comment\n");
  const std::string list = writeTemp("list.yaml", "- seed: 1\n- battery_soc: 1\n");
  const std::string scalar = writeTemp("scalar.yaml", "hello\n");
  for (const std::function<void(const std::string&)>& load : std::vector<std::function<void(const std::string&)>>{
           [](const std::string& p) { loadMissionConfig(p); },
           [](const std::string& p) { description::loadVehicleParams(p); },
           [](const std::string& p) { description::loadSensorParams(p); },
           [](const std::string& p) { sim::loadWorldParams(p); },
           [](const std::string& p) { control::loadFlightControllerConfig(p); },
           [](const std::string& p) { estimation::loadEkfConfig(p); }}) {
    EXPECT_ERROR(load(empty), "empty.yaml: the file is empty");
    EXPECT_ERROR(load(comments), "comments.yaml: the file is empty");
    EXPECT_ERROR(load(list), "list.yaml:1: expected a mapping of keys at the top level, got a list");
    EXPECT_ERROR(load(scalar), "scalar.yaml:1: expected a mapping of keys at the top level, got a single value");
  }
}

TEST_F(ConfigFiles, DuplicateKeysNameBothLines) {
  // yaml-cpp would keep the first value without a word.
  const std::string mission = variant("configs/missions/harvest_sim.yaml", "seed: 1\n", "seed: 1\nseed: 7\n");
  EXPECT_ERROR(loadMissionConfig(mission), "harvest_sim.yaml:11: seed: duplicate key \\(first at line 10");
  const std::string nested = variant("configs/vehicle/drone_bee.yaml", "  mass: 2.5 ", "  mass: 2.5\n  mass: 3.0 ");
  EXPECT_ERROR(description::loadVehicleParams(nested),
               "drone_bee.yaml:8: airframe.mass: duplicate key \\(first at line 7");
}

// ---- unknown keys: every loader, with the nearest valid key ------------------------------------

TEST_F(ConfigFiles, MisspeltKeysAreNamedWithTheNearestValidOne) {
  EXPECT_ERROR(loadMissionConfig(variant("configs/missions/harvest_sim.yaml", "seed: 1", "seeed: 1")),
               "harvest_sim.yaml:10: seeed: unknown key; did you mean 'seed'\\?");
  EXPECT_ERROR(loadMissionConfig(variant("configs/missions/harvest_sim.yaml", "  tick_hz:", "  tick_hzz:")),
               "harvest_sim.yaml:12: rates.tick_hzz: unknown key; did you mean 'tick_hz'\\?");
  EXPECT_ERROR(description::loadVehicleParams(variant("configs/vehicle/drone_bee.yaml", "  rate_kd:", "  rate_dk:")),
               "drone_bee.yaml:[0-9]+: autopilot.rate_dk: unknown key; did you mean 'rate_kd'\\?");
  EXPECT_ERROR(
      description::loadVehicleParams(variant("configs/vehicle/drone_bee.yaml", "imu_position:", "imu_postion:")),
      "drone_bee.yaml:[0-9]+: imu_postion: unknown key; did you mean 'imu_position'\\?");
  EXPECT_ERROR(description::loadSensorParams(variant("configs/sensors/default.yaml", "    yaw_deg:", "    yaw_dge:")),
               "default.yaml:[0-9]+: stereo.cam0.yaw_dge: unknown key; did you mean 'yaw_deg'\\?");
  EXPECT_ERROR(sim::loadWorldParams(variant("configs/worlds/nominal.yaml", "takeoff:", "takeof:")),
               "nominal.yaml:[0-9]+: takeof: unknown key; did you mean 'takeoff'\\?");
  EXPECT_ERROR(
      control::loadFlightControllerConfig(variant("configs/control/flight_controller.yaml", "  alpha:", "  alpah:")),
      "flight_controller.yaml:[0-9]+: tmaf.alpah: unknown key; did you mean 'alpha'\\?");
  EXPECT_ERROR(
      control::loadFlightControllerConfig(variant("configs/control/flight_controller.yaml", "{kp: 1.2,", "{kq: 1.2,")),
      "flight_controller.yaml:[0-9]+: outer_loop.horizontal.kq: unknown key; did you mean 'kp'\\?");
  EXPECT_ERROR(estimation::loadEkfConfig(variant("configs/estimation/ekf.yaml", "history:", "histroy:")),
               "ekf.yaml:[0-9]+: histroy: unknown key; did you mean 'history'\\?");
  // Far from any key: the keys known there instead.
  EXPECT_ERROR(
      estimation::loadEkfConfig(variant("configs/estimation/ekf.yaml", "gravity:", "zzzzzzzzzzzz: 1\ngravity:")),
      "ekf.yaml:[0-9]+: zzzzzzzzzzzz: unknown key \\(known at the top level: .*gravity.*\\)");
}

TEST_F(ConfigFiles, AMisspeltRequiredKeyIsNamedWhereItIsMissing) {
  EXPECT_ERROR(description::loadVehicleParams(variant("configs/vehicle/drone_bee.yaml", "  mass: 2.5", "  mas: 2.5")),
               "drone_bee.yaml:[0-9]+: airframe.mass: missing \\(is 'mas' at line 7 a misspelling of it\\?\\)");
}

// ---- missing required parts ----------------------------------------------------------------------

TEST_F(ConfigFiles, MissingRequiredPartsAreErrors) {
  // Each file the mission is made of is named: no silent fallback to a default file.
  for (const char* key : {"vehicle", "world", "sensors", "controller", "estimator", "tree"}) {
    std::string text = readFile(kSrc + "/configs/missions/harvest_sim.yaml");
    text = std::regex_replace(text, std::regex(std::string("\n") + key + ":[^\n]*"), "");
    EXPECT_ERROR(loadMissionConfig(writeTemp("no_part.yaml", text)), std::string("no_part.yaml: ") + key + ": missing");
  }
  EXPECT_ERROR(description::loadVehicleParams(variant("configs/vehicle/drone_bee.yaml", "aero:", "aer:")),
               "drone_bee.yaml:[0-9]+: aero: missing \\(is 'aer' at line [0-9]+ a misspelling of it\\?\\)");
  EXPECT_ERROR(
      control::loadFlightControllerConfig(writeTemp("partial_ctl.yaml", "thrust_law: tmaf\ntmaf:\n  alpha: 1\n")),
      "partial_ctl.yaml: limits: missing");
  EXPECT_ERROR(estimation::loadEkfConfig(writeTemp("partial_ekf.yaml", "history: 0.5\n")),
               "partial_ekf.yaml: imu: missing");
}

// ---- bounds: the mission's, shared with the command line ---------------------------------------

TEST_F(ConfigFiles, MissionValuesOutOfBoundsAreErrors) {
  const std::string m = "configs/missions/harvest_sim.yaml";
  EXPECT_ERROR(loadMissionConfig(variant(m, "battery_soc: 1.0", "battery_soc: 2")),
               "harvest_sim.yaml:16: battery_soc: must be in \\[0, 1\\], got 2");
  EXPECT_ERROR(loadMissionConfig(variant(m, "time_limit_s: 900", "time_limit_s: 0")),
               "time_limit_s: must be > 0, got 0");
  EXPECT_ERROR(loadMissionConfig(variant(m, "kill_switch_at_s: -1", "kill_switch_at_s: -2")),
               "kill_switch_at_s: must be -1 \\(never\\) or >= 0, got -2");
  EXPECT_ERROR(loadMissionConfig(variant(m, "kill_switch_at_s: -1", "kill_switch_at_s: .nan")),
               "kill_switch_at_s: must be a finite number, got .nan");
  EXPECT_ERROR(loadMissionConfig(variant(m, "battery_soc: 1.0", "battery_soc: .inf")),
               "battery_soc: must be a finite number");
  EXPECT_ERROR(loadMissionConfig(variant(m, "seed: 1", "seed: -1")),
               "harvest_sim.yaml:10: seed: expected a whole number >= 0, got -1");
  EXPECT_ERROR(loadMissionConfig(variant(m, "seed: 1", "seed: 1\napple_count: 1.5")),
               "apple_count: must be -1 \\(the world file's count\\) or a whole number in \\[0, 1000\\], got 1.5");
  EXPECT_ERROR(loadMissionConfig(variant(m, "seed: 1", "seed: 1\napple_count: -3")), "apple_count: must be -1");
  EXPECT_EQ(loadMissionConfig(variant(m, "seed: 1", "seed: 1\napple_count: 0")).apple_count, 0);
  EXPECT_DOUBLE_EQ(loadMissionConfig(variant(m, "kill_switch_at_s: -1", "kill_switch_at_s: 0")).kill_switch_at_s, 0.0);
}

TEST_F(ConfigFiles, DetectorAndItsModel) {
  const std::string m = "configs/missions/harvest_sim.yaml";
  EXPECT_EQ(loadMissionConfig(kSrc + "/" + m).detector_model, "");  // colour: no model
  EXPECT_ERROR(loadMissionConfig(variant(m, "detector: color", "detector: yolo")),
               "harvest_sim.yaml:9: detector: unknown detector 'yolo' \\(available: color, ffd\\)");
  EXPECT_ERROR(loadMissionConfig(variant(m, "detector: color", "detector: ffd\ndetector_model: nowhere.pt")),
               "harvest_sim.yaml: detector_model: no such file: nowhere.pt; looked in");
  // A model given is found as the other files are: here beside the mission's tree of configs.
  const std::string model = (fs::path(variant(m, "", "")).parent_path().parent_path() / "my_ffd.pt").string();
  std::ofstream(model) << "weights";
  const MissionConfig given =
      loadMissionConfig(variant(m, "detector: color", "detector: ffd\ndetector_model: my_ffd.pt"));
  EXPECT_EQ(given.detector, "ffd");
  EXPECT_EQ(fs::path(given.detector_model), fs::path(model));
  // Without one, the committed model; until it is committed, that it is missing is the error.
  const std::string ffd = variant(m, "detector: color", "detector: ffd");
  if (fs::exists(kSrc + "/perception/models/ffd_apple.pt")) {
    // found relative to the working directory or to the source tree: the same file either way
    EXPECT_TRUE(fs::equivalent(loadMissionConfig(ffd).detector_model, kSrc + "/perception/models/ffd_apple.pt"));
  } else {
    EXPECT_ERROR(
        loadMissionConfig(ffd),
        "harvest_sim.yaml: detector \\(the committed FFD model\\): no such file: perception/models/ffd_apple.pt");
  }
}

TEST_F(ConfigFiles, BoundsDescribeAndAdmitAlike) {
  using config::Bound;
  EXPECT_EQ(mission_bounds::kBatterySoc.describe(), "in [0, 1]");
  EXPECT_EQ(mission_bounds::kKillSwitchAt.describe(), "-1 (never) or >= 0");
  EXPECT_EQ(mission_bounds::kAppleCount.describe(), "a whole number in [0, 1000]");
  EXPECT_FALSE(mission_bounds::kKillSwitchAt.admits(std::nan("")));
  EXPECT_FALSE(mission_bounds::kTimeLimit.admits(0.0));
  EXPECT_FALSE(mission_bounds::kTimeLimit.admits(std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(mission_bounds::kKillSwitchAt.admits(-1.0));
  EXPECT_FALSE(mission_bounds::kKillSwitchAt.admits(-0.5));
  EXPECT_FALSE(mission_bounds::kAppleCount.admits(2.5));
  EXPECT_EQ(Bound::above(0).check(-3), "must be > 0, got -3");
}

// ---- physical parameters that cannot fly -------------------------------------------------------

TEST_F(ConfigFiles, VehicleParametersThatCannotFlyAreErrors) {
  const std::string v = "configs/vehicle/drone_bee.yaml";
  EXPECT_ERROR(description::loadVehicleParams(variant(v, "  mass: 2.5 ", "  mass: 0   ")),
               "drone_bee.yaml:7: airframe.mass: must be in \\(0, 100\\], got 0");
  EXPECT_ERROR(description::loadVehicleParams(variant(v, "  mass: 0.9 ", "  mass: -1  ")),
               "gripper.mass: must be in \\(0, 100\\]");
  EXPECT_ERROR(description::loadVehicleParams(variant(v, "  mass: 2.5 ", "  mass: .nan")),
               "airframe.mass: expected a finite number");
  EXPECT_ERROR(
      description::loadVehicleParams(variant(v, "inertia: [0.070, 0.070, 0.120]", "inertia: [0.070, 0.0, 0.120]")),
      "airframe.inertia: each of the 3 numbers must be in \\(0, 100\\], got 0");
  EXPECT_ERROR(description::loadVehicleParams(variant(v, "com: [-0.144, 0.0, -0.08]", "com: [-0.144, .nan, -0.08]")),
               "airframe.com: item 1 is not a finite number");
  EXPECT_ERROR(description::loadVehicleParams(variant(v, "    - [0.26, -0.26, 0.0] ", "    - [0.0, 0.0, 0.0]    ")),
               "rotors.positions: rotor 0 sits on the centre");
  EXPECT_ERROR(description::loadVehicleParams(variant(v, "torque_coeff: 6.55e-7", "torque_coeff: 0")),
               "rotors.torque_coeff: must be in \\(0, 1\\], got 0");
  EXPECT_ERROR(description::loadVehicleParams(variant(v, "thrust_coeff: 4.092e-5", "thrust_coeff: 0")),
               "rotors.thrust_coeff: must be in");
  EXPECT_ERROR(description::loadVehicleParams(variant(v, "rate_kp: [14.0, 14.0, 6.0]", "rate_kp: [14.0, 0.0, 6.0]")),
               "autopilot.rate_kp: each of the 3 numbers must be in \\(0, 1000\\]");
  EXPECT_ERROR(description::loadVehicleParams(variant(v, "  stiffness: 20000 ", "  stiffness: 0     ")),
               "ground.stiffness: must be in \\(0, 1e\\+08\\]");
  EXPECT_ERROR(description::loadVehicleParams(variant(v, "  cells: 6 ", "  cells: 0 ")),
               "battery.cells: must be a whole number in \\[1, 24\\], got 0");
}

TEST_F(ConfigFiles, SensorParametersThatCannotWorkAreErrors) {
  const std::string s = "configs/sensors/default.yaml";
  EXPECT_ERROR(description::loadSensorParams(variant(s, "  rate_hz: 400 ", "  rate_hz: 0   ")),
               "imu.rate_hz: must be in \\[1, 10000\\], got 0");
  EXPECT_ERROR(description::loadSensorParams(variant(s, "    max_depth: 4.0 ", "    max_depth: 0.28")),
               "rgbd.depth.max_depth: must be in \\(0.28, 1000\\]");
  EXPECT_ERROR(description::loadSensorParams(variant(s, "  skew: 0.0 ", "  skew: 2.0 ")),
               "stereo.skew: must be in \\[-1, 1\\], got 2");
}

}  // namespace
}  // namespace dronebee::runtime
