// Speed and quality of the SLAM front end and stereo matching at 432x240 on one core, against
// OpenCV's cv::ORB (detect + compute, same pyramid and feature budget) in the same process:
//   build/bench/estimation/bench_slam_front_end [shared_data_dir]   (default ../shared/data)
// Data (skipped when absent): the KITTI clip (rectified; the centre 432x240 of each 1226x370
// image is cut out), the EuRoC V1_01 clip (raw: rectified at 752x480 by StereoRectifier from its
// sensor.yaml, then the centre 432x240 cut out). Cropping, not resizing, keeps the pixels and
// the rectification as the cameras gave them.
// Figures: per-stage median and p95 per stereo frame (both images); repeatability (share of
// features re-found within 2 px after a known rotation 5 deg + scale 0.95 + shift of the left
// image); stereo inlier rate (matches within 1 px of OpenCV's SGBM disparity where SGBM has one,
// a pseudo ground truth). ORB's stereo matches use the same row band, Hamming and ratio tests
// (no SAD refinement: ORB has none).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "estimation/slam/front_end.hpp"
#include "estimation/slam/stereo_matcher.hpp"
#include "estimation/slam/stereo_rectifier.hpp"

namespace fs = std::filesystem;
using namespace dronebee::estimation::slam;

namespace {

constexpr int kW = 432, kH = 240;
using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

struct Pair {
  cv::Mat left, right;
};

ImageView view(const cv::Mat& m) {
  return ImageView{m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step)};
}

cv::Mat centre(const cv::Mat& m) {
  return m(cv::Rect((m.cols - kW) / 2, (m.rows - kH) / 2, kW, kH)).clone();
}

std::vector<Pair> loadKitti(const fs::path& dir) {
  std::vector<Pair> pairs;
  for (int i = 0; i <= 50; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", i);
    const cv::Mat l = cv::imread((dir / "image_l" / name).string(), cv::IMREAD_GRAYSCALE);
    const cv::Mat r = cv::imread((dir / "image_r" / name).string(), cv::IMREAD_GRAYSCALE);
    if (l.empty() || r.empty()) break;
    pairs.push_back({centre(l), centre(r)});
  }
  return pairs;
}

std::vector<Pair> loadEuroc(const fs::path& mav0) {
  std::vector<Pair> pairs;
  if (!fs::exists(mav0 / "cam0/sensor.yaml")) return pairs;
  StereoRectifier rect(
      loadEurocStereoCalibration((mav0 / "cam0/sensor.yaml").string(), (mav0 / "cam1/sensor.yaml").string()));
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(mav0 / "cam0/data")) files.push_back(e.path().filename());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    const cv::Mat l = cv::imread((mav0 / "cam0/data" / f).string(), cv::IMREAD_GRAYSCALE);
    const cv::Mat r = cv::imread((mav0 / "cam1/data" / f).string(), cv::IMREAD_GRAYSCALE);
    if (l.empty() || r.empty()) continue;
    rect.rectify(view(l), view(r));
    const ImageView a = rect.left(), b = rect.right();
    const cv::Mat ma(a.height, a.width, CV_8UC1, const_cast<std::uint8_t*>(a.data), static_cast<std::size_t>(a.stride));
    const cv::Mat mb(b.height, b.width, CV_8UC1, const_cast<std::uint8_t*>(b.data), static_cast<std::size_t>(b.stride));
    pairs.push_back({centre(ma), centre(mb)});
  }
  return pairs;
}

struct Stat {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double q(double p) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[static_cast<std::size_t>(p * (v.size() - 1) + 0.5)];
  }
};

/// Row-band Hamming matching of ORB features (what our matcher does before its SAD step).
int orbStereo(const std::vector<cv::KeyPoint>& kl, const cv::Mat& dl, const std::vector<cv::KeyPoint>& kr,
              const cv::Mat& dr, const StereoMatchParams& p, const cv::Mat& gt, int& inliers) {
  int n = 0;
  inliers = 0;
  for (std::size_t i = 0; i < kl.size(); ++i) {
    int best = 1 << 20, second = 1 << 20, bj = -1;
    const double band = p.row_band * std::pow(1.2, kl[i].octave);
    for (std::size_t j = 0; j < kr.size(); ++j) {
      if (std::abs(kr[j].pt.y - kl[i].pt.y) > band || std::abs(kr[j].octave - kl[i].octave) > 1) continue;
      const double d = kl[i].pt.x - kr[j].pt.x;
      if (d < p.min_disparity || d > p.max_disparity) continue;
      const int h =
          static_cast<int>(cv::norm(dl.row(static_cast<int>(i)), dr.row(static_cast<int>(j)), cv::NORM_HAMMING));
      if (h < best) {
        second = best;
        best = h;
        bj = static_cast<int>(j);
      } else if (h < second) {
        second = h;
      }
    }
    if (bj < 0 || best > p.max_hamming || best > p.ratio * second) continue;
    const float g = gt.at<float>(cvRound(kl[i].pt.y), cvRound(kl[i].pt.x));
    if (g <= 0) continue;  // no pseudo ground truth there: not counted either way
    ++n;
    inliers += std::abs(kl[i].pt.x - kr[static_cast<std::size_t>(bj)].pt.x - g) <= 1.0;
  }
  return n;
}

