#include "sim/world.hpp"

#include <algorithm>
#include <cmath>

#include "sim/random.hpp"

namespace dronebee::sim {

namespace {
constexpr double kGravity = 9.80665;
}

OrientedBox boxAlong(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double width, double depth,
                     const Eigen::Vector3d& depth_dir, BoxMaterial material) {
  OrientedBox box;
  box.center = 0.5 * (a + b);
  const Eigen::Vector3d along = (b - a).normalized();
  Eigen::Vector3d n = (depth_dir - depth_dir.dot(along) * along);
  if (n.norm() < 1e-9) n = along.unitOrthogonal();
  n.normalize();
  box.axes.col(0) = along;
  box.axes.col(1) = n.cross(along);
  box.axes.col(2) = n;
  box.half = Eigen::Vector3d(0.5 * (b - a).norm(), 0.5 * width, 0.5 * depth);
  box.material = material;
  return box;
}

World::World(const WorldParams& params, std::uint64_t seed) : p_(params) {
  buildSkeleton();
  buildTrellis();
  placeApples(seed);
  placeLeaves(seed);
  for (Apple& a : apples_) a.visibility = estimateVisibility(a);
}

void World::buildSkeleton() {
  const RigParams& r = p_.rig;
  const double x0 = r.front_x + 0.03, x1 = r.front_x + r.depth;
  const double y0 = -0.5 * r.width, y1 = 0.5 * r.width;
  const double s = r.post_size;
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  for (double x : {x0, x1}) {
    for (double y : {y0, y1}) {
      boxes_.push_back(boxAlong({x, y, 0}, {x, y, r.height}, s, s, ex, BoxMaterial::kAluminium));
    }
    for (double z : {0.5 * s, r.height - 0.5 * s}) {
      boxes_.push_back(boxAlong({x, y0, z}, {x, y1, z}, s, s, ex, BoxMaterial::kAluminium));
    }
  }
  for (double y : {y0, y1}) {
    for (double z : {0.5 * s, r.height - 0.5 * s}) {
      boxes_.push_back(boxAlong({x0, y, z}, {x1, y, z}, s, s, Eigen::Vector3d::UnitY(), BoxMaterial::kAluminium));
    }
  }
}

void World::buildTrellis() {
  // Diagonal lattice of laths in two layers (+45 deg in front, -45 deg behind) over the trellis
  // rectangle, plus a frame of laths around it.
  const RigParams& r = p_.rig;
  const double y0 = -0.5 * r.width, y1 = 0.5 * r.width;
  const double z0 = r.trellis_bottom, z1 = r.height;
  const double t = r.batten_thickness, w = r.batten_width;
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  auto addLath = [&](Eigen::Vector3d a, Eigen::Vector3d b, double x) {
    a.x() = b.x() = x;
    boxes_.push_back(boxAlong(a, b, w, t, ex, BoxMaterial::kWood));
    battens_.push_back(Batten{a, b, 0.5 * t});
  };
  const double d = r.batten_spacing * std::sqrt(2.0);  // along y between parallel diagonals
  for (int layer = 0; layer < 2; ++layer) {
    const double sign = layer == 0 ? 1.0 : -1.0;
    const double x = r.front_x + (layer == 0 ? 0.5 * t : 1.5 * t);
    // Lines z - z0 = sign (y - c); clip each to the rectangle.
    for (double c = y0 - (z1 - z0); c <= y1 + (z1 - z0); c += d) {
      std::vector<Eigen::Vector3d> pts;
      auto zAt = [&](double y) { return z0 + sign * (y - c); };
      auto yAt = [&](double z) { return c + sign * (z - z0); };
      for (double y : {y0, y1}) {
        const double z = zAt(y);
        if (z >= z0 && z <= z1) pts.emplace_back(0, y, z);
      }
      for (double z : {z0, z1}) {
        const double y = yAt(z);
        if (y > y0 && y < y1) pts.emplace_back(0, y, z);
      }
      if (pts.size() >= 2 && (pts[0] - pts[1]).norm() > 0.05) addLath(pts[0], pts[1], x);
    }
  }
  const double xf = r.front_x + 2.5 * t;
  addLath({0, y0, z0}, {0, y1, z0}, xf);
  addLath({0, y0, z1 - 0.5 * w}, {0, y1, z1 - 0.5 * w}, xf);
  addLath({0, y0 + 0.5 * w, z0}, {0, y0 + 0.5 * w, z1}, xf);
  addLath({0, y1 - 0.5 * w, z0}, {0, y1 - 0.5 * w, z1}, xf);
}

void World::placeApples(std::uint64_t seed) {
  Rng rng(seed, "world.apples");
  const AppleLayoutParams& a = p_.apples;
  const RigParams& r = p_.rig;
  const double ry0 = -0.5 * r.region_width, ry1 = 0.5 * r.region_width;
  const double rz0 = r.region_bottom, rz1 = r.region_bottom + r.region_height;
  for (int i = 0; i < a.count; ++i) {
    Apple apple;
    apple.id = i;
    bool placed = false;
    for (int attempt = 0; attempt < 2000 && !placed; ++attempt) {
      apple.radius = rng.uniform(a.radius_min, a.radius_max);
      const double m = apple.radius + 0.005;
      const double y = rng.uniform(ry0 + m, ry1 - m);
      const double z = rng.uniform(rz0 + m, rz1 - m);
      // Edge band: the outer 20 % of the region on any side.
      const double band_y = 0.2 * 0.5 * r.region_width, band_z = 0.2 * 0.5 * r.region_height;
      const bool in_band = y < ry0 + m + band_y || y > ry1 - m - band_y || z < rz0 + m + band_z || z > rz1 - m - band_z;
      const double bias_draw = rng.uniform(0.0, 1.0);
      if (bias_draw < a.edge_bias && !in_band) continue;
      const Eigen::Vector3d c(r.front_x - a.standoff - apple.radius, y, z);
      placed = true;
      for (const Apple& o : apples_) {
        if ((o.rest_center - c).norm() < o.radius + apple.radius + a.min_separation) placed = false;
      }
      if (placed) apple.rest_center = c;
    }
    if (!placed) break;  // region is full: fewer apples than asked (the count is an upper bound)
    apple.mass = rng.uniform(a.mass_min, a.mass_max);
    apple.stem_top = apple.rest_center + Eigen::Vector3d(0, 0, apple.radius + a.stem_length);
    // Red to yellow-red skin, varied per apple.
    const float g = static_cast<float>(rng.uniform(0.03, 0.25));
    apple.color = Eigen::Vector3f(static_cast<float>(rng.uniform(0.55, 0.8)), g, 0.04f);
    apple.center = apple.rest_center;
    apples_.push_back(apple);
  }
}

void World::placeLeaves(std::uint64_t seed) {
  Rng rng(seed, "world.leaves");
  const RigParams& r = p_.rig;
  auto makeLeaf = [&](const Eigen::Vector3d& c, double tilt) {
    Leaf leaf;
    leaf.center = c;
    const double angle = rng.uniform(0.0, 2.0 * M_PI);
    // Leaf plane mostly facing the drone (-x), tilted randomly.
    const Eigen::Matrix3d tilt_rot = (Eigen::AngleAxisd(rng.uniform(-tilt, tilt), Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(rng.uniform(-tilt, tilt), Eigen::Vector3d::UnitZ()))
                                         .toRotationMatrix();
    leaf.u = tilt_rot * Eigen::Vector3d(0, std::cos(angle), std::sin(angle));
    leaf.v = tilt_rot * Eigen::Vector3d(0, -std::sin(angle), std::cos(angle));
    const double scale = rng.uniform(0.75, 1.25);
    leaf.half_length = 0.5 * r.leaf_length * scale;
    leaf.half_width = 0.5 * r.leaf_width * scale;
    const float shade = static_cast<float>(rng.uniform(0.6, 1.1));
    leaf.color =
        Eigen::Vector3f(0.16f, 0.42f, 0.10f) * shade +
        Eigen::Vector3f(static_cast<float>(rng.uniform(0.0, 0.08)), static_cast<float>(rng.uniform(0.0, 0.1)), 0.0f);
    return leaf;
  };
  for (int i = 0; i < r.leaf_count; ++i) {
    const Eigen::Vector3d c(r.front_x + rng.uniform(-0.02, 0.03), rng.uniform(-0.5 * r.width, 0.5 * r.width),
                            rng.uniform(r.trellis_bottom, r.height));
    Leaf leaf = makeLeaf(c, 0.7);
    // Keep apples clear of the general foliage; occluders are added on purpose below.
    bool clear = true;
    for (const Apple& a : apples_) {
      if ((a.rest_center - c).norm() < a.radius + leaf.half_length) clear = false;
    }
    if (clear) leaves_.push_back(leaf);
  }
  for (const Apple& a : apples_) {
    if (!rng.chance(p_.apples.occluded_fraction)) continue;
    const int n = rng.integer(1, 3);
    for (int k = 0; k < n; ++k) {
      const double ang = rng.uniform(0.0, 2.0 * M_PI);
      const double off = rng.uniform(0.3, 1.0) * a.radius;
      const Eigen::Vector3d c = a.rest_center + Eigen::Vector3d(-a.radius - rng.uniform(0.01, 0.03),
                                                                off * std::cos(ang), off * std::sin(ang));
      leaves_.push_back(makeLeaf(c, 0.4));
    }
  }
}

double World::estimateVisibility(const Apple& apple) const {
  // Orthographic rays along +x (the drone's viewing direction) over the apple's disc.
  int hit = 0, total = 0;
  constexpr int kGrid = 15;
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double dy = (2.0 * (i + 0.5) / kGrid - 1.0) * apple.radius;
      const double dz = (2.0 * (j + 0.5) / kGrid - 1.0) * apple.radius;
      if (dy * dy + dz * dz > apple.radius * apple.radius) continue;
      ++total;
      const double x_surface = apple.rest_center.x() - std::sqrt(apple.radius * apple.radius - dy * dy - dz * dz);
      const Eigen::Vector3d origin(x_surface, apple.rest_center.y() + dy, apple.rest_center.z() + dz);
      for (const Leaf& leaf : leaves_) {
        // Ray towards the viewer: P(s) = origin - s e_x, s > 0; plane n . (P - c) = 0.
        const Eigen::Vector3d n = leaf.u.cross(leaf.v);
        if (std::abs(n.x()) < 1e-6) continue;
        const double dist = n.dot(origin - leaf.center) / n.x();
        if (dist <= 0) continue;
        const Eigen::Vector3d q = origin - Eigen::Vector3d(dist, 0, 0) - leaf.center;
        const double a = q.dot(leaf.u) / leaf.half_length, b = q.dot(leaf.v) / leaf.half_width;
        if (a * a + b * b <= 1.0) {
          ++hit;
          break;
        }
      }
    }
  }
  return total > 0 ? 1.0 - static_cast<double>(hit) / total : 1.0;
}

