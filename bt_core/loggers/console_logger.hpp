#pragma once
// Prints transitions as they happen: "[  12.340 s] tick 617  Harvest/.../VisualServo  RUNNING -> SUCCESS".
// Guards that a reactive parent re-checks every tick are printed only when their result changes.
#include <ostream>
#include <unordered_map>

#include "bt_core/observer.hpp"

namespace dronebee::bt {

class ConsoleLogger final : public TreeObserver {
 public:
  explicit ConsoleLogger(std::ostream& out, bool show_idle = false) : out_(out), show_idle_(show_idle) {}
  void onStatusChange(const StatusChange& change) override;

 private:
  std::ostream& out_;
  bool show_idle_;
  std::unordered_map<std::uint16_t, NodeStatus> last_result_;
};

}  // namespace dronebee::bt
