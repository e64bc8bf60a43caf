// Simulator speed: simulated seconds per wall second, for physics + emulated flight controller
// alone (IMU and pose sensor on, cameras off: the control-experiment set-up, target >= 200x) and
// with every sensor rendering at its default rate (target >= 1x), and with the RGB-D camera alone
// (stereo off: the mission on the pose sensor, target >= 5x). One core, single thread.
// Run: build/bench/sim/bench_sim --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <cmath>
#include <ctime>

#include <benchmark/benchmark.h>

#include "sim/simulator.hpp"

namespace dronebee::sim {
namespace {

SimulatorConfig config(bool cameras, bool stereo = true) {
  const std::string root = DRONEBEE_SOURCE_DIR;
  SimulatorConfig c =
      SimulatorConfig::fromFiles(root + "/configs/vehicle/drone_bee.yaml", root + "/configs/worlds/nominal.yaml",
                                 root + "/configs/sensors/default.yaml");
  c.enable_cameras = cameras;
  c.sensors.stereo.enabled = stereo;
  c.start_height = 1.15;
  return c;
}

/// Flies `seconds` of hover-with-wobble at a 100 Hz command rate, draining all sensor queues.
void fly(Simulator& sim, double seconds) {
  const int ticks = static_cast<int>(seconds * 100);
  for (int k = 0; k < ticks; ++k) {
    services::AttitudeCommand cmd;
    cmd.roll = 0.03 * std::sin(0.05 * k);
    cmd.thrust_percent = sim.hoverThrustPercent();
    sim.setCommand(cmd);
    sim.step(bt::fromMillis(10));
    benchmark::DoNotOptimize(sim.takeImu());
    benchmark::DoNotOptimize(sim.takePoses());
    benchmark::DoNotOptimize(sim.takeStereo());
    benchmark::DoNotOptimize(sim.takeRgbd());
    benchmark::DoNotOptimize(sim.takeGripperFeedback());
  }
}

void runBench(benchmark::State& state, bool cameras, double seconds, bool stereo = true) {
  Simulator sim(config(cameras, stereo), 1);  // construction (textures, world) is not timed
  double simulated = 0;
  const std::clock_t cpu0 = std::clock();
  for (auto _ : state) {
    fly(sim, seconds);
    simulated += seconds;
  }
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  // sim_rate: simulated s per wall s; sim_rate_cpu: per CPU s of this (single) thread, which is
  // what one uncontended core would give on a shared machine.
  state.counters["sim_rate"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["sim_rate_cpu"] = cpu > 0 ? simulated / cpu : 0.0;
}

void BM_PhysicsAndFlightController(benchmark::State& state) {
  runBench(state, false, 10.0);
}
void BM_AllSensorsRendering(benchmark::State& state) {
  runBench(state, true, 1.0);
}
// The mission set-up on the SLAM-like pose sensor: no stereo images; RGB-D 30 Hz with labels,
// IMU, pose sensor, gripper feedback, physics and flight controller (target >= 5x on one core).
void BM_RgbdOnlyWithLabels(benchmark::State& state) {
  runBench(state, true, 2.0, false);
}

BENCHMARK(BM_PhysicsAndFlightController)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AllSensorsRendering)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RgbdOnlyWithLabels)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace dronebee::sim
