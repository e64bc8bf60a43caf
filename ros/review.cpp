#include "ros/review.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <unordered_map>

namespace dronebee::ros {
namespace {

using bt::NodeStatus;

std::unordered_map<std::uint16_t, int> uidIndex(const TreeDescription& tree) {
  std::unordered_map<std::uint16_t, int> m;
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) m[tree.nodes[i].uid] = static_cast<int>(i);
  return m;
}

bool isScriptLike(const std::string& id) {
  static const std::set<std::string> ids{"Script",        "SetBlackboard", "UnsetBlackboard",
                                         "AlwaysSuccess", "AlwaysFailure", "ScriptCondition"};
  return ids.count(id) > 0;
}

bool isPhase(const TreeNodeInfo& n, const NodeRun& r) {
  if (n.kind == "SubTree") return true;
  if (n.kind == "Action") return !isScriptLike(n.id) || r.result == NodeStatus::FAILURE;
  return n.kind == "Condition" && r.result == NodeStatus::FAILURE;
}

int subtreeDepth(const TreeDescription& tree, int node) {
  int d = 0;
  for (int p = tree.nodes[static_cast<std::size_t>(node)].parent; p >= 0;
       p = tree.nodes[static_cast<std::size_t>(p)].parent)
    if (tree.nodes[static_cast<std::size_t>(p)].kind == "SubTree") ++d;
  return d;
}

std::string label(const TreeNodeInfo& n) {
  if (n.kind == "SubTree") {
    std::string id = n.id;
    for (const auto& [k, v] : n.ports)
      if (k == "ID") id = v;
    return (n.name == n.id ? id : n.name) + " (" + id + ")";
  }
  return n.name == n.id ? n.id : n.name + " (" + n.id + ")";
}

std::string seconds(bt::Nanoseconds t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", bt::toSeconds(t));
  return buf;
}

std::string resultText(NodeStatus s) {
  if (s == NodeStatus::IDLE) return "HALTED";
  if (s == NodeStatus::RUNNING) return "UNFINISHED";
  return std::string(bt::toString(s));
}

std::string pad(std::string s, std::size_t w) {
  if (s.size() < w) s.append(w - s.size(), ' ');
  return s;
}

}  // namespace

MissionReview reviewMission(const MissionLog& log) {
  MissionReview r;
  const TreeDescription& tree = log.tree;
  const auto index = uidIndex(tree);
  r.stats.resize(tree.nodes.size());
  r.start = log.start;
  r.end = log.end;
  r.ticks = log.ticks.empty() ? 0 : log.ticks.back().tick;
  if (!log.ticks.empty()) r.result = log.ticks.back().root;

  std::vector<std::optional<NodeRun>> open(tree.nodes.size());
  std::vector<std::optional<bt::Nanoseconds>> running_since(tree.nodes.size());
  std::vector<NodeRun> runs;
  std::set<std::pair<int, std::uint64_t>> failed_at;  // (node, tick)
  auto finish = [&](int n, bt::Nanoseconds t, NodeStatus result) {
    auto& run = open[static_cast<std::size_t>(n)];
    auto& since = running_since[static_cast<std::size_t>(n)];
    NodeStats& st = r.stats[static_cast<std::size_t>(n)];
    if (since) {
      run->running += t - *since;
      st.running += t - *since;
      since.reset();
    }
    run->end = t;
    run->result = result;
    if (result == NodeStatus::SUCCESS) ++st.successes;
    if (result == NodeStatus::FAILURE) ++st.failures;
    if (result == NodeStatus::IDLE) ++st.halted;
    runs.push_back(*run);
    run.reset();
  };
  for (const LoggedTransition& tr : log.transitions) {
    auto it = index.find(tr.uid);
    if (it == index.end()) continue;
    const int n = it->second;
    auto& run = open[static_cast<std::size_t>(n)];
    const NodeStatus c = tr.current;
    if (c == NodeStatus::SKIPPED) continue;
    if (c == NodeStatus::IDLE) {
      if (run) finish(n, tr.stamp, NodeStatus::IDLE);
      continue;
    }
    if (!run) {
      run = NodeRun{n, tr.stamp, tr.stamp, NodeStatus::RUNNING, 0};
      ++r.stats[static_cast<std::size_t>(n)].runs;
    }
    if (c == NodeStatus::RUNNING) {
      running_since[static_cast<std::size_t>(n)] = tr.stamp;
    } else {
      finish(n, tr.stamp, c);
      if (c == NodeStatus::FAILURE) failed_at.emplace(n, tr.tick);
      const std::string& kind = tree.nodes[static_cast<std::size_t>(n)].kind;
      if (c == NodeStatus::FAILURE && (kind == "Action" || kind == "Condition"))
        r.failures.push_back(FailureReport{tr.stamp, tr.tick, n, {}, std::nullopt});
    }
  }
  for (std::size_t n = 0; n < open.size(); ++n)
    if (open[n]) finish(static_cast<int>(n), log.end, NodeStatus::RUNNING);

  for (const NodeRun& run : runs)
    if (isPhase(tree.nodes[static_cast<std::size_t>(run.node)], run)) r.timeline.push_back(run);
  std::stable_sort(r.timeline.begin(), r.timeline.end(), [](const NodeRun& a, const NodeRun& b) {
    return a.start != b.start ? a.start < b.start : a.node < b.node;
  });

  for (FailureReport& f : r.failures) {
    const TreeNodeInfo& node = tree.nodes[static_cast<std::size_t>(f.node)];
    for (int p = node.parent; p >= 0; p = tree.nodes[static_cast<std::size_t>(p)].parent)
      if (failed_at.count({p, f.tick})) f.propagated.push_back(p);
    // The cause: the latest call made by this node up to the failure; else a failed call in the
    // same tick.
    const LoggedServiceCall* best = nullptr;
    for (const LoggedServiceCall& c : log.service_calls) {
      if (c.stamp > f.stamp) continue;
      if (!c.caller.empty() && c.caller == node.path) best = &c;
    }
    if (!best)
      for (const LoggedServiceCall& c : log.service_calls)
        if (!c.ok && c.stamp == f.stamp && (c.caller.empty() || c.caller == node.path)) best = &c;
    if (best) f.cause = *best;
  }
  return r;
}

