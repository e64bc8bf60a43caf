#pragma once
// The simulator's ground truth as the mission report words it: the grasp kind, where the jaw was
// against the nearest apple when a grasp missed, and why a flight counts as crashed. SimSide words
// every PeriodTruth with them, so SimMission and the dronebee_sim node report alike.
#include <string>

#include "services/geometry.hpp"
#include "services/ground_truth.hpp"

namespace dronebee::sim {
class Simulator;
}

namespace dronebee::runtime {

/// "full", "partial", "trellis" or "none".
const char* graspName(services::GraspKind kind);

/// The nearest apple still on its stem or gripped, from the jaw centre in the body frame (x
/// forward): what a reader needs to see why a grasp closed on nothing.
std::string describeMiss(const sim::Simulator& simulator);

/// Why `truth` is a crash (below the floor, or tilted past 75 degrees), or "" when it is not.
std::string crashCause(const services::VehicleState& truth);

}  // namespace dronebee::runtime
