#include "runtime/mission_report.hpp"

#include <cstdio>
#include <sstream>

#include "bt_core/loggers/jsonl_trace_logger.hpp"

namespace dronebee::runtime {

using bt::NodeStatus;

void MissionEventLog::onStatusChange(const bt::StatusChange& c) {
  const std::string& id = c.node.registrationId();
  const double t = bt::toSeconds(c.stamp);
  if (c.node.children().empty() && c.current == NodeStatus::RUNNING) active_leaf_ = c.node.path();
  if (id == "TakeOff" && c.current == NodeStatus::RUNNING && takeoff_start_ < 0) takeoff_start_ = t;
  if (id == "Land" && c.current == NodeStatus::SUCCESS) touchdown_ = t;
  if (id == "NextViewpoint" && c.current == NodeStatus::SUCCESS) viewpoint_chosen_ = t;
  if (id == "DetectFruit" && c.previous == NodeStatus::IDLE && viewpoint_chosen_ >= 0) {
    search_flight_ += t - viewpoint_chosen_;
    viewpoint_chosen_ = -1;
  }
  if (id == "SelectTarget" && c.current == NodeStatus::SUCCESS) {
    OnboardAttempt a;
    a.start_s = t;
    if (auto target = c.node.getInput<int>("target")) a.target = *target;  // reads the output entry
    attempts_.push_back(a);
    in_attempt_ = true;
    return;
  }
  if (!in_attempt_ || attempts_.empty()) return;
  OnboardAttempt& a = attempts_.back();
  if (id == "Grasp" && isCompleted(c.current)) {
    a.grasp_end_s = t;
    grasp_finished_ = true;
  }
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
    if (const std::string why = c.node.failureReason(); !why.empty()) a.failure += ": " + why;
  }
}

namespace {

bool inJaw(services::AppleStatus s) {
  return s == services::AppleStatus::kGripped || s == services::AppleStatus::kHarvested;
}

/// Map instances that stand for a real apple: each apple explains at most one instance.
int realFruit(const std::vector<Eigen::Vector3d>& instances, const std::vector<AppleState>& apples) {
  std::vector<bool> used(apples.size(), false);
  int real = 0;
  for (const auto& p : instances) {
    int best = -1;
    double best_d = kRealFruitGate;
    for (std::size_t i = 0; i < apples.size(); ++i) {
      const double d = (apples[i].center - p).norm();
      if (!used[i] && d <= best_d) {
        best = static_cast<int>(i);
        best_d = d;
      }
    }
    if (best >= 0) {
      used[static_cast<std::size_t>(best)] = true;
      ++real;
    }
  }
  return real;
}

}  // namespace

