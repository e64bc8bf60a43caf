#include "actions/next_viewpoint.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <vector>

#include "bt_core/convert.hpp"

namespace dronebee::actions {

namespace {

/// The region from its port text, or the reason it is not one.
std::optional<services::RigRegion> toRegion(const std::vector<double>& v, std::string& why) {
  if (v.size() != 5) {
    why = "region must be face_x;y_min;y_max;z_min;z_max, got " + std::to_string(v.size()) + " numbers";
    return std::nullopt;
  }
  for (double x : v) {
    if (!std::isfinite(x)) {
      why = "region has a value that is not a finite number";
      return std::nullopt;
    }
  }
  services::RigRegion r{v[0], v[1], v[2], v[3], v[4]};
  if (!(r.y_max > r.y_min) || !(r.z_max > r.z_min)) {
    why = "region is empty: y_max must exceed y_min and z_max z_min";
    return std::nullopt;
  }
  return r;
}

std::string percent(double fraction) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f %%", 100.0 * fraction);
  return buf;
}

}  // namespace

NextViewpoint::NextViewpoint(const std::string& name, bt::NodeConfig config, const services::MissionServices& s)
    : ServiceLeaf(name, std::move(config), s) {
  // A literal region that cannot be searched fails the build, before take-off.
  const bt::PortBinding* b = binding("region");
  // (The builder has already checked that the text converts to numbers.)
  if (b && !b->entry && !b->text.empty()) {
    std::string why;
    if (!toRegion(bt::convertFromString<std::vector<double>>(b->text), why)) throw std::runtime_error(why);
  }
}

bt::PortsList NextViewpoint::providedPorts() {
  return {bt::InputPort<std::vector<double>>("region", "1.8;-1.1;1.1;0.8;1.5",
                                             "the rig's harvesting region: face_x;y_min;y_max;z_min;z_max [m] world"),
          bt::InputPort<double>("standoff", 1.8, "viewpoints this far in front of the face [m]").atLeast(0.0),
          bt::InputPort<double>("altitude_min", 0.8, "lowest viewpoint, world z [m]").above(0.0),
          bt::InputPort<double>("altitude_max", 1.4, "highest viewpoint, world z [m]").above(0.0),
          bt::InputPort<double>("coverage_goal", 0.95, "fraction of the region to see before the search ends")
              .range(0.0, 1.0),
          bt::InputPort<int>("max_views", 8, "observation poses in all, this one included (1: one hover point)"),
          bt::OutputPort<std::vector<double>>("viewpoint", "{observation_pose}",
                                              "where to look from next: x;y;z [m] world; yaw [rad]")};
}

bt::NodeStatus NextViewpoint::fail(std::string why) {
  failure_ = std::move(why);
  return bt::NodeStatus::FAILURE;
}

bt::NodeStatus NextViewpoint::tick() {
  failure_.clear();
  const auto region_values = getInput<std::vector<double>>("region");
  const auto standoff = getInput<double>("standoff");
  const auto lo = getInput<double>("altitude_min");
  const auto hi = getInput<double>("altitude_max");
  const auto goal = getInput<double>("coverage_goal");
  const auto max_views = getInput<int>("max_views");
  // The first port that cannot be read says why (a missing entry, a value out of its range).
  if (!region_values) return fail(region_values.error());
  if (!standoff) return fail(standoff.error());
  if (!lo) return fail(lo.error());
  if (!hi) return fail(hi.error());
  if (!goal) return fail(goal.error());
  if (!max_views) return fail(max_views.error());
  std::string why;
  const auto region = toRegion(*region_values, why);
  if (!region) return fail(why);
  if (!(*standoff > 0.0) || !(*hi >= *lo) || !(*goal > 0.0 && *goal <= 1.0) || *max_views < 1)
    return fail("needs standoff > 0, altitude_max >= altitude_min, coverage_goal in (0, 1], max_views >= 1");
  const services::LocalizationEstimate e = srv().estimate();
  if (e.health != services::LocalizationHealth::kOk) return fail(std::string("localization is ") + toString(e.health));

  srv().configureSearch(*region, services::SearchParams{*standoff, *lo, *hi, *goal, *max_views});
  srv().observeFrom(e.state.pose);
  const auto next = srv().nextViewpoint(e.state.pose);
  if (!next) {
    const services::SearchStatus s = srv().searchStatus();
    return fail("search ended (" + s.ended + "): " + percent(s.coverage) + " of the region seen from " +
                std::to_string(s.views) + " view" + (s.views == 1 ? "" : "s"));
  }
  setOutput("viewpoint", std::vector<double>{next->position.x(), next->position.y(), next->position.z(), next->yaw});
  return bt::NodeStatus::SUCCESS;
}

}  // namespace dronebee::actions
