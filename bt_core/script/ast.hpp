#pragma once
// Expression tree of a compiled script. Variables hold the blackboard entry they name, resolved
// when the tree was built, so evaluation does no lookups.
#include <memory>
#include <string>
#include <vector>

#include "bt_core/blackboard.hpp"
#include "bt_core/script_value.hpp"

namespace dronebee::bt::script {

struct Expr {
  virtual ~Expr() = default;
  virtual ScriptValue eval() const = 0;
  /// Levels of this expression (a literal 1, "a + b" one more than its deeper operand). Evaluating
  /// and destroying it recurses this deep, so the parser refuses more than
  /// limits::kMaxExpressionDepth.
  int height = 1;
};
using ExprPtr = std::unique_ptr<Expr>;
inline int heightAbove(const ExprPtr& a, const ExprPtr& b = nullptr, const ExprPtr& c = nullptr) {
  int h = a ? a->height : 0;
  if (b && b->height > h) h = b->height;
  if (c && c->height > h) h = c->height;
  return h + 1;
}

struct Literal final : Expr {
  explicit Literal(ScriptValue v) : value(std::move(v)) {}
  ScriptValue eval() const override { return value; }
  ScriptValue value;
};

struct Variable final : Expr {
  Variable(std::string n, Entry* e) : name(std::move(n)), entry(e) {}
  ScriptValue eval() const override;
  std::string name;
  Entry* entry;
};

enum class UnaryOp { Negate, Not, BitNot };
struct Unary final : Expr {
  Unary(UnaryOp o, ExprPtr e) : op(o), operand(std::move(e)) { height = heightAbove(operand); }
  ScriptValue eval() const override;
  UnaryOp op;
  ExprPtr operand;
};

enum class BinaryOp {
  Add,
  Sub,
  Mul,
  Div,
  Concat,
  Equal,
  NotEqual,
  Less,
  LessEqual,
  Greater,
  GreaterEqual,
  And,
  Or,
  BitAnd,
  BitOr,
  BitXor
};
struct Binary final : Expr {
  Binary(BinaryOp o, ExprPtr l, ExprPtr r) : op(o), lhs(std::move(l)), rhs(std::move(r)) {
    height = heightAbove(lhs, rhs);
  }
  ScriptValue eval() const override;
  BinaryOp op;
  ExprPtr lhs, rhs;
};

struct Ternary final : Expr {
  Ternary(ExprPtr c, ExprPtr a, ExprPtr b) : cond(std::move(c)), then(std::move(a)), otherwise(std::move(b)) {
    height = heightAbove(cond, then, otherwise);
  }
  ScriptValue eval() const override;
  ExprPtr cond, then, otherwise;
};

enum class AssignOp { Create, Assign, Add, Sub, Mul, Div };
struct Assignment final : Expr {
  Assignment(AssignOp o, std::unique_ptr<Variable> t, ExprPtr v) : op(o), target(std::move(t)), value(std::move(v)) {
    height = heightAbove(value);
  }
  ScriptValue eval() const override;
  AssignOp op;
  std::unique_ptr<Variable> target;
  ExprPtr value;
};

/// Applies a binary arithmetic/comparison/logic operator (shared by compound assignment).
ScriptValue applyBinary(BinaryOp op, const ScriptValue& a, const ScriptValue& b);
/// Truth value of a condition: bools, and numbers (non-zero). Throws for strings and empties.
bool truthOf(const ScriptValue& v);

}  // namespace dronebee::bt::script
