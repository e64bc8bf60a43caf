#include "bt_core/script/ast.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace dronebee::bt::script {

namespace {
// Scripts can double a string in a loop of statements ("s += s; s += s; ..."): without a cap, a
// one-line script exhausts memory (found by libFuzzer). A mission script never needs more.
constexpr std::size_t kMaxStringLength = 1 << 20;

ScriptValue concatenated(const std::string& a, const std::string& b) {
  if (a.size() + b.size() > kMaxStringLength)
    throw RuntimeError("script: string longer than " + std::to_string(kMaxStringLength) + " bytes");
  return a + b;
}

[[noreturn]] void typeError(const char* op, const ScriptValue& a, const ScriptValue& b) {
  throw RuntimeError(std::string("script: operator '") + op + "' cannot combine " + a.typeName() + " (" + a.toText() +
                     ") and " + b.typeName() + " (" + b.toText() + ")");
}

const char* spelling(BinaryOp op) {
  switch (op) {
    case BinaryOp::Add:
      return "+";
    case BinaryOp::Sub:
      return "-";
    case BinaryOp::Mul:
      return "*";
    case BinaryOp::Div:
      return "/";
    case BinaryOp::Concat:
      return "..";
    case BinaryOp::Equal:
      return "==";
    case BinaryOp::NotEqual:
      return "!=";
    case BinaryOp::Less:
      return "<";
    case BinaryOp::LessEqual:
      return "<=";
    case BinaryOp::Greater:
      return ">";
    case BinaryOp::GreaterEqual:
      return ">=";
    case BinaryOp::And:
      return "&&";
    case BinaryOp::Or:
      return "||";
    case BinaryOp::BitAnd:
      return "&";
    case BinaryOp::BitOr:
      return "|";
    case BinaryOp::BitXor:
      return "^";
  }
  return "?";
}

// Integer arithmetic is checked: a result that does not fit in 64 bits is a script error (the
// node's path is added by TreeNode::executeTick), never undefined behaviour. BT.CPP computes
// + - * / and unary - in double (scripting/operators.hpp casts both operands to double), so there
// INT64_MAX + 1 gives a rounded 9.2233720368547758e18 and 1 / 0 gives inf; here integers stay
// integers (exact where BT.CPP's doubles are, below 2^53), so a result out of range is refused
// rather than rounded, and an integer division by zero is an error. The script language has no
// % and no shifts (neither has BT.CPP's).
[[noreturn]] void overflow(const char* op, std::int64_t x, std::int64_t y) {
  throw RuntimeError("script: integer overflow: " + std::to_string(x) + " " + op + " " + std::to_string(y) +
                     " does not fit in 64 bits");
}

std::int64_t checkedArithmetic(BinaryOp op, std::int64_t x, std::int64_t y) {
  std::int64_t r = 0;
  switch (op) {
    case BinaryOp::Add:
      if (__builtin_add_overflow(x, y, &r)) overflow("+", x, y);
      return r;
    case BinaryOp::Sub:
      if (__builtin_sub_overflow(x, y, &r)) overflow("-", x, y);
      return r;
    default:
      if (__builtin_mul_overflow(x, y, &r)) overflow("*", x, y);
      return r;
  }
}

// A string compared with a number is read as a number when it is one (BT.CPP does the same).
bool asNumber(const ScriptValue& v, double& out) {
  if (v.isNumber()) {
    out = v.toDouble();
    return true;
  }
  if (v.isString()) {
    char* end = nullptr;
    const std::string& s = v.asString();
    out = std::strtod(s.c_str(), &end);
    return !s.empty() && end == s.c_str() + s.size();
  }
  return false;
}

ScriptValue compare(BinaryOp op, const ScriptValue& a, const ScriptValue& b) {
  int order = 0;  // -1, 0, 1
  double x = 0, y = 0;
  if (a.isInt() && b.isInt()) {
    order = a.asInt() < b.asInt() ? -1 : (a.asInt() > b.asInt() ? 1 : 0);
  } else if ((a.isNumber() || b.isNumber()) && asNumber(a, x) && asNumber(b, y)) {
    order = x < y ? -1 : (x > y ? 1 : 0);
  } else if (a.isString() && b.isString()) {
    const int c = a.asString().compare(b.asString());
    order = c < 0 ? -1 : (c > 0 ? 1 : 0);
  } else if (a.isBool() && b.isBool() && (op == BinaryOp::Equal || op == BinaryOp::NotEqual)) {
    order = a.asBool() == b.asBool() ? 0 : 1;
  } else {
    typeError(spelling(op), a, b);
  }
  switch (op) {
    case BinaryOp::Equal:
      return order == 0;
    case BinaryOp::NotEqual:
      return order != 0;
    case BinaryOp::Less:
      return order < 0;
    case BinaryOp::LessEqual:
      return order <= 0;
    case BinaryOp::Greater:
      return order > 0;
    default:
      return order >= 0;
  }
}
}  // namespace

