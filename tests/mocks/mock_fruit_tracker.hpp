#pragma once
#include <gmock/gmock.h>

#include "services/fruit_tracker.hpp"

namespace dronebee::mocks {

class MockFruitTracker : public services::FruitTracker {
 public:
  MOCK_METHOD(void, start, (const services::Image& rgb, const services::FruitDetection& target), (override));
  MOCK_METHOD(services::TrackResult, update, (const services::Image& rgb), (override));
  MOCK_METHOD(void, reset, (), (override));
};

}  // namespace dronebee::mocks
