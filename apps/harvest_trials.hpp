#pragma once
// Which harvest trials a run flies, named alike by `experiment harvest` (which flies them) and
// `experiment merge` (which puts their --jsonl parts back in that order), and the --jsonl file a
// resumed run appends to.
#include <cstdint>
#include <string>
#include <vector>

#include "experiments/harvest/harvest_experiments.hpp"
#include "runtime/mission_config.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace dronebee::apps {

struct TrialListOptions {
  std::string config = "configs/missions/harvest_sim.yaml";
  int trials = 5;  // per paper experiment
  const CLI::Option* trials_given = nullptr;
  bool campaign = false;
  int missions = 100;
  const CLI::Option* missions_given = nullptr;
  std::uint64_t seed_base = 1;  // the seeds every campaign so far was flown with: 1..missions
  const CLI::Option* seed_base_given = nullptr;

  /// Whether the command line named the trials (--campaign, --trials, --missions, --seed-base).
  bool named() const;
};

/// Declares --config, --trials (described as `trials_help`), --campaign, --missions and --seed-base.
void addTrialListOptions(CLI::App& app, TrialListOptions& o, const std::string& trials_help);

/// The mission YAML the trials start from (looked up as runtime::findDataFile does).
runtime::MissionConfig loadTrialBase(const TrialListOptions& o);

/// The paper's experiments (--trials per group) or the campaign (--missions from --seed-base),
/// in the order one unsharded run flies them.
std::vector<experiments::TrialSpec> trialList(const TrialListOptions& o, const runtime::MissionConfig& base);

/// Makes a --jsonl file that a resumed run appends to end with a complete line: a last line the
/// stopped run did not finish writing is cut off (finishedTrialKeys() did not count it, so its
/// mission flies again), a complete one missing its newline gets it. A missing file is fine.
void prepareJsonlForAppend(const std::string& path);

}  // namespace dronebee::apps
