#pragma once
// The perception experiment's figures as a table for people and as JSON for scripts: one report
// per detector and, for several, a table of them side by side; the JSON is one detector's object,
// or a list of them for several.
#include <iosfwd>
#include <string>
#include <vector>

#include "experiments/perception/perception_experiment.hpp"

namespace dronebee::experiments {

void printPerceptionReport(const std::vector<PerceptionExperimentResult>& results, std::ostream& out);
void writePerceptionJson(const std::vector<PerceptionExperimentResult>& results, const PerceptionExperimentOptions& o,
                         const std::string& path);

}  // namespace dronebee::experiments
