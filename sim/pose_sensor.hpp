#pragma once
// SLAM-like pose sensor: a stand-in for stereo visual SLAM until the real one exists (the EKF work
// plugs into it). It never looks at images. At a camera rate it captures the true body pose, adds
// centimetre white noise and a slow position random-walk drift, and delivers the result after a
// random 30-80 ms latency (in capture order, as a SLAM thread would). Now and then tracking is lost
// for a while and nothing is delivered. Stamps are capture times.
#include <cstdint>
#include <deque>
#include <vector>

#include "description/sensor_params.hpp"
#include "services/geometry.hpp"
#include "sim/random.hpp"

namespace dronebee::sim {

class SlamLikePoseSensor {
 public:
  SlamLikePoseSensor(const description::PoseSensorParams& params, std::uint64_t seed);

  /// Captures the true pose at `stamp` (one call per capture time; see period()).
  void capture(bt::Nanoseconds stamp, const services::Pose& truth);
  /// Outputs whose delivery time is <= now, in order.
  std::vector<services::PoseStamped> deliver(bt::Nanoseconds now);
  bool inDropout() const { return dropout_until_ > last_capture_; }
  const Eigen::Vector3d& drift() const { return drift_; }

 private:
  struct Pending {
    bt::Nanoseconds deliver_at;
    services::PoseStamped pose;
  };
  description::PoseSensorParams p_;
  Rng rng_;
  std::deque<Pending> pending_;
  Eigen::Vector3d drift_ = Eigen::Vector3d::Zero();
  bt::Nanoseconds last_capture_ = -1;
  bt::Nanoseconds last_delivery_ = 0;
  bt::Nanoseconds dropout_until_ = -1;
};

}  // namespace dronebee::sim
