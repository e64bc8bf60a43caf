// `dronebee sim render` and `dronebee sim record`: look at the simulated world, and record
// datasets (EuRoC layout + RGB-D with labels) for the SLAM and detector work.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "apps/config_lookup.hpp"
#include "apps/option_checks.hpp"
#include "runtime/data_files.hpp"
#include "sim/dataset_writer.hpp"
#include "sim/simulator.hpp"
#include "sim/waypoint_pilot.hpp"

namespace dronebee::apps {
namespace {

namespace fs = std::filesystem;

/// What both commands read: the simulator's three configs, by name or path.
struct WorldOptions {
  std::string world = "nominal";
  std::string vehicle = "drone_bee";
  std::string sensors = "default";
  std::string out;
  std::uint64_t seed = 1;
};

void addWorldOptions(CLI::App& app, WorldOptions& o) {
  app.add_option("--world", o.world, "world: a name in configs/worlds/ or a YAML file");
  app.add_option("--vehicle", o.vehicle, "vehicle: a name in configs/vehicle/ or a YAML file");
  app.add_option("--sensors", o.sensors, "sensors: a name in configs/sensors/ or a YAML file");
  app.add_option("--out", o.out, "the folder to write (made if missing)")->required()->check(checks::outputFolder());
  app.add_option("--seed", o.seed, "random seed")->check(checks::seed());
}

sim::SimulatorConfig loadConfig(const WorldOptions& o) {
  return sim::SimulatorConfig::fromFiles(findConfig(o.vehicle, "vehicle", "vehicle"),
                                         findConfig(o.world, "worlds", "world"),
                                         findConfig(o.sensors, "sensors", "sensors"));
}

std::string outDir(const WorldOptions& o) {
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw CliError(o.out + ": cannot create directory: " + ec.message());
  return o.out;
}

struct RenderOptions {
  WorldOptions world;
  int views = 3;
};

int runRender(const RenderOptions& o) {
  sim::SimulatorConfig config = loadConfig(o.world);
  const std::string out = outDir(o.world);
  const std::uint64_t seed = o.world.seed;
  const int views = o.views;
  config.start_height = 1.15;
  config.world.turbulence.enabled = false;
  sim::Simulator sim(config, seed);
  const sim::RigParams& rig = config.world.rig;
  const double h = rig.region_bottom + 0.5 * rig.region_height;
  // Viewpoints approaching the trellis, a little to the side each time.
  for (int k = 0; k < views; ++k) {
    const double standoff = 1.7 - 1.0 * k / std::max(1, views - 1);
    services::VehicleState s;
    s.pose.position = Eigen::Vector3d(rig.front_x - standoff, 0.25 * std::sin(1.3 * k), h);
    s.pose.orientation = Eigen::AngleAxisd(0.12 * std::sin(0.9 * k), Eigen::Vector3d::UnitZ());
    sim.setVehicleState(s);
    sim.takeStereo();
    sim.takeRgbd();
    sim.step(bt::fromMillis(34));  // one frame period: each camera captures once
    const auto stereo = sim.takeStereo();
    const auto rgbd = sim.takeRgbd();
    const std::string n = std::to_string(k);
    if (!stereo.empty()) {
      sim::writeGreyPng(out + "/cam0_" + n + ".png", stereo.back().left);
      sim::writeGreyPng(out + "/cam1_" + n + ".png", stereo.back().right);
    }
    if (!rgbd.empty()) {
      sim::writeColorPng(out + "/rgb_" + n + ".png", rgbd.back().color);
      sim::writeDepthPreviewPng(out + "/depth_" + n + ".png", rgbd.back().depth, config.sensors.rgbd.depth.max_depth);
      sim::writeLabelPreviewPng(out + "/labels_" + n + ".png", rgbd.back());
    }
    std::cout << "view " << k << ": " << std::fixed << std::setprecision(2) << standoff << " m from the trellis, "
              << (rgbd.empty() ? 0 : rgbd.back().labels.boxes.size()) << " apples in the RGB-D view\n";
  }
  sim::writeOpenCvStereoCalibration(out + "/stereo_calibration_opencv.yaml", config.sensors.stereo);
  std::cout << "wrote " << views << " views to " << out << "\n";
  return kExitSuccess;
}

CommandRun defineRender(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  addWorldOptions(app, o->world);
  app.add_option("--views", o->views, "viewpoints, approaching the trellis")->check(checks::count());
  return [o] { return runRender(*o); };
}

struct RecordOptions {
  WorldOptions world;
  std::string trajectory = "survey";
  double duration = 40.0;
  const CLI::Option* duration_given = nullptr;
  double skew = 0.0;
  const CLI::Option* skew_given = nullptr;
  bool no_rgbd = false;
  bool quiet = false;
};

/// A built-in trajectory's name as it is, a trajectory file found as configs are.
std::string findTrajectory(const std::string& name) {
  if (name == "hover" || name == "approach" || name == "survey") return name;
  try {
    return runtime::findDataFile(name);
  } catch (const std::runtime_error& e) {
    throw CliError(std::string("--trajectory: not hover, approach or survey, and ") + e.what());
  }
}

int runRecord(const RecordOptions& o) {
  sim::SimulatorConfig config = loadConfig(o.world);
  const sim::Trajectory trajectory = sim::Trajectory::load(findTrajectory(o.trajectory), config.world);
  const double duration = *o.duration_given ? o.duration : std::min(trajectory.duration(), 40.0);
  if (*o.skew_given) config.sensors.stereo.skew = o.skew;
  if (o.no_rgbd) config.sensors.rgbd.enabled = false;
  const std::string out = outDir(o.world);
  const std::uint64_t seed = o.world.seed;
  sim::Simulator sim(config, seed);
  sim::EurocWriter writer(out, config.sensors);
  const sim::WaypointPilot pilot(trajectory);
  sim.setArmed(true);
  const int steps = static_cast<int>(std::lround(duration * 1000.0));
  int next_report = 0;
  for (int i = 0; i < steps; ++i) {
    if (i % 10 == 0) {  // pilot at 100 Hz
      sim.setCommand(pilot.command(i * 1e-3, sim.groundTruth(), sim.hoverThrustPercent()));
    }
    sim.step(sim::kPhysicsStep);
    for (const auto& s : sim.takeImu()) writer.addImu(s);
    if (i % 5 == 4) writer.addGroundTruth(sim.groundTruth(), sim.imuGyroBias(), sim.imuAccelBias());
    for (const auto& f : sim.takeStereo()) writer.addStereo(f);
    for (const auto& f : sim.takeRgbd()) writer.addRgbd(f);
    sim.takePoses();
    sim.takeGripperFeedback();
    if (!o.quiet && i >= next_report) {
      std::cerr << "\rrecord: " << std::fixed << std::setprecision(1) << i * 1e-3 << " / " << duration << " s ("
                << (100 * i / steps) << " %), " << writer.stereoCount() << " stereo, " << writer.rgbdCount()
                << " RGB-D frames" << std::flush;
      next_report += 1000;
    }
  }
  if (!o.quiet) std::cerr << "\n";
  std::cout << "wrote " << writer.stereoCount() << " stereo pairs and " << writer.rgbdCount() << " RGB-D frames ("
            << duration << " s) to " << out << "/mav0\n";
  return kExitSuccess;
}

CommandRun defineRecord(CLI::App& app) {
  auto o = std::make_shared<RecordOptions>();
  addWorldOptions(app, o->world);
  app.add_option("--trajectory", o->trajectory, "hover, approach, survey, or a waypoint YAML file");
  o->duration_given =
      app.add_option("--duration", o->duration, "seconds to record (default: the trajectory's, at most 40)")
          ->default_str("")
          ->check(checks::positive());
  o->skew_given = app.add_option("--skew", o->skew, "stereo time skew, s (default: the sensors file's)")
                      ->default_str("")
                      ->check(checks::bounded(description::StereoParams::kSkewBound));
  app.add_flag("--no-rgbd", o->no_rgbd, "no RGB-D frames (stereo and IMU only)");
  app.add_flag("--quiet", o->quiet, "no progress line");
  return [o] { return runRecord(*o); };
}

DRONEBEE_REGISTER_COMMAND(Command{
    {"sim", "render"}, "render a few frames from each camera (PNG) of a simulated world", &defineRender});
DRONEBEE_REGISTER_COMMAND(Command{
    {"sim", "record"},
    "fly a trajectory (hover|approach|survey|FILE.yaml) and write a EuRoC-layout dataset + RGB-D labels",
    &defineRecord});

}  // namespace
}  // namespace dronebee::apps
