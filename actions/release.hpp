#pragma once
#include "actions/open_gripper.hpp"

namespace dronebee::actions {

/// Opens the jaw to let the apple (or whatever it caught) go: OpenGripper under the name the
/// mission reads. SUCCESS when the stroke settles open, or, with `opened_by` > 0, as soon as the
/// stroke has opened that far from where it was when the leaf started: the fingers let go of the
/// apple a few mm past the contact stroke, and the rest of the opening (up to 2.5 s) can go on
/// while the vehicle flies back. Halt or timeout stops the jaw where it is.
class Release final : public OpenGripper {
 public:
  static constexpr const char* kDescription = "open the jaw and let the apple go";
  using OpenGripper::OpenGripper;
  static bt::PortsList providedPorts();

 protected:
  void command() override;
  std::optional<bool> settled(const services::GripperStatus& status, std::string& why) override;

 private:
  double from_stroke_ = 0.0, opened_by_ = 0.0;
};

}  // namespace dronebee::actions
