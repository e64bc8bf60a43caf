// Orientation by intensity centroid and the steered descriptor: the angle follows the bright
// side, the descriptor survives a rotation of the image, and the pattern is ours and fixed.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "estimation/slam/orb_descriptor.hpp"
#include "slam_test_images.hpp"

namespace dronebee::estimation::slam {
namespace {

using testing::blocksImage;
using testing::GreyImage;

double angleDiff(double a, double b) {
  return std::remainder(a - b, 2.0 * M_PI);
}

TEST(SlamOrbDescriptor, OrientationPointsToTheBrightSide) {
  const OrbDescriptor orb;
  for (double dir : {0.0, 0.7, 2.0, -2.5}) {
    // A ramp rising along `dir` (x right, y down): the centroid lies that way.
    GreyImage im(64, 64);
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x)
        im.at(x, y) = static_cast<std::uint8_t>(128 + 3.0 * ((x - 32) * std::cos(dir) + (y - 32) * std::sin(dir)));
    EXPECT_NEAR(angleDiff(orb.orientation(im.view(), 32, 32), dir), 0.0, 0.02) << "dir " << dir;
  }
}

TEST(SlamOrbDescriptor, DescriptorSurvivesARotationOfTheImage) {
  const GreyImage base = blocksImage(201, 201, 21, 300);
  const cv::Mat src(base.height, base.width, CV_8UC1, const_cast<std::uint8_t*>(base.data.data()));
  const OrbDescriptor orb;
  const cv::Point2f c(100, 100);
  auto describeAt = [&](const cv::Mat& m) {
    cv::Mat blurred;
    cv::GaussianBlur(m, blurred, cv::Size(7, 7), 2.0, 2.0, cv::BORDER_REFLECT_101);
    const ImageView v{m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step)};
    const ImageView b{blurred.data, blurred.cols, blurred.rows, static_cast<std::ptrdiff_t>(blurred.step)};
    const float angle = orb.orientation(v, 100, 100);
    Descriptor d;
    orb.describe(b, 100, 100, angle, d);
    return std::pair{angle, d};
  };
  const auto [a0, d0] = describeAt(src);
  int steered_sum = 0, unsteered_sum = 0;
  const int turns = 6;
  for (int k = 1; k <= turns; ++k) {
    const double deg = 360.0 * k / (turns + 1);
    cv::Mat rotated;
    cv::warpAffine(src, rotated, cv::getRotationMatrix2D(c, deg, 1.0), src.size(), cv::INTER_LINEAR);
    const auto [a1, d1] = describeAt(rotated);
    // OpenCV's positive angle turns the image anticlockwise on screen: -deg in our y-down frame.
    EXPECT_NEAR(angleDiff(a1 - a0, -deg * M_PI / 180.0), 0.0, 0.15) << deg << " deg";
    steered_sum += hamming(d0, d1);
    Descriptor fixed;
    cv::Mat blurred;
    cv::GaussianBlur(rotated, blurred, cv::Size(7, 7), 2.0, 2.0, cv::BORDER_REFLECT_101);
    orb.describe(ImageView{blurred.data, blurred.cols, blurred.rows, static_cast<std::ptrdiff_t>(blurred.step)}, 100,
                 100, a0, fixed);
    unsteered_sum += hamming(d0, fixed);
  }
  // Steered: a few tens of 256 bits differ (interpolation, 12-degree steps); unsteered: about half.
  EXPECT_LT(steered_sum / turns, 40);
  EXPECT_GT(unsteered_sum / turns, 80);
}

TEST(SlamOrbDescriptor, PatternIsSeededAndStaysInsideTheDisc) {
  const OrbDescriptor a, b, other(1234);
  EXPECT_EQ(a.pattern(), b.pattern());
  EXPECT_NE(a.pattern(), other.pattern());
  for (std::size_t i = 0; i < a.pattern().size(); i += 2) {
    const int x = a.pattern()[i], y = a.pattern()[i + 1];
    EXPECT_LE(x * x + y * y, OrbDescriptor::kPatternRadius * OrbDescriptor::kPatternRadius);
  }
  for (std::size_t i = 0; i < a.pattern().size(); i += 4)
    EXPECT_FALSE(a.pattern()[i] == a.pattern()[i + 2] && a.pattern()[i + 1] == a.pattern()[i + 3]);
}

}  // namespace
}  // namespace dronebee::estimation::slam
