#pragma once
// The error every configuration loader throws: what() names the file, the line and the key, so a
// user can fix it. Light on purpose (no yaml-cpp), for headers that document what they throw.
#include <stdexcept>

namespace dronebee::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dronebee::config