MissionReport assembleReport(const OnboardReport& onboard, const TruthReport* truth, double wall_time_s) {
  MissionReport r;
  r.outcome = truth && !truth->crash.empty() ? truth->crash : onboard.outcome;
  r.tree_status = onboard.tree_status;
  r.sim_time_s = onboard.sim_time_s;
  r.wall_time_s = wall_time_s;
  r.flight_time_s = onboard.flight_time_s;
  r.energy_wh = truth ? truth->energy_wh : onboard.energy_wh;
  r.battery_start = truth ? truth->battery_start : onboard.battery_start;
  r.battery_end = truth ? truth->battery_end : onboard.battery_end;
  r.has_truth = truth != nullptr;
  r.fruit_detected = static_cast<int>(onboard.fruit_positions.size());
  r.notes = onboard.notes;
  r.ticks = onboard.ticks;
  r.attempted = static_cast<int>(onboard.attempts.size());

  for (std::size_t i = 0; i < onboard.attempts.size(); ++i) {
    const OnboardAttempt& o = onboard.attempts[i];
    AttemptRecord a;
    a.target = o.target;
    a.start_s = o.start_s;
    a.end_s = o.end_s;
    a.tree_delivered = o.delivered;
    a.delivered = o.delivered;
    a.failure = o.failure;
    r.tree_delivered += o.delivered;
    if (truth) {
      a.delivered = false;
      for (const GraspTruth& g : truth->grasps) {
        if (g.t_s != o.grasp_end_s) continue;
        a.grasp = g.kind;
        a.apple = g.apple;
        a.miss = g.miss;
      }
      // Delivered when the apple in the jaw at the grasp reached the basket before the next
      // attempt began (a later attempt on the same apple is that attempt's delivery).
      const double until = i + 1 < onboard.attempts.size() ? onboard.attempts[i + 1].start_s : 1e300;
      if (a.apple >= 0 && static_cast<std::size_t>(a.apple) < truth->delivered_at_s.size()) {
        const double at = truth->delivered_at_s[static_cast<std::size_t>(a.apple)];
        a.delivered = at >= o.start_s && at < until;
      }
    }
    r.attempts.push_back(a);
  }

  double total = 0;
  int delivered_attempts = 0;
  for (const auto& a : r.attempts) {
    r.grasped_full += a.grasp == "full";
    r.grasped_partial += a.grasp == "partial";
    r.grasped_trellis += a.grasp == "trellis";
    if (a.delivered) {
      total += a.end_s - a.start_s;
      ++delivered_attempts;
    }
  }
  r.time_per_fruit_s = delivered_attempts ? total / delivered_attempts : 0.0;
  if (truth) {
    r.apples_in_world = static_cast<int>(truth->apples_end.size());
    for (const auto& a : truth->apples_end) {
      r.delivered += a.status == services::AppleStatus::kDelivered;
      r.dropped += a.status == services::AppleStatus::kDropped || inJaw(a.status);
    }
    r.fruit_detected_real = realFruit(onboard.fruit_positions, truth->apples_start);
    r.apples_left_seen = r.apples_left_unseen = 0;
    for (std::size_t i = 0; i < truth->apples_end.size() && i < truth->apples_start.size(); ++i) {
      if (truth->apples_end[i].status != services::AppleStatus::kOnStem) continue;
      const bool found = realFruit(onboard.fruit_positions, {truth->apples_start[i]}) > 0;
      ++(found ? r.apples_left_seen : r.apples_left_unseen);
    }
  } else {
    r.delivered = delivered_attempts;
    r.fruit_detected_real = r.fruit_detected;  // nothing to check against
  }
  r.search = onboard.search;
  r.search_flight_s = onboard.search_flight_s;
  if (r.searchUnfinished())
    r.rig = "not searched";
  else if (r.fruit_detected == 0)
    r.rig = "nothing found";
  else if (truth)
    r.rig = r.apples_left_unseen > 0 ? "apples left unseen" : (r.apples_left_seen > 0 ? "apples left" : "cleared");
  else
    r.rig = onboard.fruit_left > 0 ? "apples left" : "cleared";
  // Throughput: the flight (take-off to touch-down) shared by the fruit it delivered.
  r.mission_time_per_fruit_s = r.delivered ? r.flight_time_s / r.delivered : 0.0;
  return r;
}

