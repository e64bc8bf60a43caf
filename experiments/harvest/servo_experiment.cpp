#include "experiments/harvest/servo_experiment.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <ostream>
#include <sstream>
#include <thread>

#include "actions/timed_action.hpp"
#include "bt_core/loggers/jsonl_trace_logger.hpp"
#include "runtime/sim/sim_mission.hpp"
#include "services/geometry.hpp"
#include "services/service_call_logger.hpp"
#include "sim/simulator.hpp"

namespace dronebee::experiments {

namespace {

constexpr const char* kHoldLeaf = "HoldStandoff";

int axisIndex(char axis) {
  return axis == 'x' ? 0 : axis == 'y' ? 1 : 2;
}

double wrapAngle(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

// The standard deviation from sums, clamped against rounding below zero.
double stdevOf(long n, double sum, double sum_sq) {
  if (n < 2) return 0.0;
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum_sq / n - mean * mean));
}

std::string failureOf(bt::TreeNode* node) {
  if (auto* a = dynamic_cast<actions::TimedAction*>(node); a && !a->failureReason().empty()) return a->failureReason();
  return "no reason given";
}

// Counts the ticks on which the hold read its target from the map alone (the colour track lost):
// the leaves log every perception/target call with its source first in the response.
class TrackLossCounter final : public services::ServiceCallLogger {
 public:
  void logServiceCall(services::ServiceCallRecord r) override {
    if (r.service == "perception/target" && r.response.rfind("map", 0) == 0) ++lost_ticks;
    if (!r.ok) last_failure = r.caller + ": " + r.service + " " + r.request + " -> " + r.response;
  }
  std::string last_failure;  // the last service call that failed, for a trial's error
  bool enabled() const override { return true; }
  long lost_ticks = 0;
};

}  // namespace

void DeviationStats::add(const Eigen::Vector3d& deviation, double yaw_deviation) {
  const Eigen::Vector3d a = deviation.cwiseAbs();
  ++n;
  sum += a;
  sum_sq += a.cwiseProduct(a);
  max = max.cwiseMax(a);
  const double y = std::abs(yaw_deviation);
  yaw_sum += y;
  yaw_sum_sq += y * y;
  yaw_max = std::max(yaw_max, y);
}

void DeviationStats::merge(const DeviationStats& o) {
  n += o.n;
  sum += o.sum;
  sum_sq += o.sum_sq;
  max = max.cwiseMax(o.max);
  yaw_sum += o.yaw_sum;
  yaw_sum_sq += o.yaw_sum_sq;
  yaw_max = std::max(yaw_max, o.yaw_max);
}