void printReview(const MissionLog& log, const MissionReview& r, std::ostream& out) {
  const TreeDescription& tree = log.tree;
  out << "tree " << tree.main_tree_id << " (hash " << log.tree_hash << ", " << tree.nodes.size() << " nodes)\n"
      << "mission: " << resultText(r.result) << " after " << r.ticks << " ticks, " << seconds(r.start) << " - "
      << seconds(r.end) << " s of clock, " << log.transitions.size() << " status changes, " << log.blackboard.size()
      << " blackboard writes, " << log.service_calls.size() << " service calls\n";
  if (log.logger)
    out << "logger: " << log.logger->written << " records written, " << log.logger->dropped
        << " dropped (queue capacity " << log.logger->capacity << ", high water " << log.logger->high_water << ")\n";

  out << "\nTimeline\n";
  for (const NodeRun& run : r.timeline) {
    const TreeNodeInfo& n = tree.nodes[static_cast<std::size_t>(run.node)];
    const std::string indent(static_cast<std::size_t>(subtreeDepth(tree, run.node)) * 2, ' ');
    out << "  " << pad(seconds(run.start), 9) << " " << pad(seconds(run.end), 9) << " "
        << pad(seconds(run.end - run.start) + " s", 10) << " " << pad(resultText(run.result), 10) << " " << indent
        << (n.kind == "SubTree" ? "> " : "") << label(n) << "\n";
  }

  out << "\nNodes (runs, SUCCESS, FAILURE, halted, time RUNNING)\n";
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const NodeStats& s = r.stats[i];
    if (s.runs == 0) continue;
    const TreeNodeInfo& n = tree.nodes[i];
    out << "  " << pad(std::string(static_cast<std::size_t>(n.depth) * 2, ' ') + label(n), 48) << " "
        << pad(std::to_string(s.runs), 6) << pad(std::to_string(s.successes), 6) << pad(std::to_string(s.failures), 6)
        << pad(std::to_string(s.halted), 6) << seconds(s.running) << " s\n";
  }

  out << "\nFailures (" << r.failures.size() << ")\n";
  for (const FailureReport& f : r.failures) {
    const TreeNodeInfo& n = tree.nodes[static_cast<std::size_t>(f.node)];
    out << "  " << seconds(f.stamp) << " s  tick " << f.tick << "  " << n.path << "  (" << n.id << ")\n";
    if (f.cause)
      out << "      caused by " << f.cause->service << "(" << f.cause->request << ") -> " << f.cause->response
          << (f.cause->ok ? "" : "  [failed]") << "\n";
    if (!f.propagated.empty()) {
      out << "      failed up to:";
      for (int p : f.propagated) out << " " << tree.nodes[static_cast<std::size_t>(p)].name;
      out << "\n";
    }
  }
  if (!log.series.empty()) {
    out << "\nSeries\n";
    for (const Series& s : log.series) {
      double lo = s.points.front().second, hi = lo;
      for (const auto& p : s.points) lo = std::min(lo, p.second), hi = std::max(hi, p.second);
      out << "  " << pad(s.name, 32) << " " << s.points.size() << " samples, " << lo << " .. " << hi << ", last "
          << s.points.back().second << "\n";
    }
  }
}

Snapshot snapshotAt(const MissionLog& log, bt::Nanoseconds at) {
  Snapshot s;
  s.at = at;
  s.status.assign(log.tree.nodes.size(), NodeStatus::IDLE);
  const auto index = uidIndex(log.tree);
  for (const LoggedTransition& tr : log.transitions) {
    if (tr.stamp > at) break;
    s.tick = tr.tick;
  }
  for (const LoggedTick& t : log.ticks)
    if (t.stamp <= at) s.tick = std::max(s.tick, t.tick);
  for (const LoggedTransition& tr : log.transitions) {
    if (tr.stamp > at) break;
    // A node that completed in the shown tick keeps its result, though its parent reset it.
    if (tr.current == NodeStatus::IDLE && tr.tick == s.tick && bt::isCompleted(tr.previous)) continue;
    auto it = index.find(tr.uid);
    if (it != index.end()) s.status[static_cast<std::size_t>(it->second)] = tr.current;
  }
  std::map<std::string, LoggedBlackboardWrite> last;
  for (const LoggedBlackboardWrite& w : log.blackboard)
    if (w.stamp <= at) last[w.key] = w;
  for (auto& [k, w] : last) s.blackboard.push_back(w);
  return s;
}

void printSnapshot(const MissionLog& log, const Snapshot& s, std::ostream& out) {
  out << "at " << seconds(s.at) << " s (tick " << s.tick << ")\n";
  for (std::size_t i = 0; i < log.tree.nodes.size(); ++i) {
    const TreeNodeInfo& n = log.tree.nodes[i];
    out << "  " << pad(std::string(bt::toString(s.status[i])), 8) << " "
        << std::string(static_cast<std::size_t>(n.depth) * 2, ' ') << label(n) << "\n";
  }
  out << "blackboard\n";
  for (const LoggedBlackboardWrite& w : s.blackboard)
    out << "  " << w.key << " (" << w.type << ") = " << w.value << "   [written " << seconds(w.stamp) << " s]\n";
}

}  // namespace dronebee::ros
