#pragma once
// What a mission did, as `dronebee run` prints it and `--json` writes it: fruit detected,
// attempted, grasped (fully / partially), dropped, delivered, time per fruit, flight time, energy,
// and why each failed attempt failed. Built from the tree's transitions (MissionEventLog) and the
// simulator's ground truth.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "bt_core/observer.hpp"
#include "bt_core/tree_node.hpp"

namespace dronebee::runtime {

struct AttemptRecord {
  int target = -1;             // instance id in the fruit map
  int apple = -1;              // ground-truth apple id in the jaw at grasp time, -1 if none
  double start_s = 0, end_s = 0;
  std::string grasp;           // "full", "partial", "trellis", "none" (at Grasp's end)
  bool delivered = false;
  std::string failure;         // first failing leaf and why, empty on success
  std::string miss;            // at grasp time (truth): jaw to the nearest apple, body frame
};

struct MissionReport {
  std::string outcome;         // "SUCCESS", "FAILURE", "time limit", "crash: ..."
  std::string tree_status;
  double sim_time_s = 0;
  double wall_time_s = 0;
  double flight_time_s = 0;    // take-off start to touch-down
  double energy_wh = 0;
  double battery_start = 0, battery_end = 0;  // state of charge
  int apples_in_world = 0;
  int fruit_detected = 0;      // confirmed instances in the map at the end
  int attempted = 0;
  int grasped_full = 0, grasped_partial = 0, grasped_trellis = 0;
  int delivered = 0;
  int dropped = 0;
  double time_per_fruit_s = 0; // mean over delivered attempts, target selection to delivery
  std::vector<AttemptRecord> attempts;
  std::vector<std::string> notes;  // timed events worth a reader's eye (localization health, ...)
  std::uint64_t ticks = 0;

  void print(std::ostream& out) const;
  std::string toJson() const;
};

/// Follows the harvest leaves' transitions to cut the mission into attempts.
class MissionEventLog final : public bt::TreeObserver {
 public:
  void onStatusChange(const bt::StatusChange& change) override;
  /// Called by the runtime when Grasp finishes, with what the jaw really holds.
  void setGraspTruth(const std::string& kind, int apple, const std::string& miss) {
    grasp_kind_ = kind;
    grasp_apple_ = apple;
    if (!attempts_.empty()) {
      attempts_.back().grasp = kind;
      attempts_.back().apple = apple;
      attempts_.back().miss = miss;
    }
  }
  const std::vector<AttemptRecord>& attempts() const { return attempts_; }
  /// Path of the deepest leaf now RUNNING (for progress lines).
  const std::string& activeLeaf() const { return active_leaf_; }
  double takeOffStart() const { return takeoff_start_; }
  double touchDown() const { return touchdown_; }
  bool graspJustFinished() { bool f = grasp_finished_; grasp_finished_ = false; return f; }

 private:
  std::vector<AttemptRecord> attempts_;
  bool in_attempt_ = false;
  std::string active_leaf_;
  std::string grasp_kind_ = "none";
  int grasp_apple_ = -1;
  bool grasp_finished_ = false;
  double takeoff_start_ = -1, touchdown_ = -1;
};

}  // namespace dronebee::runtime
