#pragma once
// Port declarations, as a node's static providedPorts() returns them (same spelling as BT.CPP):
//   static bt::PortsList providedPorts() {
//     return {bt::InputPort<double>("altitude", 1.0, "hover altitude [m]"),
//             bt::OutputPort<int>("count", "apples seen")};
//   }
// An input port without a default is required: a tree that leaves it unset does not build.
// OptionalInputPort declares an input the node can do without.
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

struct PortInfo {
  std::string name;
  PortDirection direction = PortDirection::Input;
  const TypeInfo* type = nullptr;           // null: any type
  std::optional<std::string> default_text;  // literal or "{key}"
  std::string description;
  bool required = false;
  bool any_value = false;  // declared with AnyValue (type is null)

  std::string typeName() const { return type ? type->name : std::string("AnyTypeAllowed"); }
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
          std::is_same_v<T, AnyValue>};
}
template <class T, class D>
PortInfo InputPort(std::string name, const D& default_value, std::string description) {
  return {std::move(name),
          PortDirection::Input,
          detail::portType<T>(),
          detail::defaultText<T>(default_value),
          std::move(description),
          false,
          std::is_same_v<T, AnyValue>};
}
template <class T = AnyTypeAllowed>
PortInfo OptionalInputPort(std::string name, std::string description = {}) {
  return {std::move(name), PortDirection::Input,       detail::portType<T>(), std::nullopt, std::move(description),
          false,           std::is_same_v<T, AnyValue>};
}
template <class T = AnyTypeAllowed>
PortInfo OutputPort(std::string name, std::string description = {}) {
  return {std::move(name), PortDirection::Output,      detail::portType<T>(), std::nullopt, std::move(description),
          false,           std::is_same_v<T, AnyValue>};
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
          std::is_same_v<T, AnyValue>};
}
template <class T = AnyTypeAllowed>
PortInfo BidirectionalPort(std::string name, std::string description = {}) {
  return {std::move(name), PortDirection::InOut,       detail::portType<T>(), std::nullopt, std::move(description),
          false,           std::is_same_v<T, AnyValue>};
}
template <class T, class D>
PortInfo BidirectionalPort(std::string name, const D& default_value, std::string description) {
  return {std::move(name),
          PortDirection::InOut,
          detail::portType<T>(),
          detail::defaultText<T>(default_value),
          std::move(description),
          false,
          std::is_same_v<T, AnyValue>};
}

/// "{key}" -> "key"; anything else -> nullopt.
std::optional<std::string> keyReference(std::string_view text);

}  // namespace dronebee::bt
