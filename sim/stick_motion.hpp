#pragma once
// An apple held on a stick and moved by hand, scripted: the offset of the apple from where the
// stick holds it at rest, per world axis, as a sinusoid or a square wave ("steps") with one period
// and its own amplitude per axis. For the visual-servoing experiment (the paper moves an apple on
// a stick in x, y and z in front of the hovering vehicle); no stem, no sway.
#include <Eigen/Core>

#include "bt_core/clock.hpp"

namespace dronebee::sim {

enum class StickShape {
  kSine,   // amplitude * sin(2 pi (t - start) / period)
  kSteps,  // +amplitude for the first half of each period, -amplitude for the second
};

struct StickMotion {
  StickShape shape = StickShape::kSine;
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();  // m, world x, y, z
  double period = 10.0;                                 // s
  bt::Nanoseconds start = 0;                            // sim time the motion begins
  int cycles = 0;                                       // periods to move, then rest; 0 = forever

  /// Offset (m, world) from the rest position at sim time t; zero before `start` and after the
  /// last cycle (a square wave jumps back to zero there).
  Eigen::Vector3d offset(bt::Nanoseconds t) const;
  /// d offset / dt (m/s); zero across the square wave's jumps (they are instantaneous).
  Eigen::Vector3d velocity(bt::Nanoseconds t) const;
};

}  // namespace dronebee::sim
