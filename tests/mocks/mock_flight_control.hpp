#pragma once
#include <gmock/gmock.h>

#include "services/flight_control.hpp"

namespace dronebee::mocks {

class MockFlightControl : public services::FlightControl {
 public:
  MOCK_METHOD(services::FlightCommandResult, arm, (), (override));
  MOCK_METHOD(services::FlightCommandResult, disarm, (), (override));
  MOCK_METHOD(services::FlightCommandResult, takeOff, (double altitude), (override));
  MOCK_METHOD(services::FlightCommandResult, holdPosition, (), (override));
  MOCK_METHOD(services::FlightCommandResult, goTo, (const Eigen::Vector3d& position, double yaw), (override));
  MOCK_METHOD(services::FlightCommandResult, setSetpoint, (const services::FlightSetpoint& setpoint), (override));
  MOCK_METHOD(services::FlightCommandResult, land, (), (override));
  MOCK_METHOD(services::FlightPhase, phase, (), (const, override));
  MOCK_METHOD(services::FlightSetpoint, setpoint, (), (const, override));
  MOCK_METHOD(bool, setpointReached, (const services::SetpointTolerance& tolerance), (const, override));
  MOCK_METHOD(services::SaturationReport, saturation, (), (const, override));
};

}  // namespace dronebee::mocks
