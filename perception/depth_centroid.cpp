#include "perception/depth_centroid.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dronebee::perception {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

double median(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

bool fail(std::string* why, const std::string& reason) {
  if (why) *why = reason;
  return false;
}

}  // namespace

services::Pose CameraMount::cameraPose(const services::Pose& body) const {
  services::Pose c;
  c.orientation = body.orientation * body_to_camera.conjugate();
  c.position = body.position + body.orientation * position;
  return c;
}

DepthCentroid::DepthCentroid(CameraMount mount, DepthCentroidParams params)
    : mount_(mount), params_(params) {}

std::optional<CentroidResult> DepthCentroid::compute(const services::RgbdFrame& frame,
                                                     const services::FruitDetection& det,
                                                     const services::Pose& body,
                                                     const Eigen::Matrix<double, 6, 6>* pose_cov,
                                                     std::string* why) const {
  const services::CameraIntrinsics& k = mount_.intrinsics;
  const services::DepthImage& depth = frame.depth;
  if (depth.width != k.width || depth.height != k.height ||
      depth.data.size() != static_cast<std::size_t>(k.width) * k.height) {
    fail(why, "depth image does not match the camera's intrinsics");
    return std::nullopt;
  }
  const bool colour = params_.use_color && frame.color.channels == 3 &&
                      frame.color.width == depth.width && frame.color.height == depth.height &&
                      frame.color.data.size() == depth.data.size() * 3;
  double cu = det.center_x, cv = det.center_y, rpx = det.radius_px;
  if (rpx <= 0) {
    cu = 0.5 * (det.x_min + det.x_max);
    cv = 0.5 * (det.y_min + det.y_max);
    rpx = 0.5 * std::max(det.width(), det.height());
  }
  const double f = 0.5 * (k.fx + k.fy);
  // Pixels that can be the apple's skin: (u, v, z).
  struct Sample { double u, v, z; };
  std::vector<Sample> samples;
  const double inner = params_.inner_fraction * rpx, inner2 = inner * inner;
  const int x0 = std::max(det.x_min, 0), x1 = std::min(det.x_max, k.width - 1);
  const int y0 = std::max(det.y_min, 0), y1 = std::min(det.y_max, k.height - 1);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double du = x - cu, dv = y - cv;
      if (du * du + dv * dv > inner2) continue;
      const std::size_t i = static_cast<std::size_t>(y * k.width + x);
      const double z = depth.data[i];
      if (!(z >= params_.min_depth && z <= params_.max_depth)) continue;
      if (colour) {
        const std::uint8_t* p = &frame.color.data[3 * i];
        if (classifySkin(p[0], p[1], p[2], params_.color) == SkinClass::kNone) continue;
      }
      samples.push_back({static_cast<double>(x), static_cast<double>(y), z});
    }
  }
  if (static_cast<int>(samples.size()) < params_.min_pixels) {
    fail(why, "only " + std::to_string(samples.size()) + " usable depth pixels on the apple");
    return std::nullopt;
  }
  std::vector<double> zs;
  zs.reserve(samples.size());
  for (const Sample& s : samples) zs.push_back(s.z);
  const double z_near = median(zs);
  // Sphere radius from its image: r_px = f r / sqrt(zc^2 - r^2) ~ f r / zc, with zc = z_near + r.
  double r = rpx * z_near / std::max(f - rpx, 1.0);
  double zc = z_near + r;
  std::vector<double> centre_depths(samples.size());
  int inliers = 0;
  double sigma2_sum = 0;
  for (int iter = 0; iter < 2; ++iter) {
    // Each pixel's own estimate of the centre depth: its depth plus the sphere's sagitta there.
    for (std::size_t j = 0; j < samples.size(); ++j) {
      const Sample& s = samples[j];
      const double du = (s.u - cu) / f, dv = (s.v - cv) / f;
      const double lateral2 = (du * du + dv * dv) * s.z * s.z;
      centre_depths[j] = s.z + std::sqrt(std::max(0.0, r * r - lateral2));
    }
    std::vector<double> tmp = centre_depths;
    const double med = median(tmp);
    double sum = 0;
    inliers = 0;
    sigma2_sum = 0;
    for (std::size_t j = 0; j < samples.size(); ++j) {
      const double sz = params_.depth_noise_coeff * samples[j].z * samples[j].z;
      if (std::abs(centre_depths[j] - med) > params_.outlier_sigmas * sz + 0.005) continue;
      sum += centre_depths[j];
      sigma2_sum += sz * sz;
      ++inliers;
    }
    if (inliers < params_.min_pixels) {
      fail(why, "depth on the apple too inconsistent (" + std::to_string(inliers) + " inliers)");
      return std::nullopt;
    }
    zc = sum / inliers;
    r = rpx * zc / std::sqrt(f * f + rpx * rpx);
  }
  // Camera-frame centre and its covariance. Depth: the mean of `inliers` independent pixels, plus
  // the radius uncertainty, which shifts every pixel's correction alike. Lateral: the disc centre,
  // less certain when the blob is not round (partly hidden or cut by the image border).
  const double un = (cu - k.cx) / k.fx, vn = (cv - k.cy) / k.fy;
  CentroidResult out;
  out.near_surface_depth = z_near;
  out.center_camera = Eigen::Vector3d(un * zc, vn * zc, zc);
  const double sigma_r = params_.radius_sigma_px * zc / f;
  const double var_z = sigma2_sum / (static_cast<double>(inliers) * inliers) + sigma_r * sigma_r;
  const double aspect = static_cast<double>(std::min(det.width(), det.height())) /
                        std::max(det.width(), det.height());
  const double sigma_c_px = params_.center_sigma_px + 0.5 * (1.0 - aspect) * rpx;
  const double var_n = std::pow(sigma_c_px / f, 2);
  // X = un * Z, Y = vn * Z: first-order propagation of (un, vn, Z).
  Eigen::Matrix3d j;
  j << zc, 0, un, 0, zc, vn, 0, 0, 1;
  const Eigen::Matrix3d s = Eigen::Vector3d(var_n, var_n, var_z).asDiagonal();
  out.covariance_camera = j * s * j.transpose();
  // World frame through the vehicle pose.
  const services::Pose cam = mount_.cameraPose(body);
  const Eigen::Matrix3d r_wc = cam.orientation.toRotationMatrix();
  services::FruitObservation& o = out.observation;
  o.stamp = frame.depth.stamp;
  o.position = cam.position + r_wc * out.center_camera;
  o.covariance = r_wc * out.covariance_camera * r_wc.transpose();
  if (pose_cov) {
    // Position error adds directly; a small world-frame rotation error dtheta moves the point by
    // dtheta x (p - body position).
    const Eigen::Matrix3d jt = -skew(o.position - body.position);
    o.covariance += pose_cov->topLeftCorner<3, 3>() + jt * pose_cov->bottomRightCorner<3, 3>() * jt.transpose();
  }
  o.covariance = 0.5 * (o.covariance + o.covariance.transpose());
  o.radius = r;
  o.radius_sigma = sigma_r;
  o.confidence = det.confidence;
  o.depth_pixels = inliers;
  return out;
}

}  // namespace dronebee::perception
