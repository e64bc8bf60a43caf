#pragma once
// The truth half of a mission report: what only the simulator knows (what the jaw really held,
// where every apple ended up, the energy really drawn, a crash). The simulator side produces one
// PeriodTruth per control period (runtime/sim/sim_side.hpp in process, the dronebee_sim node's
// SimTruth messages over ROS); a MissionTruthLog follows them and hands the report assembly
// (assembleReport() in mission_report.hpp) a TruthReport. Nothing here reaches the onboard stack:
// the composition that owns both halves joins them once, at the end.
//
// Sim-free on purpose: the dronebee_mission node (the onboard binary) builds the same log from
// messages, so the lockstep pair and SimMission assemble their reports with the same code.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bt_core/clock.hpp"
#include "services/ground_truth.hpp"

namespace dronebee::runtime {

/// One apple at the end of a control period.
struct AppleState {
  services::AppleStatus status = services::AppleStatus::kOnStem;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // m, world
};

/// The simulator's truth after one control period.
struct PeriodTruth {
  bt::Nanoseconds stamp = 0;
  std::string grasp = "none";                 // what the jaw holds now: "full", "partial", "trellis", "none"
  int grasp_apple = -1;                       // the apple in the jaw, -1: none
  std::string miss;                           // the jaw against the nearest hanging apple, body frame (text)
  std::vector<AppleState> apples;             // indexed by apple id
  double energy_wh = 0;                       // drawn since the start
  double battery_start = 0, battery_end = 0;  // state of charge
  std::string crash;                          // non-empty once the vehicle crashed ("crash: ...")
};

/// What the jaw held at the moment the tree's Grasp leaf finished.
struct GraspTruth {
  double t_s = 0;
  std::string kind = "none";
  int apple = -1;
  std::string miss;
};

/// The whole mission's truth, for assembleReport().
struct TruthReport {
  std::vector<GraspTruth> grasps;        // in time order
  std::vector<AppleState> apples_start;  // every apple at the start (where the map saw it hang)
  std::vector<AppleState> apples_end;    // every apple at the end
  std::vector<double> delivered_at_s;    // per apple: when it reached the basket, -1: never
  double energy_wh = 0;
  double battery_start = 0, battery_end = 0;
  std::string crash;
};

/// Follows the PeriodTruth stream of one mission.
class MissionTruthLog {
 public:
  /// Every period's truth, in time order.
  void observe(const PeriodTruth& truth);
  /// The tree's Grasp leaf finished at `t_s`: keeps what the jaw holds in the latest truth.
  void graspFinished(double t_s);
  bool empty() const { return !seen_; }
  const PeriodTruth& latest() const { return latest_; }
  TruthReport report() const;

 private:
  bool seen_ = false;
  PeriodTruth latest_;
  std::vector<AppleState> apples_start_;
  std::vector<GraspTruth> grasps_;
  std::vector<double> delivered_at_s_;
};

}  // namespace dronebee::runtime
