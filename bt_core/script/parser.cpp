// Recursive-descent parser for the scripting language, lowest precedence first:
//   assignment (:= = += -= *= /=, right-assoc) < ternary ?: < || < && < | < ^ < & < == != <
//   < <= > >= < .. (concat) < + - < * / < unary - ! ~ < literals, variables, ( ... )
#include <functional>

#include "bt_core/limits.hpp"
#include "bt_core/script/ast.hpp"
#include "bt_core/script/lexer.hpp"
#include "bt_core/script/script.hpp"
#include "bt_core/script/syntax_error.hpp"

namespace dronebee::bt {

using namespace script;

namespace {

// Both refuse, never overflow the stack: kMaxDepth the parser's own recursion (parentheses,
// unary operators, right-associative ?: and assignments), limits::kMaxExpressionDepth the height
// of the tree it builds (a left-associative chain "1+1+...+1" is parsed in a loop, but evaluated
// and destroyed recursively).
constexpr int kMaxDepth = 128;

class Parser {
 public:
  using Resolver = std::function<Entry*(const std::string&)>;
  Parser(std::vector<Token> tokens, Resolver resolve, const EnumTable* enums, std::vector<std::string>& variables)
      : tokens_(std::move(tokens)), resolve_(std::move(resolve)), enums_(enums), variables_(variables) {}

  std::vector<ExprPtr> parseProgram() {
    std::vector<ExprPtr> out;
    while (peek().kind != TokenKind::End) {
      if (peek().kind == TokenKind::Semicolon) {
        ++pos_;
        continue;
      }
      out.push_back(expression());
      if (peek().kind != TokenKind::Semicolon && peek().kind != TokenKind::End)
        fail("expected ';' or end of script, found '" + peek().text + "'");
    }
    if (out.empty()) throw ScriptSyntaxError(1, "empty script");
    return out;
  }

 private:
  const Token& peek(std::size_t ahead = 0) const { return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)]; }
  bool isOp(std::string_view op, std::size_t ahead = 0) const {
    return peek(ahead).kind == TokenKind::Operator && peek(ahead).text == op;
  }
  bool accept(std::string_view op) {
    if (!isOp(op)) return false;
    ++pos_;
    return true;
  }
  [[noreturn]] void fail(const std::string& msg) const { throw ScriptSyntaxError(peek().column, msg); }

  /// Refuses an expression taller than limits::kMaxExpressionDepth (at the current token).
  ExprPtr bounded(ExprPtr e) const {
    if (e->height > limits::kMaxExpressionDepth)
      fail("expression nested deeper than " + std::to_string(limits::kMaxExpressionDepth) +
           " operations (a chain of operators counts one level per operator): split it into statements");
    return e;
  }

  struct DepthGuard {
    explicit DepthGuard(Parser& p) : parser(p) {
      if (++parser.depth_ > kMaxDepth) parser.fail("expression nested too deeply");
    }
    ~DepthGuard() { --parser.depth_; }
    Parser& parser;
  };

  std::unique_ptr<Variable> variable(const std::string& name) {
    variables_.push_back(name);
    return std::make_unique<Variable>(name, resolve_(name));
  }

  ExprPtr expression() {
    DepthGuard guard(*this);
    if (peek().kind == TokenKind::Identifier && peek(1).kind == TokenKind::Operator) {
      static const std::pair<std::string_view, AssignOp> kAssign[] = {{":=", AssignOp::Create}, {"=", AssignOp::Assign},
                                                                      {"+=", AssignOp::Add},    {"-=", AssignOp::Sub},
                                                                      {"*=", AssignOp::Mul},    {"/=", AssignOp::Div}};
      for (const auto& [spelling, op] : kAssign) {
        if (peek(1).text == spelling) {
          const std::string name = peek().text;
          if (enums_ && enums_->count(name)) fail("cannot assign to the enum value '" + name + "'");
          pos_ += 2;
          auto target = variable(name);
          return bounded(std::make_unique<Assignment>(op, std::move(target), expression()));
        }
      }
    }
    ExprPtr cond = binary(0);
    if (accept("?")) {
      ExprPtr a = expression();
      if (!accept(":")) fail("expected ':' in a ?: expression");
      ExprPtr b = expression();
      return bounded(std::make_unique<Ternary>(std::move(cond), std::move(a), std::move(b)));
    }
    if (peek().kind == TokenKind::Operator && (peek().text == "=" || peek().text == ":="))
      fail("only a variable can be assigned to");
    return cond;
  }

