#pragma once
// The learned detector's model file, found as every data file is: perception opens the path it is
// given and looks nothing up, so the mission config, the experiments and the CLI resolve it here
// (an empty one is the committed model, perception::kFfdCommittedModel).
#include <string>
#include <vector>

#include "perception/detector_factory.hpp"
#include "runtime/data_files.hpp"

namespace dronebee::runtime {

/// `choice` with its model found for a detector that has one ("ffd"): the given path, or the
/// committed model when empty, by findDataFile after `first_dirs`. Other detectors unchanged.
/// Throws std::runtime_error "PATH: no such file; looked in ..." otherwise.
perception::DetectorChoice resolveDetectorModel(perception::DetectorChoice choice,
                                                const std::vector<SearchDir>& first_dirs = {});

}  // namespace dronebee::runtime
