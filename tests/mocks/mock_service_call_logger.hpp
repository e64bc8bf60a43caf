#pragma once
#include <gmock/gmock.h>

#include "services/service_call_logger.hpp"

namespace dronebee::mocks {

class MockServiceCallLogger : public services::ServiceCallLogger {
 public:
  MOCK_METHOD(void, logServiceCall, (services::ServiceCallRecord record), (override));
  MOCK_METHOD(bool, enabled, (), (const, override));
};

/// Keeps every record (enabled), for tests that read what was logged.
class RecordingServiceCallLogger : public services::ServiceCallLogger {
 public:
  void logServiceCall(services::ServiceCallRecord record) override { records.push_back(std::move(record)); }
  std::vector<services::ServiceCallRecord> records;
};

}  // namespace dronebee::mocks
