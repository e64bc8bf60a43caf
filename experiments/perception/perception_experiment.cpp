#include "experiments/perception/perception_experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "estimation/fruit_map_service.hpp"
#include "perception/depth_centroid.hpp"
#include "perception/detector_factory.hpp"
#include "runtime/detector_model.hpp"
#include "sim/simulator.hpp"

namespace dronebee::experiments {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i =
      std::min(v.size() - 1, static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1))));
  return v[i];
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// One straight row of the scripted pass: camera `standoff` m in front of the trellis, body at
// height z, sweeping y from y0 to y1, facing the rig (+x).
struct Row {
  double standoff, z, y0, y1;
};

struct PendingFrame {
  sim::LabelledRgbdFrame frame;
  services::Pose truth_pose;
  Eigen::Vector3d velocity;
  std::vector<services::AppleTruth> apples;
};

// One detector's chain on the shared frames: its own centroids, map and scores, so that detectors
// compared in one pass differ in nothing but the detector.
struct DetectorRun {
  DetectorRun(std::unique_ptr<services::FruitDetector> d, int min_visible_pixels)
      : detector(std::move(d)), evaluator(min_visible_pixels) {}
  std::unique_ptr<services::FruitDetector> detector;
  estimation::FruitMapService map;
  DetectionEvaluator evaluator;
  std::vector<double> t_detect, t_centroid, t_map, t_occupancy, t_det_centroid;
  std::vector<double> err_cam, depth_of_err, err_world;
};

}  // namespace

