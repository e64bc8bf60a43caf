// The control experiments (experiments/control/control_experiments.*) on short runs: same seed, same
// figures (lockstep simulator, seeded noise); both laws run on identical set-ups; the pulse
// case names its shape and impulse; the shipped gains keep the short hover within the target.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "experiments/control/control_experiments.hpp"
#include "sim/disturbances.hpp"
#include "sim/simulator.hpp"

namespace dronebee::experiments {
namespace {

ExperimentOptions shortOptions(std::vector<std::string> which) {
  ExperimentOptions o;
  const std::string root = DRONEBEE_SOURCE_DIR;
  o.vehicle_yaml = root + "/" + o.vehicle_yaml;
  o.world_yaml = root + "/" + o.world_yaml;
  o.sensors_yaml = root + "/" + o.sensors_yaml;
  o.controller_yaml = root + "/" + o.controller_yaml;
  o.ekf_yaml = root + "/" + o.ekf_yaml;
  o.hover_seconds = 4.0;
  o.experiments = std::move(which);
  return o;
}

const CaseResult* find(const std::vector<CaseResult>& results, const std::string& experiment, const std::string& law,
                       const std::string& condition) {
  for (const CaseResult& r : results) {
    if (r.experiment == experiment && r.law == law && r.condition == condition) return &r;
  }
  return nullptr;
}

TEST(ControlExperiments, HoverIsDeterministicAndRunsBothLawsOnTheSameSetUp) {
  const ExperimentOptions o = shortOptions({"hover"});
  const std::vector<CaseResult> a = runControlExperiments(o);
  const std::vector<CaseResult> b = runControlExperiments(o);
  ASSERT_EQ(a.size(), 4u);  // 2 laws x 2 batteries
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].metrics.size(), b[i].metrics.size());
    for (std::size_t j = 0; j < a[i].metrics.size(); ++j) {
      EXPECT_EQ(a[i].metrics[j].value, b[i].metrics[j].value) << a[i].metrics[j].name;
    }
  }
  for (const char* law : {"TMAF", "DA-style"}) {
    for (const char* battery : {"battery 100 %", "battery 50 %"}) {
      const CaseResult* r = find(a, "hover", law, battery);
      ASSERT_NE(r, nullptr) << law << " " << battery;
      EXPECT_FALSE(r->trace.empty());
      EXPECT_EQ(r->metric("thrust_saturated_steps"), 0.0);
      EXPECT_EQ(r->metric("tilt_saturated_steps"), 0.0);
    }
  }
  // TMAF meets its hover target on the short run too.
  EXPECT_LT(find(a, "hover", "TMAF", "battery 100 %")->metric("rmse"), 0.03);
  EXPECT_LT(find(a, "hover", "TMAF", "battery 50 %")->metric("rmse"), 0.03);
}

TEST(ControlExperiments, PulseCaseNamesItsShapeAndImpulse) {
  ExperimentOptions o = shortOptions({"pulses"});
  o.pulse_seconds = 20.0;  // the first pulse (at 15 s) only
  o.pulse_durations = {kScoredPulseDuration};
  const std::vector<CaseResult> results = runControlExperiments(o);
  ASSERT_EQ(results.size(), 2u);
  const CaseResult* tmaf = find(results, "pulses", "TMAF", "6 x 15 N half-sine 0.25 s");
  const CaseResult* da = find(results, "pulses", "DA-style", "6 x 15 N half-sine 0.25 s");
  ASSERT_NE(tmaf, nullptr);
  ASSERT_NE(da, nullptr);
  // The impulse it names is the one the simulator's pulse of that shape delivers: its force
  // (sim::pulseForce) summed over the 1 ms physics steps the pulse lasts.
  sim::ForcePulse pulse;
  pulse.duration = kScoredPulseDuration;
  pulse.magnitude = 15.0;
  pulse.shape = sim::PulseShape::kHalfSine;
  double delivered = 0;
  for (bt::Nanoseconds t = 0; t < bt::fromSeconds(1.0); t += bt::kNanosPerMilli)
    delivered += sim::pulseForce(pulse, t).norm() * 1e-3;
  EXPECT_NEAR(tmaf->metric("impulse"), delivered, 1e-3);
  EXPECT_EQ(tmaf->metric("impulse"), da->metric("impulse"));
  // And the vehicle took it: along the first push (+x at 15 s) its velocity gains less than
  // impulse / mass (the controller only pushes back) but a good part of it (the autopilot needs
  // ~0.2 s to tilt against it; TMAF keeps about half, DA-style two thirds).
  const double mass = sim::Simulator(sim::SimulatorConfig::fromFiles(o.vehicle_yaml, o.world_yaml, o.sensors_yaml), 1)
                          .massProperties()
                          .mass;
  for (const CaseResult* r : {tmaf, da}) {
    double before = 0, peak = -1e9;
    for (const LoopSample& s : r->trace) {
      if (s.t < 15.0) before = s.velocity.x();
      if (s.t >= 15.0 && s.t < 15.0 + 2 * kScoredPulseDuration) peak = std::max(peak, s.velocity.x());
    }
    EXPECT_LT(peak - before, delivered / mass) << r->law;
    EXPECT_GT(peak - before, 0.25 * delivered / mass) << r->law;
  }
  EXPECT_GT(tmaf->metric("peak_offset_max"), 0.02);  // the push did move the vehicle
  EXPECT_LT(tmaf->metric("peak_offset_max"), da->metric("peak_offset_max"));
  // The push did displace both, and both come back to where they stood within the 5 s that
  // follow (the run ends then).
  for (const CaseResult* r : {tmaf, da}) {
    EXPECT_GT(r->metric("peak_moved_max"), 0.02) << r->law;
    EXPECT_EQ(r->metric("pulses_returned"), 1.0) << r->law;
    EXPECT_GT(r->metric("return_time_mean"), 0.1) << r->law;
    EXPECT_LT(r->metric("return_time_mean"), 5.0) << r->law;
  }
  EXPECT_EQ(tmaf->metric("pulses_full_tilt_commanded"), 1.0);  // TMAF asks for all it can get
}

