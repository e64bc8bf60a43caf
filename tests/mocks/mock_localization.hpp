#pragma once
#include <gmock/gmock.h>

#include "services/localization.hpp"

namespace dronebee::mocks {

class MockLocalization : public services::Localization {
 public:
  MOCK_METHOD(services::LocalizationEstimate, estimate, (), (const, override));
};

}  // namespace dronebee::mocks
