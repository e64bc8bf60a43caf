#pragma once
// The perception experiment's figures as a table for people and as JSON for scripts.
#include <iosfwd>
#include <string>

#include "experiments/perception/perception_experiment.hpp"

namespace dronebee::experiments {

void printPerceptionReport(const PerceptionExperimentResult& r, std::ostream& out);
void writePerceptionJson(const PerceptionExperimentResult& r, const PerceptionExperimentOptions& o,
                         const std::string& path);

}  // namespace dronebee::experiments
