// The mission tree of trees/harvest.xml, flown on mocks: nominal and failure cases.
#include <gtest/gtest.h>

#include <algorithm>

#include "bt_core/factory.hpp"
#include "bt_core/loggers/transition_recorder.hpp"

namespace dronebee::bt {
namespace {

struct Outcome {
  NodeStatus status;
  std::uint64_t ticks;
  Blackboard::Ptr bb;
  std::vector<std::string> completed;  // paths of leaves that reached SUCCESS, in order
};

Outcome fly(const std::string& mocks) {
  auto clock = std::make_shared<SimClock>();
  BehaviorTreeFactory factory;
  factory.setClock(clock);
  factory.setMocks(
      std::make_shared<MockSet>(MockSet::fromFile(std::string(DRONEBEE_SOURCE_DIR) + "/trees/mocks/" + mocks)));
  factory.registerBehaviorTreeFromFile(std::string(DRONEBEE_SOURCE_DIR) + "/trees/harvest.xml");
  Tree tree = factory.createMainTree();
  TransitionRecorder rec;
  tree.addObserver(rec);
  NodeStatus s = NodeStatus::RUNNING;
  for (int i = 0; i < 20000 && s == NodeStatus::RUNNING; ++i) {
    if (i) clock->advance(fromMillis(20));
    s = tree.tickOnce();
  }
  Outcome out{s, tree.tickCount(), tree.rootBlackboard(), {}};
  for (const auto& t : rec.transitions())
    if (t.current == NodeStatus::SUCCESS && tree.findNode(t.path)->children().empty()) {
      const std::string leaf = t.path.substr(t.path.rfind('/') + 1);
      if (out.completed.empty() || out.completed.back() != leaf) out.completed.push_back(leaf);
    }
  return out;
}

int count(const std::vector<std::string>& v, const std::string& x) {
  return static_cast<int>(std::count(v.begin(), v.end(), x));
}

TEST(HarvestTree, NominalMissionHarvestsEveryFruitThenLandsAndDisarms) {
  const Outcome o = fly("nominal.json");
  EXPECT_EQ(o.status, NodeStatus::SUCCESS);
  EXPECT_EQ(o.bb->get<int>("harvested"), 3);
  EXPECT_EQ(o.bb->get<int>("failed_attempts"), 0);
  EXPECT_EQ(o.bb->get<bool>("aborted"), false);
  EXPECT_EQ(count(o.completed, "Release"), 3);
  ASSERT_GE(o.completed.size(), 2u);
  EXPECT_EQ(o.completed.front(), "Script");
  EXPECT_EQ(o.completed.back(), "Disarm");
}

TEST(HarvestTree, KillSwitchMidServoAbortsAndLands) {
  const Outcome o = fly("kill_switch.json");
  EXPECT_EQ(o.status, NodeStatus::FAILURE);
  EXPECT_EQ(o.bb->get<bool>("aborted"), true);
  EXPECT_LT(o.bb->get<int>("harvested").value(), 3);
  EXPECT_EQ(o.completed.back(), "Disarm");
  EXPECT_EQ(count(o.completed, "Land"), 1);
}

TEST(HarvestTree, LowBatteryAndLostLocalizationLandSafely) {
  for (const char* m : {"low_battery.json", "localization_lost.json"}) {
    const Outcome o = fly(m);
    EXPECT_EQ(o.status, NodeStatus::FAILURE) << m;
    EXPECT_EQ(o.bb->get<bool>("aborted"), true) << m;
    EXPECT_EQ(o.completed.back(), "Disarm") << m;
  }
}

TEST(HarvestTree, AFailedGraspReleasesMarksTheFruitAndGoesOn) {
  const Outcome o = fly("grasp_fails.json");
  EXPECT_EQ(o.status, NodeStatus::SUCCESS);
  EXPECT_EQ(o.bb->get<int>("failed_attempts"), 1);
  EXPECT_EQ(o.bb->get<int>("harvested"), 2);
}

TEST(HarvestTree, NoFruitMeansTakeOffLookLandDisarm) {
  const Outcome o = fly("no_fruit.json");
  EXPECT_EQ(o.status, NodeStatus::SUCCESS);
  EXPECT_EQ(o.bb->get<int>("harvested"), 0);
  EXPECT_EQ(count(o.completed, "OpenGripper"), 0);
  EXPECT_EQ(o.completed.back(), "Disarm");
}

}  // namespace
}  // namespace dronebee::bt
