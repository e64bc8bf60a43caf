#pragma once
#include <gmock/gmock.h>

#include "services/safety.hpp"

namespace dronebee::mocks {

class MockBatteryMonitor : public services::BatteryMonitor {
 public:
  MOCK_METHOD(services::BatteryState, battery, (), (const, override));
};

}  // namespace dronebee::mocks
