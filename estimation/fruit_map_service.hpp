#pragma once
// The instance map as the mission sees it (services::FruitMap): the instance bookkeeping
// (fruit_instance_map.hpp), the rig's occupancy (rig_occupancy.hpp) and the target policies
// (target_selection.hpp) behind one service. Not thread-safe: the runtime calls it from its loop.
#include <string>

#include "estimation/fruit_instance_map.hpp"
#include "estimation/rig_occupancy.hpp"
#include "services/fruit_map.hpp"

namespace dronebee::estimation {

class FruitMapService : public services::FruitMap {
 public:
  explicit FruitMapService(FruitMapParams map = {}, OccupancyParams occupancy = {});

  std::vector<int> update(const std::vector<services::FruitObservation>& observations,
                          services::Nanoseconds stamp) override;
  void integrateDepth(const services::DepthImage& depth, const services::CameraIntrinsics& k,
                      const services::Pose& camera) override;
  std::vector<services::FruitInstance> instances(bool include_unconfirmed = false) const override;
  std::optional<services::FruitInstance> instance(int id) const override;
  std::optional<int> selectTarget(const services::TargetQuery& query) const override;
  bool isApproachClear(int id, const Eigen::Vector3d& from, double clearance) const override;
  bool markState(int id, services::FruitState state) override;

  /// `<base>.fruit` (text, fruit_map_io.hpp) and, when the occupancy is not empty, `<base>.bt`.
  void save(const std::string& base) const;
  /// Loads `<base>.fruit`, and `<base>.bt` when it exists.
  void load(const std::string& base);

  const FruitInstanceMap& map() const { return map_; }
  const RigOccupancy& occupancy() const { return occupancy_; }

 private:
  FruitInstanceMap map_;
  RigOccupancy occupancy_;
};

}  // namespace dronebee::estimation
