#pragma once
#include <gmock/gmock.h>

#include "services/fruit_perception.hpp"

namespace dronebee::mocks {

class MockFruitPerception : public services::FruitPerception {
 public:
  MOCK_METHOD(void, setMapping, (bool on), (override));
  MOCK_METHOD(void, setMinConfidence, (double confidence), (override));
  MOCK_METHOD(services::PerceptionStatus, status, (), (const, override));
  MOCK_METHOD(bool, track, (int id), (override));
  MOCK_METHOD(void, stopTracking, (), (override));
  MOCK_METHOD(services::TargetEstimate, target, (), (const, override));
};

}  // namespace dronebee::mocks
