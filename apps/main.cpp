// `dronebee`: a thin front over the runtime. Dispatches to the longest registered command path.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "apps/command_registry.hpp"

using dronebee::apps::CliArgs;
using dronebee::apps::CliError;
using dronebee::apps::Command;
using dronebee::apps::commandRegistry;

namespace {

void printUsage(std::ostream& out) {
  out << "usage: dronebee COMMAND [ARGS...]\n\ncommands:\n";
  for (const Command& c : commandRegistry()) {
    std::string path;
    for (const auto& p : c.path) path += (path.empty() ? "" : " ") + p;
    out << "  " << path << " " << c.usage << "\n      " << c.summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printUsage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  const Command* best = nullptr;
  for (const Command& c : commandRegistry()) {
    if (c.path.size() > args.size()) continue;
    bool match = true;
    for (std::size_t i = 0; i < c.path.size() && match; ++i) match = c.path[i] == args[i];
    if (match && (!best || c.path.size() > best->path.size())) best = &c;
  }
  if (!best) {
    std::cerr << "dronebee: unknown command '" << args[0] << "'\n";
    printUsage(std::cerr);
    return 2;
  }
  std::string name = "dronebee";
  for (const auto& p : best->path) name += " " + p;
  try {
    CliArgs cli(std::vector<std::string>(args.begin() + best->path.size(), args.end()), name);
    return best->run(cli);
  } catch (const CliError& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 2;
  }
}
