#pragma once
#include <gmock/gmock.h>

#include "services/rig_search.hpp"

namespace dronebee::mocks {

class MockRigSearch : public services::RigSearch {
 public:
  MOCK_METHOD(void, configure, (const services::RigRegion&, const services::SearchParams&), (override));
  MOCK_METHOD(void, observeFrom, (const services::Pose&), (override));
  MOCK_METHOD(std::optional<services::Viewpoint>, nextViewpoint, (const services::Pose&), (override));
  MOCK_METHOD(services::SearchStatus, status, (), (const, override));
};

}  // namespace dronebee::mocks
