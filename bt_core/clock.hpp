#pragma once
// The one source of time for the whole stack. Everything that needs "now" is handed a Clock;
// nothing reads the wall clock behind its back, so a mission run on a SimClock is reproducible
// tick for tick.
#include <cstdint>
#include <stdexcept>

namespace dronebee::bt {

/// Monotonic time in integer nanoseconds (since an arbitrary, clock-specific epoch).
using Nanoseconds = std::int64_t;

constexpr Nanoseconds kNanosPerSecond = 1'000'000'000;
constexpr Nanoseconds kNanosPerMilli = 1'000'000;

constexpr Nanoseconds fromSeconds(double seconds) {
  return static_cast<Nanoseconds>(seconds * 1e9 + (seconds >= 0 ? 0.5 : -0.5));
}
constexpr Nanoseconds fromMillis(double millis) {
  return fromSeconds(millis * 1e-3);
}
constexpr double toSeconds(Nanoseconds ns) {
  return static_cast<double>(ns) * 1e-9;
}

class Clock {
 public:
  virtual ~Clock() = default;
  virtual Nanoseconds now() const = 0;
};

/// A clock that only moves when told to: the simulator, the tests and `tree run` drive it.
class SimClock final : public Clock {
 public:
  explicit SimClock(Nanoseconds start = 0) : now_(start) {}
  Nanoseconds now() const override { return now_; }
  void advance(Nanoseconds dt) {
    if (dt < 0) throw std::invalid_argument("SimClock::advance: negative step");
    now_ += dt;
  }
  void set(Nanoseconds t) {
    if (t < now_) throw std::invalid_argument("SimClock::set: time may not go backwards");
    now_ = t;
  }

 private:
  Nanoseconds now_;
};

/// The host's monotonic clock, for `--realtime` runs and the drone. Never used by tests.
class SteadyClock final : public Clock {
 public:
  Nanoseconds now() const override;
};

}  // namespace dronebee::bt
