#include "runtime/detector_model.hpp"

namespace dronebee::runtime {

perception::DetectorChoice resolveDetectorModel(perception::DetectorChoice choice,
                                                const std::vector<SearchDir>& first_dirs) {
  if (choice.name != "ffd") return choice;
  choice.model = findDataFile(choice.model.empty() ? perception::kFfdCommittedModel : choice.model, first_dirs);
  return choice;
}

}  // namespace dronebee::runtime