Eigen::Vector3d DeviationStats::mean() const {
  return n ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d DeviationStats::stdev() const {
  Eigen::Vector3d s;
  for (int i = 0; i < 3; ++i) s[i] = stdevOf(n, sum[i], sum_sq[i]);
  return s;
}

double DeviationStats::yawMean() const {
  return n ? yaw_sum / n : 0.0;
}
double DeviationStats::yawStdev() const {
  return stdevOf(n, yaw_sum, yaw_sum_sq);
}

ServoTrial runServoTrial(const runtime::MissionConfig& base, const ServoExperimentParams& p, char axis,
                         std::uint64_t seed) {
  ServoTrial t;
  t.axis = axis;
  t.seed = seed;
  try {
    if (p.shape != "sine" && p.shape != "steps")
      throw std::runtime_error("unknown stick motion shape '" + p.shape + "'");
    runtime::MissionConfig c = base;
    c.seed = seed;
    c.apple_count = 0;  // the stick apple is the only one
    c.fruit_map_random_walk = p.map_random_walk;
    runtime::RunOptions options;
    options.tree_override = runtime::resolveConfigPath(p.tree, base.source, "tree");
    runtime::SimMission mission(c, options);
    sim::Simulator& sim = mission.simulator();
    sim::StickApple spec;
    spec.center = p.apple;
    spec.radius = p.apple_radius;
    const int id = sim.addAppleOnStick(spec);

    const double motion_s = p.cycles * p.period;
    auto& board = *mission.tree().rootBlackboard();
    board.set<double>("hold_s", p.settle_s + motion_s + 5.0);
    board.set<double>("standoff", p.standoff);
    board.set<double>("below", p.below);
    board.set<double>("lead", p.lead);
    TrackLossCounter track_loss;
    mission.setServiceCallLogger(&track_loss);
    const auto holds = mission.tree().findNodesById(kHoldLeaf);
    if (holds.size() != 1) throw std::runtime_error(std::string("the servo tree needs exactly one ") + kHoldLeaf);
    bt::TreeNode* hold = holds[0];

    const double yaw_ref = sim.config().world.takeoff_yaw;  // the vehicle faces the apple
    const Eigen::Vector3d heading(std::cos(yaw_ref), std::sin(yaw_ref), 0.0);
    auto now_s = [&] { return bt::toSeconds(sim.now()); };
    auto crashed = [&] {
      const auto g = sim.groundTruth();
      const double up = (g.pose.orientation * Eigen::Vector3d::UnitZ()).z();
      return up < std::cos(1.3) || g.pose.position.z() < -0.2;
    };

    // Fly to the hold and let it settle on the resting apple.
    double hold_since = -1;
    while (hold_since < 0 || now_s() - hold_since < p.settle_s) {
      const bt::NodeStatus s = mission.step();
      if (hold->status() == bt::NodeStatus::RUNNING) {
        if (hold_since < 0) hold_since = now_s();
      } else if (hold_since >= 0) {
        throw std::runtime_error("the hold ended while settling: " + failureOf(hold));
      }
      if (s != bt::NodeStatus::RUNNING || crashed() || now_s() > p.start_limit_s)
        throw std::runtime_error("the hold never started (tree " + std::string(bt::toString(s)) + " at " +
                                 std::to_string(now_s()) + " s; last failed call " +
                                 (track_loss.last_failure.empty() ? "none" : track_loss.last_failure) + ")");
    }

    sim::StickMotion motion;
    motion.shape = p.shape == "steps" ? sim::StickShape::kSteps : sim::StickShape::kSine;
    motion.amplitude = Eigen::Vector3d::Zero();
    motion.amplitude[axisIndex(axis)] = p.amplitude;
    motion.period = p.period;
    motion.cycles = p.cycles;
    motion.start = sim.now();
    sim.setStickMotion(id, motion);
    t.motion_start_s = now_s();
    track_loss.lost_ticks = 0;

    while (now_s() < t.motion_start_s + motion_s - 1e-9) {
      mission.step();
      if (hold->status() != bt::NodeStatus::RUNNING)
        throw std::runtime_error("the hold ended during the motion at " + std::to_string(now_s()) +
                                 " s: " + failureOf(hold));
      if (crashed()) throw std::runtime_error("crashed during the motion");
      const auto truth = sim.groundTruth();
      const Eigen::Vector3d apple = sim.apples()[static_cast<std::size_t>(id)].center;
      const Eigen::Vector3d jaw = sim.gripper().jaw_center;
      const Eigen::Vector3d deviation = jaw - (apple - p.standoff * heading - Eigen::Vector3d(0, 0, p.below));
      t.stats.add(deviation, wrapAngle(services::yawOf(truth.pose.orientation) - yaw_ref));
    }
    t.track_lost_s = track_loss.lost_ticks / c.tick_hz;
    mission.tree().haltTree();
  } catch (const std::exception& e) {
    t.error = e.what();
  }
  return t;
}

std::vector<ServoTrial> runServoExperiment(
    const runtime::MissionConfig& base, const ServoExperimentParams& p, int jobs,
    const std::function<void(const ServoTrial&, std::size_t, std::size_t)>& on_done) {
  std::vector<std::pair<char, std::uint64_t>> specs;
  const char axes[] = {'x', 'y', 'z'};
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < p.trials_per_axis; ++k)
      specs.emplace_back(axes[a], p.seed + static_cast<std::uint64_t>(10 * a + k));
  std::vector<ServoTrial> results(specs.size());
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      ServoTrial r = runServoTrial(base, p, specs[i].first, specs[i].second);
      std::lock_guard<std::mutex> lock(mutex);
      results[i] = std::move(r);
      ++done;
      if (on_done) on_done(results[i], done, specs.size());
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  return results;
}

std::vector<ServoGroup> summarizeServo(const std::vector<ServoTrial>& trials) {
  std::vector<ServoGroup> groups(4);
  const char* names[] = {"moved in x", "moved in y", "moved in z", "all"};
  for (std::size_t i = 0; i < groups.size(); ++i) groups[i].group = names[i];
  for (const ServoTrial& t : trials) {
    for (ServoGroup* g : {&groups[static_cast<std::size_t>(axisIndex(t.axis))], &groups[3]}) {
      ++g->trials;
      if (!t.error.empty()) {
        ++g->failed;
        continue;
      }
      g->stats.merge(t.stats);
    }
  }
  return groups;
}

