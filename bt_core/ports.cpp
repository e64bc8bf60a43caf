#include "bt_core/ports.hpp"

#include "bt_core/convert.hpp"

namespace dronebee::bt {

std::string PortLimits::describe() const {
  const bool has_low = low > -std::numeric_limits<double>::infinity();
  const bool has_high = high < std::numeric_limits<double>::infinity();
  const std::string lo = detail::formatDouble(low), hi = detail::formatDouble(high);
  if (has_low && has_high) return "a number in " + std::string(low_open ? "(" : "[") + lo + ", " + hi + "]";
  if (has_low) return std::string("a") + (finite ? " finite" : "") + " number " + (low_open ? "> " : ">= ") + lo;
  if (has_high) return std::string("a") + (finite ? " finite" : "") + " number <= " + hi;
  return finite ? "a finite number" : "a number (not NaN)";
}

const char* toString(PortDirection d) {
  switch (d) {
    case PortDirection::Input:
      return "input";
    case PortDirection::Output:
      return "output";
    case PortDirection::InOut:
      return "inout";
  }
  return "?";
}

std::optional<std::string> keyReference(std::string_view text) {
  if (text.size() >= 3 && text.front() == '{' && text.back() == '}') {
    std::string_view inner = text.substr(1, text.size() - 2);
    if (inner.find_first_of("{} \t") == std::string_view::npos) return std::string(inner);
  }
  return std::nullopt;
}

}  // namespace dronebee::bt
