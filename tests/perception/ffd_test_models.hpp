#pragma once
// TorchScript modules written by the test itself, so that the FFD detector's loading, checks and
// wiring are tested without a trained model and without committing model files. Kept apart
// (ffd_test_models.cpp is the only test source that sees libtorch).
#include <string>

namespace dronebee::perception::testing {

/// A module with no parameters whose forward(self, x) is `forward_source` (TorchScript, the whole
/// `def forward(self, x): ...`), saved to `path`.
void writeScriptedModel(const std::string& path, const std::string& forward_source);

/// An FFD look-alike: one query per 16 x 16 cell of the input, scored by the cell's mean red, its
/// box the cell (x1, y1, x2, y2 in input pixels), in row-major cell order.
std::string cellRedForward();

}  // namespace dronebee::perception::testing
