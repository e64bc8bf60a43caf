// Per-frame cost of the learned FFD detector against the colour detector, in one process on the
// same 320 x 240 frames of the nominal rig (eight views along a row), one libtorch thread: the
// ratio of the two is what choosing FFD costs the perception budget. Run from the repository root;
// the model is perception/models/ffd_apple.pt or $DRONEBEE_FFD_MODEL (its .json sidecar beside
// it); without one the FFD benchmark is left out and says so.
// Report medians: --benchmark_repetitions=10 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "perception/color_apple_detector.hpp"
#include "perception/detector_factory.hpp"
#include "perception/ffd_detector.hpp"
#include "sim/simulator.hpp"

namespace {

using namespace dronebee;

const std::vector<services::Image>& frames() {
  static const std::vector<services::Image> out = [] {
    auto cfg = sim::SimulatorConfig::fromFiles("configs/vehicle/drone_bee.yaml", "configs/worlds/nominal.yaml",
                                               "configs/sensors/default.yaml");
    cfg.sensors.stereo.enabled = false;
    cfg.start_height = 1.15;
    sim::Simulator simulator(cfg, 1);
    std::vector<services::Image> images;
    for (int view = 0; view < 8; ++view) {
      services::VehicleState v;
      v.pose.position = Eigen::Vector3d(cfg.world.rig.front_x - 1.1, -0.35 + 0.1 * view, 1.15);
      for (int i = 0; i < 40; ++i) {
        simulator.setVehicleState(v);
        simulator.step(sim::kPhysicsStep);
      }
      images.push_back(simulator.takeRgbd().back().color);
    }
    return images;
  }();
  return out;
}

void runDetector(benchmark::State& state, services::FruitDetector& det) {
  const auto& images = frames();
  std::size_t i = 0, detections = 0, calls = 0;
  for (auto _ : state) {
    const auto dets = det.detect(images[i]);
    benchmark::DoNotOptimize(dets.data());
    detections += dets.size();
    ++calls;
    i = (i + 1) % images.size();
  }
  state.counters["detections"] = calls ? static_cast<double>(detections) / calls : 0.0;
  state.SetLabel(std::to_string(images[0].width) + "x" + std::to_string(images[0].height));
}

void BM_ColorDetector(benchmark::State& state) {
  perception::ColorAppleDetector det;
  runDetector(state, det);
}

void BM_FfdDetector(benchmark::State& state, const std::string& model) {
  perception::FfdOptions o;
  o.model = model;
  o.threads = 1;
  perception::FfdDetector det(o);  // loads, optimizes and warms up outside the timed loop
  runDetector(state, det);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const char* env = std::getenv("DRONEBEE_FFD_MODEL");
  const std::string model = env && *env ? env : perception::kFfdCommittedModel;
  benchmark::RegisterBenchmark("BM_ColorDetector", BM_ColorDetector)->Unit(benchmark::kMillisecond);
  if (std::filesystem::exists(model)) {
    benchmark::RegisterBenchmark("BM_FfdDetector", BM_FfdDetector, model)->Unit(benchmark::kMillisecond);
  } else {
    std::cerr << "bench_ffd: no FFD model at " << model
              << " (run from the repository root, or set DRONEBEE_FFD_MODEL): BM_FfdDetector left out\n";
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
