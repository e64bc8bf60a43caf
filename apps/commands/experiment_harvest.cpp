// `dronebee experiment harvest`: the paper's Exp-1/2/3, a campaign of N seeded missions, or
// (--servo) Exp "servo": an apple on a stick moved in x, y, z while the vehicle holds 0.20 m before it.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "apps/command_registry.hpp"
#include "runtime/harvest_experiments.hpp"
#include "runtime/servo_experiment.hpp"

namespace dronebee::apps {
namespace {

void writeJson(const CliArgs& args, const std::string& json) {
  if (auto path = args.value("json")) {
    openOutputFile(*path) << json << "\n";
  }
}

int experimentServo(const CliArgs& args, const runtime::MissionConfig& base, int jobs) {
  runtime::ServoExperimentParams p;
  p.seed = static_cast<std::uint64_t>(args.integer("seed", 1));
  p.trials_per_axis = static_cast<int>(args.integer("trials", 3));
  p.shape = args.valueOr("shape", p.shape);
  p.amplitude = args.number("amplitude", p.amplitude);
  p.period = args.number("period", p.period);
  p.cycles = static_cast<int>(args.integer("cycles", p.cycles));
  p.below = args.number("below", p.below);
  p.lead = args.number("lead", p.lead);
  p.map_random_walk = args.number("map-walk", p.map_random_walk);
  if (p.trials_per_axis <= 0) throw CliError("--trials must be positive");
  if (!(p.map_random_walk >= 0)) throw CliError("--map-walk must be >= 0 (m/sqrt(s))");
  if (p.shape != "sine" && p.shape != "steps") throw CliError("--shape must be sine or steps");
  if (!(p.amplitude >= 0) || !(p.period > 0) || p.cycles <= 0)
    throw CliError("--amplitude must be >= 0, --period and --cycles positive");
  const bool quiet = args.flag("quiet");
  const auto trials = runtime::runServoExperiment(
      base, p, jobs, [quiet](const runtime::ServoTrial& t, std::size_t done, std::size_t total) {
        if (quiet) return;
        const Eigen::Vector3d m = 100 * t.stats.mean();
        char line[200];
        std::snprintf(line, sizeof line, "[%zu/%zu] moved in %c, seed %llu: ", done, total, t.axis,
                      static_cast<unsigned long long>(t.seed));
        std::cout << line;
        if (!t.error.empty()) {
          std::cout << "error: " << t.error << "\n" << std::flush;
          return;
        }
        std::snprintf(line, sizeof line, "mean |dev| x %.2f y %.2f z %.2f cm, yaw %.2f deg, track lost %.1f s\n", m.x(),
                      m.y(), m.z(), t.stats.yawMean() * 180 / M_PI, t.track_lost_s);
        std::cout << line << std::flush;
      });
  const auto groups = runtime::summarizeServo(trials);
  runtime::printServoSummary(groups, std::cout);
  writeJson(args, runtime::servoToJson(p, trials, groups));
  if (auto path = args.value("csv")) {
    openOutputFile(*path) << runtime::servoToCsv(trials, groups);
  }
  for (const auto& t : trials)
    if (!t.error.empty()) return 1;
  return 0;
}

int experimentHarvest(const CliArgs& args) {
  args.declare({"config", "trials", "missions", "jobs", "json", "seed", "shape", "amplitude", "period", "cycles",
                "below", "lead", "map-walk", "csv", "jsonl"},
               {"campaign", "servo", "quiet"});
  runtime::MissionConfig base = runtime::loadMissionConfig(args.valueOr("config", "configs/missions/harvest_sim.yaml"));
  const long long jobs = args.integer("jobs", static_cast<long long>(std::max(1u, std::thread::hardware_concurrency())));
  if (args.flag("servo")) return experimentServo(args, base, static_cast<int>(jobs));
  std::vector<runtime::TrialSpec> trials;
  if (args.flag("campaign")) {
    const long long n = args.integer("missions", 100);
    if (n <= 0) throw CliError("--missions must be positive");
    trials = runtime::campaign(base, static_cast<int>(n));
  } else {
    const long long n = args.integer("trials", 5);
    if (n <= 0) throw CliError("--trials must be positive");
    trials = runtime::paperExperiments(base, static_cast<int>(n));
  }
  const bool quiet = args.flag("quiet");
  // --jsonl: every finished mission at once, one line each, so a long campaign cut short keeps
  // what it flew (--json is written only at the end, with the group summaries).
  std::ofstream jsonl;
  if (auto path = args.value("jsonl")) {
    jsonl = openOutputFile(*path);
  }
  auto results = runtime::runTrials(base, trials, static_cast<int>(jobs),
                                    [quiet, &jsonl](const runtime::TrialResult& r, std::size_t done, std::size_t total) {
                                      if (jsonl.is_open()) jsonl << runtime::trialToJson(r) << "\n" << std::flush;
                                      if (quiet) return;
                                      std::cout << "[" << done << "/" << total << "] " << r.spec.group << " seed "
                                                << r.spec.seed << ": "
                                                << (r.error.empty() ? r.report.outcome : "error: " + r.error) << ", "
                                                << r.report.delivered << "/" << r.report.attempted << " delivered\n"
                                                << std::flush;
                                    });
  const auto groups = runtime::summarize(results);
  runtime::printSummary(groups, std::cout);
  writeJson(args, runtime::trialsToJson(results, groups));
  return 0;
}

DRONEBEE_REGISTER_COMMAND(Command{{"experiment", "harvest"},
                                  "[--config C] [--trials N] [--campaign --missions N] [--servo [--seed S] [--shape sine|steps] "
                                  "[--amplitude M] [--period S] [--cycles N] [--below M] [--lead S] [--map-walk M] [--csv OUT]] [--jobs J] [--json OUT] [--jsonl OUT] [--quiet]",
                                  "the paper's harvest experiments, a seeded campaign, or (--servo) the servoing experiment "
                                  "(apple on a stick, --trials per axis), in the simulator",
                                  &experimentHarvest});

}  // namespace
}  // namespace dronebee::apps
