#pragma once
// What the tests of the leaves that fly the jaw to a tracked apple (VisualServo, HoldStandoff)
// share: an apple estimate as perception reports it, and a fixture in which perception tracks
// instance 4 and the flight service accepts every setpoint, keeping the last one.
#include "tests/mocks/leaf_test_fixture.hpp"

namespace dronebee::testing {

/// The tracked apple at `p` (radius 4 cm), seen at `stamp` (-1: no stamp) by `source`.
inline services::TargetEstimate appleAt(const Eigen::Vector3d& p, bt::Nanoseconds stamp = -1,
                                        services::TargetSource source = services::TargetSource::kTrack) {
  services::TargetEstimate t;
  t.source = source;
  t.position = p;
  t.radius = 0.04;
  t.stamp = stamp;
  return t;
}

class ServoLeafTest : public LeafTest {
 protected:
  ServoLeafTest() {
    ON_CALL(perception, track(4)).WillByDefault(Return(true));
    ON_CALL(flight, setSetpoint(_))
        .WillByDefault(::testing::DoAll(::testing::SaveArg<0>(&last), Return(services::FlightCommandResult::ok())));
  }
  services::FlightSetpoint last;  // the last setpoint the leaf sent
  const services::VehicleGeometry geometry;
};

}  // namespace dronebee::testing
