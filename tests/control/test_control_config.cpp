// Loading the controller YAML: the shipped file, and errors that name the file, key and line.
#include <algorithm>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "control/flight_controller_config.hpp"

namespace dronebee::control {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ControlConfig, ShippedFileLoads) {
  const FlightControllerConfig c =
      loadFlightControllerConfig(DRONEBEE_SOURCE_DIR "/configs/control/flight_controller.yaml");
  EXPECT_EQ(c.thrust_law, ThrustLawKind::kTmaf);
  EXPECT_NEAR(c.limits.max_tilt, 35.0 * 3.14159265358979 / 180.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.tmaf.alpha, 0.6);
  EXPECT_DOUBLE_EQ(c.tmaf.limits.thrust_max_percent, 100.0);
  EXPECT_DOUBLE_EQ(c.da_style.mass_estimate, 3.4);
}

TEST(ControlConfig, ErrorsNameFileKeyAndLine) {
  // The shipped file with one bad value (a controller file is whole: every part is required).
  std::ifstream in(DRONEBEE_SOURCE_DIR "/configs/control/flight_controller.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("  alpha: 0.6"), 12, "  alpha: fast");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("alpha: fast"), '\n'));
  const std::string path = writeTemp("bad_ctl.yaml", text);
  try {
    loadFlightControllerConfig(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(":" + std::to_string(line) + ":"), std::string::npos) << what;
    EXPECT_NE(what.find("tmaf.alpha"), std::string::npos) << what;
  }
  EXPECT_THROW(loadFlightControllerConfig(writeTemp("r.yaml", "limits:\n  max_tilt_deg: 80\n")), std::runtime_error);
  EXPECT_THROW(loadFlightControllerConfig(writeTemp("l.yaml", "thrust_law: pid\n")), std::runtime_error);
  EXPECT_THROW(loadFlightControllerConfig("/nonexistent.yaml"), std::runtime_error);
}

}  // namespace
}  // namespace dronebee::control
