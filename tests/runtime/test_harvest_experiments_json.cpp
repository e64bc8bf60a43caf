// The harvest experiments' JSON: one trial is one line (what --jsonl appends as each mission
// finishes), and the whole-run document holds exactly those lines as its "trials"; the group
// summaries count and average what the trials report.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "experiments/harvest/harvest_experiments.hpp"

namespace dronebee::experiments {
namespace {

TrialResult trial(std::uint64_t seed, const std::string& group) {
  TrialResult r;
  r.spec.group = group;
  r.spec.world = "configs/worlds/nominal.yaml";
  r.spec.seed = seed;
  r.spec.battery = 0.5;
  r.spec.wind = 0.3;
  r.report.outcome = "SUCCESS";
  r.report.delivered = 3;
  r.report.attempted = 4;
  return r;
}

runtime::AttemptRecord attempt(double start, double end, bool delivered) {
  runtime::AttemptRecord a;
  a.start_s = start;
  a.end_s = end;
  a.delivered = delivered;
  return a;
}

TEST(HarvestExperimentsJson, OneTrialIsOneLineWithItsSpecAndReport) {
  const std::string line = trialToJson(trial(7, "crowded, \"quoted\"\nname"));
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  EXPECT_EQ(line.front(), '{');
  EXPECT_EQ(line.back(), '}');
  EXPECT_NE(line.find("\"seed\":7"), std::string::npos) << line;
  EXPECT_NE(line.find("\"wind\":0.3"), std::string::npos) << line;
  EXPECT_NE(line.find("\"report\":{"), std::string::npos) << line;
  EXPECT_NE(line.find("\\\"quoted\\\""), std::string::npos) << line;
}

TEST(HarvestExperimentsJson, TheRunDocumentHoldsEveryTrialLineInOrder) {
  const std::vector<TrialResult> results{trial(1, "a"), trial(2, "b")};
  const std::string doc = trialsToJson(results, summarize(results));
  const std::size_t first = doc.find(trialToJson(results[0]));
  const std::size_t second = doc.find(trialToJson(results[1]));
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  EXPECT_LT(first, second);
  EXPECT_NE(doc.find("\"groups\":["), std::string::npos);
}

// Four trials in two groups, the numbers worked by hand:
//   a1  SUCCESS     4 attempted (2 full, 1 partial, 1 trellis), 3 delivered in 5, 7, 9 s (a
//                   fourth attempt of 100 s was not delivered)
//   b1  time limit  2 attempted (1 full), 1 delivered in 6 s, 1 dropped
//   a2  error       the mission could not run
//   a3  SUCCESS     1 attempted (partial), delivered in 3 s
// and their searches: a1 flew 131 s (4 s between viewpoints) and cleared the rig; b1 flew 40 s and
// ran out of time mid-search, 2 apples never seen; a3 flew 10 s (2 s between viewpoints), 1 apple
// never seen; a2 never flew (-1: unknown, counted as none).
std::vector<TrialResult> fourTrials() {
  TrialResult a1 = trial(1, "a"), b1 = trial(2, "b"), a2 = trial(3, "a"), a3 = trial(4, "a");
  a1.report.attempted = 4, a1.report.grasped_full = 2, a1.report.grasped_partial = 1, a1.report.grasped_trellis = 1;
  a1.report.delivered = 3;
  a1.report.attempts = {attempt(10, 15, true), attempt(15, 22, true), attempt(22, 122, false), attempt(122, 131, true)};
  b1.report.outcome = "time limit";
  b1.report.attempted = 2, b1.report.grasped_full = 1, b1.report.delivered = 1, b1.report.dropped = 1;
  b1.report.attempts = {attempt(30, 36, true), attempt(36, 40, false)};
  a2.report = runtime::MissionReport{};
  a2.error = "world file not found";
  a3.report.attempted = 1, a3.report.grasped_partial = 1, a3.report.delivered = 1;
  a3.report.attempts = {attempt(7, 10, true)};
  a1.report.flight_time_s = 131, a1.report.search_flight_s = 4, a1.report.rig = "cleared";
  a1.report.search.started = true, a1.report.search.ended = "covered";
  b1.report.flight_time_s = 40, b1.report.apples_left_unseen = 2, b1.report.search.started = true;
  a3.report.flight_time_s = 10, a3.report.search_flight_s = 2, a3.report.apples_left_unseen = 1;
  a3.report.rig = "apples left unseen";
  return {a1, b1, a2, a3};
}

const GroupSummary& group(const std::vector<GroupSummary>& groups, const std::string& name) {
  for (const GroupSummary& g : groups)
    if (g.group == name) return g;
  throw std::runtime_error("no group " + name);
}

TEST(HarvestExperimentsJson, GroupSummariesCountAndAverageTheirTrials) {
  const std::vector<GroupSummary> groups = summarize(fourTrials());
  ASSERT_EQ(groups.size(), 3u);  // a, b and all
  const GroupSummary& a = group(groups, "a");
  EXPECT_EQ(a.missions, 3);
  EXPECT_EQ(a.failed_missions, 1);  // the error; "SUCCESS" twice
  EXPECT_EQ(a.attempted, 5);
  EXPECT_EQ(a.grasped, 4);  // full and partial, not the trellis
  EXPECT_EQ(a.delivered, 4);
  EXPECT_EQ(a.dropped, 0);
  EXPECT_DOUBLE_EQ(a.grasp_success(), 0.8);
  // Over delivered attempts: 5, 7, 9, 3 s -> mean 6, population sd sqrt((1 + 1 + 9 + 9) / 4).
  EXPECT_DOUBLE_EQ(a.time_per_fruit_mean, 6.0);
  EXPECT_DOUBLE_EQ(a.time_per_fruit_std, std::sqrt(5.0));

  const GroupSummary& b = group(groups, "b");
  EXPECT_EQ(b.missions, 1);
  EXPECT_EQ(b.failed_missions, 1);  // "time limit" is not SUCCESS
  EXPECT_EQ(b.attempted, 2);
  EXPECT_EQ(b.grasped, 1);
  EXPECT_EQ(b.delivered, 1);
  EXPECT_EQ(b.dropped, 1);
  EXPECT_DOUBLE_EQ(b.grasp_success(), 0.5);
  EXPECT_DOUBLE_EQ(b.time_per_fruit_mean, 6.0);
  EXPECT_DOUBLE_EQ(b.time_per_fruit_std, 0.0);

  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].group, "all");  // the whole campaign first, then the groups as met
  EXPECT_EQ(groups[1].group, "a");
  EXPECT_EQ(groups[2].group, "b");
  const GroupSummary& all = group(groups, "all");
  EXPECT_EQ(all.missions, 4);
  EXPECT_EQ(all.failed_missions, 2);
  EXPECT_EQ(all.attempted, 7);
  EXPECT_EQ(all.grasped, 5);
  EXPECT_EQ(all.delivered, 5);
  EXPECT_EQ(all.dropped, 1);
  EXPECT_DOUBLE_EQ(all.grasp_success(), 5.0 / 7.0);
  // 5, 7, 9, 6, 3 s -> mean 6, sd sqrt((1 + 1 + 9 + 0 + 9) / 5) = 2.
  EXPECT_DOUBLE_EQ(all.time_per_fruit_mean, 6.0);
  EXPECT_DOUBLE_EQ(all.time_per_fruit_std, 2.0);
  EXPECT_DOUBLE_EQ(all.flight_s_mean, (131 + 40 + 0 + 10) / 4.0);
  EXPECT_DOUBLE_EQ(all.search_flight_s_mean, (4 + 0 + 0 + 2) / 4.0);
  EXPECT_EQ(all.rig_cleared, 1);
  EXPECT_EQ(all.unsearched, 1);  // b1
  EXPECT_EQ(all.apples_left_unseen, 3);
  EXPECT_EQ(group(groups, "a").apples_left_unseen, 1);

