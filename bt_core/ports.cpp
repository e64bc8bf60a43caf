#include "bt_core/ports.hpp"

namespace dronebee::bt {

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
