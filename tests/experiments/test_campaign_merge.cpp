// A campaign flown in three shards, one of them cut short and resumed, merges back into the
// summary JSON of the same campaign flown in one run, byte for byte (wall-clock times aside).
// Short missions (14 s: take-off, hover, and the first attempt, delivered at about 13 s) to keep
// CI's two cores busy for well under a minute.
#include <cstdio>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "experiments/harvest/campaign_shards.hpp"

namespace dronebee::experiments {
namespace {

runtime::MissionConfig shortMissions() {
  runtime::MissionConfig c =
      runtime::loadMissionConfig(std::string(DRONEBEE_SOURCE_DIR) + "/configs/missions/harvest_sim.yaml");
  c.time_limit_s = 14;
  return c;
}

/// What `experiment harvest --jsonl P` does with each finished mission: one line, appended.
void flyInto(const runtime::MissionConfig& base, const std::vector<TrialSpec>& trials, const std::string& path) {
  std::ofstream out(path, std::ios::app | std::ios::binary);
  runTrials(base, trials, 2, [&out](const TrialResult& r, std::size_t, std::size_t) {
    out << trialToJson(r) << "\n" << std::flush;  // serialised by runTrials
  });
}

std::string summaryJson(std::vector<TrialResult> results) {
  for (TrialResult& r : results) r.report.wall_time_s = 0;  // the one field that is not the mission's
  return trialsToJson(results, summarize(results));
}

TEST(CampaignMerge, ThreeShardsMergedEqualTheUnshardedCampaign) {
  const runtime::MissionConfig base = shortMissions();
  const std::vector<TrialSpec> trials = campaign(base, 4, 41);  // seeds 41..44, one per world
  const std::string whole = summaryJson(runTrials(base, trials, 2, nullptr));

  std::vector<std::string> parts;
  for (int i = 1; i <= 3; ++i) {
    parts.push_back(::testing::TempDir() + "campaign_merge_part_" + std::to_string(i) + ".jsonl");
    std::remove(parts.back().c_str());
  }
  // Shards 2/3 and 3/3 whole; 1/3 (trials 0 and 3) stopped after its first mission, then resumed.
  flyInto(base, shardOf(trials, parseShard("2/3")), parts[1]);
  flyInto(base, shardOf(trials, parseShard("3/3")), parts[2]);
  const std::vector<TrialSpec> first = shardOf(trials, parseShard("1/3"));
  ASSERT_EQ(first.size(), 2u);
  flyInto(base, {first[0]}, parts[0]);
  const std::set<std::string> done = finishedTrialKeys(parts[0]);
  std::vector<TrialSpec> rest;
  for (const TrialSpec& t : first)
    if (!done.count(trialKey(t))) rest.push_back(t);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].seed, first[1].seed);
  flyInto(base, rest, parts[0]);

  const std::vector<TrialResult> merged = inTrialOrder(readTrialsJsonl(parts), trials);
  ASSERT_EQ(merged.size(), trials.size());
  EXPECT_EQ(summaryJson(merged), whole);

  // The comparison covered attempts, not only take-offs.
  std::size_t attempts = 0;
  for (const TrialResult& r : merged) attempts += r.report.attempts.size();
  EXPECT_GT(attempts, 0u) << whole;
  for (const std::string& p : parts) std::remove(p.c_str());
}

}  // namespace
}  // namespace dronebee::experiments
