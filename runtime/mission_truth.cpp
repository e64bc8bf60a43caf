#include "runtime/mission_truth.hpp"

namespace dronebee::runtime {

void MissionTruthLog::observe(const PeriodTruth& truth) {
  const double t_s = bt::toSeconds(truth.stamp);
  if (delivered_at_s_.size() < truth.apples.size()) delivered_at_s_.resize(truth.apples.size(), -1.0);
  for (std::size_t id = 0; id < truth.apples.size(); ++id)
    if (truth.apples[id].status == services::AppleStatus::kDelivered && delivered_at_s_[id] < 0)
      delivered_at_s_[id] = t_s;
  if (!seen_) apples_start_ = truth.apples;
  latest_ = truth;
  seen_ = true;
}

void MissionTruthLog::graspFinished(double t_s) {
  grasps_.push_back(GraspTruth{t_s, latest_.grasp, latest_.grasp_apple, latest_.miss});
}

TruthReport MissionTruthLog::report() const {
  TruthReport r;
  r.grasps = grasps_;
  r.apples_start = apples_start_;
  r.apples_end = latest_.apples;
  r.delivered_at_s = delivered_at_s_;  // observe() sized it to the apples
  r.energy_wh = latest_.energy_wh;
  r.battery_start = latest_.battery_start;
  r.battery_end = latest_.battery_end;
  r.crash = latest_.crash;
  return r;
}

}  // namespace dronebee::runtime
