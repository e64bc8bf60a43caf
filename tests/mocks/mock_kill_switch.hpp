#pragma once
#include <gmock/gmock.h>

#include "services/safety.hpp"

namespace dronebee::mocks {

class MockKillSwitch : public services::KillSwitch {
 public:
  MOCK_METHOD(bool, pressed, (), (const, override));
};

}  // namespace dronebee::mocks
