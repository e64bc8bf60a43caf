#include "bt_core/script/lexer.hpp"

#include <cctype>

#include "bt_core/script/syntax_error.hpp"

namespace dronebee::bt::script {

namespace {
bool isIdentStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '@';
}
bool isIdentChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool isDigit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

// Longest first, so ":=" wins over ":" and "<=" over "<".
constexpr std::string_view kOperators[] = {":=", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&",
                                           "||", "..", "=",  "+",  "-",  "*",  "/",  "<",  ">",  "!",
                                           "?",  ":",  "(",  ")",  "&",  "|",  "^",  "~"};
}  // namespace

std::vector<Token> tokenize(std::string_view src) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < src.size()) {
    const char c = src[i];
    const std::size_t col = i + 1;
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == ';') {
      out.push_back({TokenKind::Semicolon, ";", col});
      ++i;
    } else if (c == '\'' || c == '"') {
      const char quote = c;
      std::size_t j = i + 1;
      while (j < src.size() && src[j] != quote) ++j;
      if (j >= src.size()) throw ScriptSyntaxError(col, "unterminated string");
      out.push_back({TokenKind::String, std::string(src.substr(i + 1, j - i - 1)), col});
      i = j + 1;
    } else if (isDigit(c) || (c == '.' && i + 1 < src.size() && isDigit(src[i + 1]))) {
      std::size_t j = i;
      bool real = false;
      if (c == '0' && j + 1 < src.size() && (src[j + 1] == 'x' || src[j + 1] == 'X')) {
        j += 2;
        while (j < src.size() && std::isxdigit(static_cast<unsigned char>(src[j]))) ++j;
        if (j == i + 2) throw ScriptSyntaxError(col, "hexadecimal number without digits");
      } else {
        while (j < src.size() && isDigit(src[j])) ++j;
        // "1..2" is concatenation, not a real number
        if (j < src.size() && src[j] == '.' && !(j + 1 < src.size() && src[j + 1] == '.')) {
          real = true;
          ++j;
          while (j < src.size() && isDigit(src[j])) ++j;
        }
        if (j < src.size() && (src[j] == 'e' || src[j] == 'E')) {
          std::size_t k = j + 1;
          if (k < src.size() && (src[k] == '+' || src[k] == '-')) ++k;
          if (k < src.size() && isDigit(src[k])) {
            real = true;
            j = k;
            while (j < src.size() && isDigit(src[j])) ++j;
          }
        }
      }
      if (j < src.size() && isIdentStart(src[j]))
        throw ScriptSyntaxError(j + 1, "malformed number '" + std::string(src.substr(i, j - i + 1)) + "'");
      out.push_back({real ? TokenKind::Real : TokenKind::Integer, std::string(src.substr(i, j - i)), col});
      i = j;
    } else if (isIdentStart(c)) {
      std::size_t j = i + 1;
      while (j < src.size() && isIdentChar(src[j])) ++j;
      std::string word(src.substr(i, j - i));
      if (word == "@") throw ScriptSyntaxError(col, "'@' must be followed by a key name");
      const TokenKind kind = word == "true"    ? TokenKind::True
                             : word == "false" ? TokenKind::False
                                               : TokenKind::Identifier;
      out.push_back({kind, std::move(word), col});
      i = j;
    } else {
      bool matched = false;
      for (std::string_view op : kOperators) {
        if (src.substr(i, op.size()) == op) {
          out.push_back({TokenKind::Operator, std::string(op), col});
          i += op.size();
          matched = true;
          break;
        }
      }
      if (!matched) throw ScriptSyntaxError(col, std::string("unexpected character '") + c + "'");
    }
  }
  out.push_back({TokenKind::End, "", src.size() + 1});
  return out;
}

}  // namespace dronebee::bt::script
