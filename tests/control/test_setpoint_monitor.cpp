// SetpointMonitor: "reached and stable within tolerance for a time", judged from stamped records.
#include <gtest/gtest.h>

#include "control/setpoint_monitor.hpp"

namespace dronebee::control {
namespace {

constexpr bt::Nanoseconds kMs = 1'000'000;

TrackingError at(bt::Nanoseconds stamp, double position) {
  TrackingError e;
  e.stamp = stamp;
  e.position = position;
  return e;
}

services::SetpointTolerance tolerance(double hold_s) {
  services::SetpointTolerance t;
  t.position = 0.05;
  t.hold_time = hold_s;
  return t;
}

TEST(SetpointMonitor, ReachedOnlyWhenTheWholeHoldWindowIsWithinTolerance) {
  SetpointMonitor m(5000 * kMs);
  m.restart(0);
  for (int i = 0; i <= 100; ++i) m.record(at(i * 10 * kMs, i < 60 ? 0.2 : 0.01));  // inside from 0.6 s
  EXPECT_TRUE(m.reached(tolerance(0.3), 1000 * kMs, 100 * kMs));
  EXPECT_FALSE(m.reached(tolerance(0.5), 1000 * kMs, 100 * kMs));  // 0.5 s back is 0.59 s: outside
}

TEST(SetpointMonitor, NotReachedBeforeTheSetpointIsAsOldAsTheHoldTime) {
  SetpointMonitor m(5000 * kMs);
  m.restart(900 * kMs);
  for (int i = 90; i <= 100; ++i) m.record(at(i * 10 * kMs, 0.0));
  EXPECT_FALSE(m.reached(tolerance(0.5), 1000 * kMs, 100 * kMs));
  EXPECT_TRUE(m.reached(tolerance(0.1), 1000 * kMs, 100 * kMs));
}

// On the drone the state is stamped by its IMU sample, older than the clock: with hold 0 the window
// (now, now] holds no record. The newest record must still be judged, or an apple still on its stem
// would count as "retreated" at once.
TEST(SetpointMonitor, ZeroHoldJudgesTheNewestRecordWhenItIsOlderThanNow) {
  SetpointMonitor m(5000 * kMs);
  m.restart(0);
  m.record(at(500 * kMs, 0.3));  // far off the setpoint
  EXPECT_FALSE(m.reached(tolerance(0.0), 520 * kMs, 100 * kMs));
  m.record(at(510 * kMs, 0.01));
  EXPECT_TRUE(m.reached(tolerance(0.0), 520 * kMs, 100 * kMs));
}

TEST(SetpointMonitor, TheNewestRecordMustBeAgainstTheCurrentSetpoint) {
  SetpointMonitor m(5000 * kMs);
  m.restart(0);
  m.record(at(500 * kMs, 0.0));
  m.restart(505 * kMs);  // a new setpoint after the last record
  EXPECT_FALSE(m.reached(tolerance(0.0), 520 * kMs, 100 * kMs));
}

TEST(SetpointMonitor, AStaleControllerHasReachedNothing) {
  SetpointMonitor m(5000 * kMs);
  m.restart(0);
  m.record(at(100 * kMs, 0.0));
  EXPECT_FALSE(m.reached(tolerance(0.0), 500 * kMs, 100 * kMs));
}

}  // namespace
}  // namespace dronebee::control
