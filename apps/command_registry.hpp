#pragma once
// Sub-commands of the `dronebee` CLI register themselves here, one file per command under
// apps/commands/: each declares its options on the CLI::App that main.cpp made for it and
// returns what runs once they are parsed, so adding a command never touches the dispatcher.
// CLI11 is only forward-declared: its header is included by the .cpp files that use it.
#include <functional>
#include <string>
#include <vector>

#include "apps/cli_common.hpp"

namespace CLI {
class App;
}

namespace dronebee::apps {

/// What a command runs once its options are parsed; returns the exit code (ExitCode).
using CommandRun = std::function<int()>;

struct Command {
  std::vector<std::string> path;  // e.g. {"tree", "validate"}
  std::string summary;            // one line, in the parent's --help
  /// Declares the command's options and positionals on `app` (bound to state that the returned
  /// CommandRun reads). Empty for a group ("tree", "sim", ...) that only holds sub-commands.
  std::function<CommandRun(CLI::App& app)> define;
};

/// All registered commands and groups, in registration order.
std::vector<Command>& commandRegistry();

struct CommandRegistrar {
  explicit CommandRegistrar(Command command) { commandRegistry().push_back(std::move(command)); }
};

}  // namespace dronebee::apps

#define DRONEBEE_CONCAT_INNER(a, b) a##b
#define DRONEBEE_CONCAT(a, b) DRONEBEE_CONCAT_INNER(a, b)
/// DRONEBEE_REGISTER_COMMAND(Command{{"tree", "validate"}, "check trees", &defineValidate});
#define DRONEBEE_REGISTER_COMMAND(...) \
  static const ::dronebee::apps::CommandRegistrar DRONEBEE_CONCAT(dronebee_command_, __LINE__)(__VA_ARGS__)
