// `dronebee experiment harvest`: the paper's Exp-1/2/3, a campaign of N seeded missions (whole,
// or one shard of it, resumable), or (--servo) Exp "servo": an apple on a stick moved in x, y, z
// while the vehicle holds 0.20 m before it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <thread>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "apps/harvest_trials.hpp"
#include "apps/option_checks.hpp"
#include "experiments/harvest/campaign_shards.hpp"
#include "experiments/harvest/harvest_experiments.hpp"
#include "experiments/harvest/servo_experiment.hpp"

namespace dronebee::apps {
namespace {

struct HarvestOptions {
  TrialListOptions list;
  std::string shard;  // "I/N", or empty: every trial
  bool resume = false;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string json, jsonl;
  bool quiet = false;
  bool servo = false;
  experiments::ServoExperimentParams servo_params;
  std::string csv;
};

void writeJson(const HarvestOptions& h, const std::string& json) {
  if (!h.json.empty()) openOutputFile(h.json) << json << "\n";
}

int experimentServo(const HarvestOptions& h, const runtime::MissionConfig& base) {
  experiments::ServoExperimentParams p = h.servo_params;
  p.trials_per_axis = *h.list.trials_given ? h.list.trials : 3;
  const bool quiet = h.quiet;
  const auto trials = experiments::runServoExperiment(
      base, p, h.jobs, [quiet](const experiments::ServoTrial& t, std::size_t done, std::size_t total) {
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
  const auto groups = experiments::summarizeServo(trials);
  experiments::printServoSummary(groups, std::cout);
  writeJson(h, experiments::servoToJson(p, trials, groups));
  if (!h.csv.empty()) openOutputFile(h.csv) << experiments::servoToCsv(trials, groups);
  for (const auto& t : trials)
    if (!t.error.empty()) return kExitFailure;
  return kExitSuccess;
}

int experimentHarvest(const HarvestOptions& h) {
  const runtime::MissionConfig base = loadTrialBase(h.list);
  if (h.servo) return experimentServo(h, base);
  std::vector<experiments::TrialSpec> share = trialList(h.list, base);
  if (!h.shard.empty()) share = experiments::shardOf(share, experiments::parseShard(h.shard));
  std::vector<experiments::TrialSpec> to_fly = share;
  if (h.resume) {
    const std::set<std::string> finished = experiments::finishedTrialKeys(h.jsonl);
    to_fly.erase(
        std::remove_if(to_fly.begin(), to_fly.end(),
                       [&](const experiments::TrialSpec& s) { return finished.count(experiments::trialKey(s)) != 0; }),
        to_fly.end());
    prepareJsonlForAppend(h.jsonl);
    std::cout << "resume: " << share.size() - to_fly.size() << " of " << share.size() << " missions already in "
              << h.jsonl << ", " << to_fly.size() << " to fly\n";
  }
  const bool quiet = h.quiet;
  // --jsonl: every finished mission at once, one line each, so a long campaign cut short keeps
  // what it flew (--json is written only at the end, with the group summaries).
  std::ofstream jsonl;
  if (!h.jsonl.empty()) jsonl = openOutputFile(h.jsonl, h.resume);
  auto results = experiments::runTrials(
      base, to_fly, h.jobs, [quiet, &jsonl](const experiments::TrialResult& r, std::size_t done, std::size_t total) {
        if (jsonl.is_open()) jsonl << experiments::trialToJson(r) << "\n" << std::flush;
        if (quiet) return;
        std::cout << "[" << done << "/" << total << "] " << r.spec.group << " seed " << r.spec.seed << ": "
                  << (r.error.empty() ? r.report.outcome : "error: " + r.error) << ", " << r.report.delivered << "/"
                  << r.report.attempted << " delivered\n"
                  << std::flush;
      });
  if (h.resume) {
    // The summary of the whole share, as an uninterrupted run gives it: what the file held
    // before, and what this run added, in the share's order (other lines of the file left out).
    jsonl.close();
    results = experiments::inTrialOrder(experiments::readTrialsJsonl({h.jsonl}), share);
    std::set<std::string> in_share;
    for (const auto& s : share) in_share.insert(experiments::trialKey(s));
    results.erase(std::remove_if(results.begin(), results.end(),
                                 [&](const experiments::TrialResult& r) {
                                   return in_share.count(experiments::trialKey(r.spec)) == 0;
                                 }),
                  results.end());
  }
  const auto groups = experiments::summarize(results);
  experiments::printSummary(groups, std::cout);
  writeJson(h, experiments::trialsToJson(results, groups));
  return kExitSuccess;
}

CommandRun defineHarvest(CLI::App& app) {
  auto h = std::make_shared<HarvestOptions>();
  addTrialListOptions(app, h->list, "trials per paper experiment (default 5), or per axis with --servo (default 3)");
  CLI::Option* servo = app.add_flag("--servo", h->servo, "Exp \"servo\" instead (options below)");
  CLI::Option* jsonl = app.add_option("--jsonl", h->jsonl, "append each mission's result as it finishes (OUT.jsonl)")
                           ->check(checks::outputFile());
  app.add_option("--shard", h->shard,
                 "fly only part I of N of the trials (every N-th from the I-th; merge the parts "
                 "with `experiment merge`)")
      ->check(checks::shard())
      ->excludes(servo);
  app.add_flag("--resume", h->resume,
               "skip the missions already in the --jsonl file and append to it (same --config, "
               "same working directory)")
      ->needs(jsonl)
      ->excludes(servo);
  app.add_option("--jobs", h->jobs, "missions flown at once (default: the number of cores)")->check(checks::count());
  app.add_option("--json", h->json, "write the results and group summaries as JSON (OUT.json)")
      ->check(checks::outputFile());
  app.add_flag("--quiet", h->quiet, "no line per mission");
  const std::string servo_group = "Exp \"servo\" (with --servo)";
  experiments::ServoExperimentParams& p = h->servo_params;
  app.add_option("--seed", p.seed, "first seed")->check(checks::seed())->group(servo_group);
  app.add_option("--shape", p.shape, "the stick's motion")->check(checks::oneOf({"sine", "steps"}))->group(servo_group);
  app.add_option("--amplitude", p.amplitude, "m")->check(checks::nonNegative())->group(servo_group);
  app.add_option("--period", p.period, "s")->check(checks::positive())->group(servo_group);
  app.add_option("--cycles", p.cycles, "periods of motion")->check(checks::count())->group(servo_group);
  app.add_option("--below", p.below, "m, the jaw centre below the apple centre")->group(servo_group);
  app.add_option("--lead", p.lead, "s, how far ahead the hold extrapolates the apple")->group(servo_group);
  app.add_option("--map-walk", p.map_random_walk, "m/sqrt(s), the fruit map's motion prior")
      ->check(checks::nonNegative())
      ->group(servo_group);
  app.add_option("--csv", h->csv, "write the deviations as CSV (OUT.csv)")
      ->check(checks::outputFile())
      ->group(servo_group);
  return [h] { return experimentHarvest(*h); };
}

DRONEBEE_REGISTER_COMMAND(Command{{"experiment", "harvest"},
                                  "the paper's harvest experiments, a seeded campaign (or a shard of it), or (--servo) "
                                  "the servoing experiment (apple on a stick, --trials per axis), in the simulator",
                                  &defineHarvest});

}  // namespace
}  // namespace dronebee::apps
