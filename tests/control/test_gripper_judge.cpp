// The gripper judged from its stroke feedback alone (control::GripperJudge): moving until a full
// settle window of still feedback is in, then open / partly open when told to open or to an
// intermediate stroke, holding / closed on nothing when told to close; and the command-stamp rule
// (after a new target, "moving" until a whole window of feedback taken after the command).
// Feedback at 50 Hz, as the simulator's gripper sends it; stamps in whole milliseconds.
#include <functional>

#include <gtest/gtest.h>

#include "control/gripper_judge.hpp"

namespace dronebee::control {
namespace {

using services::GripState;

constexpr bt::Nanoseconds ms(long long t) {
  return t * 1'000'000;
}

/// Feeds one sample every 20 ms for t in [from, to] ms, stroke(t) in m.
void feed(GripperJudge& judge, long long from, long long to, const std::function<double(long long)>& stroke) {
  for (long long t = from; t <= to; t += 20) {
    services::GripperFeedback f;
    f.stamp = ms(t);
    f.stroke = stroke(t);
    judge.onFeedback(f);
  }
}

std::function<double(long long)> at(double stroke) {
  return [stroke](long long) { return stroke; };
}

TEST(GripperJudge, StillFeedbackIsSettledOnlyOnceItSpansTheWindow) {
  GripperJudge judge;            // settle window 0.15 s: settled needs >= 0.135 s of samples in it
  feed(judge, 0, 120, at(0.0));  // 7 samples, 0.12 s
  EXPECT_EQ(judge.status().state, GripState::kMoving);
  feed(judge, 140, 140, at(0.0));  // 0.14 s spanned
  EXPECT_EQ(judge.status().state, GripState::kOpen);
}

TEST(GripperJudge, MotionAboveTheThresholdOverTheWindowIsMoving) {
  GripperJudge judge;
  // 40 mm/s (the actuator's speed): 5.6 mm within the window, far above 1.5 mm.
  feed(judge, 0, 400, [](long long t) { return 0.04 * t / 1000.0; });
  EXPECT_EQ(judge.status().state, GripState::kMoving);
  // A creep of 1.4 mm over the 0.14 s the window spans is under the 1.5 mm threshold: settled.
  GripperJudge creeping;
  creeping.onCommand(0.05, ms(0));
  feed(creeping, 0, 400, [](long long t) { return 0.05 + 0.01 * t / 1000.0; });
  EXPECT_EQ(creeping.status().state, GripState::kPartlyOpen);
  // 1.6 mm over the same span is not.
  GripperJudge faster;
  faster.onCommand(0.05, ms(0));
  feed(faster, 0, 400, [](long long t) { return 0.05 + 0.0115 * t / 1000.0; });
  EXPECT_EQ(faster.status().state, GripState::kMoving);
}

TEST(GripperJudge, ToldToOpenItIsOpenNearZeroAndPartlyOpenElsewhere) {
  for (const auto& [stroke, expected] :
       {std::pair{0.0, GripState::kOpen}, std::pair{0.0029, GripState::kOpen},
        std::pair{0.0031, GripState::kPartlyOpen}, std::pair{0.05, GripState::kPartlyOpen}}) {
    GripperJudge judge;
    judge.onCommand(0.0, ms(0));
    feed(judge, 0, 200, at(stroke));
    EXPECT_EQ(judge.status().state, expected) << "stroke " << stroke;
  }
}

TEST(GripperJudge, ToldToCloseItHoldsWhenStoppedShortAndIsEmptyWhenFullyClosed) {
  // Closed within closed_margin (4 mm) of the 0.10 m stroke: nothing between the fingers.
  // Stopped anywhere short of it, even at the open end (a big apple against a finger): holding.
  for (const auto& [stroke, expected] :
       {std::pair{0.1, GripState::kClosedEmpty}, std::pair{0.0961, GripState::kClosedEmpty},
        std::pair{0.0959, GripState::kHolding}, std::pair{0.06, GripState::kHolding},
        std::pair{0.002, GripState::kHolding}}) {
    GripperJudge judge;
    judge.onCommand(0.1, ms(0));
    feed(judge, 0, 200, at(stroke));
    EXPECT_EQ(judge.status().state, expected) << "stroke " << stroke;
  }
  // "Told to close" is a target within the margin of closed; 0.09 is an intermediate stroke.
  GripperJudge intermediate;
  intermediate.onCommand(0.09, ms(0));
  feed(intermediate, 0, 200, at(0.09));
  EXPECT_EQ(intermediate.status().state, GripState::kPartlyOpen);
}

TEST(GripperJudge, ANewTargetIsMovingUntilAWindowOfLaterFeedbackIsIn) {
  GripperJudge judge;
  judge.onCommand(0.0, ms(0));
  feed(judge, 0, 1000, at(0.0));
  ASSERT_EQ(judge.status().state, GripState::kOpen);
  // Told to close at 1.0 s; the actuator has not started when the next ticks look. The old,
  // still window must not be read as "stopped, so holding": moving until samples from 1.00 s
  // on span the window (the 1.14 s sample), although the stroke never changed.
  judge.onCommand(0.1, ms(1000));
  feed(judge, 1020, 1120, at(0.0));
  EXPECT_EQ(judge.status().state, GripState::kMoving);
  feed(judge, 1140, 1140, at(0.0));
  EXPECT_EQ(judge.status().state, GripState::kHolding);  // told to close, stopped at 0: blocked
  // The same target again does not restart the wait.
  judge.onCommand(0.1, ms(1150));
  feed(judge, 1160, 1160, at(0.0));
  EXPECT_EQ(judge.status().state, GripState::kHolding);
  // A different one does.
  judge.onCommand(0.0, ms(1170));
  feed(judge, 1180, 1300, at(0.0));
  EXPECT_EQ(judge.status().state, GripState::kMoving);
  feed(judge, 1320, 1320, at(0.0));
  EXPECT_EQ(judge.status().state, GripState::kOpen);
}

TEST(GripperJudge, StatusCarriesTheLatestSampleTheTargetAndTheStrokeRange) {
  GripperJudgeParams p;
  p.stroke_max = 0.08;
  GripperJudge judge(p);
  judge.onCommand(0.08, ms(0));
  feed(judge, 0, 180, [](long long t) { return t < 100 ? 0.03 : 0.031; });
  const services::GripperStatus s = judge.status();
  EXPECT_EQ(s.stamp, ms(180));
  EXPECT_DOUBLE_EQ(s.stroke, 0.031);
  EXPECT_DOUBLE_EQ(s.target, 0.08);
  EXPECT_DOUBLE_EQ(s.stroke_max, 0.08);
  EXPECT_EQ(s.state, GripState::kHolding);  // 1 mm of motion in the window: settled, short of closed
}

}  // namespace
}  // namespace dronebee::control
