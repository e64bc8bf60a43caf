#include "config/bounds.hpp"

#include <cmath>
#include <cstdio>

namespace dronebee::config {

std::string showNumber(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

bool Bound::admits(double x) const {
  if (!std::isfinite(x)) return false;
  if (has_special && x == special) return true;
  if (whole && x != std::floor(x)) return false;
  if (x < lo || x > hi) return false;
  if ((lo_open && x == lo) || (hi_open && x == hi)) return false;
  return true;
}

std::string Bound::describe() const {
  std::string range;
  if (hi == kInf && lo == -kInf) {
    range = "finite";
  } else if (hi == kInf) {
    range = (lo_open ? "> " : ">= ") + showNumber(lo);
  } else if (lo == -kInf) {
    range = (hi_open ? "< " : "<= ") + showNumber(hi);
  } else {
    range = std::string("in ") + (lo_open ? "(" : "[") + showNumber(lo) + ", " + showNumber(hi) + (hi_open ? ")" : "]");
  }
  if (whole) range = "a whole number " + range;
  if (has_special) range = showNumber(special) + " (" + special_means + ") or " + range;
  return range;
}

std::string Bound::check(double x) const {
  if (admits(x)) return {};
  return "must be " + describe() + ", got " + showNumber(x);
}

}  // namespace dronebee::config
