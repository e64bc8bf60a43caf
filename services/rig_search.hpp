#pragma once
// The search of the rig: which part of the harvesting region the camera has looked at, and where
// to look from next. The region comes from the mission (the tree's own parameters), never from
// the simulator's world, so the same search runs on the simulator and on the drone.
#include <optional>
#include <string>

#include "services/geometry.hpp"

namespace dronebee::services {

/// The harvesting region as the mission gives it: the rig's front face, a rectangle in the
/// vertical plane x = face_x (world), observed from x < face_x looking along +x.
struct RigRegion {
  double face_x = 1.8;  // m
  double y_min = -1.1, y_max = 1.1;
  double z_min = 0.8, z_max = 1.5;
};

struct SearchParams {
  double standoff = 1.8;        // m, viewpoints at face_x - standoff (vehicle position)
  double altitude_min = 0.8;    // m, lowest viewpoint
  double altitude_max = 1.4;    // m, highest viewpoint
  double coverage_goal = 0.95;  // fraction of the region to have seen before the search ends
  int max_views = 8;            // observation poses in all, the first (where the search began) included
};

/// A viewpoint: where the vehicle hovers to look at the rig.
struct Viewpoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  double yaw = 0.0;                                    // rad
};

struct SearchStatus {
  bool started = false;   // a search was asked for (the tree configured one)
  double coverage = 0.0;  // fraction of the region seen so far
  double coverage_goal = 0.0;
  int views = 0;  // observation poses looked from
  int max_views = 0;
  /// Why the search ended, empty while it goes on: "covered", "view limit", "nothing more to see".
  std::string ended;
  bool complete() const { return started && !ended.empty(); }
};

class RigSearch {
 public:
  virtual ~RigSearch() = default;
  /// Starts a search of `region` (a second call with the same region and parameters keeps the
  /// progress; a different one starts over).
  virtual void configure(const RigRegion& region, const SearchParams& params) = 0;
  /// Marks what the camera sees with the vehicle at `vehicle` as looked at; counts one view.
  virtual void observeFrom(const Pose& vehicle) = 0;
  /// The next viewpoint, or none when the search has ended (status().ended says why).
  virtual std::optional<Viewpoint> nextViewpoint(const Pose& from) = 0;
  virtual SearchStatus status() const = 0;
};

}  // namespace dronebee::services
