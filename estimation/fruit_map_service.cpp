#include "estimation/fruit_map_service.hpp"

#include <fstream>

#include "estimation/fruit_map_io.hpp"
#include "estimation/target_selection.hpp"

namespace dronebee::estimation {

FruitMapService::FruitMapService(FruitMapParams map, OccupancyParams occupancy) : map_(map), occupancy_(occupancy) {}

std::vector<int> FruitMapService::update(const std::vector<services::FruitObservation>& observations,
                                         services::Nanoseconds stamp) {
  return map_.update(observations, stamp);
}

void FruitMapService::integrateDepth(const services::DepthImage& depth, const services::CameraIntrinsics& k,
                                     const services::Pose& camera) {
  occupancy_.insertDepth(depth, k, camera);
}

std::vector<services::FruitInstance> FruitMapService::instances(bool include_unconfirmed) const {
  return include_unconfirmed ? map_.all() : map_.confirmed();
}

std::optional<services::FruitInstance> FruitMapService::instance(int id) const {
  return map_.find(id);
}

std::optional<int> FruitMapService::selectTarget(const services::TargetQuery& query) const {
  return estimation::selectTarget(map_.all(), query, &occupancy_);
}

bool FruitMapService::isApproachClear(int id, const Eigen::Vector3d& from, double clearance) const {
  const auto inst = map_.find(id);
  if (!inst) return false;
  return occupancy_.isSegmentClear(from, inst->position, clearance, inst->position,
                                   inst->radius + occupancy_.params().resolution);
}

bool FruitMapService::markState(int id, services::FruitState state) {
  return map_.markState(id, state);
}

void FruitMapService::save(const std::string& base) const {
  saveFruitMap(map_.all(), base + ".fruit");
  if (!occupancy_.empty()) occupancy_.save(base + ".bt");
}

void FruitMapService::load(const std::string& base) {
  map_.restore(loadFruitMap(base + ".fruit"));
  if (std::ifstream(base + ".bt").good()) {
    RigOccupancy loaded(occupancy_.params());
    loaded.load(base + ".bt");
    occupancy_ = std::move(loaded);
  }
}

}  // namespace dronebee::estimation