bool truthOf(const ScriptValue& v) {
  if (v.isBool()) return v.asBool();
  if (v.isInt()) return v.asInt() != 0;
  if (v.isReal()) return v.asReal() != 0.0;
  throw RuntimeError(std::string("script: a ") + v.typeName() + " (" + v.toText() + ") is not a condition");
}

ScriptValue Variable::eval() const {
  if (!entry->hasValue()) {
    if (!entry->exists()) throw RuntimeError("script: unknown variable '" + name + "'");
    throw RuntimeError("script: variable '" + name + "' has no value yet");
  }
  return entry->toScript();
}

ScriptValue Unary::eval() const {
  const ScriptValue v = operand->eval();
  switch (op) {
    case UnaryOp::Negate:
      if (v.isInt()) {
        if (v.asInt() == std::numeric_limits<std::int64_t>::min())
          throw RuntimeError("script: integer overflow: -(" + v.toText() + ") does not fit in 64 bits");
        return -v.asInt();
      }
      if (v.isReal()) return -v.asReal();
      break;
    case UnaryOp::Not:
      return !truthOf(v);
    case UnaryOp::BitNot:
      if (v.isInt()) return ~v.asInt();
      break;
  }
  throw RuntimeError(std::string("script: unary operator cannot apply to ") + v.typeName() + " (" + v.toText() + ")");
}

ScriptValue applyBinary(BinaryOp op, const ScriptValue& a, const ScriptValue& b) {
  switch (op) {
    case BinaryOp::Add:
    case BinaryOp::Sub:
    case BinaryOp::Mul:
    case BinaryOp::Div: {
      if (!a.isNumber() || !b.isNumber()) typeError(spelling(op), a, b);
      if (a.isInt() && b.isInt()) {
        const std::int64_t x = a.asInt(), y = b.asInt();
        if (op != BinaryOp::Div) return checkedArithmetic(op, x, y);
        if (y == 0) throw RuntimeError("script: integer division by zero: " + std::to_string(x) + " / 0");
        // the one quotient out of range (and x % -1 traps on x86 for this x)
        if (x == std::numeric_limits<std::int64_t>::min() && y == -1) overflow("/", x, y);
        if (x % y == 0) return x / y;
        return static_cast<double>(x) / static_cast<double>(y);
      }
      const double x = a.toDouble(), y = b.toDouble();
      if (op == BinaryOp::Add) return x + y;
      if (op == BinaryOp::Sub) return x - y;
      if (op == BinaryOp::Mul) return x * y;
      return x / y;
    }
    case BinaryOp::Concat:
      return concatenated(a.toText(), b.toText());
    case BinaryOp::BitAnd:
    case BinaryOp::BitOr:
    case BinaryOp::BitXor: {
      if (!a.isInt() || !b.isInt()) typeError(spelling(op), a, b);
      if (op == BinaryOp::BitAnd) return a.asInt() & b.asInt();
      if (op == BinaryOp::BitOr) return a.asInt() | b.asInt();
      return a.asInt() ^ b.asInt();
    }
    case BinaryOp::And:
      return truthOf(a) && truthOf(b);
    case BinaryOp::Or:
      return truthOf(a) || truthOf(b);
    default:
      return compare(op, a, b);
  }
}

ScriptValue Binary::eval() const {
  // && and || short-circuit, so "has_target && target_id > 0" is safe when has_target is false
  if (op == BinaryOp::And) return truthOf(lhs->eval()) && truthOf(rhs->eval());
  if (op == BinaryOp::Or) return truthOf(lhs->eval()) || truthOf(rhs->eval());
  return applyBinary(op, lhs->eval(), rhs->eval());
}

ScriptValue Ternary::eval() const {
  return truthOf(cond->eval()) ? then->eval() : otherwise->eval();
}

ScriptValue Assignment::eval() const {
  Entry& e = *target->entry;
  ScriptValue v = value->eval();
  switch (op) {
    case AssignOp::Create:
      break;
    case AssignOp::Assign:
      if (!e.exists())
        throw RuntimeError("script: variable '" + target->name + "' does not exist; use ':=' to create it");
      break;
    default: {
      const ScriptValue old = target->eval();
      const BinaryOp bop = op == AssignOp::Add   ? BinaryOp::Add
                           : op == AssignOp::Sub ? BinaryOp::Sub
                           : op == AssignOp::Mul ? BinaryOp::Mul
                                                 : BinaryOp::Div;
      // "name += 'x'" on strings concatenates, as users expect
      v = (bop == BinaryOp::Add && old.isString() && v.isString()) ? concatenated(old.asString(), v.asString())
                                                                   : applyBinary(bop, old, v);
    }
  }
  e.setFromScript(v);
  return v;
}

}  // namespace dronebee::bt::script
