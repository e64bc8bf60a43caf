#pragma once
// A small, strict argument parser shared by every subcommand: `--name value`, `--name=value`,
// `--flag`, and positionals. Unknown or malformed options are errors, reported once, clearly.
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dronebee::apps {

class CliError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `path` opened for writing (truncated), or CliError("cannot write PATH").
std::ofstream openOutputFile(const std::string& path);

class CliArgs {
 public:
  /// `args` excludes the program name and the command path.
  CliArgs(std::vector<std::string> args, std::string command_name);

  /// Declares the options the command accepts; call before reading. Flags take no value.
  void declare(const std::vector<std::string>& options_with_value,
               const std::vector<std::string>& flags) const;

  const std::vector<std::string>& positionals() const { return positionals_; }
  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::string valueOr(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;
  long long integer(const std::string& name, long long fallback) const;
  const std::string& commandName() const { return command_name_; }

 private:
  std::vector<std::string> raw_;
  std::string command_name_;
  mutable std::vector<std::string> positionals_;
  mutable std::map<std::string, std::string> values_;
  mutable std::map<std::string, bool> flags_;
};

}  // namespace dronebee::apps
