#pragma once
#include <gmock/gmock.h>

#include "services/fruit_map.hpp"

namespace dronebee::mocks {

class MockFruitMap : public services::FruitMap {
 public:
  MOCK_METHOD(std::vector<int>, update,
              (const std::vector<services::FruitObservation>& observations, services::Nanoseconds stamp), (override));
  MOCK_METHOD(void, integrateDepth,
              (const services::DepthImage& depth, const services::CameraIntrinsics& intrinsics,
               const services::Pose& camera),
              (override));
  MOCK_METHOD(std::vector<services::FruitInstance>, instances, (bool include_unconfirmed), (const, override));
  MOCK_METHOD(std::optional<services::FruitInstance>, instance, (int id), (const, override));
  MOCK_METHOD(std::optional<int>, selectTarget, (const services::TargetQuery& query), (const, override));
  MOCK_METHOD(bool, isApproachClear, (int id, const Eigen::Vector3d& from, double clearance), (const, override));
  MOCK_METHOD(bool, markState, (int id, services::FruitState state), (override));
};

}  // namespace dronebee::mocks
