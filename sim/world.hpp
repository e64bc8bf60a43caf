#pragma once
// The harvesting world built from WorldParams and a seed: room, rig skeleton, diagonal trellis
// lattice, artificial leaves, and apples on stems. Geometry only (plus the apples' sway state);
// the renderer and the grasp logic both read it.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "services/ground_truth.hpp"
#include "sim/world_params.hpp"

namespace dronebee::sim {

enum class BoxMaterial { kAluminium, kWood, kStem };

/// An oriented box: centre, orthonormal axes (columns) and half extents along them.
struct OrientedBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  BoxMaterial material = BoxMaterial::kWood;
};

/// A trellis batten as the grasp logic sees it: a segment with a half thickness.
struct Batten {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double half_thickness = 0.0;
};

/// A flat elliptical leaf: centre, unit axes along its length (u) and width (v), half sizes.
struct Leaf {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  double half_length = 0.04;
  double half_width = 0.02;
  Eigen::Vector3f color = Eigen::Vector3f(0.2f, 0.5f, 0.15f);  // linear RGB 0..1
};

struct Apple {
  int id = 0;
  double radius = 0.04;
  double mass = 0.3;
  Eigen::Vector3d rest_center = Eigen::Vector3d::Zero();  // hanging still
  Eigen::Vector3d stem_top = Eigen::Vector3d::Zero();     // where the stem meets the branch
  Eigen::Vector3f color = Eigen::Vector3f(0.7f, 0.08f, 0.05f);
  double visibility = 1.0;
  services::AppleStatus status = services::AppleStatus::kOnStem;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // now (sway, held or fallen)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  /// Held on a stick from below (World::addAppleOnStick) instead of hanging on a stem: it does
  /// not sway, and whoever holds the stick sets `center` and `velocity` (Simulator, StickMotion).
  bool on_stick = false;
  double stick_length = 0.0;  // m, from the apple's bottom downwards
};

class World {
 public:
  World(const WorldParams& params, std::uint64_t seed);

  const WorldParams& params() const { return p_; }
  const std::vector<OrientedBox>& boxes() const { return boxes_; }  // skeleton + trellis wood
  const std::vector<Batten>& battens() const { return battens_; }
  const std::vector<Leaf>& leaves() const { return leaves_; }
  std::vector<Apple>& apples() { return apples_; }
  const std::vector<Apple>& apples() const { return apples_; }
  /// Distance (m) from a point to the trellis rectangle.
  double distanceToTrellis(const Eigen::Vector3d& p) const;
  /// The stem of an apple now, as a box (from the apple's top to the branch); for an apple on a
  /// stick, the stick (from the apple's bottom down, `stick_length` long).
  OrientedBox stemBox(const Apple& apple) const;
  /// Adds an apple held on a stick at `center` (its rest position; id, rest_center, center,
  /// stem_top and visibility 1 are set here) and returns its id. Stick apples do not sway.
  int addAppleOnStick(Apple apple);
  /// Advances the apples' sway (damped pendulum, m x'' = -k_eff x - c x' + F) by dt.
  void stepSway(double dt, const std::vector<Eigen::Vector3d>& wash_forces);

 private:
  void buildSkeleton();
  void buildTrellis();
  void placeApples(std::uint64_t seed);
  void placeLeaves(std::uint64_t seed);
  double estimateVisibility(const Apple& apple) const;

  WorldParams p_;
  std::vector<OrientedBox> boxes_;
  std::vector<Batten> battens_;
  std::vector<Leaf> leaves_;
  std::vector<Apple> apples_;
};

/// Box from the segment a-b with a square cross-section of side `width` (and `depth` along `n`).
OrientedBox boxAlong(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double width, double depth,
                     const Eigen::Vector3d& depth_dir, BoxMaterial material);

}  // namespace dronebee::sim
