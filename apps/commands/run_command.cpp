// `dronebee run`: the main job. Flies the harvest mission in the embedded simulator, shows
// progress (active leaf, fruit delivered, battery) and ends with the harvest summary.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/command_registry.hpp"
#include "bt_core/errors.hpp"
#include "bt_core/loggers/jsonl_trace_logger.hpp"
#include "runtime/mission_core.hpp"
#include "runtime/sim_mission.hpp"
#ifdef DRONEBEE_HAVE_ROS
#include "ros/mission_recorder.hpp"
#endif

namespace dronebee::apps {
namespace {

int runMission(const CliArgs& args) {
  args.declare({"config", "tree", "world", "seed", "json", "battery", "time-limit", "kill-switch-at", "main-tree", "trace", "bag",
                "apples"},
               {"realtime", "quiet"});
  if (!args.positionals().empty()) throw CliError("unexpected argument '" + args.positionals()[0] + "'");
  runtime::MissionConfig config;
  try {
    config = runtime::loadMissionConfig(args.valueOr("config", "configs/missions/harvest_sim.yaml"));
    if (auto w = args.value("world")) config.world = runtime::resolveConfigPath(*w, config.source, "--world");
    config.seed = static_cast<std::uint64_t>(args.integer("seed", static_cast<long long>(config.seed)));
    config.battery_soc = args.number("battery", config.battery_soc);
    config.time_limit_s = args.number("time-limit", config.time_limit_s);
    config.kill_switch_at_s = args.number("kill-switch-at", config.kill_switch_at_s);
    config.apple_count = static_cast<int>(args.integer("apples", config.apple_count));
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
#ifdef DRONEBEE_HAVE_ROS
  std::unique_ptr<ros::MissionRecorder> recorder;  // set once the tree exists
#else
  if (args.value("bag")) throw CliError("--bag needs the ROS layer (build with DRONEBEE_WITH_ROS=ON)");
#endif
  runtime::RunOptions options;
  options.realtime = args.flag("realtime");
  options.tree_override = args.valueOr("tree", "");
  options.main_tree = args.valueOr("main-tree", "");
  if (!args.flag("quiet")) {
    options.on_progress = [](const runtime::MissionProgress& p) {
      std::printf("[%7.1f s] battery %5.1f %%  delivered %d  at (%5.2f %5.2f %5.2f)  %s\n", p.sim_time_s,
                  100 * p.battery_soc, p.delivered, p.position.x(), p.position.y(), p.position.z(),
                  p.active_leaf.c_str());
      std::fflush(stdout);
    };
  }
#ifdef DRONEBEE_HAVE_ROS
  runtime::SimMission* flying = nullptr;  // set once the mission exists
  bt::Nanoseconds next_map = 0;
  options.on_telemetry = [&recorder, &flying, &next_map](const runtime::MissionTelemetry& t) {
    if (!recorder) return;
    const bt::Nanoseconds stamp = bt::fromSeconds(t.sim_time_s);
    const Eigen::Vector3d err = t.position_estimate - t.position_truth;
    recorder->logSample("position_error", stamp, err.norm());
    recorder->logSample("position_z", stamp, t.position_truth.z());
    recorder->logSample("thrust_percent", stamp, t.thrust_percent);
    recorder->logSample("battery_soc", stamp, t.battery_soc);
    recorder->logSample("battery_voltage", stamp, t.battery_voltage);
    // The vehicle in standard messages, at the telemetry rate (10 Hz): the topics dronebee_sim
    // and dronebee_mission publish live (ros/nodes/topics.hpp).
    recorder->logPose("true_pose", stamp, t.truth.pose);
    if (t.estimate.health != services::LocalizationHealth::kUninitialized) {
      recorder->logPose("estimated_pose", stamp, t.estimate.state.pose);
      recorder->logOdometry(stamp, t.estimate);
    }
    recorder->logCommand(stamp, t.command, t.estimate.health != services::LocalizationHealth::kUninitialized,
                         flying && flying->core().phase() != services::FlightPhase::kDisarmed);
    recorder->logBattery(stamp, t.battery);
    if (flying) {
      for (const auto& d : flying->core().takeDetections())
        recorder->logDetections(d.stamp, d.detections, flying->core().detectorName());
      if (stamp >= next_map) {  // 2 Hz: a MarkerArray per instance is the largest record
        recorder->logFruitMap(stamp, flying->core().fruitMap().instances(true));
        next_map = stamp + bt::fromSeconds(0.5);
      }
    }
  };
#endif
  try {
    runtime::SimMission mission(config, options);
    std::ofstream trace_file;
    std::unique_ptr<bt::JsonlTraceLogger> trace;
    if (auto path = args.value("trace")) {
      trace_file.open(*path);
      if (!trace_file) throw CliError("cannot write " + *path);
      trace = std::make_unique<bt::JsonlTraceLogger>(trace_file);
      mission.tree().addObserver(*trace);
    }
    std::cout << "mission: " << config.source << "  world: " << config.world << "  seed: " << config.seed << "\n";
#ifdef DRONEBEE_HAVE_ROS
    // The recorder watches the mission's tree: it must go first, whatever way this block ends.
    struct ResetFirst {
      std::unique_ptr<ros::MissionRecorder>& r;
      ~ResetFirst() { r.reset(); }
    } reset_first{recorder};
    if (auto bag = args.value("bag")) {
      recorder = ros::makeBagRecorder(mission.tree(), *bag);
      mission.setServiceCallLogger(recorder.get());
      mission.core().recordDetections(true);
      flying = &mission;
    }
#endif
    const runtime::MissionReport report = mission.run();
    report.print(std::cout);
#ifdef DRONEBEE_HAVE_ROS
    if (recorder) {
      // The harvest summary as printed, and the JSON report: `dronebee review` prints the former.
      std::ostringstream summary;
      report.print(summary);
      recorder->logReport(bt::fromSeconds(report.sim_time_s), report.outcome, summary.str(), report.toJson());
      flying = nullptr;
      mission.setServiceCallLogger(nullptr);
      recorder->close();
      const auto s = recorder->stats();
      std::cout << "bag: " << *args.value("bag") << ": " << s.written << " records, " << s.dropped << " dropped"
                << (s.error.empty() ? "" : ", error: " + s.error) << "\n";
    }
#endif
    if (auto path = args.value("json")) {
      std::ofstream out(*path);
      if (!out) throw CliError("cannot write " + *path);
      out << report.toJson() << "\n";
    }
    return report.outcome == "SUCCESS" ? 0 : 1;
  } catch (const bt::BuildError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const bt::NodeError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}

DRONEBEE_REGISTER_COMMAND(Command{{"run"},
                                  "[--config C] [--tree T] [--world W] [--seed S] [--battery SOC] [--kill-switch-at T] "
                                  "[--apples N] [--time-limit S] [--realtime] [--json OUT] [--trace OUT.jsonl] [--bag OUT.bag] [--quiet]",
                                  "fly the harvest mission in the embedded simulator (the main job)", &runMission});

}  // namespace
}  // namespace dronebee::apps
