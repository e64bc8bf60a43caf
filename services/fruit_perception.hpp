#pragma once
// The perception pipeline as the leaves see it. The runtime runs detector -> depth centroid ->
// instance map on every RGB-D frame while mapping is on; for visual servoing it also tracks one
// apple and reports its 3-D position, falling back on the instance map's fused estimate while
// the colour track is lost (the paper's remedy for noisy depth and lost tracks).
#include <Eigen/Core>

#include "bt_core/clock.hpp"

namespace dronebee::services {

struct PerceptionStatus {
  bt::Nanoseconds last_frame = -1;  // stamp of the last processed frame, -1 if none yet
  long frames = 0;                  // frames processed since mapping was switched on
  int detections_last_frame = 0;
};

enum class TargetSource { kNone, kTrack, kMap };

struct TargetEstimate {
  bt::Nanoseconds stamp = -1;
  TargetSource source = TargetSource::kNone;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world, apple centre
  double radius = 0.0;                                 // m
  int frames_lost = 0;                                 // consecutive frames without the colour track
};

class FruitPerception {
 public:
  virtual ~FruitPerception() = default;
  /// Feed detections into the instance map on every frame (on), or stop (off).
  virtual void setMapping(bool on) = 0;
  virtual void setMinConfidence(double confidence) = 0;
  virtual PerceptionStatus status() const = 0;
  /// Starts following instance `id` of the map; false if the map has no such apple.
  virtual bool track(int id) = 0;
  virtual void stopTracking() = 0;
  /// The tracked apple now: from this frame's track, else the map, else none.
  virtual TargetEstimate target() const = 0;
};

inline const char* toString(TargetSource s) {
  switch (s) {
    case TargetSource::kNone:
      return "none";
    case TargetSource::kTrack:
      return "track";
    case TargetSource::kMap:
      return "map";
  }
  return "?";
}

}  // namespace dronebee::services
