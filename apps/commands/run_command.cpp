// `dronebee run`: the main job. Flies the harvest mission in the embedded simulator, shows
// progress (active leaf, fruit delivered, battery) and ends with the harvest summary.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "apps/config_lookup.hpp"
#include "apps/option_checks.hpp"
#include "bt_core/errors.hpp"
#include "bt_core/loggers/jsonl_trace_logger.hpp"
#include "runtime/data_files.hpp"
#include "runtime/sim/sim_mission.hpp"
#include "runtime/sim/sim_setup.hpp"
#include "runtime/sim/telemetry_csv.hpp"
#include "sim/world.hpp"
#ifdef DRONEBEE_HAVE_ROS
#include "ros/mission_recorder.hpp"
#include "ros/telemetry_log.hpp"
#endif

namespace dronebee::apps {
namespace {

struct RunCommandOptions {
  std::string config = "configs/missions/harvest_sim.yaml";
  std::string tree, main_tree, world;
  // Scenario overrides of the mission YAML: applied only when given (the YAML holds the default).
  std::uint64_t seed = 0;
  double battery = 1.0, time_limit = 900.0, kill_switch_at = -1.0;
  int apples = 0;
  const CLI::Option *seed_given = nullptr, *battery_given = nullptr, *time_limit_given = nullptr,
                    *kill_switch_given = nullptr, *apples_given = nullptr;
  std::string json, trace, bag, telemetry;
  double telemetry_period = runtime::RunOptions().telemetry_period_s;
  bool realtime = false, quiet = false;
};

/// Fewer apples on the rig than asked (the region full at the world's min_separation) is an
/// error: a mission flown on fewer apples than the user named is not the one asked for.
void checkApplesFit(const runtime::MissionConfig& config, bool from_option) {
  sim::WorldParams world = runtime::simulatorConfigFor(config).world;
  world.rig.leaf_count = 0;  // the apples are placed first, from their own random stream
  const std::size_t placed = sim::World(world, config.seed).apples().size();
  const auto asked = static_cast<std::size_t>(world.apples.count);
  if (placed >= asked) return;
  const std::string key = from_option               ? std::string("--apples")
                          : config.apple_count >= 0 ? config.source + ": apple_count"
                                                    : config.world + ": apples.count";
  throw CliError(key + ": " + std::to_string(asked) + " apples asked for, only " + std::to_string(placed) +
                 " fit on the rig (seed " + std::to_string(config.seed) + ", apples.min_separation " +
                 config::showNumber(world.apples.min_separation) + " m in the world file); ask for at most " +
                 std::to_string(placed));
}

/// The mission YAML with the command line's overrides, or a configuration error (exit 2).
runtime::MissionConfig loadConfig(const RunCommandOptions& o) {
  runtime::MissionConfig config = runtime::loadMissionConfig(runtime::findDataFile(o.config));
  if (!o.world.empty()) {
    // A path (looked for beside the mission YAML too, as its own paths are), else a world's name.
    try {
      config.world = runtime::resolveConfigPath(o.world, config.source, "--world");
    } catch (const std::runtime_error&) {
      config.world = findConfig(o.world, "worlds", "--world");
    }
  }
  if (*o.seed_given) config.seed = o.seed;
  if (*o.battery_given) config.battery_soc = o.battery;
  if (*o.time_limit_given) config.time_limit_s = o.time_limit;
  if (*o.kill_switch_given) config.kill_switch_at_s = o.kill_switch_at;
  if (*o.apples_given) config.apple_count = o.apples;
  checkApplesFit(config, static_cast<bool>(*o.apples_given));
  return config;
}

int runMission(const RunCommandOptions& o) {
  runtime::MissionConfig config;
  try {
    config = loadConfig(o);
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  }
#ifdef DRONEBEE_HAVE_ROS
  std::unique_ptr<ros::MissionRecorder> recorder;  // set once the tree exists
#else
  if (!o.bag.empty()) throw CliError("--bag needs the ROS layer (build with DRONEBEE_WITH_ROS=ON)");
#endif
  runtime::RunOptions options;
  options.realtime = o.realtime;
  if (!o.tree.empty()) {
    try {
      options.tree_override = runtime::findDataFile(o.tree);
    } catch (const std::runtime_error& e) {
      std::cerr << "error: --tree: " << e.what() << "\n";
      return kExitUsage;
    }
  }
  options.main_tree = o.main_tree;
  if (!o.quiet) {
    options.on_progress = [](const runtime::MissionProgress& p) {
      std::printf("[%7.1f s] battery %5.1f %%  delivered %d  at (%5.2f %5.2f %5.2f)  %s\n", p.sim_time_s,
                  100 * p.battery_soc, p.delivered, p.position.x(), p.position.y(), p.position.z(),
                  p.active_leaf.c_str());
      std::fflush(stdout);
    };
  }
  // Output files are opened before the flight, so that a bad path fails at once, not after it.
  std::ofstream json_file;
  if (!o.json.empty()) json_file = openOutputFile(o.json);
  std::ofstream telemetry_file;
  std::unique_ptr<runtime::TelemetryCsv> telemetry_csv;
  if (!o.telemetry.empty()) {
    telemetry_file = openOutputFile(o.telemetry);
    telemetry_csv = std::make_unique<runtime::TelemetryCsv>(telemetry_file);
  }
  options.telemetry_period_s = o.telemetry_period;
#ifdef DRONEBEE_HAVE_ROS
  std::unique_ptr<ros::TelemetryLog> telemetry_log;  // set with the recorder
#endif
  // Sampled only when something records it (the CSV, or the bag's telemetry log).
  if (telemetry_csv || !o.bag.empty()) {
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
    if (!o.trace.empty()) {
      trace_file = openOutputFile(o.trace);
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
    if (!o.bag.empty()) {
      recorder = ros::makeBagRecorder(mission.tree(), o.bag);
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
      std::cout << "bag: " << o.bag << ": " << s.written << " records, " << s.dropped << " dropped"
                << (s.error.empty() ? "" : ", error: " + s.error) << "\n";
    }
#endif
    if (json_file.is_open()) json_file << report.toJson() << "\n";
    if (report.outcome != "SUCCESS") return kExitFailure;
    if (report.searchUnfinished()) {
      // The tree succeeded without finishing the search it was asked for (a fallback, a guard):
      // the rig was not searched, which a SUCCESS must not hide.
      std::cerr << "run: the mission ended before the rig search did ("
                << static_cast<int>(100 * report.search.coverage) << " % of the region seen)\n";
      return kExitFailure;
    }
    return kExitSuccess;
  } catch (const bt::BuildError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const bt::NodeError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  }
}

CommandRun defineRun(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  app.add_option("--config", o->config, "the mission YAML");
  app.add_option("--tree", o->tree, "a tree file instead of the config's");
  app.add_option("--main-tree", o->main_tree, "the BehaviorTree ID to run (default: the file's main tree)");
  app.add_option("--world", o->world, "a world instead of the config's: a name in configs/worlds/ or a YAML file");
  // The bounds are the mission YAML's (runtime::mission_bounds): an option accepts what its key does.
  namespace b = runtime::mission_bounds;
  o->seed_given = app.add_option("--seed", o->seed, "random seed (default: the config's; 1 in harvest_sim.yaml)")
                      ->default_str("")
                      ->check(checks::bounded(b::kSeed));
  o->apples_given =
      app.add_option("--apples", o->apples, "apples on the rig (default: the world's); all must fit, or it is an error")
          ->default_str("")
          ->check(checks::bounded(b::kAppleCount));
  o->battery_given = app.add_option("--battery", o->battery, "start charge, 0..1 (default: the config's; 1.0)")
                         ->default_str("")
                         ->check(checks::bounded(b::kBatterySoc));
  o->kill_switch_given =
      app.add_option("--kill-switch-at", o->kill_switch_at,
                     "press the kill switch at this simulated time, s; -1: never (default: the config's; -1)")
          ->default_str("")
          ->check(checks::bounded(b::kKillSwitchAt));
  o->time_limit_given = app.add_option("--time-limit", o->time_limit,
                                       "simulated seconds before the run is stopped (default: the config's; 900)")
                            ->default_str("")
                            ->check(checks::bounded(b::kTimeLimit));
  app.add_flag("--realtime", o->realtime, "pace the simulation to the wall clock (for watching)");
  app.add_flag("--quiet", o->quiet, "no progress lines");
  // Output paths are checked when the line is parsed: a bad one fails before anything flies.
  app.add_option("--json", o->json, "write the mission report as JSON (OUT.json)")->check(checks::outputFile());
  app.add_option("--trace", o->trace, "write one JSON line per tree status change (OUT.jsonl)")
      ->check(checks::outputFile());
  app.add_option("--bag", o->bag, "record the mission into a rosbag (OUT.bag; needs the ROS layer)")
      ->check(checks::outputFile());
  app.add_option("--telemetry", o->telemetry, "write the flight as CSV for plotting (OUT.csv)")
      ->check(checks::outputFile());
  app.add_option("--telemetry-period", o->telemetry_period, "seconds between telemetry rows")
      ->check(checks::positive());
  return [o] { return runMission(*o); };
}

DRONEBEE_REGISTER_COMMAND(Command{
    {"run"}, "fly the harvest mission in the embedded simulator (the main job)", &defineRun});

}  // namespace
}  // namespace dronebee::apps