cv::Mat sgbmDisparity(const Pair& p) {
  auto sgbm = cv::StereoSGBM::create(0, 128, 5, 8 * 25, 32 * 25, 1, 0, 10, 100, 2, cv::StereoSGBM::MODE_SGBM);
  cv::Mat d16, d;
  sgbm->compute(p.left, p.right, d16);
  d16.convertTo(d, CV_32F, 1.0 / 16.0);
  return d;
}

double repeatability(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const cv::Mat& warp) {
  int visible = 0, found = 0;
  for (const cv::Point2f& p : a) {
    const cv::Point2f q(
        static_cast<float>(warp.at<double>(0, 0) * p.x + warp.at<double>(0, 1) * p.y + warp.at<double>(0, 2)),
        static_cast<float>(warp.at<double>(1, 0) * p.x + warp.at<double>(1, 1) * p.y + warp.at<double>(1, 2)));
    if (q.x < 16 || q.y < 16 || q.x >= kW - 16 || q.y >= kH - 16) continue;
    ++visible;
    for (const cv::Point2f& r : b) {
      if (std::hypot(r.x - q.x, r.y - q.y) <= 2.0f) {
        ++found;
        break;
      }
    }
  }
  return visible ? static_cast<double>(found) / visible : 0.0;
}

void run(const char* name, const std::vector<Pair>& pairs) {
  if (pairs.empty()) {
    std::printf("%s: data not found, skipped\n", name);
    return;
  }
  const SlamParams params;
  FrontEnd fl(params.front_end, kW, kH), fr(params.front_end, kW, kH);
  StereoMatcher matcher(params.stereo);
  std::vector<StereoMatch> matches;
  const auto& pp = params.front_end;
  cv::Ptr<cv::ORB> orb = cv::ORB::create(pp.culling.max_features, static_cast<float>(pp.pyramid.scale),
                                         pp.pyramid.levels, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, pp.fast.threshold);
  Stat pyr, cor, des, ste, fe_total, frame_total, orb_total;
  double feat_ours = 0, feat_orb = 0;
  const int passes = 3;
  for (int pass = 0; pass < passes; ++pass) {
    for (const Pair& p : pairs) {
      const auto t0 = Clock::now();
      fl.buildPyramid(view(p.left));
      fr.buildPyramid(view(p.right));
      const auto t1 = Clock::now();
      fl.detectCorners();
      fr.detectCorners();
      const auto t2 = Clock::now();
      fl.describeCorners();
      fr.describeCorners();
      const auto t3 = Clock::now();
      matcher.match(fl.features(), fl.pyramid(), fr.features(), fr.pyramid(), matches);
      const auto t4 = Clock::now();
      std::vector<cv::KeyPoint> kl, kr;
      cv::Mat dl, dr;
      const auto o0 = Clock::now();
      orb->detectAndCompute(p.left, cv::noArray(), kl, dl);
      orb->detectAndCompute(p.right, cv::noArray(), kr, dr);
      const auto o1 = Clock::now();
      pyr.add(ms(t0, t1));
      cor.add(ms(t1, t2));
      des.add(ms(t2, t3));
      ste.add(ms(t3, t4));
      fe_total.add(ms(t0, t3));
      frame_total.add(ms(t0, t4));
      orb_total.add(ms(o0, o1));
      if (pass == 0) {
        feat_ours += 0.5 * static_cast<double>(fl.features().features.size() + fr.features().features.size());
        feat_orb += 0.5 * static_cast<double>(kl.size() + kr.size());
      }
    }
  }
  const double n = static_cast<double>(pairs.size());
  std::printf("\n== %s: %zu stereo pairs at %dx%d, %d passes, one thread ==\n", name, pairs.size(), kW, kH, passes);
  std::printf("features per image: ours %.0f, cv::ORB %.0f (budget %d)\n", feat_ours / n, feat_orb / n,
              pp.culling.max_features);
  std::printf("%-34s %8s %8s\n", "ms per stereo frame (both images)", "median", "p95");
  auto row = [](const char* what, Stat& s) { std::printf("%-34s %8.3f %8.3f\n", what, s.q(0.5), s.q(0.95)); };
  row("pyramid", pyr);
  row("corners (FAST + culling)", cor);
  row("descriptors (orientation + BRIEF)", des);
  row("stereo matching", ste);
  std::printf("%-34s %8s %8s\n", "tracking", "n/a", "n/a");
  row("front end (both images)", fe_total);
  row("whole frame (front end + stereo)", frame_total);
  row("cv::ORB detect+compute (both)", orb_total);
  std::printf("front end / cv::ORB (medians): %.2f\n", fe_total.q(0.5) / orb_total.q(0.5));

  // Quality, on every 5th pair.
  Stat rep_ours, rep_orb, inl_ours, inl_orb, m_ours, m_orb;
  const cv::Mat warp = [] {
    cv::Mat w = cv::getRotationMatrix2D(cv::Point2f(kW / 2.0f, kH / 2.0f), 5.0, 0.95);
    w.at<double>(0, 2) += 3.3;
    w.at<double>(1, 2) += -2.6;
    return w;
  }();
  FrontEnd fw(params.front_end, kW, kH);
  for (std::size_t i = 0; i < pairs.size(); i += 5) {
    const Pair& p = pairs[i];
    cv::Mat warped;
    cv::warpAffine(p.left, warped, warp, p.left.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    std::vector<cv::Point2f> a, b;
    for (const Feature& f : fl.extract(view(p.left)).features) a.emplace_back(f.x, f.y);
    for (const Feature& f : fw.extract(view(warped)).features) b.emplace_back(f.x, f.y);
    rep_ours.add(repeatability(a, b, warp));
    std::vector<cv::KeyPoint> ka, kb, kr;
    cv::Mat da, dr;
    orb->detectAndCompute(p.left, cv::noArray(), ka, da);
    orb->detect(warped, kb);
    a.clear();
    b.clear();
    for (const cv::KeyPoint& k : ka) a.push_back(k.pt);
    for (const cv::KeyPoint& k : kb) b.push_back(k.pt);
    rep_orb.add(repeatability(a, b, warp));
    // Stereo inliers against SGBM.
    const cv::Mat gt = sgbmDisparity(p);
    fr.extract(view(p.right));
    matcher.match(fl.features(), fl.pyramid(), fr.features(), fr.pyramid(), matches);
    int counted = 0, good = 0;
    for (const StereoMatch& m : matches) {
      const Feature& f = fl.features().features[static_cast<std::size_t>(m.left)];
      const float g = gt.at<float>(cvRound(f.y), cvRound(f.x));
      if (g <= 0) continue;
      ++counted;
      good += std::abs(m.disparity - g) <= 1.0f;
    }
    m_ours.add(counted);
    inl_ours.add(counted ? static_cast<double>(good) / counted : 0);
    orb->detectAndCompute(p.right, cv::noArray(), kr, dr);
    int orb_good = 0;
    const int orb_n = orbStereo(ka, da, kr, dr, params.stereo, gt, orb_good);
    m_orb.add(orb_n);
    inl_orb.add(orb_n ? static_cast<double>(orb_good) / orb_n : 0);
  }
  std::printf("repeatability (rot 5 deg, scale 0.95, shift; within 2 px), median over pairs: ours %.2f, cv::ORB %.2f\n",
              rep_ours.q(0.5), rep_orb.q(0.5));
  std::printf("stereo matches with an SGBM disparity, median: ours %.0f, cv::ORB %.0f\n", m_ours.q(0.5), m_orb.q(0.5));
  std::printf("stereo inlier rate (|d - d_SGBM| <= 1 px), median: ours %.2f, cv::ORB %.2f\n", inl_ours.q(0.5),
              inl_orb.q(0.5));
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  const fs::path data = argc > 1 ? fs::path(argv[1]) : fs::path(DRONEBEE_SOURCE_DIR) / "../shared/data";
  run("KITTI (rectified, centre crop)", loadKitti(data / "kitti_stereo_clip"));
  run("EuRoC V1_01 (rectified here, centre crop)", loadEuroc(data / "euroc_v101_micro/mav0"));
  return 0;
}
