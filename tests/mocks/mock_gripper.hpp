#pragma once
#include <gmock/gmock.h>

#include "services/gripper.hpp"

namespace dronebee::mocks {

class MockGripper : public services::Gripper {
 public:
  MOCK_METHOD(void, open, (), (override));
  MOCK_METHOD(void, close, (), (override));
  MOCK_METHOD(void, setStroke, (double stroke), (override));
  MOCK_METHOD(services::GripperStatus, status, (), (const, override));
};

}  // namespace dronebee::mocks
