#pragma once
// A compiled script: the code of Script/ScriptCondition/Precondition nodes and of the _skipIf ...
// _post attributes. Compiled once when the tree is built (syntax errors are build errors); its
// variables are bound to blackboard entries then, so evaluation does no lookups.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "bt_core/blackboard.hpp"
#include "bt_core/convert.hpp"
#include "bt_core/script_value.hpp"

namespace dronebee::bt {

namespace script {
struct Expr;
}

class Script {
 public:
  /// Throws script::ScriptSyntaxError. `enums` may be null.
  static std::shared_ptr<const Script> compile(std::string_view source, Blackboard& blackboard, const EnumTable* enums);
  /// Parses without binding (for validation tools and fuzzing). Throws ScriptSyntaxError.
  static void checkSyntax(std::string_view source);

  ~Script();
  /// Runs every statement; returns the value of the last. Throws RuntimeError.
  ScriptValue evaluate() const;
  /// The last statement's value as a condition.
  bool evaluateBool() const;
  const std::string& source() const { return source_; }
  /// Names of the variables the script reads or writes (for validation and tooling).
  const std::vector<std::string>& variables() const { return variables_; }

 private:
  Script() = default;
  std::string source_;
  std::vector<std::unique_ptr<script::Expr>> statements_;
  std::vector<std::string> variables_;
};

}  // namespace dronebee::bt
