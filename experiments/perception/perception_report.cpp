#include "experiments/perception/perception_report.hpp"

#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace dronebee::experiments {

namespace {

void printOne(const PerceptionExperimentResult& r, std::ostream& out) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3);
  s << "perception experiment, detector '" << r.detector << "', world '" << r.world << "': " << r.frames
    << " RGB-D frames, " << r.ignored_boxes << " ground-truth boxes ignored (too few visible pixels), "
    << r.frames_without_pose << " frames with no pose reading near them (not mapped)\n\n";
  s << "detector       gt   dets  precision  recall   AP50   AP50:95\n";
  for (const DetectionScores& d : r.detection) {
    s << std::left << std::setw(12) << d.range << std::right << std::setw(6) << d.ground_truth << std::setw(7)
      << d.detections << std::setw(11) << d.precision << std::setw(8) << d.recall << std::setw(7) << d.ap50
      << std::setw(10) << d.ap50_95 << "\n";
  }
  s << "\n3-D centroid error (camera frame, true pose), by apple-centre depth\n";
  s << "depth [m]        n   mean [cm]  p95 [cm]\n";
  for (const DepthBinError& b : r.centroid) {
    s << std::setprecision(2) << b.depth_min << "-" << b.depth_max << std::setw(9) << b.count << std::setw(11)
      << 100 * b.mean << std::setw(10) << 100 * b.p95 << "\n";
  }
  s << "all        " << std::setw(6) << r.centroid_all.count << std::setw(11) << 100 * r.centroid_all.mean
    << std::setw(10) << 100 * r.centroid_all.p95 << "\n";
  s << "single reading in the world (pose used): mean " << 100 * r.single_reading_world_mean << " cm\n\n";
  s << "instance map after the pass: " << r.instances << " confirmed instances for " << r.apples_seen
    << " apples seen; matched " << r.matched << ", duplicates " << r.duplicates << ", false " << r.false_instances
    << ", missed " << r.missed << "\n";
  s << "  position error: mean " << 100 * r.map_error_mean << " cm, p95 " << 100 * r.map_error_p95 << " cm, max "
    << 100 * r.map_error_max << " cm; occupancy " << r.occupied_voxels << " occupied voxels\n";
  s << "  shared by all instances (pose drift): [" << 100 * r.map_common_offset.x() << ", "
    << 100 * r.map_common_offset.y() << ", " << 100 * r.map_common_offset.z() << "] cm; without it: mean "
    << 100 * r.map_error_less_offset_mean << " cm, p95 " << 100 * r.map_error_less_offset_p95 << " cm\n";
  s << "  apples moved while seen (RMS about the scored mean position): " << 100 * r.apple_motion_rms << " cm\n\n";
  s << "per-frame time (this machine, one core)  median [ms]  p95 [ms]\n";
  for (const StageTime& t : r.timing) {
    s << "  " << std::left << std::setw(36) << t.stage << std::right << std::setprecision(3) << std::setw(13)
      << t.median_ms << std::setw(10) << t.p95_ms << "\n";
  }
  out << s.str();
}

