#pragma once
// The range a configuration number may take, declared once next to its key and used by both the
// YAML loader that reads the key and the command-line option that overrides it, so that both
// accept the same values and word their errors alike ("must be in [0, 1], got 2"). NaN and
// infinities are never inside a Bound. Light on purpose (no yaml-cpp, no CLI11).
#include <limits>
#include <string>

namespace dronebee::config {

struct Bound {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  bool whole = false;              // a whole number
  bool has_special = false;        // one value outside the range that also means something
  double special = 0.0;            // e.g. -1
  const char* special_means = "";  // e.g. "never"

  /// [lo, hi].
  static constexpr Bound closed(double lo, double hi) { return Bound{lo, hi}; }
  /// >= lo.
  static constexpr Bound atLeast(double lo) { return Bound{lo, kInf}; }
  /// > lo.
  static constexpr Bound above(double lo) { return Bound{lo, kInf, true}; }
  /// (lo, hi].
  static constexpr Bound aboveUpTo(double lo, double hi) { return Bound{lo, hi, true}; }
  /// Any finite number.
  static constexpr Bound finite() { return Bound{}; }
  /// A whole number in [lo, hi].
  static constexpr Bound wholeIn(double lo, double hi = kInf) { return Bound{lo, hi, false, false, true}; }
  /// This bound, or exactly `value` (which means `means`: "-1 (never) or >= 0").
  constexpr Bound orExactly(double value, const char* means) const {
    Bound b = *this;
    b.has_special = true;
    b.special = value;
    b.special_means = means;
    return b;
  }

  /// Whether `x` is allowed (never NaN or an infinity).
  bool admits(double x) const;
  /// "in [0, 1]", "> 0", "a whole number >= 0", "-1 (never) or >= 0".
  std::string describe() const;
  /// "" when `x` is allowed, else "must be DESCRIPTION, got X".
  std::string check(double x) const;
};

/// `x` as it is best shown in a message: "2", "0.5", "1e-09", "nan".
std::string showNumber(double x);

}  // namespace dronebee::config