// The oracle bound: no estimator, no controller, full tilt against a push it knows about. Its
// peak grows with its reaction time, and even a perfect, instant reaction leaves a few
// centimetres (the autopilot takes ~0.2 s to tilt), which is what bounds every controller here.
TEST(ControlExperiments, OracleBoundGrowsWithReactionTimeAndNeverReachesZero) {
  const std::vector<CaseResult> results = runControlExperiments(shortOptions({"bound"}));
  ASSERT_EQ(results.size(), 8u);  // 2 directions x 4 reaction times
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(results[i].law, "oracle");
    EXPECT_GT(results[i].metric("peak_moved"), 0.02) << results[i].condition;
    EXPECT_LT(results[i].metric("peak_moved"), 0.15) << results[i].condition;
    if (i % 4 != 0) {
      EXPECT_GT(results[i].metric("peak_moved"), results[i - 1].metric("peak_moved")) << results[i].condition;
    }
  }
}

// The bare attach (Simulator::attachPayload, 300 g at the jaw): both laws run it on the same
// set-up, it does tip the vehicle, neither saturates, and TMAF, which needs no model of the new
// mass, is moved less than DA-style, whose model is now wrong.
TEST(ControlExperiments, AttachCaseTipsTheVehicleAndTmafHoldsItCloser) {
  const std::vector<CaseResult> results = runControlExperiments(shortOptions({"attach"}));
  ASSERT_EQ(results.size(), 2u);
  const CaseResult* tmaf = find(results, "attach", "TMAF", "300 g attached at the jaw, hovering");
  const CaseResult* da = find(results, "attach", "DA-style", "300 g attached at the jaw, hovering");
  ASSERT_NE(tmaf, nullptr);
  ASSERT_NE(da, nullptr);
  for (const CaseResult* r : {tmaf, da}) {
    EXPECT_GT(r->metric("peak_pitch"), 0.5) << r->law;
    EXPECT_EQ(r->metric("tilt_saturated_steps"), 0.0) << r->law;
    EXPECT_EQ(r->metric("thrust_saturated_steps"), 0.0) << r->law;
  }
  EXPECT_LT(tmaf->metric("peak_excursion"), da->metric("peak_excursion"));
}

// Seed 3's apple nearest the middle of the region hangs in front of a batten: the fingers used to
// close on the trellis and the transient was never measured. The apple is now chosen on the
// world's geometry, clear of wood, the same for both laws, and pulled off on that seed too.
TEST(ControlExperiments, GraspCasePullsTheSameAppleOffForBothLawsOnSeedThree) {
  ExperimentOptions o = shortOptions({"grasp"});
  o.seed = 3;
  const std::vector<CaseResult> results = runControlExperiments(o);
  ASSERT_EQ(results.size(), 2u);
  for (const CaseResult& r : results) {
    EXPECT_EQ(r.metric("grasp_full"), 1.0) << r.law << ": " << r.note;
    EXPECT_EQ(r.metric("detached"), 1.0) << r.law << ": " << r.note;
    EXPECT_GT(r.metric("peak_pitch"), 1.0) << r.law;  // the release did tip the vehicle
  }
  EXPECT_EQ(results[0].metric("apple_index"), results[1].metric("apple_index"));
  EXPECT_EQ(results[0].metric("apple_mass"), results[1].metric("apple_mass"));
}

}  // namespace
}  // namespace dronebee::experiments
