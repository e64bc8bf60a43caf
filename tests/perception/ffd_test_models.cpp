#include "tests/perception/ffd_test_models.hpp"

#include <torch/csrc/jit/api/module.h>

namespace dronebee::perception::testing {

void writeScriptedModel(const std::string& path, const std::string& forward_source) {
  torch::jit::Module m("FakeFfd");
  m.define(forward_source);
  m.save(path);
}

std::string cellRedForward() {
  return R"(
def forward(self, x):
    h = x.size(2) // 16
    w = x.size(3) // 16
    scores = x[0, 0].reshape([h, 16, w, 16]).mean([1, 3]).reshape([1, h * w])
    ys = torch.arange(h).float().reshape([h, 1]).expand([h, w]).reshape([1, h * w]) * 16.0
    xs = torch.arange(w).float().reshape([1, w]).expand([h, w]).reshape([1, h * w]) * 16.0
    boxes = torch.stack([xs, ys, xs + 16.0, ys + 16.0], 2)
    return scores, boxes
)";
}

}  // namespace dronebee::perception::testing
