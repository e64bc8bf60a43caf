#pragma once
#include <gmock/gmock.h>

#include "services/fruit_detector.hpp"

namespace dronebee::mocks {

class MockFruitDetector : public services::FruitDetector {
 public:
  MOCK_METHOD(std::vector<services::FruitDetection>, detect, (const services::Image& rgb), (override));
  MOCK_METHOD(std::string, name, (), (const, override));
};

}  // namespace dronebee::mocks
