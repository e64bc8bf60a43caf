#include "experiments/harvest/harvest_experiments.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "bt_core/loggers/jsonl_trace_logger.hpp"
#include "experiments/harvest/trial_json.hpp"
#include "runtime/sim/sim_mission.hpp"

namespace dronebee::experiments {

std::vector<TrialSpec> paperExperiments(const runtime::MissionConfig& base, int trials_per_group) {
  std::vector<TrialSpec> out;
  // Exp-1: 2 to 8 fruits on the rig (paper: grasp success 66-100 %).
  for (int n : {2, 3, 6, 8})
    for (int t = 0; t < trials_per_group; ++t)
      out.push_back({std::to_string(n) + " fruits", base.world, n, static_cast<std::uint64_t>(100 * n + t + 1),
                     base.battery_soc, 0.0});
  // Exp-2/3: 5 fruits at varied positions, edges of the region included (paper: 4-11 s per fruit).
  const std::string edges = runtime::resolveConfigPath("configs/worlds/edges.yaml", base.source, "world");
  for (int t = 0; t < trials_per_group; ++t)
    out.push_back({"5 fruits, varied", edges, 5, static_cast<std::uint64_t>(900 + t + 1), base.battery_soc, 0.0});
  return out;
}

std::vector<TrialSpec> campaign(const runtime::MissionConfig& base, int missions, std::uint64_t seed_base) {
  const char* worlds[] = {"configs/worlds/nominal.yaml", "configs/worlds/crowded.yaml", "configs/worlds/sparse.yaml",
                          "configs/worlds/edges.yaml"};
  const double batteries[] = {1.0, 0.75, 0.5};
  const double winds[] = {0.0, 0.3};
  std::vector<TrialSpec> out;
  for (int i = 0; i < missions; ++i) {
    TrialSpec s;
    s.world = runtime::resolveConfigPath(worlds[i % 4], base.source, "world");
    s.battery = batteries[(i / 4) % 3];
    s.wind = winds[(i / 12) % 2];
    s.seed = seed_base + static_cast<std::uint64_t>(i);
    char group[96];
    std::snprintf(group, sizeof group, "%s, battery %.0f %%, wind %.1f m/s",
                  s.world.substr(s.world.rfind('/') + 1).c_str(), 100 * s.battery, s.wind);
    s.group = group;
    out.push_back(s);
  }
  return out;
}

std::vector<TrialResult> runTrials(const runtime::MissionConfig& base, const std::vector<TrialSpec>& trials, int jobs,
                                   const std::function<void(const TrialResult&, std::size_t, std::size_t)>& on_done) {
  std::vector<TrialResult> results(trials.size());
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < trials.size(); i = next++) {
      TrialResult r;
      r.spec = trials[i];
      try {
        runtime::MissionConfig c = base;
        c.world = trials[i].world;
        c.apple_count = trials[i].apples;
        c.seed = trials[i].seed;
        c.battery_soc = trials[i].battery;
        c.mean_wind_x = trials[i].wind;
        runtime::SimMission mission(c);
        r.report = mission.run();
      } catch (const std::exception& e) {
        r.error = e.what();
      }
      std::lock_guard<std::mutex> lock(mutex);
      results[i] = r;
      ++done;
      if (on_done) on_done(results[i], done, trials.size());
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return results;
}

std::vector<GroupSummary> summarize(const std::vector<TrialResult>& results) {
  std::vector<GroupSummary> groups;
  std::map<std::string, std::size_t> index;
  std::map<std::string, std::vector<double>> times;
  auto add = [&](const std::string& name, const TrialResult& r) {
    auto [it, fresh] = index.try_emplace(name, groups.size());
    if (fresh) groups.push_back(GroupSummary{name});
    GroupSummary& g = groups[it->second];
    ++g.missions;
    if (!r.error.empty() || r.report.outcome != "SUCCESS") ++g.failed_missions;
    g.attempted += r.report.attempted;
    g.grasped += r.report.grasped_full + r.report.grasped_partial;
    g.delivered += r.report.delivered;
    g.dropped += r.report.dropped;
    // Sums until the end, where they become means over the group's missions.
    g.flight_s_mean += r.report.flight_time_s;
    g.search_flight_s_mean += r.report.search_flight_s;
    g.rig_cleared += r.report.rig == "cleared";
    g.unsearched += r.report.searchUnfinished();
    g.apples_left_unseen += std::max(0, r.report.apples_left_unseen);
    for (const auto& a : r.report.attempts)
      if (a.delivered) times[name].push_back(a.end_s - a.start_s);
  };
  // "all" heads the list (it used to come second, after the first trial's group).
  if (!results.empty()) {
    index.emplace("all", 0);
    groups.push_back(GroupSummary{"all"});
  }
  for (const auto& r : results) {
    add(r.spec.group, r);
    add("all", r);
  }
  for (auto& g : groups) {
    g.flight_s_mean /= g.missions;
    g.search_flight_s_mean /= g.missions;
    const auto& t = times[g.group];
    if (t.empty()) continue;
    double sum = 0, sq = 0;
    for (double x : t) sum += x;
    g.time_per_fruit_mean = sum / t.size();
    for (double x : t) sq += (x - g.time_per_fruit_mean) * (x - g.time_per_fruit_mean);
    g.time_per_fruit_std = std::sqrt(sq / t.size());
  }
  return groups;
}

void printSummary(const std::vector<GroupSummary>& groups, std::ostream& out) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-44s %8s %9s %8s %9s %7s %8s %12s %9s %8s %7s %7s\n", "group", "missions",
                "attempted", "grasped", "delivered", "dropped", "success", "s per fruit", "flight s", "search s",
                "cleared", "unseen");
  out << buf;
  for (const auto& g : groups) {
    std::snprintf(buf, sizeof buf, "%-44s %8d %9d %8d %9d %7d %7.0f%% %6.1f +- %.1f %9.1f %8.1f %7d %7d\n",
                  g.group.c_str(), g.missions, g.attempted, g.grasped, g.delivered, g.dropped, 100 * g.grasp_success(),
                  g.time_per_fruit_mean, g.time_per_fruit_std, g.flight_s_mean, g.search_flight_s_mean, g.rig_cleared,
                  g.apples_left_unseen);
    out << buf;
  }
}

