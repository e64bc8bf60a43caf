// Speed of one controller step (outer loop + TMAF + Lee + command) and of the laws alone.
#include <benchmark/benchmark.h>

#include "bt_core/clock.hpp"
#include "control/flight_controller.hpp"
#include "control/lee_attitude.hpp"
#include "control/tmaf.hpp"

namespace {

using namespace dronebee;

void BM_FlightControllerStep(benchmark::State& state) {
  bt::SimClock clock;
  control::FlightControllerConfig config;
  config.thrust_law = state.range(0) ? control::ThrustLawKind::kDaStyle : control::ThrustLawKind::kTmaf;
  control::FlightController fc(config, clock);
  services::VehicleState s;
  s.pose.position = Eigen::Vector3d(0.1, -0.2, 1.0);
  fc.startInFlight(s);
  fc.goTo(Eigen::Vector3d(0.5, 0.0, 1.2), 0.3);
  for (auto _ : state) {
    s.stamp += bt::fromMillis(10);
    s.acceleration.x() = 0.01 * static_cast<double>(s.stamp % 7);
    benchmark::DoNotOptimize(fc.update(s));
  }
  state.SetLabel(fc.thrustLawName());
}
BENCHMARK(BM_FlightControllerStep)->Arg(0)->Arg(1);

void BM_TmafUpdate(benchmark::State& state) {
  control::TmafThrust tmaf(control::TmafParams{});
  tmaf.reset(Eigen::Vector3d(0, 0, 40));
  Eigen::Vector3d a(0.1, 0.0, -0.1);
  for (auto _ : state) {
    a.x() = -a.x();
    benchmark::DoNotOptimize(tmaf.update({Eigen::Vector3d::Zero(), a, 0.01, false}));
  }
}
BENCHMARK(BM_TmafUpdate);

void BM_LeeDesiredRotation(benchmark::State& state) {
  Eigen::Vector3d f(3.0, -2.0, 40.0);
  for (auto _ : state) {
    f.x() = -f.x();
    benchmark::DoNotOptimize(control::desiredRotation(f, 0.4).rotation);
  }
}
BENCHMARK(BM_LeeDesiredRotation);

}  // namespace

BENCHMARK_MAIN();