void printServoSummary(const std::vector<ServoGroup>& groups, std::ostream& out) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-12s %6s %6s  %-16s %-16s %-16s %-16s\n", "group", "trials", "failed",
                "x [cm] mean+-sd", "y [cm] mean+-sd", "z [cm] mean+-sd", "yaw [deg] mean+-sd");
  out << buf;
  for (const auto& g : groups) {
    const Eigen::Vector3d m = 100 * g.stats.mean(), s = 100 * g.stats.stdev();
    std::snprintf(buf, sizeof buf, "%-12s %6d %6d  %6.2f +- %-6.2f %6.2f +- %-6.2f %6.2f +- %-6.2f %6.2f +- %-6.2f\n",
                  g.group.c_str(), g.trials, g.failed, m.x(), s.x(), m.y(), s.y(), m.z(), s.z(),
                  g.stats.yawMean() * 180 / M_PI, g.stats.yawStdev() * 180 / M_PI);
    out << buf;
  }
}

namespace {
void statsJson(std::ostream& j, const DeviationStats& s) {
  const Eigen::Vector3d m = 100 * s.mean(), d = 100 * s.stdev(), mx = 100 * s.max;
  j << "\"samples\":" << s.n;
  const char* names[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    j << ",\"" << names[i] << "_mean_cm\":" << m[i] << ",\"" << names[i] << "_std_cm\":" << d[i] << ",\"" << names[i]
      << "_max_cm\":" << mx[i];
  j << ",\"yaw_mean_deg\":" << s.yawMean() * 180 / M_PI << ",\"yaw_std_deg\":" << s.yawStdev() * 180 / M_PI
    << ",\"yaw_max_deg\":" << s.yaw_max * 180 / M_PI;
}
}  // namespace

std::string servoToCsv(const std::vector<ServoTrial>& trials, const std::vector<ServoGroup>& groups) {
  std::ostringstream c;
  c << "row,axis,seed,trials,failed,samples,x_mean_cm,x_std_cm,x_max_cm,y_mean_cm,y_std_cm,y_max_cm,z_mean_cm,z_std_cm,"
       "z_max_cm,yaw_mean_deg,yaw_std_deg,yaw_max_deg,track_lost_s,error\n";
  auto figures = [&c](const DeviationStats& s) {
    const Eigen::Vector3d m = 100 * s.mean(), d = 100 * s.stdev(), mx = 100 * s.max;
    c << s.n;
    for (int i = 0; i < 3; ++i) c << "," << m[i] << "," << d[i] << "," << mx[i];
    c << "," << s.yawMean() * 180 / M_PI << "," << s.yawStdev() * 180 / M_PI << "," << s.yaw_max * 180 / M_PI;
  };
  for (const auto& t : trials) {
    c << "trial," << t.axis << "," << t.seed << ",1," << (t.error.empty() ? 0 : 1) << ",";
    figures(t.stats);
    std::string why = t.error;
    for (char& ch : why)
      if (ch == ',' || ch == '"' || ch == '\n') ch = ' ';
    c << "," << t.track_lost_s << "," << why << "\n";
  }
  for (const auto& g : groups) {
    c << "group," << (g.group == "all" ? std::string("all") : g.group.substr(g.group.size() - 1)) << ",," << g.trials
      << "," << g.failed << ",";
    figures(g.stats);
    c << ",,\n";
  }
  return c.str();
}

std::string servoToJson(const ServoExperimentParams& p, const std::vector<ServoTrial>& trials,
                        const std::vector<ServoGroup>& groups) {
  std::ostringstream j;
  j << "{\"experiment\":\"servo\",\"params\":{\"seed\":" << p.seed << ",\"trials_per_axis\":" << p.trials_per_axis
    << ",\"shape\":" << bt::jsonQuote(p.shape) << ",\"amplitude_m\":" << p.amplitude << ",\"period_s\":" << p.period
    << ",\"cycles\":" << p.cycles << ",\"settle_s\":" << p.settle_s << ",\"standoff_m\":" << p.standoff
    << ",\"below_m\":" << p.below << ",\"lead_s\":" << p.lead << ",\"map_random_walk\":" << p.map_random_walk
    << ",\"apple\":[" << p.apple.x() << "," << p.apple.y() << "," << p.apple.z() << "]},\"groups\":[";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    j << (i ? "," : "") << "{\"group\":" << bt::jsonQuote(groups[i].group) << ",\"trials\":" << groups[i].trials
      << ",\"failed\":" << groups[i].failed << ",";
    statsJson(j, groups[i].stats);
    j << "}";
  }
  j << "],\"trials\":[";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& t = trials[i];
    j << (i ? "," : "") << "{\"axis\":\"" << t.axis << "\",\"seed\":" << t.seed
      << ",\"error\":" << bt::jsonQuote(t.error) << ",\"motion_start_s\":" << t.motion_start_s
      << ",\"track_lost_s\":" << t.track_lost_s << ",";
    statsJson(j, t.stats);
    j << "}";
  }
  j << "]}";
  return j.str();
}

}  // namespace dronebee::experiments
