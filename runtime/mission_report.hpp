#pragma once
// What a mission did, as `dronebee run` prints it and `--json` writes it: fruit detected,
// attempted, grasped (fully / partially), dropped, delivered, time per fruit, flight time, energy,
// and why each failed attempt failed. Assembled once (assembleReport()) from two halves that never
// mix before: the onboard part (OnboardReport: the tree's transitions through MissionEventLog, the
// map, the battery telemetry; what the drone knows) and, in simulation, the truth part
// (TruthReport, mission_truth.hpp: what only the simulator knows).
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bt_core/observer.hpp"
#include "bt_core/tree_node.hpp"
#include "runtime/mission_truth.hpp"
#include "services/rig_search.hpp"

namespace dronebee::runtime {

/// One attempt as the tree saw it: SelectTarget's success to MarkTarget's.
struct OnboardAttempt {
  int target = -1;  // instance id in the fruit map
  double start_s = 0, end_s = 0;
  double grasp_end_s = -1;  // when Grasp finished, -1: it did not run
  bool delivered = false;   // what the tree believed: MarkTarget state="delivered"
  std::string failure;      // first failing leaf and why, empty on success
};

/// The mission as the onboard stack saw it (MissionCore::onboardReport()).
struct OnboardReport {
  std::string outcome;  // "SUCCESS", "FAILURE", "time limit", "crash: ...", "interrupted"
  std::string tree_status;
  double sim_time_s = 0;
  double flight_time_s = 0;  // take-off start to touch-down
  double energy_wh = 0;      // from the battery telemetry
  double battery_start = 0, battery_end = 0;
  std::vector<Eigen::Vector3d> fruit_positions;  // confirmed map instances at the end, world
  std::vector<OnboardAttempt> attempts;
  std::vector<std::string> notes;
  std::uint64_t ticks = 0;
  int fruit_left = 0;             // map instances not delivered at the end (seen, targeted, failed)
  services::SearchStatus search;  // the rig search, if the tree ran one
  double search_flight_s = 0;     // flying from one viewpoint to the next
};

struct AttemptRecord {
  int target = -1;  // instance id in the fruit map
  int apple = -1;   // ground-truth apple id in the jaw at grasp time, -1 if none
  double start_s = 0, end_s = 0;
  std::string grasp;            // "full", "partial", "trellis", "none" (at Grasp's end)
  bool delivered = false;       // truth when there is any: the gripped apple reached the basket
  bool tree_delivered = false;  // what the tree believed
  std::string failure;          // first failing leaf and why, empty on success
  std::string miss;             // at grasp time (truth): jaw to the nearest apple, body frame
};

struct MissionReport {
  std::string outcome;  // "SUCCESS", "FAILURE", "time limit", "crash: ..."
  std::string tree_status;
  double sim_time_s = 0;
  double wall_time_s = 0;
  double flight_time_s = 0;  // take-off start to touch-down
  double energy_wh = 0;
  double battery_start = 0, battery_end = 0;  // state of charge
  bool has_truth = false;                     // false on the drone: apples, grasps and drops are unknown
  int apples_in_world = 0;
  int fruit_detected = 0;       // confirmed instances in the map at the end
  int fruit_detected_real = 0;  // of those, instances within kRealFruitGate of a distinct real apple
  int attempted = 0;
  int grasped_full = 0, grasped_partial = 0, grasped_trellis = 0;
  int delivered = 0;                    // apples in the basket at the end (truth), else the tree's count
  int tree_delivered = 0;               // attempts the tree believed delivered
  int dropped = 0;                      // released outside the basket, or still in the jaw at the end
  double time_per_fruit_s = 0;          // mean over delivered attempts, target selection to delivery
  double mission_time_per_fruit_s = 0;  // throughput: flight time / delivered
  // The search of the rig (from the tree's NextViewpoint; none when the tree flies one hover point).
  services::SearchStatus search;
  double search_flight_s = 0;   // flying between viewpoints
  int apples_left_seen = -1;    // truth: apples still on the rig that the map had found; -1: unknown
  int apples_left_unseen = -1;  // truth: apples still on the rig that the map never found; -1: unknown
  /// What is left on the rig: "cleared", "apples left", "apples left unseen", "nothing found", or
  /// "not searched" (a search was asked for and did not end). Truth decides where there is any.
  std::string rig;
  /// A search was asked for and the mission ended before it did (dronebee run exits non-zero).
  bool searchUnfinished() const { return search.started && !search.complete(); }
  std::vector<AttemptRecord> attempts;
  std::vector<std::string> notes;  // timed events worth a reader's eye (localization health, ...)
  std::uint64_t ticks = 0;

  void print(std::ostream& out) const;
  std::string toJson() const;
};

/// A map instance counts as a real fruit when a not yet matched apple's centre lies this close.
constexpr double kRealFruitGate = 0.10;  // m

/// The report, assembled once. `truth` null: the onboard view alone (a drone without a
/// simulator); otherwise the truth decides delivered, dropped, grasps, energy and a crash.
MissionReport assembleReport(const OnboardReport& onboard, const TruthReport* truth, double wall_time_s);

/// Follows the harvest leaves' transitions to cut the mission into attempts. A failing leaf's
/// reason comes from bt::TreeNode::failureReason(), which the leaves implement.
class MissionEventLog final : public bt::TreeObserver {
 public:
  void onStatusChange(const bt::StatusChange& change) override;
  const std::vector<OnboardAttempt>& attempts() const { return attempts_; }
  /// Path of the deepest leaf now RUNNING (for progress lines).
  const std::string& activeLeaf() const { return active_leaf_; }
  double takeOffStart() const { return takeoff_start_; }
  double touchDown() const { return touchdown_; }
  /// Time spent flying from one viewpoint of the rig search to the next (NextViewpoint's success
  /// to the next DetectFruit).
  double searchFlight() const { return search_flight_; }
  /// True once after each time Grasp finished (for the composition that samples the truth).
  bool graspJustFinished() {
    bool f = grasp_finished_;
    grasp_finished_ = false;
    return f;
  }

 private:
  std::vector<OnboardAttempt> attempts_;
  bool in_attempt_ = false;
  std::string active_leaf_;
  bool grasp_finished_ = false;
  double takeoff_start_ = -1, touchdown_ = -1;
  double viewpoint_chosen_ = -1;  // NextViewpoint's success, until the next DetectFruit starts
  double search_flight_ = 0;
};

}  // namespace dronebee::runtime
