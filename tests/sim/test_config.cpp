// Configuration errors are reported with the file, the key and the line.
#include <fstream>

#include <gtest/gtest.h>

#include "config/config_error.hpp"
#include "description/description_files.hpp"
#include "sim/config_loader.hpp"
#include "sim_test_util.hpp"

namespace dronebee::sim {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SimConfig, ProvidedFilesLoad) {
  for (const char* w : {"nominal", "crowded", "sparse", "edges"}) {
    const SimulatorConfig c = testing::defaultConfig(w);
    EXPECT_EQ(c.world.name, w);
    Simulator sim(c, 1);
    EXPECT_GE(sim.apples().size(), 4u);
  }
  const SimulatorConfig c = testing::defaultConfig();
  EXPECT_NEAR(c.vehicle.autopilot.max_tilt, 35.0 * M_PI / 180, 1e-12);
  EXPECT_EQ(c.sensors.stereo.cam0.intrinsics.width, 432);
  EXPECT_EQ(c.sensors.rgbd.color.intrinsics.width, 320);
}

TEST(SimConfig, MissingFileNamesThePath) {
  const std::string e = errorOf([] { loadWorldParams("/nonexistent/world.yaml"); });
  EXPECT_NE(e.find("/nonexistent/world.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
}

TEST(SimConfig, InvalidYamlGivesTheLine) {
  const std::string p = writeTemp("bad.yaml", "name: x\nroom: [1, 2\n");
  const std::string e = errorOf([&] { loadWorldParams(p); });
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("invalid YAML"), std::string::npos) << e;
}

TEST(SimConfig, MissingAndOutOfRangeKeysAreNamed) {
  std::ifstream in(testing::repoPath("configs/worlds/nominal.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string no_count = text;
  no_count.replace(no_count.find("  count: 12"), 11, "  cuont: 12");
  std::string e = errorOf([&] { loadWorldParams(writeTemp("w1.yaml", no_count)); });
  EXPECT_NE(e.find("apples.count: missing (is 'cuont' at line 32 a misspelling of it?)"), std::string::npos) << e;
  std::string big = text;
  big.replace(big.find("  radius_min: 0.03"), 18, "  radius_min: 9.00");
  e = errorOf([&] { loadWorldParams(writeTemp("w2.yaml", big)); });
  EXPECT_NE(e.find("w2.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("apples.radius_min"), std::string::npos) << e;
  EXPECT_NE(e.find("must be in [0.005, 0.5], got 9"), std::string::npos) << e;
  std::string word = text;
  word.replace(word.find("  height: 1.5 "), 14, "  height: tall");
  e = errorOf([&] { loadWorldParams(writeTemp("w3.yaml", word)); });
  EXPECT_NE(e.find("rig.height: expected a number"), std::string::npos) << e;
}

TEST(SimConfig, ATakeOffPointOutsideTheRoomOrAtTheRigIsAnError) {
  std::ifstream in(testing::repoPath("configs/worlds/nominal.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string outside = text;
  outside.replace(outside.find("takeoff: [0.0, 0.0, 0.0]"), 24, "takeoff: [-5.0, 0.0, 0.0]");
  std::string e = errorOf([&] { loadWorldParams(writeTemp("w_out.yaml", outside)); });
  EXPECT_NE(e.find("takeoff: take-off point is outside the room"), std::string::npos) << e;
  std::string at_rig = text;
  at_rig.replace(at_rig.find("takeoff: [0.0, 0.0, 0.0]"), 24, "takeoff: [1.6, 0.0, 0.0]");
  e = errorOf([&] { loadWorldParams(writeTemp("w_rig.yaml", at_rig)); });
  EXPECT_NE(e.find("in front of the rig"), std::string::npos) << e;
}

TEST(SimConfig, UnknownAndDuplicateKeysAreErrors) {
  std::ifstream in(testing::repoPath("configs/worlds/nominal.yaml"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string typo = text;
  typo.replace(typo.find("  min_separation:"), 17, "  min_seperation:");
  std::string e = errorOf([&] { loadWorldParams(writeTemp("w4.yaml", typo)); });
  // A required key misspelt is missing, and the misspelling named.
  EXPECT_NE(e.find("apples.min_separation: missing (is 'min_seperation' at line 37 a misspelling of it?)"),
            std::string::npos)
      << e;
  std::string extra = text;
  extra.replace(extra.find("  min_separation:"), 17, "  max_separation: 1\n  min_separation:");
  e = errorOf([&] { loadWorldParams(writeTemp("w7.yaml", extra)); });
  EXPECT_NE(e.find("w7.yaml:37: apples.max_separation: unknown key; did you mean 'min_separation'?"), std::string::npos)
      << e;
  std::string twice = text;
  twice.replace(twice.find("  count: 12"), 11, "  count: 12\n  count: 30");
  e = errorOf([&] { loadWorldParams(writeTemp("w5.yaml", twice)); });
  EXPECT_NE(e.find("w5.yaml:33: apples.count: duplicate key (first at line 32"), std::string::npos) << e;
  e = errorOf([&] { loadWorldParams(writeTemp("w6.yaml", "")); });
  EXPECT_NE(e.find("w6.yaml: the file is empty"), std::string::npos) << e;
}

}  // namespace
}  // namespace dronebee::sim
