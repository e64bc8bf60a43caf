// Campaigns cut into shards (experiments/harvest/campaign_shards.*), without flying: "I/N"
// parsing, shards that partition a campaign, the seed base, the lossless --jsonl round trip,
// errors that name file:line, resume from a part cut short, and merged parts put back in order.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiments/harvest/campaign_shards.hpp"

namespace dronebee::experiments {
namespace {

runtime::MissionConfig baseConfig() {
  return runtime::loadMissionConfig(std::string(DRONEBEE_SOURCE_DIR) + "/configs/missions/harvest_sim.yaml");
}

/// A file of this test's own under the test temp dir, removed when the test ends.
class TempFile {
 public:
  explicit TempFile(const std::string& name)
      : path_(::testing::TempDir() + "campaign_shards_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name) {
    std::remove(path_.c_str());
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }
  void write(const std::string& text) const { std::ofstream(path_, std::ios::binary) << text; }

 private:
  std::string path_;
};

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

// ---- parseShard ---------------------------------------------------------------------------------

TEST(CampaignShards, ParseShardTakesOneBasedPartsOfN) {
  const std::pair<const char*, Shard> cases[] = {{"1/1", {0, 1}}, {"1/3", {0, 3}},    {"3/8", {2, 8}},
                                                 {"8/8", {7, 8}}, {"10/12", {9, 12}}, {"007/10", {6, 10}}};
  for (const auto& [text, expected] : cases) {
    const Shard s = parseShard(text);
    EXPECT_EQ(s.index, expected.index) << text;
    EXPECT_EQ(s.count, expected.count) << text;
  }
}

TEST(CampaignShards, ParseShardRejectsWhatIsNotIOfN) {
  for (const char* text : {"",     "3",     "/",    "0/3", "4/3", "1/0",   "0/0",
                           "-1/3", "1/-3",  "+1/3", "a/3", "1/b", "1/3x",  " 1/3",
                           "1/3 ", "1.5/3", "1//3", "/3",  "1/",  "1/3/5", "99999999999/99999999999"}) {
    EXPECT_THROW(parseShard(text), std::invalid_argument) << "'" << text << "'";
  }
  const std::string message = errorOf([] { parseShard("0/4"); });
  EXPECT_NE(message.find("'0/4'"), std::string::npos) << message;
  EXPECT_NE(message.find("1 <= I <= N"), std::string::npos) << message;
}

// ---- shardOf, trialKey, campaign seeds ------------------------------------------------------------

TEST(CampaignShards, ShardsOfACampaignAreDisjointAndTogetherHoldEveryTrial) {
  const std::vector<TrialSpec> trials = campaign(baseConfig(), 50);
  std::set<std::string> all;
  for (const TrialSpec& t : trials) all.insert(trialKey(t));
  ASSERT_EQ(all.size(), trials.size()) << "every mission of a campaign has its own key";
  for (int n : {1, 2, 3, 7, 50, 64}) {
    std::set<std::string> seen;
    std::size_t total = 0, smallest = trials.size(), largest = 0;
    for (int i = 0; i < n; ++i) {
      const std::vector<TrialSpec> part = shardOf(trials, Shard{i, n});
      const std::vector<TrialSpec> again = shardOf(trials, Shard{i, n});
      ASSERT_EQ(part.size(), again.size());
      for (std::size_t k = 0; k < part.size(); ++k) {
        EXPECT_EQ(trialKey(part[k]), trialKey(again[k])) << "deterministic";
        // Round robin: trial i + k n, in campaign order.
        EXPECT_EQ(trialKey(part[k]), trialKey(trials[static_cast<std::size_t>(i) + k * static_cast<std::size_t>(n)]));
        EXPECT_TRUE(seen.insert(trialKey(part[k])).second) << "trial in two shards of " << n;
      }
      total += part.size();
      smallest = std::min(smallest, part.size());
      largest = std::max(largest, part.size());
    }
    EXPECT_EQ(total, trials.size()) << n << " shards";
    EXPECT_EQ(seen, all) << n << " shards";
    EXPECT_LE(largest - smallest, 1u) << n << " shards";
  }
  EXPECT_THROW(shardOf(trials, Shard{3, 3}), std::invalid_argument);
  EXPECT_THROW(shardOf(trials, Shard{-1, 3}), std::invalid_argument);
  EXPECT_THROW(shardOf(trials, Shard{0, 0}), std::invalid_argument);
}

TEST(CampaignShards, ShardsShareTheCampaignsCycle) {
  // Round robin over the campaign's 4-world cycle with a count that divides it gives a shard one
  // world; with 3 shards of 24 missions each shard sees all 4 worlds, 3 batteries and both winds.
  const std::vector<TrialSpec> trials = campaign(baseConfig(), 24);
  for (int i = 0; i < 3; ++i) {
    std::set<std::string> worlds;
    std::set<double> batteries, winds;
    for (const TrialSpec& t : shardOf(trials, Shard{i, 3})) {
      worlds.insert(t.world);
      batteries.insert(t.battery);
      winds.insert(t.wind);
    }
    EXPECT_EQ(worlds.size(), 4u);
    EXPECT_EQ(batteries.size(), 3u);
    EXPECT_EQ(winds.size(), 2u);
  }
}

TEST(CampaignShards, TheSeedBaseMovesTheSeedsAndKeepsTheCycle) {
  const std::vector<TrialSpec> today = campaign(baseConfig(), 30);
  const std::vector<TrialSpec> fresh = campaign(baseConfig(), 30, 1001);
  ASSERT_EQ(today.size(), 30u);
  ASSERT_EQ(fresh.size(), 30u);
  for (std::size_t i = 0; i < today.size(); ++i) {
    EXPECT_EQ(today[i].seed, i + 1) << "the default reproduces the seeds campaigns were flown with";
    EXPECT_EQ(fresh[i].seed, 1001 + i);
    EXPECT_EQ(fresh[i].group, today[i].group);
    EXPECT_EQ(fresh[i].world, today[i].world);
    EXPECT_EQ(fresh[i].battery, today[i].battery);
    EXPECT_EQ(fresh[i].wind, today[i].wind);
    EXPECT_NE(trialKey(fresh[i]), trialKey(today[i]));
  }
}

TEST(CampaignShards, TheKeyNamesEveryFieldOfTheSpec) {
  TrialSpec a;
  a.group = "g";
  a.world = "w.yaml";
  a.apples = 5;
  a.seed = 3;
  a.battery = 0.75;
  a.wind = 0.3;
  const std::string key = trialKey(a);
  for (auto change : std::vector<std::function<void(TrialSpec&)>>{
           [](TrialSpec& s) { s.group = "h"; }, [](TrialSpec& s) { s.world = "v.yaml"; },
           [](TrialSpec& s) { s.apples = 6; }, [](TrialSpec& s) { s.seed = 4; },
           [](TrialSpec& s) { s.battery = std::nextafter(0.75, 1.0); }, [](TrialSpec& s) { s.wind = 0.0; }}) {
    TrialSpec b = a;
    change(b);
    EXPECT_NE(trialKey(b), key);
  }
}

// ---- the --jsonl round trip -------------------------------------------------------------------

runtime::AttemptRecord attempt(int i) {
  runtime::AttemptRecord a;
  a.target = i;
  a.apple = i == 1 ? -1 : 10 + i;
  a.start_s = 10.0 / 3.0 + i;
  a.end_s = 0.1 + 0.2 + 7 * i;
  a.grasp = i == 1 ? "none" : "partial";
  a.delivered = i != 1;
  a.tree_delivered = true;
  a.failure = i == 1 ? "Grasp failed: jaw closed empty \"at once\"" : "";
  a.miss = "dx +0.012 dy -0.003 dz 0.000 m";
  return a;
}

/// Every field set, to values an ostream's 6 digits would not give back.
TrialResult awkwardTrial() {
  TrialResult t;
  t.spec.group = "nominal.yaml, battery 75 %, wind 0.3 m/s \\ \"q\"\n\t\x01 \xc3\xa9";
  t.spec.world = "/abs/configs/worlds/nominal.yaml";
  t.spec.apples = -1;
  t.spec.seed = std::numeric_limits<std::uint64_t>::max();
  t.spec.battery = 0.1 + 0.2;
  t.spec.wind = 1e-300;
  t.error = "";
  runtime::MissionReport& r = t.report;
  r.outcome = "time limit";
  r.tree_status = "RUNNING";
  r.sim_time_s = 123.456789012345;
  r.wall_time_s = 17.000000000000004;
  r.flight_time_s = 1.0 / 3.0;
  r.energy_wh = 2.0 / 3.0;
  r.battery_start = -0.0;
  r.battery_end = 0.7071067811865476;
  r.has_truth = true;
  r.apples_in_world = 12;
  r.fruit_detected = 11;
  r.fruit_detected_real = 10;
  r.attempted = 3;
  r.grasped_full = 1;
  r.grasped_partial = 1;
  r.grasped_trellis = 1;
  r.delivered = 2;
  r.tree_delivered = 3;
  r.dropped = 1;
  r.time_per_fruit_s = 5.8234567891234;
  r.mission_time_per_fruit_s = std::numeric_limits<double>::quiet_NaN();
  r.attempts = {attempt(0), attempt(1), attempt(2)};
  r.notes = {"localization stale at 12.3 s", ""};
  r.ticks = (1ull << 53) + 1;
  return t;
}

/// Exact equality of every field (NaN equals NaN, -0 is not +0).
void expectSame(double a, double b, const char* what) {
  if (std::isnan(a) || std::isnan(b)) {
    EXPECT_TRUE(std::isnan(a) && std::isnan(b)) << what << ": " << a << " vs " << b;
    return;
  }
  EXPECT_EQ(a, b) << what;
  EXPECT_EQ(std::signbit(a), std::signbit(b)) << what;
}

void expectSameTrial(const TrialResult& a, const TrialResult& b) {
  EXPECT_EQ(a.spec.group, b.spec.group);
  EXPECT_EQ(a.spec.world, b.spec.world);
  EXPECT_EQ(a.spec.apples, b.spec.apples);
  EXPECT_EQ(a.spec.seed, b.spec.seed);
  expectSame(a.spec.battery, b.spec.battery, "battery");
  expectSame(a.spec.wind, b.spec.wind, "wind");
  EXPECT_EQ(a.error, b.error);
  const runtime::MissionReport &x = a.report, &y = b.report;
  EXPECT_EQ(x.outcome, y.outcome);
  EXPECT_EQ(x.tree_status, y.tree_status);
  expectSame(x.sim_time_s, y.sim_time_s, "sim_time_s");
  expectSame(x.wall_time_s, y.wall_time_s, "wall_time_s");
  expectSame(x.flight_time_s, y.flight_time_s, "flight_time_s");
  expectSame(x.energy_wh, y.energy_wh, "energy_wh");
  expectSame(x.battery_start, y.battery_start, "battery_start");
  expectSame(x.battery_end, y.battery_end, "battery_end");
  EXPECT_EQ(x.has_truth, y.has_truth);
  EXPECT_EQ(x.apples_in_world, y.apples_in_world);
  EXPECT_EQ(x.fruit_detected, y.fruit_detected);
  EXPECT_EQ(x.fruit_detected_real, y.fruit_detected_real);
  EXPECT_EQ(x.attempted, y.attempted);
  EXPECT_EQ(x.grasped_full, y.grasped_full);
  EXPECT_EQ(x.grasped_partial, y.grasped_partial);
  EXPECT_EQ(x.grasped_trellis, y.grasped_trellis);
  EXPECT_EQ(x.delivered, y.delivered);
  EXPECT_EQ(x.tree_delivered, y.tree_delivered);
  EXPECT_EQ(x.dropped, y.dropped);
  expectSame(x.time_per_fruit_s, y.time_per_fruit_s, "time_per_fruit_s");
  expectSame(x.mission_time_per_fruit_s, y.mission_time_per_fruit_s, "mission_time_per_fruit_s");
  EXPECT_EQ(x.notes, y.notes);
  EXPECT_EQ(x.ticks, y.ticks);
  ASSERT_EQ(x.attempts.size(), y.attempts.size());
  for (std::size_t i = 0; i < x.attempts.size(); ++i) {
    const runtime::AttemptRecord &p = x.attempts[i], &q = y.attempts[i];
    EXPECT_EQ(p.target, q.target) << i;
    EXPECT_EQ(p.apple, q.apple) << i;
    expectSame(p.start_s, q.start_s, "start_s");
    expectSame(p.end_s, q.end_s, "end_s");
    EXPECT_EQ(p.grasp, q.grasp) << i;
    EXPECT_EQ(p.delivered, q.delivered) << i;
    EXPECT_EQ(p.tree_delivered, q.tree_delivered) << i;
    EXPECT_EQ(p.failure, q.failure) << i;
    EXPECT_EQ(p.miss, q.miss) << i;
  }
}

TEST(CampaignShards, TrialJsonReadsBackExactly) {
  TrialResult errored;
  errored.spec.group = "2 fruits";
  errored.spec.seed = 201;
  errored.error = "world file not found";
  const TrialResult awkward = awkwardTrial();
  TempFile part("part.jsonl");
  part.write(trialToJson(awkward) + "\n\n" + trialToJson(errored) + "\n");
  const std::vector<TrialResult> back = readTrialsJsonl({part.path()});
  ASSERT_EQ(back.size(), 2u);
  expectSameTrial(back[0], awkward);
  expectSameTrial(back[1], errored);
  EXPECT_EQ(trialToJson(back[0]), trialToJson(awkward));
  EXPECT_EQ(trialToJson(back[1]), trialToJson(errored));
}

TEST(CampaignShards, TheTrialsReportHasMissionReportToJsonsFieldsAndValues) {
  // The trial writer lists the report's fields itself (for the round trip); a field added to
  // MissionReport::toJson() and not to it would be lost in a merged campaign.
  TrialResult t = awkwardTrial();
  t.report.mission_time_per_fruit_s = 31.5;  // toJson() writes NaN as nan, which is not JSON
  const nlohmann::json ours = nlohmann::json::parse(trialToJson(t)).at("report");
  const nlohmann::json reference = nlohmann::json::parse(t.report.toJson());
  std::vector<std::string> our_keys, reference_keys;
  for (auto it = ours.begin(); it != ours.end(); ++it) our_keys.push_back(it.key());
  for (auto it = reference.begin(); it != reference.end(); ++it) reference_keys.push_back(it.key());
  std::sort(our_keys.begin(), our_keys.end());
  std::sort(reference_keys.begin(), reference_keys.end());
  EXPECT_EQ(our_keys, reference_keys);
  for (const std::string& key : reference_keys) {
    if (!ours.contains(key)) continue;
    if (reference[key].is_number()) {  // toJson() keeps 6 significant digits
      EXPECT_NEAR(ours[key].get<double>(), reference[key].get<double>(),
                  std::max(1e-5 * std::abs(reference[key].get<double>()), 1e-12))
          << key;
    } else if (key != "attempts") {
      EXPECT_EQ(ours[key], reference[key]) << key;
    }
  }
  ASSERT_EQ(ours.at("attempts").size(), reference.at("attempts").size());
  for (std::size_t i = 0; i < reference.at("attempts").size(); ++i) {
    std::set<std::string> a, b;
    for (auto it = ours["attempts"][i].begin(); it != ours["attempts"][i].end(); ++it) a.insert(it.key());
    for (auto it = reference["attempts"][i].begin(); it != reference["attempts"][i].end(); ++it) b.insert(it.key());
    EXPECT_EQ(a, b) << "attempt " << i;
  }
}

TEST(CampaignShards, ReadErrorsNameTheFileTheLineAndTheField) {
  const std::string good = trialToJson(awkwardTrial());
  nlohmann::json no_seed = nlohmann::json::parse(good);
  no_seed.erase("seed");
  nlohmann::json text_seed = nlohmann::json::parse(good);
  text_seed["seed"] = "7";
  nlohmann::json bad_attempt = nlohmann::json::parse(good);
  bad_attempt["report"]["attempts"][2]["start_s"] = "soon";
  nlohmann::json fractional = nlohmann::json::parse(good);
  fractional["report"]["delivered"] = 2.5;
  const std::pair<std::string, std::string> cases[] = {
      {no_seed.dump(), "\"seed\" is missing"},
      {text_seed.dump(), "\"seed\" is not a whole number"},
      {bad_attempt.dump(), "\"report.attempts[2].start_s\" is not a number"},
      {fractional.dump(), "\"report.delivered\" is not a whole number"},
      {"{\"group\": ", "not JSON"},
      {"[1, 2]", "not an object"},
  };
  for (const auto& [line, expected] : cases) {
    TempFile part("bad.jsonl");
    part.write(good + "\n\n" + line + "\n" + good + "\n");
    const std::string message = errorOf([&] { readTrialsJsonl({part.path()}); });
    EXPECT_NE(message.find(part.path() + ":3: "), std::string::npos) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
  const std::string missing = ::testing::TempDir() + "campaign_shards_no_such_part.jsonl";
  const std::string message = errorOf([&] { readTrialsJsonl({missing}); });
  EXPECT_NE(message.find(missing), std::string::npos) << message;
}

// ---- resume -------------------------------------------------------------------------------------

TrialResult flown(const TrialSpec& spec) {
  TrialResult r;
  r.spec = spec;
  r.report.outcome = "SUCCESS";
  r.report.sim_time_s = 90.0 + static_cast<double>(spec.seed) / 7.0;
  return r;
}

TEST(CampaignShards, ResumeSkipsTheMissionsAPartAlreadyHolds) {
  const std::vector<TrialSpec> shard = shardOf(campaign(baseConfig(), 20), parseShard("2/3"));  // trials 1, 4, ..., 19
  ASSERT_EQ(shard.size(), 7u);
  TempFile part("part_2.jsonl");
  EXPECT_TRUE(finishedTrialKeys(part.path()).empty()) << "no file yet: nothing finished";

  // Two missions done (out of order, as --jobs finishes them), the third cut off mid-write.
  const std::string third = trialToJson(flown(shard[1]));
  part.write(trialToJson(flown(shard[3])) + "\n" + trialToJson(flown(shard[0])) + "\n" +
             third.substr(0, third.size() / 2));
  const std::set<std::string> done = finishedTrialKeys(part.path());
  EXPECT_EQ(done, (std::set<std::string>{trialKey(shard[0]), trialKey(shard[3])}));
  std::vector<TrialSpec> todo;
  for (const TrialSpec& t : shard)
    if (!done.count(trialKey(t))) todo.push_back(t);
  ASSERT_EQ(todo.size(), 5u);
  EXPECT_EQ(todo[0].seed, shard[1].seed) << "the cut-off mission is flown again";
  // Merging the part as it is says where it was cut.
  const std::string message = errorOf([&] { readTrialsJsonl({part.path()}); });
  EXPECT_NE(message.find(part.path() + ":3: "), std::string::npos) << message;
  EXPECT_NE(message.find("cut off"), std::string::npos) << message;

  // A broken line that is not the last one is not a cut-off write: resume stops on it.
  part.write(third.substr(0, third.size() / 2) + "\n" + trialToJson(flown(shard[0])) + "\n");
  const std::string broken = errorOf([&] { finishedTrialKeys(part.path()); });
  EXPECT_NE(broken.find(part.path() + ":1: "), std::string::npos) << broken;

  // A complete last line without its newline is finished.
  part.write(trialToJson(flown(shard[0])) + "\n" + trialToJson(flown(shard[1])));
  EXPECT_EQ(finishedTrialKeys(part.path()).size(), 2u);
}

// ---- merging ------------------------------------------------------------------------------------

TEST(CampaignShards, MergedPartsGoBackIntoCampaignOrder) {
  const std::vector<TrialSpec> order = campaign(baseConfig(), 6);
  TrialSpec stranger = order[0];
  stranger.seed = 999;
  // Parts in completion order, one mission twice (a part flown again), one missing (order[4]),
  // one that is not in this campaign.
  std::vector<TrialResult> merged{flown(order[5]), flown(order[1]), flown(stranger), flown(order[3]),
                                  flown(order[0]), flown(order[2]), flown(order[1])};
  merged.back().report.outcome = "the second copy";
  const std::vector<TrialResult> ordered = inTrialOrder(merged, order);
  std::vector<std::uint64_t> seeds;
  for (const TrialResult& r : ordered) seeds.push_back(r.spec.seed);
  EXPECT_EQ(seeds, (std::vector<std::uint64_t>{1, 2, 3, 4, 6, 999}));
  EXPECT_EQ(ordered[1].report.outcome, "SUCCESS") << "the first copy met is kept";
}

}  // namespace
}  // namespace dronebee::experiments
