// The SLAM parameters file: the shipped one loads, bad values and unknown keys are located errors.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "config/config_error.hpp"
#include "estimation/slam/slam_params.hpp"

namespace dronebee::estimation::slam {
namespace {

namespace fs = std::filesystem;

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("dronebee_slam_" + name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

TEST(SlamParams, TheShippedFileHoldsTheDefaults) {
  const SlamParams p = loadSlamParams(std::string(DRONEBEE_SOURCE_DIR) + "/configs/estimation/slam.yaml");
  const SlamParams d;
  EXPECT_EQ(p.front_end.pyramid.levels, d.front_end.pyramid.levels);
  EXPECT_EQ(p.front_end.pyramid.scale, d.front_end.pyramid.scale);
  EXPECT_EQ(p.front_end.fast.arc_min, d.front_end.fast.arc_min);
  EXPECT_EQ(p.front_end.fast.arc_max, d.front_end.fast.arc_max);
  EXPECT_EQ(p.front_end.culling.tile_size, d.front_end.culling.tile_size);
  EXPECT_EQ(p.stereo.max_disparity, d.stereo.max_disparity);
  EXPECT_EQ(p.stereo.sad_half_window, d.stereo.sad_half_window);
  EXPECT_EQ(p.tracking.search_radius, d.tracking.search_radius);
  EXPECT_EQ(p.tracking.kf_ratio, d.tracking.kf_ratio);
  EXPECT_EQ(p.tracking.max_depth_baselines, d.tracking.max_depth_baselines);
  EXPECT_EQ(p.mapping.ba_window, d.mapping.ba_window);
  EXPECT_EQ(p.mapping.min_found_ratio, d.mapping.min_found_ratio);
  EXPECT_NO_THROW(validate(p));
  // KITTI's file differs from the drone's only where it says so.
  const SlamParams k = loadSlamParams(std::string(DRONEBEE_SOURCE_DIR) + "/configs/estimation/slam_kitti.yaml");
  EXPECT_EQ(k.tracking.max_depth_baselines, 40.0);
  EXPECT_EQ(k.mapping.ba_window, d.mapping.ba_window);
}

TEST(SlamParams, BadValuesAndUnknownKeysNameTheKey) {
  auto message = [](const std::string& text) {
    try {
      loadSlamParams(writeTemp("bad", text));
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("fast:\n  arc_min: 17\n").find("fast.arc_min"), std::string::npos);
  EXPECT_NE(message("fast:\n  arc_min: 12\n  arc_max: 10\n").find("arc_max"), std::string::npos);
  EXPECT_NE(message("pyramid:\n  scale: 1.0\n").find("pyramid.scale"), std::string::npos);
  EXPECT_NE(message("stereo:\n  max_disparty: 50\n").find("max_disparty"), std::string::npos);
  EXPECT_EQ(message("pyramid:\n  levels: 3\n"), "accepted");
  EXPECT_NE(message("tracking:\n  kf_ratio: 1.5\n").find("tracking.kf_ratio"), std::string::npos);
  EXPECT_NE(message("mapping:\n  ba_windw: 5\n").find("ba_windw"), std::string::npos);
  SlamParams p;
  p.front_end.fast.threshold = 0;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
}  // namespace dronebee::estimation::slam
