// `dronebee run --bag` records the vehicle in standard messages and its harvest summary, and
// `dronebee review` prints that summary back (a one-apple mission, ~23 s simulated); a bag cut
// before the run's end still has the report so far.
#include <gtest/gtest.h>

#include <filesystem>

#include "ros/mission_log.hpp"
#include "tests/ros/ros_test_util.hpp"

namespace dronebee::ros {
namespace {

TEST(RunBag, RecordsTheVehicleAndReviewPrintsTheHarvestSummary) {
  const std::string bag = test::scratchPath("run_one_apple.bag");
  int status = -1;
  const std::string run = test::capture(std::string("cd ") + DRONEBEE_SOURCE_DIR + " && " + DRONEBEE_CLI +
                                            " run --apples 1 --quiet --time-limit 120 --bag " + bag + " 2>&1",
                                        &status);
  ASSERT_EQ(status, 0) << run;
  const MissionLog log = readMissionBag(bag);
  for (const char* topic : {"/dronebee/vehicle/true_pose", "/dronebee/vehicle/estimated_pose", "/dronebee/odometry",
                            "/dronebee/command/attitude", "/dronebee/battery", "/dronebee/fruit_map",
                            "/dronebee/detections", "/dronebee/mission_report"})
    EXPECT_GT(log.topic_counts.count(topic) ? log.topic_counts.at(topic) : 0u, 0u) << topic;
  EXPECT_EQ(log.topic_counts.at("/dronebee/mission_report"), 1u);
  ASSERT_TRUE(log.report.has_value());
  EXPECT_EQ(log.report->outcome, "SUCCESS");
  EXPECT_NE(log.report->json.find("\"delivered\":1"), std::string::npos) << log.report->json;

  const std::string review = test::capture(std::string(DRONEBEE_CLI) + " review " + bag + " 2>&1", &status);
  ASSERT_EQ(status, 0) << review;
  // The summary `dronebee run` printed, verbatim, after the review's timeline.
  const auto at = run.find("== Harvest summary ==");
  ASSERT_NE(at, std::string::npos) << run;
  const std::string summary = run.substr(at, run.find("bag: ", at) - at);
  EXPECT_NE(review.find(summary), std::string::npos) << review;
  EXPECT_LT(review.find("Timeline"), review.find("== Harvest summary =="));

  // The report so far, once a second of the flight (the onboard view), on its own topic.
  ASSERT_TRUE(log.progress.has_value());
  EXPECT_GE(log.topic_counts.at("/dronebee/mission_progress"), 20u);  // ~23 s flown
  EXPECT_EQ(log.progress->outcome, "in progress");

  // The run killed before its end (here: its bag cut at 70 %, which leaves the same thing: the
  // chunks before the cut): review says so and prints the last progress report instead.
  const std::string cut = test::scratchPath("run_one_apple_cut.bag");
  std::filesystem::copy_file(bag, cut);
  std::filesystem::resize_file(cut, std::filesystem::file_size(bag) * 7 / 10);
  const MissionLog partial = readMissionBag(cut);
  ASSERT_TRUE(partial.damage.has_value());
  EXPECT_FALSE(partial.report.has_value());
  ASSERT_TRUE(partial.progress.has_value());
  EXPECT_GT(bt::toSeconds(partial.progress->stamp), 10.0);
  EXPECT_NE(partial.progress->json.find("\"outcome\":\"in progress\""), std::string::npos) << partial.progress->json;
  const std::string cut_review = test::capture(std::string(DRONEBEE_CLI) + " review " + cut + " 2>&1", &status);
  EXPECT_EQ(status, 4) << cut_review;
  EXPECT_NE(cut_review.find("the run did not end"), std::string::npos) << cut_review;
  EXPECT_NE(cut_review.find("== Harvest summary =="), std::string::npos) << cut_review;
  EXPECT_NE(cut_review.find("outcome           in progress"), std::string::npos) << cut_review;
}

}  // namespace
}  // namespace dronebee::ros
