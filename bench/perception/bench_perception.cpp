// Per-frame cost of the perception chain on one core: the colour detector on a 320 x 240 frame of
// the nominal rig, depth-to-3-D for all its detections, and both together (the < 5 ms target).
// Report medians: --benchmark_repetitions=10 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include "perception/color_apple_detector.hpp"
#include "perception/depth_centroid.hpp"
#include "sim/simulator.hpp"

namespace {

using namespace dronebee;

struct Scene {
  sim::LabelledRgbdFrame frame;
  perception::CameraMount mount;
  services::Pose body;
};

const Scene& scene() {
  static const Scene s = [] {
    auto cfg = sim::SimulatorConfig::fromFiles("configs/vehicle/drone_bee.yaml", "configs/worlds/nominal.yaml",
                                               "configs/sensors/default.yaml");
    cfg.sensors.stereo.enabled = false;
    cfg.start_height = 1.15;
    sim::Simulator simulator(cfg, 1);
    services::VehicleState v;
    v.pose.position = Eigen::Vector3d(cfg.world.rig.front_x - 1.1, 0.0, 1.15);
    Scene out;
    for (int i = 0; i < 40; ++i) {
      simulator.setVehicleState(v);
      simulator.step(sim::kPhysicsStep);
    }
    out.frame = simulator.takeRgbd().back();
    const description::CameraParams& c = cfg.sensors.rgbd.color;
    out.mount = {c.intrinsics, c.position, c.body_to_camera};
    out.body = v.pose;
    return out;
  }();
  return s;
}

void BM_ColorDetector(benchmark::State& state) {
  perception::ColorAppleDetector det;
  for (auto _ : state) benchmark::DoNotOptimize(det.detect(scene().frame.color));
}
BENCHMARK(BM_ColorDetector)->Unit(benchmark::kMillisecond);

void BM_DepthCentroidAllDetections(benchmark::State& state) {
  perception::ColorAppleDetector det;
  const auto dets = det.detect(scene().frame.color);
  const perception::DepthCentroid dc(scene().mount);
  for (auto _ : state) {
    for (const auto& d : dets) benchmark::DoNotOptimize(dc.compute(scene().frame, d, scene().body));
  }
  state.counters["detections"] = static_cast<double>(dets.size());
}
BENCHMARK(BM_DepthCentroidAllDetections)->Unit(benchmark::kMillisecond);

void BM_DetectPlusCentroid(benchmark::State& state) {
  perception::ColorAppleDetector det;
  const perception::DepthCentroid dc(scene().mount);
  for (auto _ : state) {
    for (const auto& d : det.detect(scene().frame.color)) {
      benchmark::DoNotOptimize(dc.compute(scene().frame, d, scene().body));
    }
  }
}
BENCHMARK(BM_DetectPlusCentroid)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
