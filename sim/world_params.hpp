#pragma once
// Parameters of the harvesting world: room, the paper's rig (skeleton, trellis, leaves), the apple
// layout (placed by seed), take-off and delivery spots, wind and turbulence, scheduled disturbances.
// Loaded from configs/worlds/*.yaml.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/disturbances.hpp"

namespace dronebee::sim {

struct RoomParams {
  double x_min = -3.0, x_max = 5.0;  // m, walls (world ENU, origin at take-off)
  double y_min = -4.0, y_max = 4.0;
  double height = 3.0;
};

struct RigParams {
  double front_x = 1.8;             // m, distance from take-off to the trellis plane (paper: 1.8 m)
  double width = 2.6;               // m, skeleton width (y)
  double depth = 0.5;               // m, skeleton depth (x)
  double height = 1.5;              // m, skeleton height (paper: 1.50 m)
  double post_size = 0.04;          // m, square posts of the skeleton
  double trellis_bottom = 0.30;     // m, lowest trellis batten
  double batten_width = 0.025;      // m
  double batten_thickness = 0.012;  // m
  double batten_spacing = 0.20;     // m, diagonal lattice pitch
  int leaf_count = 700;
  double leaf_length = 0.09;  // m
  double leaf_width = 0.045;  // m
  // Harvesting region (paper: starts 0.80 m up, 2.20 m x 0.70 m), centred on the rig in y.
  double region_bottom = 0.80;
  double region_width = 2.20;
  double region_height = 0.70;
};

struct AppleLayoutParams {
  int count = 12;
  double radius_min = 0.03;  // m (paper: 3-6 cm)
  double radius_max = 0.06;
  double mass_min = 0.25;  // kg (paper: about 300 g)
  double mass_max = 0.35;
  double min_separation = 0.03;    // m, surface to surface
  double edge_bias = 0.0;          // 0 = uniform in the region; 1 = all in the outer 20 % band
  double occluded_fraction = 0.3;  // share of apples that get leaves in front of them
  double stem_length = 0.05;       // m
  double stem_stiffness = 200;     // N/m, stem + branch at the apple
  double stem_damping_ratio = 0.08;
  double detach_force = 8.0;  // N
  double standoff = 0.015;    // m, gap between apple surface and trellis plane
};

struct TurbulenceParams {
  Eigen::Vector3d mean_wind = Eigen::Vector3d::Zero();      // m/s, world
  Eigen::Vector3d sigma = Eigen::Vector3d(0.2, 0.2, 0.1);   // m/s, RMS gust (u, v, w)
  Eigen::Vector3d length_scale = Eigen::Vector3d(2, 2, 1);  // m
  double min_airspeed = 0.5;                                // m/s, advection speed floor for the Dryden time constants
  double near_trellis_gain = 2.5;                           // turbulence sigma multiplier at the trellis
  double near_trellis_decay = 0.6;                          // m, e-folding distance of that increase
  bool enabled = true;
};

struct RotorWashParams {
  double induced_velocity = 6.0;  // m/s at the rotor disc in hover
  double radius = 1.2;            // m, beyond this the wash is neglected
  double drag_coeff = 0.5;        // Cd of an apple in the wash
  double fluctuation = 0.4;       // relative random fluctuation of the wash force
};

struct WorldParams {
  std::string source;
  std::string name;
  RoomParams room;
  RigParams rig;
  AppleLayoutParams apples;
  Eigen::Vector3d takeoff = Eigen::Vector3d::Zero();       // m, world
  double takeoff_yaw = 0.0;                                // rad
  Eigen::Vector3d delivery = Eigen::Vector3d(0, -1.5, 0);  // m, world, basket on the floor
  double delivery_radius = 0.4;                            // m
  TurbulenceParams turbulence;
  RotorWashParams wash;
  std::vector<ForcePulse> pulses;  // scheduled force disturbances
};

}  // namespace dronebee::sim
