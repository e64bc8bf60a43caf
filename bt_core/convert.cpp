#include "bt_core/convert.hpp"

#include <cmath>
#include <cstdio>

namespace dronebee::bt::detail {

void throwConversion(std::string_view text, const char* type) {
  throw RuntimeError("cannot convert '" + std::string(text) + "' to " + type);
}

double parseDouble(std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) throwConversion(text, "number");
  return d;
}

std::int64_t parseInteger(std::string_view text) {
  std::int64_t v = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  int base = 10;
  bool negative = false;
  if (first != last && (*first == '-' || *first == '+')) {
    negative = *first == '-';
    ++first;
  }
  if (last - first > 2 && first[0] == '0' && (first[1] == 'x' || first[1] == 'X')) {
    base = 16;
    first += 2;
  }
  auto [ptr, ec] = std::from_chars(first, last, v, base);
  if (first == last || ec != std::errc() || ptr != last) throwConversion(text, "integer");
  return negative ? -v : v;
}

bool parseBool(std::string_view text) {
  if (text == "true" || text == "True" || text == "TRUE" || text == "1") return true;
  if (text == "false" || text == "False" || text == "FALSE" || text == "0") return false;
  throwConversion(text, "bool");
}

std::int64_t parseEnum(std::string_view text, const EnumTable* enums, const char* type) {
  if (enums) {
    auto it = enums->find(std::string(text));
    if (it != enums->end()) return it->second;
  }
  try {
    return parseInteger(text);
  } catch (const RuntimeError&) {
    throwConversion(text, type);
  }
}

std::string formatDouble(double d) {
  if (std::isnan(d)) return "nan";  // whatever its sign bit ("-nan" from 0.0 / 0.0 on x86)
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", d);
  return buf;
}

}  // namespace dronebee::bt::detail
