#pragma once
// String conversion for port values written in XML. Built-in: bool, integers, floating point,
// std::string, NodeStatus, enums (by registered name or number) and ';'-separated std::vector of
// those. A user type gets XML support by specialising
//   template <> MyType dronebee::bt::convertFromString<MyType>(std::string_view text);
// and, optionally, toText via `std::string toText(const MyType&)` found by ADL.
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "bt_core/errors.hpp"
#include "bt_core/status.hpp"

namespace dronebee::bt {

/// Names of registered scripting enums, e.g. {"RED", 0}, shared by scripts and enum ports.
using EnumTable = std::unordered_map<std::string, std::int64_t>;

namespace detail {
template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};
/// std::shared_ptr<std::deque<T>>: the queues of the Loop nodes.
template <class T>
struct IsSharedQueue : std::false_type {};
template <class T>
struct IsSharedQueue<std::shared_ptr<std::deque<T>>> : std::true_type {};

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\n' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\n' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

[[noreturn]] void throwConversion(std::string_view text, const char* type);
double parseDouble(std::string_view text);
std::int64_t parseInteger(std::string_view text);
bool parseBool(std::string_view text);
std::int64_t parseEnum(std::string_view text, const EnumTable* enums, const char* type);
}  // namespace detail

/// Customisation point: specialise for user types. `enums` may be null.
template <class T>
T convertFromString(std::string_view text, const EnumTable* enums = nullptr);

template <class T>
T convertFromStringDefault(std::string_view raw, const EnumTable* enums) {
  const std::string_view text = detail::trim(raw);
  if constexpr (std::is_same_v<T, std::string>) {
    return std::string(raw);
  } else if constexpr (std::is_same_v<T, bool>) {
    return detail::parseBool(text);
  } else if constexpr (std::is_same_v<T, NodeStatus>) {
    if (auto s = statusFromString(text)) return *s;
    detail::throwConversion(text, "NodeStatus");
  } else if constexpr (std::is_enum_v<T>) {
    return static_cast<T>(detail::parseEnum(text, enums, "enum"));
  } else if constexpr (std::is_integral_v<T>) {
    const std::int64_t v = detail::parseInteger(text);
    if (v < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
        (v > 0 && static_cast<std::uint64_t>(v) > static_cast<std::uint64_t>(std::numeric_limits<T>::max())))
      detail::throwConversion(text, "integer in range");
    return static_cast<T>(v);
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(detail::parseDouble(text));
  } else if constexpr (detail::IsVector<T>::value) {
    T out;
    if (text.empty()) return out;
    std::size_t start = 0;
    while (true) {
      const std::size_t end = text.find(';', start);
      out.push_back(convertFromString<typename T::value_type>(
          text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start), enums));
      if (end == std::string_view::npos) break;
      start = end + 1;
    }
    return out;
  } else if constexpr (detail::IsSharedQueue<T>::value) {
    using Item = typename T::element_type::value_type;
    auto q = std::make_shared<std::deque<Item>>();
    for (auto&& v : convertFromString<std::vector<Item>>(raw, enums)) q->push_back(std::move(v));
    return q;
  } else {
    // Not a compile error: a port of a user type may be fed only from the blackboard.
    detail::throwConversion(text, "a type without convertFromString<T> (specialise it)");
  }
}

template <class T>
T convertFromString(std::string_view text, const EnumTable* enums) {
  return convertFromStringDefault<T>(text, enums);
}

namespace detail {
template <class T, class = void>
struct HasAdlToText : std::false_type {};
template <class T>
struct HasAdlToText<T, std::void_t<decltype(toText(std::declval<const T&>()))>> : std::true_type {};
std::string formatDouble(double d);
}  // namespace detail

/// Text form of a value, for traces, logs and `tree print`.
template <class T>
std::string valueToText(const T& v) {
  if constexpr (std::is_same_v<T, std::string>) {
    return v;
  } else if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_same_v<T, NodeStatus>) {
    return std::string(toString(v));
  } else if constexpr (std::is_enum_v<T>) {
    return std::to_string(static_cast<std::int64_t>(v));
  } else if constexpr (std::is_integral_v<T>) {
    return std::to_string(v);
  } else if constexpr (std::is_floating_point_v<T>) {
    return detail::formatDouble(static_cast<double>(v));
  } else if constexpr (detail::IsVector<T>::value) {
    std::string out;
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ";" : "") + valueToText(v[i]);
    return out;
  } else if constexpr (detail::IsSharedQueue<T>::value) {
    std::string out;
    if (v)
      for (std::size_t i = 0; i < v->size(); ++i) out += (i ? ";" : "") + valueToText((*v)[i]);
    return out;
  } else if constexpr (detail::HasAdlToText<T>::value) {
    return toText(v);
  } else {
    return "<value>";
  }
}

}  // namespace dronebee::bt
