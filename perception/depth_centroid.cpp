#include "perception/depth_centroid.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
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

// Share of the disc's pixels inside the image that are apple-coloured (lenticels, the stem
// and the highlight keep a whole apple a little under 1).
double discFill(const services::Image& rgb, double cu, double cv, double rpx, const AppleColorParams& colour) {
  const int x0 = std::max(0, static_cast<int>(std::ceil(cu - rpx)));
  const int x1 = std::min(rgb.width - 1, static_cast<int>(std::floor(cu + rpx)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(cv - rpx)));
  const int y1 = std::min(rgb.height - 1, static_cast<int>(std::floor(cv + rpx)));
  int in_disc = 0, skin = 0;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if ((x - cu) * (x - cu) + (y - cv) * (y - cv) > rpx * rpx) continue;
      ++in_disc;
      const std::uint8_t* p = &rgb.data[3 * static_cast<std::size_t>(y * rgb.width + x)];
      skin += classifySkin(p[0], p[1], p[2], colour) != SkinClass::kNone;
    }
  }
  return in_disc > 0 ? static_cast<double>(skin) / in_disc : 0.0;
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
    : mount_(std::move(mount)), params_(params) {}

std::optional<CentroidResult> DepthCentroid::compute(const services::RgbdFrame& frame,
                                                     const services::FruitDetection& det, const services::Pose& body,
                                                     const Eigen::Matrix<double, 6, 6>* pose_cov,
                                                     std::string* why) const {
  const services::CameraIntrinsics& k = mount_.intrinsics;
  const services::DepthImage& depth = frame.depth;
  if (depth.width != k.width || depth.height != k.height ||
      depth.data.size() != static_cast<std::size_t>(k.width) * k.height) {
    fail(why, "depth image does not match the camera's intrinsics");
    return std::nullopt;
  }
  const bool colour = params_.use_color && frame.color.channels == 3 && frame.color.width == depth.width &&
                      frame.color.height == depth.height && frame.color.data.size() == depth.data.size() * 3;
  double cu = det.center_x, cv = det.center_y, rpx = det.radius_px;
  if (rpx <= 0) {
    cu = 0.5 * (det.x_min + det.x_max);
    cv = 0.5 * (det.y_min + det.y_max);
    rpx = 0.5 * std::max(det.width(), det.height());
  }
  const double f = 0.5 * (k.fx + k.fy);
  // The sphere's silhouette is a circular cone about the direction to its centre. In the plane
  // through the optical axis and that direction ("radial"), the disc's two extreme points are the
  // cone's two tangent rays, exactly, at angles theta -+ alpha off the axis; an off-axis apple's
  // image is stretched along that line (its disc is larger than f tan(alpha)), which is why the
  // angles, not the disc radius in pixels, give the apple's size and direction.
  const double eu = (cu - k.cx) / f, ev = (cv - k.cy) / f, rho = std::hypot(eu, ev);
  const double th_hi = std::atan(rho + rpx / f), th_lo = std::atan(rho - rpx / f);
  const double alpha = 0.5 * (th_hi - th_lo), theta = 0.5 * (th_hi + th_lo);
  const double sin_t = std::sin(theta);
  const Eigen::Vector3d axis =
      rho > 1e-12 ? Eigen::Vector3d(sin_t * eu / rho, sin_t * ev / rho, std::cos(theta)) : Eigen::Vector3d::UnitZ();
  const double cos2_a = std::cos(alpha) * std::cos(alpha), sin_a = std::sin(alpha);
  // Pixels that can be the apple's skin, each one's own estimate of the distance to the centre:
  // its surface point P (depth along its ray) lies on the sphere |P - D axis| = D sin(alpha), so
  // D = (a.P + sqrt((a.P)^2 - |P|^2 cos^2(alpha))) / cos^2(alpha) (the near-side root).
  struct Sample {
    double z, d;
  };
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
      const Eigen::Vector3d pt((x - k.cx) / k.fx * z, (y - k.cy) / k.fy * z, z);
      const double ap = axis.dot(pt);
      samples.push_back({z, (ap + std::sqrt(std::max(0.0, ap * ap - pt.squaredNorm() * cos2_a))) / cos2_a});
    }
  }
  if (static_cast<int>(samples.size()) < params_.min_pixels) {
    fail(why, "only " + std::to_string(samples.size()) + " usable depth pixels on the apple");
    return std::nullopt;
  }
  std::vector<double> tmp;
  tmp.reserve(samples.size());
  for (const Sample& s : samples) tmp.push_back(s.z);
  const double z_near = median(tmp);
  tmp.clear();
  for (const Sample& s : samples) tmp.push_back(s.d);
  const double med = median(tmp);
  // The mean of the inliers within 3 sigma_z of the median (holes, leaves in front and the
  // trellis behind drop out); each pixel's noise is sigma_z of its own depth.
  double sum = 0, sigma2_sum = 0;
  int inliers = 0;
  for (const Sample& s : samples) {
    const double sz = params_.depth_noise_coeff * s.z * s.z;
    if (std::abs(s.d - med) > params_.outlier_sigmas * sz + 0.005) continue;
    sum += s.d;
    sigma2_sum += sz * sz;
    ++inliers;
  }
  if (inliers < params_.min_pixels) {
    fail(why, "depth on the apple too inconsistent (" + std::to_string(inliers) + " inliers)");
    return std::nullopt;
  }
  const double dist = sum / inliers;
  const double r = dist * sin_a;
  const double zc = dist * axis.z();
  if (r > params_.max_apple_radius) {
    // A red poster far behind the rig, or one box over two apples: no apple is that big.
    fail(why, "sphere of radius " + std::to_string(r) + " m is too big for an apple");
    return std::nullopt;
  }
  // Camera-frame centre and its covariance. Depth: the mean of `inliers` independent pixels, plus
  // the radius uncertainty, which shifts every pixel's correction alike. Lateral: the disc centre,
  // less certain when the blob is not round (partly hidden or cut by the image border).
  const double un = axis.x() / axis.z(), vn = axis.y() / axis.z();
  CentroidResult out;
  out.near_surface_depth = z_near;
  out.center_camera = dist * axis;
  // A partly hidden apple's disc is the detector's guess from what shows: its radius is then
  // rather a lower bound and its centre a guess, so both are widened by the share of the disc
  // (inside the image) that is not apple-coloured. A simplified model: the widening is the
  // missing share of the radius, not a fit of the hidden outline.
  const double missing =
      colour ? 1.0 - std::min(1.0, discFill(frame.color, cu, cv, rpx, params_.color) / params_.complete_fill) : 0.0;
  // No apple is smaller than min_apple_radius: a smaller sphere is a piece of one seen through
  // the leaves, its centre up to the shortfall off in any direction.
  const double shortfall = std::max(0.0, params_.min_apple_radius - r);
  const double sigma_r = (params_.radius_sigma_px + missing * rpx) * zc / f + shortfall;
  const double var_z = sigma2_sum / (static_cast<double>(inliers) * inliers) + sigma_r * sigma_r;
  const double aspect = static_cast<double>(std::min(det.width(), det.height())) / std::max(det.width(), det.height());
  const double sigma_c_px = params_.center_sigma_px + 0.5 * (1.0 - aspect) * rpx + missing * rpx;
  const double var_n = std::pow(sigma_c_px / f + shortfall / zc, 2);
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
