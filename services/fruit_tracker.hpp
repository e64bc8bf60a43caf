#pragma once
// The visual-servoing tracker contract: follow one chosen apple from frame to frame, say when it
// is lost, and pick it up again. VisualServo reads the instance map (fruit_map.hpp) while the
// track is lost, so a lost track never loses the target.
#include "services/fruit_detector.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::services {

enum class TrackStatus {
  kIdle,        // no target given yet (or reset)
  kTracking,    // target found in this frame
  kLost,        // not found in this frame; `box` holds the motion prediction
  kReacquired,  // found again in this frame after being lost
};

struct TrackResult {
  TrackStatus status = TrackStatus::kIdle;
  FruitDetection box;     // where the apple is (or is predicted to be, when lost)
  double similarity = 0;  // 0..1 appearance match with the target's model
  int frames_lost = 0;    // consecutive frames without the target
};

class FruitTracker {
 public:
  virtual ~FruitTracker() = default;
  /// Starts following the apple inside `target` in `rgb` (learns its appearance).
  virtual void start(const Image& rgb, const FruitDetection& target) = 0;
  /// One frame; frames must come in capture order.
  virtual TrackResult update(const Image& rgb) = 0;
  virtual void reset() = 0;
};

inline const char* toString(TrackStatus s) {
  switch (s) {
    case TrackStatus::kIdle:
      return "idle";
    case TrackStatus::kTracking:
      return "tracking";
    case TrackStatus::kLost:
      return "lost";
    case TrackStatus::kReacquired:
      return "reacquired";
  }
  return "?";
}

}  // namespace dronebee::services
