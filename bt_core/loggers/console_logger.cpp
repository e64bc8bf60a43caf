#include "bt_core/loggers/console_logger.hpp"

#include <cstdio>

#include "bt_core/tree_node.hpp"

namespace dronebee::bt {

void ConsoleLogger::onStatusChange(const StatusChange& c) {
  // Resets to IDLE after completion are noise for a reader; show them on request.
  if (!show_idle_ && c.current == NodeStatus::IDLE) return;
  if (!show_idle_ && c.previous == NodeStatus::IDLE) {
    auto [it, fresh] = last_result_.try_emplace(c.node.uid(), c.current);
    if (!fresh && it->second == c.current && isCompleted(c.current)) return;
    it->second = c.current;
  } else if (!show_idle_) {
    last_result_[c.node.uid()] = c.current;
  }
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "[%9.3f s]", toSeconds(c.stamp));
  out_ << stamp << " tick " << c.tick << "  " << c.node.path() << "  " << toString(c.previous) << " -> "
       << toString(c.current) << "\n";
}

}  // namespace dronebee::bt