void writeOne(const PerceptionExperimentResult& r, const PerceptionExperimentOptions& o, std::ostream& f) {
  f << "{\n  \"detector\": \"" << r.detector << "\", \"world\": \"" << r.world << "\", \"world_yaml\": \""
    << o.world_yaml << "\", \"seed\": " << o.seed << ", \"frames\": " << r.frames << ", \"pose\": \""
    << (o.pose_from_sensor ? "sensor" : "truth") << "\", \"depth_noise\": " << (o.depth_noise ? "true" : "false")
    << ",\n  \"ignored_boxes\": " << r.ignored_boxes << ", \"frames_without_pose\": " << r.frames_without_pose
    << ",\n  \"detection\": {";
  for (std::size_t i = 0; i < r.detection.size(); ++i) {
    const DetectionScores& d = r.detection[i];
    f << (i ? ", " : "") << "\"" << d.range << "\": {\"ground_truth\": " << d.ground_truth
      << ", \"detections\": " << d.detections << ", \"precision\": " << d.precision << ", \"recall\": " << d.recall
      << ", \"ap50\": " << d.ap50 << ", \"ap50_95\": " << d.ap50_95 << "}";
  }
  f << "},\n  \"centroid_error_m\": {\"all\": {\"count\": " << r.centroid_all.count
    << ", \"mean\": " << r.centroid_all.mean << ", \"p95\": " << r.centroid_all.p95 << "}, \"by_depth\": [";
  for (std::size_t i = 0; i < r.centroid.size(); ++i) {
    const DepthBinError& b = r.centroid[i];
    f << (i ? ", " : "") << "{\"depth_min\": " << b.depth_min << ", \"depth_max\": " << b.depth_max
      << ", \"count\": " << b.count << ", \"mean\": " << b.mean << ", \"p95\": " << b.p95 << "}";
  }
  f << "]},\n  \"single_reading_world_error_mean_m\": " << r.single_reading_world_mean
    << ",\n  \"map\": {\"apples_seen\": " << r.apples_seen << ", \"instances\": " << r.instances
    << ", \"matched\": " << r.matched << ", \"duplicates\": " << r.duplicates
    << ", \"false_instances\": " << r.false_instances << ", \"missed\": " << r.missed
    << ", \"count_error\": " << (r.instances - r.apples_seen) << ", \"position_error_mean_m\": " << r.map_error_mean
    << ", \"position_error_p95_m\": " << r.map_error_p95 << ", \"position_error_max_m\": " << r.map_error_max
    << ", \"common_offset_m\": [" << r.map_common_offset.x() << ", " << r.map_common_offset.y() << ", "
    << r.map_common_offset.z() << "], \"position_error_less_offset_mean_m\": " << r.map_error_less_offset_mean
    << ", \"position_error_less_offset_p95_m\": " << r.map_error_less_offset_p95
    << ", \"apple_motion_rms_m\": " << r.apple_motion_rms << ", \"occupied_voxels\": " << r.occupied_voxels
    << "},\n  \"timing_ms\": {";
  for (std::size_t i = 0; i < r.timing.size(); ++i) {
    f << (i ? ", " : "") << "\"" << r.timing[i].stage << "\": {\"median\": " << r.timing[i].median_ms
      << ", \"p95\": " << r.timing[i].p95_ms << "}";
  }
  f << "}\n}";
}

const DetectionScores* scores(const PerceptionExperimentResult& r, const std::string& range) {
  for (const DetectionScores& d : r.detection)
    if (d.range == range) return &d;
  return nullptr;
}

}  // namespace

void printPerceptionReport(const std::vector<PerceptionExperimentResult>& results, std::ostream& out) {
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (i) out << "\n";
    printOne(results[i], out);
  }
  if (results.size() < 2) return;
  std::ostringstream s;
  s << std::fixed << std::setprecision(3);
  s << "\ndetectors side by side (the same " << results.front().frames << " frames, world '" << results.front().world
    << "')\n";
  s << "detector   AP50   AP50:95  tiny AP50  precision  recall   map [cm]  instances/apples  dup  false  detect "
       "median [ms]\n";
  for (const PerceptionExperimentResult& r : results) {
    const DetectionScores* all = scores(r, "all");
    const DetectionScores* tiny = scores(r, "tiny");
    s << std::left << std::setw(9) << r.detector << std::right << std::setw(6) << (all ? all->ap50 : 0.0)
      << std::setw(10) << (all ? all->ap50_95 : 0.0) << std::setw(11) << (tiny ? tiny->ap50 : 0.0) << std::setw(11)
      << (all ? all->precision : 0.0) << std::setw(8) << (all ? all->recall : 0.0) << std::setw(11)
      << std::setprecision(2) << 100 * r.map_error_mean << std::setw(11) << r.instances << "/" << std::left
      << std::setw(6) << r.apples_seen << std::right << std::setw(5) << r.duplicates << std::setw(7)
      << r.false_instances << std::setw(20) << std::setprecision(3) << (r.timing.empty() ? 0.0 : r.timing[0].median_ms)
      << "\n";
  }
  out << s.str();
}

void writePerceptionJson(const std::vector<PerceptionExperimentResult>& results, const PerceptionExperimentOptions& o,
                         const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  f << std::setprecision(6);
  // One detector: its object, as before detectors could be compared; several: a list of them.
  if (results.size() == 1) {
    writeOne(results.front(), o, f);
  } else {
    f << "[";
    for (std::size_t i = 0; i < results.size(); ++i) {
      f << (i ? ",\n" : "\n");
      writeOne(results[i], o, f);
    }
    f << "\n]";
  }
  f << "\n";
  if (!f) throw std::runtime_error("error writing '" + path + "'");
}

}  // namespace dronebee::experiments
