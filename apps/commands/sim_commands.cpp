// `dronebee sim render` and `dronebee sim record`: look at the simulated world, and record
// datasets (EuRoC layout + RGB-D with labels) for the SLAM and detector work.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>

#include "apps/command_registry.hpp"
#include "sim/dataset_writer.hpp"
#include "sim/simulator.hpp"
#include "sim/waypoint_pilot.hpp"

namespace dronebee::apps {
namespace {

namespace fs = std::filesystem;

/// A config given by name (configs/<kind>/<name>.yaml) or by path.
std::string resolveConfig(const std::string& given, const std::string& kind) {
  if (fs::exists(given)) return given;
  const std::string by_name = "configs/" + kind + "/" + given + ".yaml";
  if (fs::exists(by_name)) return by_name;
  const std::string what = kind == "worlds" ? "world" : kind;
  throw CliError(what + " '" + given + "': no such file (tried " + given + " and " + by_name + ")");
}

sim::SimulatorConfig loadConfig(const CliArgs& args) {
  return sim::SimulatorConfig::fromFiles(
      resolveConfig(args.valueOr("vehicle", "drone_bee"), "vehicle"),
      resolveConfig(args.valueOr("world", "nominal"), "worlds"),
      resolveConfig(args.valueOr("sensors", "default"), "sensors"));
}

std::string outDir(const CliArgs& args) {
  const auto out = args.value("out");
  if (!out) throw CliError("--out DIR is required");
  std::error_code ec;
  fs::create_directories(*out, ec);
  if (ec) throw CliError(*out + ": cannot create directory: " + ec.message());
  return *out;
}

int runRender(const CliArgs& args) {
  args.declare({"world", "vehicle", "sensors", "out", "seed", "views"}, {});
  sim::SimulatorConfig config = loadConfig(args);
  const std::string out = outDir(args);
  const auto seed = static_cast<std::uint64_t>(args.integer("seed", 1));
  const int views = static_cast<int>(args.integer("views", 3));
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
      sim::writeDepthPreviewPng(out + "/depth_" + n + ".png", rgbd.back().depth,
                                config.sensors.rgbd.depth.max_depth);
      sim::writeLabelPreviewPng(out + "/labels_" + n + ".png", rgbd.back());
    }
    std::cout << "view " << k << ": " << std::fixed << std::setprecision(2) << standoff
              << " m from the trellis, " << (rgbd.empty() ? 0 : rgbd.back().labels.boxes.size())
              << " apples in the RGB-D view\n";
  }
  sim::writeOpenCvStereoCalibration(out + "/stereo_calibration_opencv.yaml", config.sensors.stereo);
  std::cout << "wrote " << views << " views to " << out << "\n";
  return 0;
}

int runRecord(const CliArgs& args) {
  args.declare({"world", "vehicle", "sensors", "trajectory", "duration", "out", "seed", "skew"},
               {"no-rgbd", "quiet"});
  sim::SimulatorConfig config = loadConfig(args);
  const std::string traj_name = args.valueOr("trajectory", "survey");
  const sim::Trajectory trajectory = sim::Trajectory::load(traj_name, config.world);
  const double duration = args.number("duration", std::min(trajectory.duration(), 40.0));
  if (!(duration > 0)) throw CliError("--duration must be positive");
  if (args.value("skew")) config.sensors.stereo.skew = args.number("skew", 0.0);
  if (args.flag("no-rgbd")) config.sensors.rgbd.enabled = false;
  const std::string out = outDir(args);
  const auto seed = static_cast<std::uint64_t>(args.integer("seed", 1));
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
    if (!args.flag("quiet") && i >= next_report) {
      std::cerr << "\rrecord: " << std::fixed << std::setprecision(1) << i * 1e-3 << " / "
                << duration << " s (" << (100 * i / steps) << " %), " << writer.stereoCount()
                << " stereo, " << writer.rgbdCount() << " RGB-D frames" << std::flush;
      next_report += 1000;
    }
  }
  if (!args.flag("quiet")) std::cerr << "\n";
  std::cout << "wrote " << writer.stereoCount() << " stereo pairs and " << writer.rgbdCount()
            << " RGB-D frames (" << duration << " s) to " << out << "/mav0\n";
  return 0;
}

DRONEBEE_REGISTER_COMMAND(Command{{"sim", "render"},
                                  "--world W --out DIR [--vehicle V --sensors S --seed N --views K]",
                                  "render a few frames from each camera (PNG) of a simulated world",
                                  &runRender});
DRONEBEE_REGISTER_COMMAND(Command{
    {"sim", "record"},
    "--world W --trajectory T --duration S --out DIR [--seed N --skew S --no-rgbd --quiet]",
    "fly a trajectory (hover|approach|survey|FILE.yaml) and write a EuRoC-layout dataset + RGB-D labels",
    &runRecord});

}  // namespace
}  // namespace dronebee::apps