void MissionReport::print(std::ostream& out) const {
  char buf[256];
  out << "\n== Harvest summary ==\n";
  std::snprintf(
      buf, sizeof buf, "outcome           %s (tree %s) after %.1f s simulated, %.1f s wall (%.1fx real time)\n",
      outcome.c_str(), tree_status.c_str(), sim_time_s, wall_time_s, wall_time_s > 0 ? sim_time_s / wall_time_s : 0.0);
  out << buf;
  if (has_truth)
    std::snprintf(buf, sizeof buf, "fruit             %d in the rig, %d detected (%d real), %d attempted\n",
                  apples_in_world, fruit_detected, fruit_detected_real, attempted);
  else
    std::snprintf(buf, sizeof buf, "fruit             %d detected, %d attempted (no ground truth)\n", fruit_detected,
                  attempted);
  out << buf;
  std::snprintf(buf, sizeof buf, "grasps            %d full, %d partial, %d on trellis\n", grasped_full,
                grasped_partial, grasped_trellis);
  out << buf;
  std::snprintf(buf, sizeof buf, "delivered         %d   dropped %d\n", delivered, dropped);
  out << buf;
  if (tree_delivered != delivered) {
    std::snprintf(buf, sizeof buf, "  (the tree believed %d delivered)\n", tree_delivered);
    out << buf;
  }
  std::snprintf(buf, sizeof buf, "time per fruit    %.1f s (target selection to delivery, mean)\n", time_per_fruit_s);
  out << buf;
  std::snprintf(buf, sizeof buf, "throughput        %.1f s of flight per delivered fruit\n", mission_time_per_fruit_s);
  out << buf;
  std::snprintf(buf, sizeof buf, "flight            %.1f s, %.2f Wh, battery %.0f %% -> %.0f %%\n", flight_time_s,
                energy_wh, 100 * battery_start, 100 * battery_end);
  out << buf;
  if (search.started) {
    std::snprintf(
        buf, sizeof buf,
        "search            %.0f %% of the region seen from %d view%s (goal %.0f %%), %s; %.1f s flying between views\n",
        100 * search.coverage, search.views, search.views == 1 ? "" : "s", 100 * search.coverage_goal,
        search.ended.empty() ? "not finished" : ("ended: " + search.ended).c_str(), search_flight_s);
    out << buf;
  }
  if (apples_left_unseen >= 0)
    std::snprintf(buf, sizeof buf, "rig               %s (%d left on the rig: %d seen, %d never seen)\n", rig.c_str(),
                  apples_left_seen + apples_left_unseen, apples_left_seen, apples_left_unseen);
  else
    std::snprintf(buf, sizeof buf, "rig               %s\n", rig.c_str());
  out << buf;
  for (const auto& n : notes) out << "  note: " << n << "\n";
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    const auto& a = attempts[i];
    std::snprintf(buf, sizeof buf, "  attempt %zu: target %d, apple %d, %.1f-%.1f s, grasp %s, %s%s%s\n", i + 1,
                  a.target, a.apple, a.start_s, a.end_s, a.grasp.empty() ? "-" : a.grasp.c_str(),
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
    << ",\"attempted\":" << attempted << ",\"grasped_full\":" << grasped_full
    << ",\"grasped_partial\":" << grasped_partial << ",\"grasped_trellis\":" << grasped_trellis
    << ",\"delivered\":" << delivered << ",\"dropped\":" << dropped << ",\"time_per_fruit_s\":" << time_per_fruit_s
    << ",\"ticks\":" << ticks << ",\"has_truth\":" << (has_truth ? "true" : "false")
    << ",\"fruit_detected_real\":" << fruit_detected_real << ",\"tree_delivered\":" << tree_delivered
    << ",\"mission_time_per_fruit_s\":" << mission_time_per_fruit_s << ",\"rig\":" << bt::jsonQuote(rig)
    << ",\"apples_left_seen\":" << apples_left_seen << ",\"apples_left_unseen\":" << apples_left_unseen
    << ",\"search\":{\"started\":" << (search.started ? "true" : "false") << ",\"coverage\":" << search.coverage
    << ",\"coverage_goal\":" << search.coverage_goal << ",\"views\":" << search.views
    << ",\"max_views\":" << search.max_views << ",\"ended\":" << bt::jsonQuote(search.ended) << "}"
    << ",\"search_flight_s\":" << search_flight_s << ",\"notes\":[";
  for (std::size_t i = 0; i < notes.size(); ++i) j << (i ? "," : "") << bt::jsonQuote(notes[i]);
  j << "],\"attempts\":[";
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    const auto& a = attempts[i];
    j << (i ? "," : "") << "{\"target\":" << a.target << ",\"apple\":" << a.apple << ",\"start_s\":" << a.start_s
      << ",\"end_s\":" << a.end_s << ",\"grasp\":" << bt::jsonQuote(a.grasp)
      << ",\"delivered\":" << (a.delivered ? "true" : "false")
      << ",\"tree_delivered\":" << (a.tree_delivered ? "true" : "false") << ",\"failure\":" << bt::jsonQuote(a.failure)
      << ",\"miss\":" << bt::jsonQuote(a.miss) << "}";
  }
  j << "]}";
  return j.str();
}

}  // namespace dronebee::runtime