  // The document carries the same numbers.
  const std::string doc = trialsToJson(fourTrials(), groups);
  EXPECT_NE(doc.find("{\"group\":\"all\",\"missions\":4,\"failed_missions\":2,\"attempted\":7,\"grasped\":5,"
                     "\"delivered\":5,\"dropped\":1,\"grasp_success\":0.714286,\"time_per_fruit_mean_s\":6,"
                     "\"time_per_fruit_std_s\":2,\"flight_s_mean\":45.25,\"search_flight_s_mean\":1.5,"
                     "\"rig_cleared\":1,\"unsearched\":1,\"apples_left_unseen\":3}"),
            std::string::npos)
      << doc;
}

TEST(HarvestExperimentsJson, AGroupWithNothingDeliveredHasZeroTimesAndSuccess) {
  TrialResult r = trial(1, "empty");
  r.report.attempted = 0;
  r.report.delivered = 0;
  const std::vector<GroupSummary> groups = summarize({r});
  const GroupSummary& g = group(groups, "empty");
  EXPECT_EQ(g.missions, 1);
  EXPECT_EQ(g.failed_missions, 0);
  EXPECT_EQ(g.grasp_success(), 0.0);
  EXPECT_EQ(g.time_per_fruit_mean, 0.0);
  EXPECT_EQ(g.time_per_fruit_std, 0.0);
}

}  // namespace
}  // namespace dronebee::experiments