double World::distanceToTrellis(const Eigen::Vector3d& p) const {
  const RigParams& r = p_.rig;
  const double y = std::clamp(p.y(), -0.5 * r.width, 0.5 * r.width);
  const double z = std::clamp(p.z(), r.trellis_bottom, r.height);
  return (p - Eigen::Vector3d(r.front_x, y, z)).norm();
}

OrientedBox World::stemBox(const Apple& apple) const {
  if (apple.on_stick) {
    const Eigen::Vector3d bottom = apple.center - Eigen::Vector3d(0, 0, apple.radius * 0.9);
    return boxAlong(bottom, bottom - Eigen::Vector3d(0, 0, apple.stick_length), 0.008, 0.008, Eigen::Vector3d::UnitX(),
                    BoxMaterial::kStem);
  }
  const Eigen::Vector3d top = apple.center + Eigen::Vector3d(0, 0, apple.radius * 0.9);
  return boxAlong(top, apple.stem_top, 0.004, 0.004, Eigen::Vector3d::UnitX(), BoxMaterial::kStem);
}

int World::addAppleOnStick(Apple apple) {
  apple.id = static_cast<int>(apples_.size());
  apple.on_stick = true;
  apple.rest_center = apple.center;
  apple.stem_top = apple.center;  // no stem: a grasp's pull is measured from the rest position
  apple.velocity = Eigen::Vector3d::Zero();
  apple.visibility = 1.0;  // no leaves are placed in front of it
  apple.status = services::AppleStatus::kOnStem;
  apples_.push_back(apple);
  return apple.id;
}

void World::stepSway(double dt, const std::vector<Eigen::Vector3d>& wash_forces) {
  const AppleLayoutParams& a = p_.apples;
  for (std::size_t i = 0; i < apples_.size(); ++i) {
    Apple& apple = apples_[i];
    if (apple.status != services::AppleStatus::kOnStem || apple.on_stick) continue;
    // Pendulum about the stem top (small angles) in the horizontal plane.
    const double length = (apple.stem_top - apple.rest_center).norm();
    const double wn2 = kGravity / length;
    const double c = 2.0 * a.stem_damping_ratio * std::sqrt(wn2);
    Eigen::Vector3d x = apple.center - apple.rest_center;
    x.z() = 0;
    Eigen::Vector3d f = i < wash_forces.size() ? wash_forces[i] : Eigen::Vector3d::Zero();
    f.z() = 0;
    const Eigen::Vector3d acc = -wn2 * x - c * apple.velocity + f / apple.mass;
    // Semi-implicit Euler (stable for wn dt << 1; wn ~ 11 rad/s at 1 kHz).
    apple.velocity += dt * acc;
    apple.velocity.z() = 0;
    apple.center += dt * apple.velocity;
  }
}

}  // namespace dronebee::sim
