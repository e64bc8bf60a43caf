#pragma once
// External force disturbances: pulses of a given shape, size, direction and time (the paper pushes
// the vehicle with 15 N), applied at the vehicle's centre of mass.
#include <vector>

#include <Eigen/Core>

#include "bt_core/clock.hpp"

namespace dronebee::sim {

enum class PulseShape {
  kRectangle,  // full magnitude for the whole duration
  kHalfSine,   // magnitude * sin(pi t / duration)
  kTriangle,   // linear up to the midpoint and back down
};

struct ForcePulse {
  bt::Nanoseconds start = 0;                             // sim time of onset
  double duration = 0.5;                                 // s
  double magnitude = 15.0;                               // N, peak
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // world, normalised on use
  PulseShape shape = PulseShape::kRectangle;
};

/// Force (world, N) of one pulse at sim time t; zero outside [start, start + duration).
Eigen::Vector3d pulseForce(const ForcePulse& pulse, bt::Nanoseconds t);

/// The pulses scheduled in a run; their forces add up.
class PulseSchedule {
 public:
  void add(const ForcePulse& pulse) { pulses_.push_back(pulse); }
  Eigen::Vector3d force(bt::Nanoseconds t) const;
  const std::vector<ForcePulse>& pulses() const { return pulses_; }

 private:
  std::vector<ForcePulse> pulses_;
};

}  // namespace dronebee::sim
