#pragma once
// Runtime description of a port / blackboard type: its name (as Groot2 shows it), how to make,
// parse, print, copy and script-convert a value. One static instance per C++ type, so a type
// check is a pointer comparison.
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>

#include "bt_core/convert.hpp"
#include "bt_core/script_value.hpp"

namespace dronebee::bt {

struct ValueHolder {
  virtual ~ValueHolder() = default;
};
template <class T>
struct TypedHolder final : ValueHolder {
  T value{};
};

struct TypeInfo {
  std::string name;
  std::type_index index;
  std::unique_ptr<ValueHolder> (*make)();
  /// Throws RuntimeError when the text does not convert.
  void (*parse)(std::string_view text, ValueHolder& out, const EnumTable* enums);
  std::string (*format)(const ValueHolder&);
  void (*copy)(const ValueHolder& from, ValueHolder& to);
  /// False when the type has no script representation (user structs).
  bool (*toScript)(const ValueHolder&, ScriptValue& out);
  /// Throws RuntimeError when the value does not fit (a real into an int, a string into a bool).
  void (*fromScript)(const ScriptValue&, ValueHolder& out, const EnumTable* enums);
  bool scriptable;
};

std::string demangle(const char* mangled);

/// The name BT.CPP 4.10 prints for a type in the models it writes (BT::demangle): "std::string"
/// (and std::string_view, std::chrono::seconds/milliseconds/microseconds) as such, every other
/// type as the compiler demangles it, default template arguments included
/// ("std::vector<double, std::allocator<double> >", "unsigned int"), and NodeStatus as
/// "BT::NodeStatus". Groot2 compares these names with the ones BT.CPP's models carry.
std::string btcppTypeName(std::type_index type);

template <class T>
std::string portTypeName() {
  if constexpr (std::is_same_v<T, std::string>)
    return "std::string";
  else
    return demangle(typeid(T).name());
}

namespace detail {
template <class T>
bool toScriptImpl(const ValueHolder& h, ScriptValue& out) {
  const T& v = static_cast<const TypedHolder<T>&>(h).value;
  if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string> || std::is_same_v<T, ScriptValue>)
    out = v;
  else if constexpr (std::is_enum_v<T> || std::is_integral_v<T>)
    out = static_cast<std::int64_t>(v);
  else if constexpr (std::is_floating_point_v<T>)
    out = static_cast<double>(v);
  else
    return false;
  return true;
}

void throwScriptType(const ScriptValue& v, const std::string& target);

/// A real that is a whole number within int64 (a cast of anything else is undefined behaviour).
inline bool isWholeInt64(double d) {
  return d >= -9223372036854775808.0 && d < 9223372036854775808.0 &&
         d == static_cast<double>(static_cast<std::int64_t>(d));
}
template <class T>
bool fitsIn(std::int64_t v) {
  if constexpr (std::is_enum_v<T> || std::is_same_v<T, std::int64_t>) {
    return true;
  } else {
    return v >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
           (v <= 0 || static_cast<std::uint64_t>(v) <= static_cast<std::uint64_t>(std::numeric_limits<T>::max()));
  }
}

template <class T>
void fromScriptImpl(const ScriptValue& s, ValueHolder& h, const EnumTable* enums) {
  T& v = static_cast<TypedHolder<T>&>(h).value;
  if constexpr (std::is_same_v<T, ScriptValue>) {
    v = s;
  } else if constexpr (std::is_same_v<T, bool>) {
    if (s.isBool())
      v = s.asBool();
    else if (s.isInt() && (s.asInt() == 0 || s.asInt() == 1))
      v = s.asInt() == 1;
    else
      throwScriptType(s, "bool");
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!s.isString()) throwScriptType(s, "std::string");
    v = s.asString();
  } else if constexpr (std::is_enum_v<T> || std::is_integral_v<T>) {
    // a value out of T's range is refused, not wrapped (nor, for a real, an undefined cast)
    if (s.isInt() && fitsIn<T>(s.asInt()))
      v = static_cast<T>(s.asInt());
    else if (s.isReal() && isWholeInt64(s.asReal()) && fitsIn<T>(static_cast<std::int64_t>(s.asReal())))
      v = static_cast<T>(static_cast<std::int64_t>(s.asReal()));
    else if (s.isString())
      v = convertFromString<T>(s.asString(), enums);
    else
      throwScriptType(s, portTypeName<T>());
  } else if constexpr (std::is_floating_point_v<T>) {
    if (s.isNumber())
      v = static_cast<T>(s.toDouble());
    else if (s.isString())
      v = convertFromString<T>(s.asString(), enums);
    else
      throwScriptType(s, portTypeName<T>());
  } else {
    if (s.isString())
      v = convertFromString<T>(s.asString(), enums);
    else
      throwScriptType(s, portTypeName<T>());
  }
}

template <class T>
constexpr bool kScriptable =
    std::is_arithmetic_v<T> || std::is_enum_v<T> || std::is_same_v<T, std::string> || std::is_same_v<T, ScriptValue>;
}  // namespace detail

template <class T>
const TypeInfo& typeInfoOf() {
  static const TypeInfo info{std::is_same_v<T, ScriptValue> ? std::string("any") : portTypeName<T>(),
                             std::type_index(typeid(T)),
                             []() -> std::unique_ptr<ValueHolder> { return std::make_unique<TypedHolder<T>>(); },
                             [](std::string_view text, ValueHolder& out, const EnumTable* enums) {
                               if constexpr (std::is_same_v<T, ScriptValue>) {
                                 static_cast<TypedHolder<T>&>(out).value = ScriptValue::fromText(text);
                               } else {
                                 static_cast<TypedHolder<T>&>(out).value = convertFromString<T>(text, enums);
                               }
                             },
                             [](const ValueHolder& h) -> std::string {
                               if constexpr (std::is_same_v<T, ScriptValue>) {
                                 return static_cast<const TypedHolder<T>&>(h).value.toText();
                               } else {
                                 return valueToText(static_cast<const TypedHolder<T>&>(h).value);
                               }
                             },
                             [](const ValueHolder& from, ValueHolder& to) {
                               static_cast<TypedHolder<T>&>(to).value = static_cast<const TypedHolder<T>&>(from).value;
                             },
                             &detail::toScriptImpl<T>,
                             &detail::fromScriptImpl<T>,
                             detail::kScriptable<T>};
  return info;
}

/// The type of entries that only scripts and "any"-typed ports use.
inline const TypeInfo& anyTypeInfo() {
  return typeInfoOf<ScriptValue>();
}

}  // namespace dronebee::bt
