#include "estimation/slam/stereo_rectifier.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace dronebee::estimation::slam {
struct StereoRectifier::Impl {
  RectifiedGeometry geometry;
  cv::Mat map1[2], map2[2];  // fixed-point remap tables (CV_16SC2 + CV_16UC1), per camera
  cv::Mat out[2];
};

StereoRectifier::StereoRectifier(const StereoCalibration& c) : impl_(std::make_unique<Impl>()) {
  if (const std::string why = calibrationProblem(c); !why.empty())
    throw std::invalid_argument("stereo calibration: " + why);
  const cv::Size size(c.width, c.height);
  const cv::Matx33d k1(c.k1.data()), k2(c.k2.data()), r(c.r.data());
  const cv::Mat d1(1, 5, CV_64F, const_cast<double*>(c.d1.data())), d2(1, 5, CV_64F, const_cast<double*>(c.d2.data()));
  const cv::Vec3d t(c.t.data());
  cv::Mat r1, r2, p1, p2, q;
  cv::stereoRectify(k1, d1, k2, d2, size, r, t, r1, r2, p1, p2, q, cv::CALIB_ZERO_DISPARITY, 0.0, size);
  cv::initUndistortRectifyMap(k1, d1, r1, p1, size, CV_16SC2, impl_->map1[0], impl_->map2[0]);
  cv::initUndistortRectifyMap(k2, d2, r2, p2, size, CV_16SC2, impl_->map1[1], impl_->map2[1]);
  for (cv::Mat& o : impl_->out) o.create(size, CV_8UC1);
  RectifiedGeometry& g = impl_->geometry;
  g.width = c.width;
  g.height = c.height;
  g.fx = p1.at<double>(0, 0);
  g.fy = p1.at<double>(1, 1);
  g.cx = p1.at<double>(0, 2);
  g.cy = p1.at<double>(1, 2);
  // P2 = [fx 0 cx Tx fx; ...] with Tx = -baseline for a horizontal rig.
  for (int i = 0; i < 9; ++i) g.rectified_from_raw[static_cast<std::size_t>(i)] = r1.at<double>(i / 3, i % 3);
  g.baseline = std::abs(p2.at<double>(0, 3) / p2.at<double>(0, 0));
  if (std::abs(p2.at<double>(1, 3)) > 1e-9 * std::abs(p2.at<double>(0, 3)))
    throw std::invalid_argument("stereo calibration: the rig is vertical; the matcher needs a horizontal one");
}

StereoRectifier::~StereoRectifier() = default;

void StereoRectifier::rectify(const ImageView& left, const ImageView& right) {
  const RectifiedGeometry& g = impl_->geometry;
  requireSize(left, g.width, g.height, "stereo rectifier: left");
  requireSize(right, g.width, g.height, "stereo rectifier: right");
  const ImageView* in[2] = {&left, &right};
  for (int i = 0; i < 2; ++i) {
    const cv::Mat src(in[i]->height, in[i]->width, CV_8UC1, const_cast<std::uint8_t*>(in[i]->data),
                      static_cast<std::size_t>(in[i]->stride));
    cv::remap(src, impl_->out[i], impl_->map1[i], impl_->map2[i], cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  }
}

ImageView StereoRectifier::left() const {
  const cv::Mat& m = impl_->out[0];
  return ImageView{m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step)};
}

ImageView StereoRectifier::right() const {
  const cv::Mat& m = impl_->out[1];
  return ImageView{m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step)};
}

const RectifiedGeometry& StereoRectifier::geometry() const {
  return impl_->geometry;
}

}  // namespace dronebee::estimation::slam
