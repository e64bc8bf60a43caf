// NextViewpoint: the tree's step of the rig search, on a mocked RigSearch.
#include <sstream>
#include <vector>

#include "bt_core/loggers/jsonl_trace_logger.hpp"

#include "tests/mocks/leaf_test_fixture.hpp"

namespace dronebee::testing {
namespace {

using ::testing::AllOf;
using ::testing::Field;
using ::testing::HasSubstr;
using ::testing::InSequence;

class NextViewpointTest : public LeafTest {
 protected:
  services::SearchStatus ended(const std::string& why, double coverage, int views) {
    services::SearchStatus s;
    s.started = true;
    s.coverage = coverage;
    s.views = views;
    s.ended = why;
    return s;
  }
  std::vector<double> viewpointOnBlackboard() {
    return tree.rootBlackboard()->get<std::vector<double>>("observation_pose").value_or(std::vector<double>{});
  }
};

TEST_F(NextViewpointTest, ConfiguresObservesFromHereAndWritesTheNextViewpoint) {
  InSequence order;
  EXPECT_CALL(
      search,
      configure(AllOf(Field(&services::RigRegion::face_x, 2.0), Field(&services::RigRegion::y_min, -1.0),
                      Field(&services::RigRegion::z_max, 1.6)),
                AllOf(Field(&services::SearchParams::standoff, 1.5), Field(&services::SearchParams::max_views, 3))));
  EXPECT_CALL(search, observeFrom(Field(&services::Pose::position, Eigen::Vector3d(0.0, 0.0, 1.0))));
  EXPECT_CALL(search, nextViewpoint(_)).WillOnce(Return(services::Viewpoint{Eigen::Vector3d(0.5, 0.6, 1.1), 0.0}));
  build(R"(<NextViewpoint region="2.0;-1.0;1.0;0.9;1.6" standoff="1.5" max_views="3"/>)");
  EXPECT_EQ(tick(), NodeStatus::SUCCESS);
  EXPECT_EQ(viewpointOnBlackboard(), (std::vector<double>{0.5, 0.6, 1.1, 0.0}));
}

TEST_F(NextViewpointTest, FailsSayingWhyWhenTheSearchHasEnded) {
  EXPECT_CALL(search, nextViewpoint(_)).WillOnce(Return(std::nullopt));
  EXPECT_CALL(search, status()).WillRepeatedly(Return(ended("covered", 0.97, 3)));
  build("<NextViewpoint/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_EQ(failureReason("NextViewpoint"), "search ended (covered): 97 % of the region seen from 3 views");
}

TEST_F(NextViewpointTest, FailsWithoutTouchingTheSearchWhileLocalizationIsLost) {
  ON_CALL(localization, estimate())
      .WillByDefault(Return(estimateAt({0.0, 0.0, 1.0}, 0.0, services::LocalizationHealth::kDiverged)));
  EXPECT_CALL(search, observeFrom(_)).Times(0);
  build("<NextViewpoint/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("NextViewpoint"), HasSubstr("localization is"));
}

TEST_F(NextViewpointTest, TheTraceSaysWhyALeafFailed) {
  ON_CALL(localization, estimate())
      .WillByDefault(Return(estimateAt({0.0, 0.0, 1.0}, 0.0, services::LocalizationHealth::kDiverged)));
  std::ostringstream out;
  bt::JsonlTraceLogger trace(out);
  build("<NextViewpoint/>");
  tree.addObserver(trace);
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(out.str(), HasSubstr(R"("status":"FAILURE","why":"localization is )"));
}

TEST_F(NextViewpointTest, ALiteralRegionThatCannotBeSearchedFailsTheBuild) {
  EXPECT_THROW(build(R"(<NextViewpoint region="1.8;1.1;-1.1;0.8;1.5"/>)"), bt::BuildError);  // y_max < y_min
  EXPECT_THROW(build(R"(<NextViewpoint region="1.8;-1.1;1.1;0.8"/>)"), bt::BuildError);      // four numbers
  EXPECT_THROW(build(R"(<NextViewpoint region="1.8;-1.1;x;0.8;1.5"/>)"), bt::BuildError);    // not a number
}

TEST_F(NextViewpointTest, BadParametersFromTheBlackboardFailTheTick) {
  EXPECT_CALL(search, configure(_, _)).Times(0);
  build(R"(<Sequence><Script code="goal := 1.5"/><NextViewpoint coverage_goal="{goal}"/></Sequence>)");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("NextViewpoint"), HasSubstr("coverage_goal"));
}

}  // namespace
}  // namespace dronebee::testing
