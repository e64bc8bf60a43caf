#pragma once
// The gripper contract: a linear actuator (10 cm stroke) that closes a three-finger jaw at the end
// of the 0.84 m arm. Commands are non-blocking; leaves poll the stroke feedback until it settles.
// A grasp is confirmed by the stroke: the jaw stops short of fully closed when it holds something.
#include "bt_core/clock.hpp"

namespace dronebee::services {

enum class GripState {
  kOpen,         // at (or near) the open end of the stroke
  kMoving,       // the stroke is still changing
  kHolding,      // settled short of closed: something is between the fingers
  kClosedEmpty,  // settled fully closed: nothing was caught
  kPartlyOpen,   // settled elsewhere (commanded to an intermediate stroke)
};

struct GripperStatus {
  bt::Nanoseconds stamp = 0;
  double stroke = 0.0;      // m, from feedback (0 = open)
  double target = 0.0;      // m, commanded
  double stroke_max = 0.1;  // m, fully closed
  GripState state = GripState::kOpen;
};

class Gripper {
 public:
  virtual ~Gripper() = default;
  virtual void open() = 0;
  virtual void close() = 0;
  /// Commands an intermediate stroke, m (clamped to [0, stroke_max]).
  virtual void setStroke(double stroke) = 0;
  virtual GripperStatus status() const = 0;
};

inline const char* toString(GripState s) {
  switch (s) {
    case GripState::kOpen:
      return "open";
    case GripState::kMoving:
      return "moving";
    case GripState::kHolding:
      return "holding";
    case GripState::kClosedEmpty:
      return "closed_empty";
    case GripState::kPartlyOpen:
      return "partly_open";
  }
  return "?";
}

}  // namespace dronebee::services
