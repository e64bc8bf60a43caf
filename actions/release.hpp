#pragma once
#include "actions/open_gripper.hpp"

namespace dronebee::actions {

/// Opens the jaw to let the apple (or whatever it caught) go: OpenGripper under the name the
/// mission reads. SUCCESS when the stroke settles open; halt or timeout stops the jaw where it is.
class Release final : public OpenGripper {
 public:
  static constexpr const char* kDescription = "open the jaw and let the apple go";
  using OpenGripper::OpenGripper;
};

}  // namespace dronebee::actions
