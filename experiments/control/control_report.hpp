#pragma once
// Writing control experiment results: a console table with the paper's figures beside ours,
// one CSV per case trace, a summary CSV, JSON for scripts, SVG plots.
#include <ostream>
#include <string>
#include <vector>

#include "experiments/control/control_experiments.hpp"

namespace dronebee::experiments {

void printResultTable(const std::vector<CaseResult>& results, std::ostream& out);
/// summary.csv, <experiment>_<law>_<condition>.csv traces and <experiment>.svg plots in `dir`.
void writeResultFiles(const std::vector<CaseResult>& results, const std::string& dir);
void writeResultJson(const std::vector<CaseResult>& results, const ExperimentOptions& options, const std::string& path);

}  // namespace dronebee::experiments
