#include "estimation/rig_occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <octomap/OcTree.h>

namespace dronebee::estimation {

namespace {

octomap::point3d toOcto(const Eigen::Vector3d& v) {
  return octomap::point3d(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

struct RigOccupancy::Impl {
  explicit Impl(double resolution) : tree(resolution) {}
  octomap::OcTree tree;
};

RigOccupancy::RigOccupancy(OccupancyParams params) : params_(params), impl_(std::make_unique<Impl>(params.resolution)) {
  if (!(params.resolution > 0) || params.pixel_stride < 1) {
    throw std::invalid_argument("RigOccupancy: resolution must be > 0 and pixel_stride >= 1");
  }
}
RigOccupancy::~RigOccupancy() = default;
RigOccupancy::RigOccupancy(RigOccupancy&&) noexcept = default;
RigOccupancy& RigOccupancy::operator=(RigOccupancy&&) noexcept = default;

void RigOccupancy::insertDepth(const services::DepthImage& depth, const services::CameraIntrinsics& k,
                               const services::Pose& camera) {
  if (depth.width != k.width || depth.height != k.height ||
      depth.data.size() != static_cast<std::size_t>(depth.width) * depth.height) {
    throw std::invalid_argument("RigOccupancy::insertDepth: depth size does not match intrinsics");
  }
  const Eigen::Matrix3d r = camera.orientation.toRotationMatrix();
  std::vector<Eigen::Vector3d> points;
  points.reserve(depth.data.size() / static_cast<std::size_t>(params_.pixel_stride * params_.pixel_stride));
  for (int y = 0; y < depth.height; y += params_.pixel_stride) {
    for (int x = 0; x < depth.width; x += params_.pixel_stride) {
      const double z =
          depth.data[static_cast<std::size_t>(y) * static_cast<std::size_t>(depth.width) + static_cast<std::size_t>(x)];
      if (!(z > 0) || z > params_.max_range) continue;
      const Eigen::Vector3d pc((x - k.cx) / k.fx * z, (y - k.cy) / k.fy * z, z);
      points.emplace_back(camera.position + r * pc);
    }
  }
  insertPoints(points, camera.position);
}

void RigOccupancy::insertPoints(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin) {
  octomap::Pointcloud cloud;
  cloud.reserve(points.size());
  for (const Eigen::Vector3d& p : points) cloud.push_back(toOcto(p));
  // discretize: one ray per end voxel, which is what makes a dense depth image affordable.
  impl_->tree.insertPointCloud(cloud, toOcto(origin), params_.max_range + 1.0, false, true);
}

bool RigOccupancy::empty() const {
  return impl_->tree.size() == 0;
}

std::size_t RigOccupancy::occupiedLeafCount() const {
  std::size_t n = 0;
  for (auto it = impl_->tree.begin_leafs(); it != impl_->tree.end_leafs(); ++it) {
    if (impl_->tree.isNodeOccupied(*it)) ++n;
  }
  return n;
}

bool RigOccupancy::isOccupied(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* n = impl_->tree.search(toOcto(p));
  return n && impl_->tree.isNodeOccupied(n);
}

bool RigOccupancy::isSegmentClear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double clearance,
                                  const Eigen::Vector3d& ignore_center, double ignore_radius) const {
  const octomap::OcTree& t = impl_->tree;
  if (t.size() == 0) return true;
  const double pad = clearance + t.getResolution();
  const Eigen::Vector3d lo = a.cwiseMin(b).array() - pad, hi = a.cwiseMax(b).array() + pad;
  for (auto it = t.begin_leafs_bbx(toOcto(lo), toOcto(hi)); it != t.end_leafs_bbx(); ++it) {
    if (!t.isNodeOccupied(*it)) continue;
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    const double half_diag = 0.5 * std::sqrt(3.0) * it.getSize();
    if ((c - ignore_center).norm() < ignore_radius + half_diag) continue;
    // A voxel blocks when any part of it may be within the clearance: centre distance minus
    // its half-diagonal (conservative for the jaw).
    if (distanceToSegment(c, a, b) - half_diag < clearance) return false;
  }
  return true;
}

void RigOccupancy::save(const std::string& path) const {
  if (!impl_->tree.writeBinary(path)) throw std::runtime_error("cannot write octomap '" + path + "'");
}

void RigOccupancy::load(const std::string& path) {
  if (!impl_->tree.readBinary(path)) throw std::runtime_error("cannot read octomap '" + path + "'");
  params_.resolution = impl_->tree.getResolution();
}

}  // namespace dronebee::estimation