  // Binary levels, from loosest to tightest.
  ExprPtr binary(int level) {
    static const std::vector<std::vector<std::pair<std::string_view, BinaryOp>>> kLevels = {
        {{"||", BinaryOp::Or}},
        {{"&&", BinaryOp::And}},
        {{"|", BinaryOp::BitOr}},
        {{"^", BinaryOp::BitXor}},
        {{"&", BinaryOp::BitAnd}},
        {{"==", BinaryOp::Equal}, {"!=", BinaryOp::NotEqual}},
        {{"<=", BinaryOp::LessEqual}, {">=", BinaryOp::GreaterEqual}, {"<", BinaryOp::Less}, {">", BinaryOp::Greater}},
        {{"..", BinaryOp::Concat}},
        {{"+", BinaryOp::Add}, {"-", BinaryOp::Sub}},
        {{"*", BinaryOp::Mul}, {"/", BinaryOp::Div}},
    };
    if (level == static_cast<int>(kLevels.size())) return unary();
    DepthGuard guard(*this);
    ExprPtr lhs = binary(level + 1);
    while (true) {
      bool matched = false;
      for (const auto& [spelling, op] : kLevels[level]) {
        if (isOp(spelling)) {
          ++pos_;
          lhs = bounded(std::make_unique<Binary>(op, std::move(lhs), binary(level + 1)));
          matched = true;
          break;
        }
      }
      if (!matched) return lhs;
    }
  }

  ExprPtr unary() {
    DepthGuard guard(*this);
    if (accept("-")) return bounded(std::make_unique<Unary>(UnaryOp::Negate, unary()));
    if (accept("!")) return bounded(std::make_unique<Unary>(UnaryOp::Not, unary()));
    if (accept("~")) return bounded(std::make_unique<Unary>(UnaryOp::BitNot, unary()));
    return primary();
  }

  ExprPtr primary() {
    const Token& t = peek();
    switch (t.kind) {
      case TokenKind::Integer: {
        ++pos_;
        try {
          return std::make_unique<Literal>(ScriptValue(detail::parseInteger(t.text)));
        } catch (const RuntimeError&) {
          throw ScriptSyntaxError(t.column, "integer out of range '" + t.text + "'");
        }
      }
      case TokenKind::Real:
        ++pos_;
        return std::make_unique<Literal>(ScriptValue(std::strtod(t.text.c_str(), nullptr)));
      case TokenKind::String:
        ++pos_;
        return std::make_unique<Literal>(ScriptValue(t.text));
      case TokenKind::True:
        ++pos_;
        return std::make_unique<Literal>(ScriptValue(true));
      case TokenKind::False:
        ++pos_;
        return std::make_unique<Literal>(ScriptValue(false));
      case TokenKind::Identifier: {
        ++pos_;
        if (enums_) {
          if (auto it = enums_->find(t.text); it != enums_->end())
            return std::make_unique<Literal>(ScriptValue(it->second));
        }
        return variable(t.text);
      }
      case TokenKind::Operator:
        if (t.text == "(") {
          ++pos_;
          ExprPtr inner = expression();
          if (!accept(")")) fail("expected ')'");
          return inner;
        }
        fail("unexpected '" + t.text + "'");
      case TokenKind::Semicolon:
      case TokenKind::End:
        fail("expression expected");
    }
    fail("expression expected");
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  Resolver resolve_;
  const EnumTable* enums_;
  std::vector<std::string>& variables_;
};

}  // namespace

Script::~Script() = default;

std::shared_ptr<const Script> Script::compile(std::string_view source, Blackboard& blackboard, const EnumTable* enums) {
  std::shared_ptr<Script> s(new Script());
  s->source_ = std::string(source);
  Parser parser(
      tokenize(source),
      [&blackboard](const std::string& name) {
        return &blackboard.declare(name, anyTypeInfo(), /*materialize=*/false);
      },
      enums, s->variables_);
  s->statements_ = parser.parseProgram();
  return s;
}

void Script::checkSyntax(std::string_view source) {
  auto scratch = Blackboard::create();
  compile(source, *scratch, nullptr);
}

ScriptValue Script::evaluate() const {
  ScriptValue last;
  for (const auto& st : statements_) last = st->eval();
  return last;
}

bool Script::evaluateBool() const {
  return truthOf(evaluate());
}

}  // namespace dronebee::bt
