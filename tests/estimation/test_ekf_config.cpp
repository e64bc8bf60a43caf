// The shipped EKF configuration loads; a bad value is reported with file, key and line.
#include <fstream>

#include <gtest/gtest.h>

#include "estimation/ekf_config.hpp"

namespace dronebee::estimation {
namespace {

TEST(EkfConfig, ShippedFileLoads) {
  const EkfConfig c = loadEkfConfig(DRONEBEE_SOURCE_DIR "/configs/estimation/ekf.yaml");
  EXPECT_DOUBLE_EQ(c.gate_chi2, 22.46);
  EXPECT_DOUBLE_EQ(c.history, 0.5);
  EXPECT_NEAR(c.gravity.z(), -9.81, 1e-12);
  EXPECT_NEAR(c.imu_to_body.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
}

TEST(EkfConfig, BadValuesAreReportedWithTheirLine) {
  const std::string path = ::testing::TempDir() + "bad_ekf.yaml";
  std::ofstream(path) << "history: 0.5\nimu:\n  imu_to_body_rpy_deg: [1, 2]\ninitial: {}\n";
  try {
    loadEkfConfig(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dronebee::estimation
