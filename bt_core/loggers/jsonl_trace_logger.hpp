#pragma once
// One JSON object per status change, one per line (JSON Lines):
// {"t":1.25,"t_ns":1250000000,"tick":63,"uid":7,"path":"Harvest/Approach","id":"VisualServo",
//  "prev":"RUNNING","status":"SUCCESS"}
// The stream is flushed at the end of every tick, so a killed run keeps all complete ticks.
#include <ostream>
#include <string>

#include "bt_core/observer.hpp"

namespace dronebee::bt {

class JsonlTraceLogger final : public TreeObserver {
 public:
  explicit JsonlTraceLogger(std::ostream& out) : out_(out) {}
  void onStatusChange(const StatusChange& change) override;
  void onTickEnd(std::uint64_t tick, Nanoseconds stamp, NodeStatus root) override;
  std::size_t linesWritten() const { return lines_; }

 private:
  std::ostream& out_;
  std::size_t lines_ = 0;
};

/// JSON string literal with escapes.
std::string jsonQuote(const std::string& s);

}  // namespace dronebee::bt
