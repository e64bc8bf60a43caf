#pragma once
// Harvest experiments: the paper's Exp-1/2/3 (2, 3, 6, 8 fruits, 5 trials each; 5 fruits at
// varied positions) and a campaign of N seeded missions over several worlds, battery levels and
// wind, run on as many threads as asked (each mission owns its whole simulation).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "runtime/mission_config.hpp"
#include "runtime/mission_report.hpp"

namespace dronebee::experiments {

struct TrialSpec {
  std::string group;  // e.g. "2 fruits"
  std::string world;  // world YAML path
  int apples = -1;
  std::uint64_t seed = 1;
  double battery = 1.0;
  double wind = 0.0;  // m/s mean wind along x, added to the world's
};

struct TrialResult {
  TrialSpec spec;
  runtime::MissionReport report;
  std::string error;  // set when the mission could not run at all
};

/// The paper's experiments ("paper") or a campaign ("campaign" with `missions` runs).
std::vector<TrialSpec> paperExperiments(const runtime::MissionConfig& base, int trials_per_group);
/// Mission i (0-based) flies seed `seed_base + i` over the worlds x battery levels x wind cycle.
/// The default base gives the seeds every campaign so far was flown with (1..missions); another
/// base checks the figures on seeds no tuning has seen.
std::vector<TrialSpec> campaign(const runtime::MissionConfig& base, int missions, std::uint64_t seed_base = 1);

/// Runs every trial (in `jobs` threads), calling `on_done` (serialised) as each finishes.
std::vector<TrialResult> runTrials(
    const runtime::MissionConfig& base, const std::vector<TrialSpec>& trials, int jobs,
    const std::function<void(const TrialResult&, std::size_t done, std::size_t total)>& on_done);

struct GroupSummary {
  std::string group;
  int missions = 0, attempted = 0, grasped = 0, delivered = 0, dropped = 0, failed_missions = 0;
  double time_per_fruit_mean = 0, time_per_fruit_std = 0;  // over delivered fruit, s
  // The search of the rig: flight per mission, of it flying between viewpoints; missions that left
  // the rig cleared, that ended before their search did; apples never seen, over all missions.
  double flight_s_mean = 0, search_flight_s_mean = 0;
  int rig_cleared = 0, unsearched = 0, apples_left_unseen = 0;
  double grasp_success() const { return attempted ? static_cast<double>(delivered) / attempted : 0.0; }
};

std::vector<GroupSummary> summarize(const std::vector<TrialResult>& results);
void printSummary(const std::vector<GroupSummary>& groups, std::ostream& out);
std::string trialsToJson(const std::vector<TrialResult>& results, const std::vector<GroupSummary>& groups);
/// One trial as one line of JSON (no newline inside): the element of trialsToJson's "trials", and
/// what `experiment harvest --jsonl` appends as each mission finishes. Lossless: every spec and
/// MissionReport field, numbers in the shortest form that reads back to the same double, so
/// readTrialsJsonl() (campaign_shards.hpp) gives back exactly this result.
std::string trialToJson(const TrialResult& result);

}  // namespace dronebee::experiments
