#pragma once
// Port declarations, as a node's static providedPorts() returns them (same spelling as BT.CPP):
//   static bt::PortsList providedPorts() {
//     return {bt::InputPort<double>("altitude", 1.0, "hover altitude [m]"),
//             bt::OutputPort<int>("count", "apples seen")};
//   }
// An input port without a default is required: a tree that leaves it unset does not build.
// OptionalInputPort declares an input the node can do without.
//
// A numeric input may also say which values are valid (BT.CPP has no such thing; nothing of it
// appears in the tree XML or the exported models):
//   bt::InputPort<double>("altitude", 1.0, "hover altitude [m]").range(0.2, 5.0)
//   bt::InputPort<double>("timeout", 20.0, "give up after this long [s]").atLeast(0.0)
//   bt::InputPort<double>("speed", 0.1, "[m/s]").above(0.0)
//   bt::InputPort<double>("gain", 1.0, "[1/s]").finite()
// A literal is checked when the tree is built (a BuildError naming file:line, node, port, value
// and what is valid), a blackboard value when the node reads it (getInput fails with the same
// words, which a leaf reports as its failure reason). NaN is never valid for a floating-point
// port, declared or not; bounds of a floating-point port are finite unless finite() says so.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bt_core/type_info.hpp"

namespace dronebee::bt {

enum class PortDirection { Input, Output, InOut };
const char* toString(PortDirection d);

/// Marks a port that accepts any type (stored as text or script values).
struct AnyTypeAllowed {};
/// Marks a port that names an entry whose value the node does not read (WasEntryUpdated, say):
/// any type, as AnyTypeAllowed; exported models call it "BT::Any", as BT.CPP does.
struct AnyValue {};

/// The valid values of a numeric port (for a vector of numbers, of each element).
struct PortLimits {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_open = false;  // low itself is not valid
  bool finite = false;    // +-inf are not valid

  /// Declared beyond the default (NaN refused for floating-point ports).
  bool declared() const {
    return finite || low > -std::numeric_limits<double>::infinity() || high < std::numeric_limits<double>::infinity();
  }
  bool accepts(double v) const {
    if (std::isnan(v)) return false;
    if (finite && std::isinf(v)) return false;
    return (low_open ? v > low : v >= low) && v <= high;
  }
  /// "a number in [0.2, 5]", "a number >= 0", "a number > 0", "a finite number", "a number (not NaN)".
  std::string describe() const;
};

struct PortInfo {
  std::string name;
  PortDirection direction = PortDirection::Input;
  const TypeInfo* type = nullptr;           // null: any type
  std::optional<std::string> default_text;  // literal or "{key}"
  std::string description;
  bool required = false;
  bool any_value = false;  // declared with AnyValue (type is null)
  PortLimits limits;

  std::string typeName() const { return type ? type->name : std::string("AnyTypeAllowed"); }

  /// Valid values in [low, high] (finite bounds make the port finite).
  PortInfo& range(double low, double high) & {
    limits.low = low;
    limits.high = high;
    limits.finite = limits.finite || (std::isfinite(low) && std::isfinite(high));
    return *this;
  }
  /// Valid values >= low.
  PortInfo& atLeast(double low) & {
    limits.low = low;
    limits.low_open = false;
    return *this;
  }
  /// Valid values > low.
  PortInfo& above(double low) & {
    limits.low = low;
    limits.low_open = true;
    return *this;
  }
  /// +-inf are not valid either.
  PortInfo& finite() & {
    limits.finite = true;
    return *this;
  }
  PortInfo range(double low, double high) && { return std::move(range(low, high)); }
  PortInfo atLeast(double low) && { return std::move(atLeast(low)); }
  PortInfo above(double low) && { return std::move(above(low)); }
  PortInfo finite() && { return std::move(finite()); }
};

using PortsList = std::vector<PortInfo>;

namespace detail {
template <class T>
const TypeInfo* portType() {
  if constexpr (std::is_same_v<T, AnyTypeAllowed> || std::is_same_v<T, AnyValue>)
    return nullptr;
  else
    return &typeInfoOf<T>();
}
template <class T, class D>
std::string defaultText(const D& value) {
  if constexpr (std::is_convertible_v<D, std::string>)
    return std::string(value);
  else
    return valueToText(static_cast<T>(value));
}
}  // namespace detail

template <class T = AnyTypeAllowed>
PortInfo InputPort(std::string name, std::string description = {}) {
  return {std::move(name),
          PortDirection::Input,
          detail::portType<T>(),
          std::nullopt,
          std::move(description),
          true,
          std::is_same_v<T, AnyValue>,
          {}};
}
template <class T, class D>
PortInfo InputPort(std::string name, const D& default_value, std::string description) {
  return {std::move(name),
          PortDirection::Input,
          detail::portType<T>(),
          detail::defaultText<T>(default_value),
          std::move(description),
          false,
          std::is_same_v<T, AnyValue>,
          {}};
}
template <class T = AnyTypeAllowed>
PortInfo OptionalInputPort(std::string name, std::string description = {}) {
  return {std::move(name),
          PortDirection::Input,
          detail::portType<T>(),
          std::nullopt,
          std::move(description),
          false,
          std::is_same_v<T, AnyValue>,
          {}};
}
template <class T = AnyTypeAllowed>
PortInfo OutputPort(std::string name, std::string description = {}) {
  return {std::move(name),
          PortDirection::Output,
          detail::portType<T>(),
          std::nullopt,
          std::move(description),
          false,
          std::is_same_v<T, AnyValue>,
          {}};
}
/// An output with a default key, e.g. OutputPort<int>("count", "{apple_count}", "...").
template <class T>
PortInfo OutputPort(std::string name, std::string default_key, std::string description) {
  return {std::move(name),
          PortDirection::Output,
          detail::portType<T>(),
          std::move(default_key),
          std::move(description),
          false,
          std::is_same_v<T, AnyValue>,
          {}};
}
template <class T = AnyTypeAllowed>
PortInfo BidirectionalPort(std::string name, std::string description = {}) {
  return {std::move(name),
          PortDirection::InOut,
          detail::portType<T>(),
          std::nullopt,
          std::move(description),
          false,
          std::is_same_v<T, AnyValue>,
          {}};
}
template <class T, class D>
PortInfo BidirectionalPort(std::string name, const D& default_value, std::string description) {
  return {std::move(name),
          PortDirection::InOut,
          detail::portType<T>(),
          detail::defaultText<T>(default_value),
          std::move(description),
          false,
          std::is_same_v<T, AnyValue>,
          {}};
}

/// "{key}" -> "key"; anything else -> nullopt.
std::optional<std::string> keyReference(std::string_view text);

}  // namespace dronebee::bt
