#pragma once
// Tokens of the BT.CPP v4 scripting language: numbers, 'strings', identifiers (with an optional
// leading '@' for root-blackboard keys), operators and ';'.
#include <string>
#include <string_view>
#include <vector>

namespace dronebee::bt::script {

enum class TokenKind { Integer, Real, String, Identifier, True, False, Operator, Semicolon, End };

struct Token {
  TokenKind kind;
  std::string text;    // identifier name, string contents, operator spelling, number spelling
  std::size_t column;  // 1-based position in the source, for error messages
};

/// Throws ScriptSyntaxError on a character that starts no token or an unterminated string.
std::vector<Token> tokenize(std::string_view source);

}  // namespace dronebee::bt::script
