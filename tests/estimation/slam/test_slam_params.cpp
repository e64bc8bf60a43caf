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
  EXPECT_NO_THROW(validate(p));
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
  SlamParams p;
  p.front_end.fast.threshold = 0;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
}  // namespace dronebee::estimation::slam
