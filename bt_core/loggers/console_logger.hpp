#pragma once
// Prints transitions as they happen: "[  12.340 s] #37 Harvest/Approach/VisualServo RUNNING -> SUCCESS".
#include <ostream>

#include "bt_core/observer.hpp"

namespace dronebee::bt {

class ConsoleLogger final : public TreeObserver {
 public:
  explicit ConsoleLogger(std::ostream& out, bool show_idle = false) : out_(out), show_idle_(show_idle) {}
  void onStatusChange(const StatusChange& change) override;

 private:
  std::ostream& out_;
  bool show_idle_;
};

}  // namespace dronebee::bt
