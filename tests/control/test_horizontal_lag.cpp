// The horizontal TMAF gains against the autopilot's attitude lag: a point-mass plant whose
// attitude follows the command with a 0.2 s lag (the emulated DJI loop's order) carries a
// steady 8 N pull (an apple's stem) that lets go at once. The shipped gains, whose beta term
// gives phase lead, must settle the release without reaching the tilt limit; without the lead
// (beta_h = 0) the same loop rings far longer. Deterministic, no noise.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "control/flight_controller.hpp"
#include "tests/control/point_mass_plant.hpp"

namespace dronebee::control {
namespace {

struct ReleaseOutcome {
  double peak_error = 0.0;      // m, |p - p_hold| after the release
  double peak_tilt = 0.0;       // rad
  double error_after_4s = 0.0;  // m, largest |p - p_hold| from 4 s after the release on
  int tilt_saturated_steps = 0;
};

ReleaseOutcome releaseAgainstLag(FlightControllerConfig config, double attitude_tau) {
  bt::SimClock clock;
  testing::PointMassPlant plant;
  plant.mass = 3.7;                  // vehicle + apple
  plant.newtons_per_percent = 1.15;  // hover near 32 %, as in the simulator
  plant.attitude_tau = attitude_tau;
  plant.position = Eigen::Vector3d(0.0, 0.0, 1.0);
  plant.thrust = plant.mass * 9.81;
  config.hover_thrust_percent = plant.mass * 9.81 / plant.newtons_per_percent;
  FlightController fc(config, clock);
  fc.startInFlight(plant.state());
  ReleaseOutcome out;
  const auto run = [&](double seconds, double since_release) {
    const int steps = static_cast<int>(std::lround(seconds * 100.0));
    for (int k = 0; k < steps; ++k) {
      const services::AttitudeCommand cmd = fc.update(plant.state());
      for (int i = 0; i < 10; ++i) plant.step(cmd, 0.001);
      clock.set(plant.stamp);
      if (since_release < 0.0) continue;
      const double e = (plant.position - Eigen::Vector3d(0.0, 0.0, 1.0)).norm();
      const double t = since_release + 0.01 * (k + 1);
      out.peak_error = std::max(out.peak_error, e);
      out.peak_tilt = std::max(out.peak_tilt, std::hypot(plant.rpy.x(), plant.rpy.y()));
      if (t >= 4.0) out.error_after_4s = std::max(out.error_after_4s, e);
      if (fc.saturation().tilt) ++out.tilt_saturated_steps;
    }
  };
  plant.external_force = Eigen::Vector3d(8.0, 0.0, 0.0);  // the stem pulls forward
  run(10.0, -1.0);
  plant.external_force.setZero();  // it lets go
  run(8.0, 0.0);
  return out;
}

FlightControllerConfig shipped() {
  return loadFlightControllerConfig(std::string(DRONEBEE_SOURCE_DIR) + "/configs/control/flight_controller.yaml");
}

TEST(HorizontalLag, ShippedGainsHaveLeadAboveTheAttitudeBandwidth) {
  const FlightControllerConfig c = shipped();
  ASSERT_GT(c.tmaf.beta_horizontal, 0.0);
  // PI on e_a with its zero at alpha/beta: near the ~5 rad/s of a 0.2 s attitude lag.
  const double zero = c.tmaf.alpha_horizontal / c.tmaf.beta_horizontal;
  EXPECT_GT(zero, 3.0);
  EXPECT_LT(zero, 15.0);
}

TEST(HorizontalLag, ShippedGainsSettleAStemReleaseWithoutReachingTheTiltLimit) {
  for (double tau : {0.15, 0.2}) {
    const ReleaseOutcome r = releaseAgainstLag(shipped(), tau);
    SCOPED_TRACE("attitude lag " + std::to_string(tau) + " s");
    EXPECT_EQ(r.tilt_saturated_steps, 0);
    EXPECT_LT(r.peak_tilt, services::degToRad(25.0));
    EXPECT_LT(r.peak_error, 0.25);
    EXPECT_LT(r.error_after_4s, 0.02);
  }
}

TEST(HorizontalLag, WithoutTheLeadTheSameReleaseRingsLonger) {
  FlightControllerConfig no_lead = shipped();
  no_lead.tmaf.beta_horizontal = 0.0;
  const ReleaseOutcome with = releaseAgainstLag(shipped(), 0.2);
  const ReleaseOutcome without = releaseAgainstLag(no_lead, 0.2);
  EXPECT_GT(without.error_after_4s, with.error_after_4s);
  EXPECT_GT(without.peak_tilt, with.peak_tilt);
}

}  // namespace
}  // namespace dronebee::control
