#pragma once
#include <stdexcept>
#include <string>

namespace dronebee::bt::script {

/// A script that does not parse. what() names the column and what was expected.
class ScriptSyntaxError : public std::runtime_error {
 public:
  ScriptSyntaxError(std::size_t column, const std::string& message)
      : std::runtime_error("script column " + std::to_string(column) + ": " + message), column_(column) {}
  std::size_t column() const { return column_; }

 private:
  std::size_t column_;
};

}  // namespace dronebee::bt::script
