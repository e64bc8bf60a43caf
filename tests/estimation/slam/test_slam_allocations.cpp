// The front end and the stereo matcher allocate nothing per frame once warm. This binary replaces
// the global operator new with a counting one (OpenCV's own scratch buffers large enough to reach
// the heap go through it too, via cv::AutoBuffer's new[]; cv::fastMalloc does not, see the report
// of the test).
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>
#include <opencv2/core/utility.hpp>

#include "estimation/slam/front_end.hpp"
#include "estimation/slam/stereo_matcher.hpp"
#include "slam_test_images.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace dronebee::estimation::slam {
namespace {

TEST(SlamAllocations, FrontEndAndStereoMatchingAllocateNothingPerFrameOnceWarm) {
  cv::setNumThreads(1);
  std::vector<testing::GreyImage> frames;
  for (std::uint32_t s = 0; s < 6; ++s) frames.push_back(testing::blocksImage(432, 240, 100 + s, 150 + 40 * s));
  FrontEnd left(FrontEndParams{}, 432, 240), right(FrontEndParams{}, 432, 240);
  StereoMatcher matcher{StereoMatchParams{}};
  std::vector<StereoMatch> matches;
  auto frame = [&](std::size_t i) {
    left.extract(frames[i % frames.size()].view());
    right.extract(frames[(i + 1) % frames.size()].view());
    matcher.match(left.features(), left.pyramid(), right.features(), right.pyramid(), matches);
  };
  for (std::size_t i = 0; i < frames.size(); ++i) frame(i);  // warm: every list reaches its size
  const long before = g_allocations.load();
  for (std::size_t i = 0; i < 3 * frames.size(); ++i) frame(i);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in 18 warm stereo frames";
  EXPECT_GT(left.features().features.size(), 100u);
}

}  // namespace
}  // namespace dronebee::estimation::slam
