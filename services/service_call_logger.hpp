#pragma once
// The seam through which services log every call a leaf makes into them (service name, request
// and response as text, latency), without knowing who records it: the ROS layer implements it
// (ros::MissionRecorder writes dronebee_msgs/ServiceCall to topics and the bag), tests use a
// vector, and nothing is logged by default. No ROS header is needed to log.
#include <string>
#include <utility>

#include "bt_core/clock.hpp"

namespace dronebee::services {

struct ServiceCallRecord {
  std::string service;          // e.g. "gripper/close", "flight_control/setpoint"
  std::string caller;           // path of the calling tree node, empty when unknown
  std::string request;          // text
  std::string response;         // text
  bool ok = true;               // false when the call failed (the usual cause of a leaf's FAILURE)
  bt::Nanoseconds stamp = 0;    // clock reading when the call was made (sim time in simulation)
  bt::Nanoseconds latency = 0;  // as measured by the service, on whatever clock it chooses
};

class ServiceCallLogger {
 public:
  virtual ~ServiceCallLogger() = default;
  /// Never blocks (implementations drop and count when full); callable from any thread.
  virtual void logServiceCall(ServiceCallRecord record) = 0;
  /// False lets callers skip formatting request/response text when nobody records.
  virtual bool enabled() const { return true; }
};

/// The default: logs nothing, costs one virtual call.
class NullServiceCallLogger final : public ServiceCallLogger {
 public:
  void logServiceCall(ServiceCallRecord) override {}
  bool enabled() const override { return false; }
};

inline ServiceCallLogger& nullServiceCallLogger() {
  static NullServiceCallLogger logger;
  return logger;
}

/// Logs one call made at `clock`'s current reading: times `call()` on that clock, formats the
/// response with `describe(result)` and judges it with `ok(result)`. Returns call()'s result.
template <class Call, class Describe, class Ok>
auto loggedCall(ServiceCallLogger& logger, const bt::Clock& clock, std::string service, std::string caller,
                std::string request, Call&& call, Describe&& describe, Ok&& ok) {
  const bt::Nanoseconds t0 = clock.now();
  auto result = std::forward<Call>(call)();
  if (logger.enabled()) {
    ServiceCallRecord r;
    r.service = std::move(service);
    r.caller = std::move(caller);
    r.request = std::move(request);
    r.response = describe(result);
    r.ok = ok(result);
    r.stamp = t0;
    r.latency = clock.now() - t0;
    logger.logServiceCall(std::move(r));
  }
  return result;
}

}  // namespace dronebee::services
