#pragma once
// Subcommands of the `dronebee` CLI register themselves here, one file per command under
// apps/commands/, so adding a command never touches the dispatcher.
#include <functional>
#include <string>
#include <vector>

#include "apps/cli_args.hpp"

namespace dronebee::apps {

struct Command {
  std::vector<std::string> path;  // e.g. {"tree", "validate"}
  std::string usage;              // e.g. "FILE... "
  std::string summary;            // one line for `dronebee --help`
  std::function<int(const CliArgs&)> run;  // exit code
};

/// All registered commands, in registration order.
std::vector<Command>& commandRegistry();

struct CommandRegistrar {
  explicit CommandRegistrar(Command command) { commandRegistry().push_back(std::move(command)); }
};

}  // namespace dronebee::apps

#define DRONEBEE_CONCAT_INNER(a, b) a##b
#define DRONEBEE_CONCAT(a, b) DRONEBEE_CONCAT_INNER(a, b)
/// DRONEBEE_REGISTER_COMMAND(Command{{"tree", "validate"}, "FILE...", "check trees", &fn});
#define DRONEBEE_REGISTER_COMMAND(...)                                                   \
  static const ::dronebee::apps::CommandRegistrar DRONEBEE_CONCAT(dronebee_command_, \
                                                                  __LINE__)(__VA_ARGS__)
