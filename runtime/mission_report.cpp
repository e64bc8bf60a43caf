#include "runtime/mission_report.hpp"

#include <cstdio>
#include <sstream>

#include "actions/timed_action.hpp"
#include "bt_core/loggers/jsonl_trace_logger.hpp"

namespace dronebee::runtime {

using bt::NodeStatus;

void MissionEventLog::onStatusChange(const bt::StatusChange& c) {
  const std::string& id = c.node.registrationId();
  const double t = bt::toSeconds(c.stamp);
  if (c.node.children().empty() && c.current == NodeStatus::RUNNING) active_leaf_ = c.node.path();
  if (id == "TakeOff" && c.current == NodeStatus::RUNNING && takeoff_start_ < 0) takeoff_start_ = t;
  if (id == "Land" && c.current == NodeStatus::SUCCESS) touchdown_ = t;
  if (id == "SelectTarget" && c.current == NodeStatus::SUCCESS) {
    AttemptRecord a;
    a.start_s = t;
    if (auto target = c.node.getInput<int>("target")) a.target = *target;  // reads the output entry
    attempts_.push_back(a);
    in_attempt_ = true;
    grasp_kind_ = "none";
    grasp_apple_ = -1;
    return;
  }
  if (!in_attempt_ || attempts_.empty()) return;
  AttemptRecord& a = attempts_.back();
  if (id == "Grasp" && isCompleted(c.current)) grasp_finished_ = true;  // the runtime adds the truth
  if (id == "MarkTarget" && c.current == NodeStatus::SUCCESS) {
    const auto state = c.node.getInput<std::string>("state");
    if (state && *state == "delivered") a.delivered = true;
    if (auto target = c.node.getInput<int>("target")) a.target = *target;
    a.end_s = t;
    in_attempt_ = false;
  }
  // The first leaf to fail inside an attempt explains it (the recovery branch runs after it).
  if (c.current == NodeStatus::FAILURE && c.node.children().empty() && a.failure.empty()) {
    a.failure = id + " failed";
    if (const auto* timed = dynamic_cast<const actions::TimedAction*>(&c.node))
      if (!timed->failureReason().empty()) a.failure += ": " + timed->failureReason();
    if (id == "IsGrasped" || id == "Grasp") a.failure += " (jaw: " + grasp_kind_ + ")";
  }
}

void MissionReport::print(std::ostream& out) const {
  char buf[256];
  out << "\n== Harvest summary ==\n";
  std::snprintf(buf, sizeof buf, "outcome           %s (tree %s) after %.1f s simulated, %.1f s wall (%.1fx real time)\n",
                outcome.c_str(), tree_status.c_str(), sim_time_s, wall_time_s,
                wall_time_s > 0 ? sim_time_s / wall_time_s : 0.0);
  out << buf;
  std::snprintf(buf, sizeof buf, "fruit             %d in the rig, %d detected, %d attempted\n", apples_in_world,
                fruit_detected, attempted);
  out << buf;
  std::snprintf(buf, sizeof buf, "grasps            %d full, %d partial, %d on trellis\n", grasped_full,
                grasped_partial, grasped_trellis);
  out << buf;
  std::snprintf(buf, sizeof buf, "delivered         %d   dropped %d\n", delivered, dropped);
  out << buf;
  std::snprintf(buf, sizeof buf, "time per fruit    %.1f s (target selection to delivery, mean)\n", time_per_fruit_s);
  out << buf;
  std::snprintf(buf, sizeof buf, "flight            %.1f s, %.2f Wh, battery %.0f %% -> %.0f %%\n", flight_time_s,
                energy_wh, 100 * battery_start, 100 * battery_end);
  out << buf;
  for (const auto& n : notes) out << "  note: " << n << "\n";
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    const auto& a = attempts[i];
    std::snprintf(buf, sizeof buf, "  attempt %zu: target %d, apple %d, %.1f-%.1f s, grasp %s, %s%s%s\n", i + 1, a.target,
                  a.apple, a.start_s, a.end_s, a.grasp.empty() ? "-" : a.grasp.c_str(),
                  a.delivered ? "delivered" : (a.failure.empty() ? "not delivered" : a.failure.c_str()),
                  a.miss.empty() ? "" : "; ", a.miss.c_str());
    out << buf;
  }
}

std::string MissionReport::toJson() const {
  std::ostringstream j;
  j << "{\"outcome\":" << bt::jsonQuote(outcome) << ",\"tree_status\":" << bt::jsonQuote(tree_status)
    << ",\"sim_time_s\":" << sim_time_s << ",\"wall_time_s\":" << wall_time_s << ",\"flight_time_s\":" << flight_time_s
    << ",\"energy_wh\":" << energy_wh << ",\"battery_start\":" << battery_start << ",\"battery_end\":" << battery_end
    << ",\"apples_in_world\":" << apples_in_world << ",\"fruit_detected\":" << fruit_detected
    << ",\"attempted\":" << attempted << ",\"grasped_full\":" << grasped_full << ",\"grasped_partial\":" << grasped_partial
    << ",\"grasped_trellis\":" << grasped_trellis << ",\"delivered\":" << delivered << ",\"dropped\":" << dropped
    << ",\"time_per_fruit_s\":" << time_per_fruit_s << ",\"ticks\":" << ticks << ",\"notes\":[";
  for (std::size_t i = 0; i < notes.size(); ++i) j << (i ? "," : "") << bt::jsonQuote(notes[i]);
  j << "],\"attempts\":[";
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    const auto& a = attempts[i];
    j << (i ? "," : "") << "{\"target\":" << a.target << ",\"apple\":" << a.apple << ",\"start_s\":" << a.start_s
      << ",\"end_s\":" << a.end_s << ",\"grasp\":" << bt::jsonQuote(a.grasp) << ",\"delivered\":" << (a.delivered ? "true" : "false")
      << ",\"failure\":" << bt::jsonQuote(a.failure) << ",\"miss\":" << bt::jsonQuote(a.miss) << "}";
  }
  j << "]}";
  return j.str();
}

}  // namespace dronebee::runtime
