#include "bt_core/clock.hpp"

#include <chrono>

namespace dronebee::bt {

Nanoseconds SteadyClock::now() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace dronebee::bt
