// The servoing tracker on synthetic frames: follows a moving apple, ignores a differently coloured
// one, reports the loss while the apple is hidden and re-acquires it.
#include <gtest/gtest.h>

#include "perception/color_apple_detector.hpp"
#include "perception/color_tracker.hpp"

namespace dronebee::perception {
namespace {

struct Disc {
  double x, y, r;
  std::uint8_t red, green, blue;
};

services::Image frame(const std::vector<Disc>& discs) {
  services::Image img;
  img.width = 320, img.height = 240, img.channels = 3;
  img.data.resize(320 * 240 * 3);
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      std::uint8_t* p = &img.data[static_cast<std::size_t>(3 * (y * 320 + x))];
      p[0] = 60, p[1] = 130, p[2] = 50;  // leaves
      for (const Disc& d : discs) {
        if ((x - d.x) * (x - d.x) + (y - d.y) * (y - d.y) <= d.r * d.r) p[0] = d.red, p[1] = d.green, p[2] = d.blue;
      }
    }
  }
  return img;
}

TEST(ColorTracker, FollowsLosesAndReacquires) {
  ColorAppleDetector det;
  ColorTracker tracker(det);
  const Disc other{250, 60, 18, 215, 120, 30};  // an orange apple elsewhere
  Disc target{80, 120, 20, 200, 35, 30};
  auto first = det.detect(frame({target, other}));
  ASSERT_EQ(first.size(), 2u);
  const auto chosen = first[0].center_x < 150 ? first[0] : first[1];
  tracker.start(frame({target, other}), chosen);
  // Moves right 3 px a frame.
  for (int i = 0; i < 20; ++i) {
    target.x += 3;
    const auto r = tracker.update(frame({target, other}));
    ASSERT_EQ(r.status, services::TrackStatus::kTracking) << "frame " << i;
    EXPECT_NEAR(r.box.center_x, target.x, 1.5);
    EXPECT_GT(r.similarity, 0.6);
  }
  // Hidden (e.g. behind a leaf in the rotor wash) for 8 frames while it keeps moving.
  for (int i = 0; i < 8; ++i) {
    target.x += 3;
    const auto r = tracker.update(frame({other}));
    EXPECT_EQ(r.status, services::TrackStatus::kLost);
    EXPECT_EQ(r.frames_lost, i + 1);
  }
  target.x += 3;
  const auto back = tracker.update(frame({target, other}));
  EXPECT_EQ(back.status, services::TrackStatus::kReacquired);
  EXPECT_NEAR(back.box.center_x, target.x, 1.5);
  target.x += 3;
  EXPECT_EQ(tracker.update(frame({target, other})).status, services::TrackStatus::kTracking);
  tracker.reset();
  EXPECT_EQ(tracker.update(frame({target})).status, services::TrackStatus::kIdle);
}

TEST(ColorTracker, DoesNotJumpToADifferentAppleWhenTheTargetVanishes) {
  ColorAppleDetector det;
  ColorTracker tracker(det);
  const Disc target{150, 120, 20, 200, 35, 30};
  const Disc other{175, 125, 16, 215, 120, 30};  // near, but orange
  const auto d = det.detect(frame({target}));
  ASSERT_EQ(d.size(), 1u);
  tracker.start(frame({target}), d[0]);
  const auto r = tracker.update(frame({other}));
  EXPECT_EQ(r.status, services::TrackStatus::kLost);
}

TEST(ColorTracker, HistogramSimilarityIsOneForTheSameApple) {
  const auto img = frame({{100, 100, 15, 200, 35, 30}});
  ColorAppleDetector det;
  const auto d = det.detect(img);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(bhattacharyya(appleHistogram(img, d[0]), appleHistogram(img, d[0])), 1.0, 1e-6);
}

}  // namespace
}  // namespace dronebee::perception
