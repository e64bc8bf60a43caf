#include "bt_core/script_value.hpp"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstdlib>

namespace dronebee::bt {

ScriptValue ScriptValue::fromText(std::string_view text) {
  if (text == "true") return true;
  if (text == "false") return false;
  if (!text.empty()) {
    std::int64_t i = 0;
    auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), i);
    if (ec == std::errc() && p == text.data() + text.size()) return i;
    const std::string s(text);
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    if (end == s.c_str() + s.size() && !std::isspace(static_cast<unsigned char>(s[0]))) return d;
  }
  return std::string(text);
}

const char* ScriptValue::typeName() const {
  switch (v_.index()) {
    case 1:
      return "bool";
    case 2:
      return "int";
    case 3:
      return "real";
    case 4:
      return "string";
    default:
      return "empty";
  }
}

std::string ScriptValue::toText() const {
  switch (v_.index()) {
    case 1:
      return asBool() ? "true" : "false";
    case 2:
      return std::to_string(asInt());
    case 3: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", asReal());
      return buf;
    }
    case 4:
      return asString();
    default:
      return "";
  }
}

std::string btcppNumberText(const ScriptValue& number) {
  // BT.CPP's Any converts int64 and double to std::string with std::to_string, "%f" for doubles
  return number.isInt() ? std::to_string(number.asInt()) : std::to_string(number.asReal());
}

}  // namespace dronebee::bt
