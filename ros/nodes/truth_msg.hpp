#pragma once
// runtime::PeriodTruth <-> dronebee_msgs/SimTruth, lossless (float64 fields), so that the truth
// half the dronebee_mission node assembles from messages equals SimMission's.
#include <dronebee_msgs/SimTruth.h>

#include "runtime/mission_truth.hpp"

namespace dronebee::ros {

dronebee_msgs::SimTruth toMsg(const runtime::PeriodTruth& t);
runtime::PeriodTruth fromMsg(const dronebee_msgs::SimTruth& m);

}  // namespace dronebee::ros
