#pragma once
// The values scripts compute with: nothing (unset), bool, integer, real, string. Typed blackboard
// entries convert to and from these at the script boundary.
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

namespace dronebee::bt {

class ScriptValue {
 public:
  ScriptValue() = default;
  ScriptValue(bool b) : v_(b) {}                      // NOLINT: implicit by design
  ScriptValue(std::int64_t i) : v_(i) {}              // NOLINT
  ScriptValue(int i) : v_(std::int64_t{i}) {}         // NOLINT
  ScriptValue(double d) : v_(d) {}                    // NOLINT
  ScriptValue(std::string s) : v_(std::move(s)) {}    // NOLINT
  ScriptValue(const char* s) : v_(std::string(s)) {}  // NOLINT

  /// Reads XML text the way a user means it: "3" is an int, "0.5" a real, "true" a bool,
  /// anything else a string.
  static ScriptValue fromText(std::string_view text);

  bool empty() const { return v_.index() == 0; }
  bool isBool() const { return v_.index() == 1; }
  bool isInt() const { return v_.index() == 2; }
  bool isReal() const { return v_.index() == 3; }
  bool isNumber() const { return isInt() || isReal(); }
  bool isString() const { return v_.index() == 4; }

  bool asBool() const { return std::get<bool>(v_); }
  std::int64_t asInt() const { return std::get<std::int64_t>(v_); }
  double asReal() const { return std::get<double>(v_); }
  const std::string& asString() const { return std::get<std::string>(v_); }
  /// Numbers only.
  double toDouble() const { return isInt() ? static_cast<double>(asInt()) : asReal(); }

  /// "bool", "int", "real", "string" or "empty": used in error messages.
  const char* typeName() const;
  /// Human-readable text (strings unquoted).
  std::string toText() const;

  friend bool operator==(const ScriptValue& a, const ScriptValue& b) { return a.v_ == b.v_; }

 private:
  std::variant<std::monostate, bool, std::int64_t, double, std::string> v_;
};

/// A number as BT.CPP prints it for a std::string reader (std::to_string): 3 is "3", 3.5 is
/// "3.500000". Used where a script stores a number in a string-typed entry, so string ports read
/// the same text as under BT.CPP.
std::string btcppNumberText(const ScriptValue& number);

}  // namespace dronebee::bt
