#pragma once
// Sample times of a periodic sensor: stamp_k = start + round(k * 1e9 / rate), k = 1, 2, ...
// Integer nanoseconds computed from k (not accumulated), so rates like 30 Hz never drift.
#include <cmath>

#include "bt_core/clock.hpp"

namespace dronebee::sim {

class SensorClock {
 public:
  SensorClock(bt::Nanoseconds start, double rate_hz) : start_(start), rate_hz_(rate_hz) {}
  bt::Nanoseconds next() const {
    return start_ + static_cast<bt::Nanoseconds>(std::llround(static_cast<double>(k_) * 1e9 / rate_hz_));
  }
  void advance() { ++k_; }
  double period() const { return 1.0 / rate_hz_; }

 private:
  bt::Nanoseconds start_;
  double rate_hz_;
  long long k_ = 1;
};

}  // namespace dronebee::sim
