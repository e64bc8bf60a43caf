// `dronebee run`: the main job. Flies the harvest mission in the embedded simulator, shows
// progress (active leaf, fruit delivered, battery) and ends with the harvest summary.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "apps/command_registry.hpp"
#include "bt_core/errors.hpp"
#include "bt_core/loggers/jsonl_trace_logger.hpp"
#include "runtime/sim_mission.hpp"
#include "runtime/telemetry_csv.hpp"
#ifdef DRONEBEE_HAVE_ROS
#include "ros/mission_recorder.hpp"
#include "ros/telemetry_log.hpp"
#endif

namespace dronebee::apps {
namespace {

int runMission(const CliArgs& args) {
  args.declare({"config", "tree", "world", "seed", "json", "battery", "time-limit", "kill-switch-at", "main-tree", "trace", "bag",
                "apples", "telemetry", "telemetry-period"},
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
  // Output files are opened before the flight, so that a bad path fails at once, not after it.
  std::ofstream json_file;
  if (auto path = args.value("json")) json_file = openOutputFile(*path);
  std::ofstream telemetry_file;
  std::unique_ptr<runtime::TelemetryCsv> telemetry_csv;
  if (auto path = args.value("telemetry")) {
    telemetry_file = openOutputFile(*path);
    telemetry_csv = std::make_unique<runtime::TelemetryCsv>(telemetry_file);
  }
  options.telemetry_period_s = args.number("telemetry-period", options.telemetry_period_s);
  if (!(options.telemetry_period_s > 0)) throw CliError("--telemetry-period must be positive (seconds)");
#ifdef DRONEBEE_HAVE_ROS
  std::unique_ptr<ros::TelemetryLog> telemetry_log;  // set with the recorder
#endif
  // Sampled only when something records it (the CSV, or the bag's telemetry log).
  if (telemetry_csv || args.value("bag")) {
    options.on_telemetry = [&](const runtime::MissionTelemetry& t) {
      if (telemetry_csv) telemetry_csv->write(t);
#ifdef DRONEBEE_HAVE_ROS
      if (telemetry_log) telemetry_log->onTelemetry(t);
#endif
    };
  }
  try {
    runtime::SimMission mission(config, options);
    std::ofstream trace_file;
    std::unique_ptr<bt::JsonlTraceLogger> trace;
    if (auto path = args.value("trace")) {
      trace_file = openOutputFile(*path);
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
      telemetry_log = std::make_unique<ros::TelemetryLog>(*recorder, mission);
    }
#endif
    const runtime::MissionReport report = mission.run();
    report.print(std::cout);
#ifdef DRONEBEE_HAVE_ROS
    if (recorder) {
      // The harvest summary as printed, and the JSON report: `dronebee review` prints the former.
      telemetry_log->onReport(report);
      telemetry_log.reset();
      mission.setServiceCallLogger(nullptr);
      recorder->close();
      const auto s = recorder->stats();
      std::cout << "bag: " << *args.value("bag") << ": " << s.written << " records, " << s.dropped << " dropped"
                << (s.error.empty() ? "" : ", error: " + s.error) << "\n";
    }
#endif
    if (json_file.is_open()) json_file << report.toJson() << "\n";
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
                                  "[--apples N] [--time-limit S] [--realtime] [--json OUT] [--trace OUT.jsonl] [--bag OUT.bag] "
                                  "[--telemetry OUT.csv] [--telemetry-period S] [--quiet]",
                                  "fly the harvest mission in the embedded simulator (the main job)", &runMission});

}  // namespace
}  // namespace dronebee::apps
