// The harvest experiments' JSON: one trial is one line (what --jsonl appends as each mission
// finishes), and the whole-run document holds exactly those lines as its "trials".
#include <gtest/gtest.h>

#include "runtime/harvest_experiments.hpp"

namespace dronebee::runtime {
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

}  // namespace
}  // namespace dronebee::runtime