std::string trialsToJson(const std::vector<TrialResult>& results, const std::vector<GroupSummary>& groups) {
  std::ostringstream j;
  j << "{\"groups\":[";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const auto& g = groups[i];
    j << (i ? "," : "") << "{\"group\":" << bt::jsonQuote(g.group) << ",\"missions\":" << g.missions
      << ",\"failed_missions\":" << g.failed_missions << ",\"attempted\":" << g.attempted
      << ",\"grasped\":" << g.grasped << ",\"delivered\":" << g.delivered << ",\"dropped\":" << g.dropped
      << ",\"grasp_success\":" << g.grasp_success() << ",\"time_per_fruit_mean_s\":" << g.time_per_fruit_mean
      << ",\"time_per_fruit_std_s\":" << g.time_per_fruit_std << ",\"flight_s_mean\":" << g.flight_s_mean
      << ",\"search_flight_s_mean\":" << g.search_flight_s_mean << ",\"rig_cleared\":" << g.rig_cleared
      << ",\"unsearched\":" << g.unsearched << ",\"apples_left_unseen\":" << g.apples_left_unseen << "}";
  }
  j << "],\"trials\":[";
  for (std::size_t i = 0; i < results.size(); ++i) j << (i ? "," : "") << trialToJson(results[i]);
  j << "]}";
  return j.str();
}

std::string trialToJson(const TrialResult& r) {
  return detail::trialJson(r);
}

}  // namespace dronebee::experiments
