#include "ros/progress_report.hpp"

#include <sstream>

#include "runtime/mission_core.hpp"
#include "runtime/mission_report.hpp"

namespace dronebee::ros {

ProgressReport::ProgressReport(MissionRecorder& recorder, const runtime::MissionCore& core, bt::Nanoseconds period)
    : recorder_(recorder), core_(core), period_(period) {}

void ProgressReport::update(bt::Nanoseconds now) {
  if (!first_ && now < next_) return;
  first_ = false;
  next_ = now + period_;
  // Wall time 0: the bag's content stays a function of the mission alone.
  const runtime::MissionReport report = runtime::assembleReport(core_.onboardReport(kProgressOutcome), nullptr, 0.0);
  std::ostringstream summary;
  report.print(summary);
  recorder_.logProgress(now, report.outcome, summary.str(), report.toJson());
}

}  // namespace dronebee::ros
