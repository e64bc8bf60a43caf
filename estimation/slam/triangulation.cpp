#include "estimation/slam/triangulation.hpp"

#include <climits>
#include <cmath>

#include <Eigen/SVD>

namespace dronebee::estimation::slam {
namespace {

constexpr double kChi2OneDof = 3.841;
constexpr double kChi2TwoDof = 5.991;

Eigen::Vector3d ray(const RectifiedGeometry& cam, const Feature& f) {
  return Eigen::Vector3d((f.x - cam.cx) / cam.fx, (f.y - cam.cy) / cam.fy, 1.0);
}

double sigmaOf(const Feature& f, const TriangulationParams& p) {
  return p.pixel_sigma * std::pow(p.scale, f.level);
}

/// Squared left-image reprojection error (px^2) of a camera-frame point; huge behind.
double reprojection2(const RectifiedGeometry& cam, const Feature& f, const Eigen::Vector3d& p_c) {
  if (p_c.z() <= 1e-6) return 1e12;
  const double du = cam.fx * p_c.x() / p_c.z() + cam.cx - f.x, dv = cam.fy * p_c.y() / p_c.z() + cam.cy - f.y;
  return du * du + dv * dv;
}

}  // namespace

std::vector<int> triangulateBetween(Map& map, int kf, int other, const RectifiedGeometry& cam,
                                    const TriangulationParams& params) {
  std::vector<int> made;
  const KeyFrame& a = map.keyFrame(kf);
  const KeyFrame& b = map.keyFrame(other);
  const Eigen::Isometry3d T_ba = b.T_cw * a.T_cw.inverse();  // a's camera -> b's
  if (T_ba.translation().norm() < 1e-6) return made;         // no baseline: nothing to triangulate
  // Epipolar constraint on normalised rays: x_b^T E x_a = 0 with E = [t]x R.
  Eigen::Matrix3d tx;
  const Eigen::Vector3d t = T_ba.translation();
  tx << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  const Eigen::Matrix3d e = tx * T_ba.linear();
  const double cos_min = std::cos(params.min_parallax_deg * M_PI / 180.0);
  const Eigen::Vector3d centre_a = a.centre(), centre_b = b.centre();

  std::vector<int> owner(b.frame.size(), -1), owner_dist(b.frame.size(), INT_MAX);
  std::vector<int> match(a.frame.size(), -1);
  for (std::size_t i = 0; i < a.frame.size(); ++i) {
    if (a.frame.points[i] >= 0) continue;
    const Feature& fa = a.frame.features.features[i];
    const Eigen::Vector3d line = e * ray(cam, fa);  // in b's normalised coordinates
    const double line_norm = std::hypot(line.x(), line.y());
    if (line_norm < 1e-12) continue;
    int best = INT_MAX, second = INT_MAX, best_j = -1;
    for (std::size_t j = 0; j < b.frame.size(); ++j) {
      if (b.frame.points[j] >= 0) continue;
      const int h = hamming(a.frame.features.descriptors[i], b.frame.features.descriptors[j]);
      if (h >= second) continue;
      const Feature& fb = b.frame.features.features[j];
      // Distance to the line in pixels (normalised distance times the focal length).
      const double d = std::abs(line.dot(ray(cam, fb))) / line_norm * cam.fx;
      if (d * d > kChi2OneDof * sigmaOf(fb, params) * sigmaOf(fb, params)) continue;
      if (h < best) {
        second = best;
        best = h;
        best_j = static_cast<int>(j);
      } else {
        second = h;
      }
    }
    if (best_j < 0 || best > params.max_hamming) continue;
    if (second != INT_MAX && best > params.ratio * second) continue;
    const auto bj = static_cast<std::size_t>(best_j);
    if (best >= owner_dist[bj]) continue;
    if (owner[bj] >= 0) match[static_cast<std::size_t>(owner[bj])] = -1;
    owner[bj] = static_cast<int>(i);
    owner_dist[bj] = best;
    match[i] = best_j;
  }

  const Eigen::Matrix<double, 3, 4> pa = a.T_cw.matrix().topRows<3>(), pb = b.T_cw.matrix().topRows<3>();
  for (std::size_t i = 0; i < a.frame.size(); ++i) {
    if (match[i] < 0) continue;
    const auto j = static_cast<std::size_t>(match[i]);
    const Feature& fa = a.frame.features.features[i];
    const Feature& fb = b.frame.features.features[j];
    const Eigen::Vector3d xa = ray(cam, fa), xb = ray(cam, fb);
    // Parallax of the two viewing rays, in the world.
    const Eigen::Vector3d wa = a.T_cw.linear().transpose() * xa, wb = b.T_cw.linear().transpose() * xb;
    if (wa.normalized().dot(wb.normalized()) > cos_min) continue;
    Eigen::Matrix4d m;
    m.row(0) = xa.x() * pa.row(2) - pa.row(0);
    m.row(1) = xa.y() * pa.row(2) - pa.row(1);
    m.row(2) = xb.x() * pb.row(2) - pb.row(0);
    m.row(3) = xb.y() * pb.row(2) - pb.row(1);
    const Eigen::Vector4d h = Eigen::JacobiSVD<Eigen::Matrix4d>(m, Eigen::ComputeFullV).matrixV().col(3);
    if (std::abs(h.w()) < 1e-12) continue;
    const Eigen::Vector3d p = h.head<3>() / h.w();
    if (reprojection2(cam, fa, a.T_cw * p) > kChi2TwoDof * sigmaOf(fa, params) * sigmaOf(fa, params)) continue;
    if (reprojection2(cam, fb, b.T_cw * p) > kChi2TwoDof * sigmaOf(fb, params) * sigmaOf(fb, params)) continue;
    if ((p - centre_a).norm() < 1e-6 || (p - centre_b).norm() < 1e-6) continue;
    const int id = map.addPoint(p, kf, static_cast<int>(i));
    map.addObservation(id, other, static_cast<int>(j));
    made.push_back(id);
  }
  return made;
}

}  // namespace dronebee::estimation::slam