std::vector<PerceptionExperimentResult> runPerceptionExperiments(const PerceptionExperimentOptions& o) {
  if (o.detectors.empty()) throw std::invalid_argument("perception experiment: no detector to run");
  // The detectors first: a model that cannot be read fails before the pass is flown.
  std::vector<std::unique_ptr<DetectorRun>> runs;
  for (const perception::DetectorChoice& choice : o.detectors) {
    runs.push_back(std::make_unique<DetectorRun>(perception::makeFruitDetector(runtime::resolveDetectorModel(choice)),
                                                 o.min_visible_pixels));
  }
  sim::SimulatorConfig cfg = sim::SimulatorConfig::fromFiles(o.vehicle_yaml, o.world_yaml, o.sensors_yaml);
  cfg.enable_cameras = true;
  cfg.enable_labels = true;
  cfg.sensors.stereo.enabled = false;
  cfg.start_height = 1.1;
  if (!o.depth_noise) {
    cfg.sensors.rgbd.depth.coeff = 0.0;
    cfg.sensors.rgbd.depth.dropout_prob = 0.0;
    cfg.sensors.rgbd.depth.edge_invalid_prob = 0.0;
    cfg.sensors.rgbd.depth.edge_flying_prob = 0.0;
  }
  sim::Simulator simulator(cfg, o.seed);

  const description::CameraParams& cam = cfg.sensors.rgbd.color;
  perception::CameraMount mount{cam.intrinsics, cam.position, cam.body_to_camera};
  perception::DepthCentroidParams dcp;
  dcp.depth_noise_coeff = std::max(cfg.sensors.rgbd.depth.coeff, 0.002);
  dcp.min_depth = cfg.sensors.rgbd.depth.min_depth;
  dcp.max_depth = cfg.sensors.rgbd.depth.max_depth;
  const perception::DepthCentroid centroid(mount, dcp);

  const double front = cfg.world.rig.front_x;
  const double half = 0.5 * cfg.world.rig.region_width + 0.15;
  const double mid = cfg.world.rig.region_bottom + 0.5 * cfg.world.rig.region_height;
  // A far row that sees the whole region, then two near rows (upper and lower half).
  const std::vector<Row> rows = {
      {1.4, mid, -half, half}, {0.9, mid + 0.17, half, -half}, {0.9, mid - 0.17, -half, half}};

  int frames_without_pose = 0;
  std::deque<PendingFrame> pending;
  std::vector<services::PoseStamped> poses;
  std::map<int, Eigen::Vector3d> truth_sum;
  std::map<int, int> truth_frames;
  std::map<int, double> truth_sq;
  int frame_index = 0;

  auto detectAndMap = [&](DetectorRun& r, const PendingFrame& pf, const services::Pose& pose,
                          const Eigen::Matrix<double, 6, 6>& pose_cov, bool pose_known) {
    const sim::LabelledRgbdFrame& f = pf.frame;
    const bt::Nanoseconds stamp = f.color.stamp;
    auto t0 = Clock::now();
    const std::vector<services::FruitDetection> dets = r.detector->detect(f.color);
    const double ms_det = msSince(t0);
    r.t_detect.push_back(ms_det);
    r.evaluator.addFrame(dets, f.labels.boxes);

    t0 = Clock::now();
    std::vector<services::FruitObservation> obs;
    std::vector<perception::CentroidResult> results;
    for (const services::FruitDetection& d : dets) {
      if (auto c = centroid.compute(f, d, pose, o.pose_from_sensor ? &pose_cov : nullptr)) {
        obs.push_back(c->observation);
      }
    }
    const double ms_cen = msSince(t0);
    r.t_centroid.push_back(ms_cen);
    r.t_det_centroid.push_back(ms_det + ms_cen);

    // Centroid accuracy, separate from the pose: true pose, detections matched to a box at IoU 0.5.
    const services::Pose cam_truth = mount.cameraPose(pf.truth_pose);
    for (const services::FruitDetection& d : dets) {
      const services::AppleBox* best = nullptr;
      double best_iou = 0.5;
      for (const services::AppleBox& g : f.labels.boxes) {
        const double v = iou(d, g);
        if (v >= best_iou) best_iou = v, best = &g;
      }
      if (!best) continue;
      const auto it = std::find_if(pf.apples.begin(), pf.apples.end(),
                                   [&](const services::AppleTruth& a) { return a.id == best->id; });
      if (it == pf.apples.end()) continue;
      const auto c = centroid.compute(f, d, pf.truth_pose);
      if (!c) continue;
      const Eigen::Vector3d truth_cam = cam_truth.orientation.conjugate() * (it->center - cam_truth.position);
      r.err_cam.push_back((c->center_camera - truth_cam).norm());
      r.depth_of_err.push_back(truth_cam.z());
      const auto cw = pose_known ? centroid.compute(f, d, pose) : std::nullopt;
      if (cw) r.err_world.push_back((cw->observation.position - it->center).norm());
    }

    if (!pose_known) obs.clear();
    t0 = Clock::now();
    r.map.update(obs, stamp);
    r.t_map.push_back(msSince(t0));
    if (pose_known && o.occupancy_every > 0 && frame_index % o.occupancy_every == 0) {
      t0 = Clock::now();
      r.map.integrateDepth(f.depth, mount.intrinsics, mount.cameraPose(pose));
      r.t_occupancy.push_back(msSince(t0));
    }
  };

  auto processFrame = [&](const PendingFrame& pf) {
    const sim::LabelledRgbdFrame& f = pf.frame;
    const bt::Nanoseconds stamp = f.color.stamp;
    // The pose the stack would have: the pose sensor's reading nearest in time, carried to the
    // frame's stamp with the vehicle's velocity (the EKF would do this), or the truth.
    services::Pose pose = pf.truth_pose;
    Eigen::Matrix<double, 6, 6> pose_cov = Eigen::Matrix<double, 6, 6>::Zero();
    bool pose_known = true;
    if (o.pose_from_sensor && !poses.empty()) {
      const auto best = std::min_element(poses.begin(), poses.end(), [&](const auto& a, const auto& b) {
        return std::llabs(a.stamp - stamp) < std::llabs(b.stamp - stamp);
      });
      // The scripted pass jumps to the next row between frames and the pose sensor's next reading
      // comes up to ~0.4 s later: carrying the last row's pose over that gap put whole frames
      // 0.5 m off (two false instances on nominal seed 5). Such a frame updates no map.
      // Known: the readings on either side of the frame (or the nearest, at a row's end) are no
      // further apart than max_pose_gap.
      const auto after = std::lower_bound(poses.begin(), poses.end(), stamp,
                                          [](const auto& p, bt::Nanoseconds t) { return p.stamp < t; });
      const bt::Nanoseconds span = after != poses.end() && after != poses.begin()
                                       ? after->stamp - std::prev(after)->stamp
                                       : std::llabs(best->stamp - stamp);
      pose_known = static_cast<double>(span) * 1e-9 <= o.max_pose_gap;
      pose = best->pose;
      pose.position += pf.velocity * (static_cast<double>(stamp - best->stamp) * 1e-9);
      pose_cov = best->covariance;
    }
    if (!pose_known) ++frames_without_pose;
    for (auto& run : runs) detectAndMap(*run, pf, pose, pose_cov, pose_known);
    // Where each detectable apple really was while it was seen (it sways on its stem).
    for (const services::AppleBox& g : f.labels.boxes) {
      if (g.visible_pixels < o.min_visible_pixels) continue;
      for (const services::AppleTruth& a : pf.apples) {
        if (a.id != g.id) continue;
        truth_sum[a.id] = truth_sum.count(a.id) ? truth_sum[a.id] + a.center : a.center;
        truth_sq[a.id] += a.center.squaredNorm();
        ++truth_frames[a.id];
      }
    }
    ++frame_index;
  };

  const bt::Nanoseconds ms = sim::kPhysicsStep;
  for (const Row& row : rows) {
    const double body_x = front - row.standoff - cam.position.x();
    const double length = std::abs(row.y1 - row.y0);
    const double dir = row.y1 > row.y0 ? 1.0 : -1.0;
    const int steps = static_cast<int>(length / o.speed * 1000.0);
    services::VehicleState s;
    s.velocity = Eigen::Vector3d(0, dir * o.speed, 0);
    for (int i = 0; i <= steps; ++i) {
      s.pose.position = Eigen::Vector3d(body_x, row.y0 + dir * o.speed * i * 1e-3, row.z);
      simulator.setVehicleState(s);
      simulator.step(ms);
      for (auto& p : simulator.takePoses()) poses.push_back(p);
      for (auto& f : simulator.takeRgbd()) {
        pending.push_back({std::move(f), simulator.groundTruth().pose, s.velocity, simulator.apples()});
      }
      // A frame is processed once a pose at or after its stamp has arrived (poses come late).
      while (!pending.empty() &&
             (!o.pose_from_sensor || (!poses.empty() && poses.back().stamp >= pending.front().frame.color.stamp))) {
        processFrame(pending.front());
        pending.pop_front();
      }
      if (poses.size() > 64) poses.erase(poses.begin(), poses.begin() + 32);
    }
    while (!pending.empty()) {  // end of row: the last frames with the poses there are
      processFrame(pending.front());
      pending.pop_front();
    }
  }
  // The map against the apples that were detectable: one-to-one by distance, the nearest first.
  std::map<int, Eigen::Vector3d> truth;
  for (const auto& [id, sum] : truth_sum) {
    if (truth_frames[id] >= 5) truth[id] = sum / truth_frames[id];
  }
  std::vector<PerceptionExperimentResult> out;
  for (const auto& run : runs) {
    const DetectorRun& r = *run;
    PerceptionExperimentResult res;
    res.detector = r.detector->name();
    res.world = cfg.world.name;
    res.frames = frame_index;
    res.frames_without_pose = frames_without_pose;
    res.ignored_boxes = r.evaluator.ignoredBoxes();
    for (const SizeRange& range : defaultSizeRanges()) res.detection.push_back(r.evaluator.score(range));

    // Centroid error by depth of the apple's centre.
    for (double d0 = 0.5; d0 < 2.0; d0 += 0.25) {
      DepthBinError b;
      b.depth_min = d0;
      b.depth_max = d0 + 0.25;
      std::vector<double> e;
      for (std::size_t i = 0; i < r.err_cam.size(); ++i) {
        if (r.depth_of_err[i] >= b.depth_min && r.depth_of_err[i] < b.depth_max) e.push_back(r.err_cam[i]);
      }
      if (e.empty()) continue;
      b.count = static_cast<int>(e.size());
      b.mean = mean(e);
      b.p95 = percentile(e, 0.95);
      res.centroid.push_back(b);
    }
    res.centroid_all = {0, 0, static_cast<int>(r.err_cam.size()), mean(r.err_cam), percentile(r.err_cam, 0.95)};
    res.single_reading_world_mean = mean(r.err_world);

    // The map after the pass.
    res.apples_seen = static_cast<int>(truth.size());
    const std::vector<services::FruitInstance> inst = r.map.instances();
    res.instances = static_cast<int>(inst.size());
    std::vector<std::tuple<double, int, std::size_t>> pairs;
    for (const auto& [id, p] : truth) {
      for (std::size_t k = 0; k < inst.size(); ++k) pairs.emplace_back((inst[k].position - p).norm(), id, k);
    }
    std::sort(pairs.begin(), pairs.end());
    std::set<int> truth_used;
    std::set<std::size_t> inst_used;
    std::vector<double> map_err;
    std::vector<Eigen::Vector3d> map_err_vec;
    double motion_sq = 0;
    int motion_frames = 0;
    for (const auto& [dist, id, k] : pairs) {
      if (dist > o.map_match_distance || truth_used.count(id) || inst_used.count(k)) continue;
      truth_used.insert(id);
      inst_used.insert(k);
      map_err.push_back(dist);
      map_err_vec.emplace_back(inst[k].position - truth[id]);
      // sum |c|^2 - n |mean|^2 = sum |c - mean|^2
      motion_sq += std::max(0.0, truth_sq[id] - truth_frames[id] * truth[id].squaredNorm());
      motion_frames += truth_frames[id];
    }
    res.apple_motion_rms = motion_frames > 0 ? std::sqrt(motion_sq / motion_frames) : 0.0;
    for (const Eigen::Vector3d& e : map_err_vec) res.map_common_offset += e / static_cast<double>(map_err_vec.size());
    std::vector<double> less_offset;
    less_offset.reserve(map_err_vec.size());
    for (const Eigen::Vector3d& e : map_err_vec) less_offset.push_back((e - res.map_common_offset).norm());
    res.map_error_less_offset_mean = mean(less_offset);
    res.map_error_less_offset_p95 = percentile(less_offset, 0.95);
    res.matched = static_cast<int>(map_err.size());
    res.missed = res.apples_seen - res.matched;
    for (std::size_t k = 0; k < inst.size(); ++k) {
      if (inst_used.count(k)) continue;
      // An unmatched instance near an apple that already has one is a duplicate; else it is false.
      bool near_apple = false;
      for (const auto& [id, p] : truth) near_apple |= (inst[k].position - p).norm() < 2 * o.map_match_distance;
      (near_apple ? res.duplicates : res.false_instances) += 1;
    }
    res.map_error_mean = mean(map_err);
    res.map_error_p95 = percentile(map_err, 0.95);
    res.map_error_max = map_err.empty() ? 0.0 : *std::max_element(map_err.begin(), map_err.end());
    res.occupied_voxels = r.map.occupancy().occupiedLeafCount();
    res.timing = {{"detect", percentile(r.t_detect, 0.5), percentile(r.t_detect, 0.95)},
                  {"centroid", percentile(r.t_centroid, 0.5), percentile(r.t_centroid, 0.95)},
                  {"detect+centroid", percentile(r.t_det_centroid, 0.5), percentile(r.t_det_centroid, 0.95)},
                  {"map_update", percentile(r.t_map, 0.5), percentile(r.t_map, 0.95)},
                  {"occupancy_insert", percentile(r.t_occupancy, 0.5), percentile(r.t_occupancy, 0.95)}};
    out.push_back(std::move(res));
  }
  return out;
}

}  // namespace dronebee::experiments
