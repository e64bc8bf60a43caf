// `dronebee`: a thin front over the runtime. Builds one CLI11 command tree from the registered
// commands (apps/commands/), parses the command line against it and runs the command it names.
#include <algorithm>
#include <exception>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "apps/suggest.hpp"
#include "runtime/data_files.hpp"

namespace dronebee::apps {
namespace {

struct CommandTree {
  CLI::App root{"Drone-Bee: behavior-tree missions for an apple-harvesting drone, flown in an embedded simulator.",
                "dronebee"};
  std::map<const CLI::App*, CommandRun> runs;  // the leaves; a group has none
};

std::string filesHelp() {
  std::string text =
      "Files: a config, world or tree is looked for as given (relative to the working directory),\n"
      "then in each folder of $DRONEBEE_CONFIG_DIR (':'-separated, laid out like the repository:\n"
      "configs/, trees/), then in the source tree";
#ifdef DRONEBEE_SOURCE_DIR
  text += std::string(" (") + DRONEBEE_SOURCE_DIR + ")";
#endif
  return text + ".\nPaths a mission YAML names are looked for beside it (and above) first.\n";
}

void build(CommandTree& tree) {
  std::vector<Command> commands = commandRegistry();
  // By path: groups before their commands, and one order whatever the link order of the files.
  std::stable_sort(commands.begin(), commands.end(),
                   [](const Command& a, const Command& b) { return a.path < b.path; });
  CLI::App& root = tree.root;
  root.allow_extras();            // inherited: main.cpp reports what no option took, with the nearest name
  root.require_subcommand(0, 1);  // one command; a later word is never read as a second one
  root.get_formatter()->column_width(36);
  root.option_defaults()->always_capture_default();  // --help shows each option's default
  std::map<std::vector<std::string>, CLI::App*> apps{{{}, &root}};
  for (const Command& c : commands) {
    std::vector<std::string> path;
    for (const std::string& word : c.path) {
      CLI::App* parent = apps.at(path);
      path.push_back(word);
      if (!apps.count(path)) {
        CLI::App* app = parent->add_subcommand(word, "");
        app->require_subcommand(0, 1);
        apps[path] = app;
      }
    }
    CLI::App* app = apps.at(path);
    if (!c.summary.empty()) app->description(c.summary);
    if (c.define) tree.runs[app] = c.define(*app);
  }
  // Set last: a sub-command inherits its parent's footer when it is made.
  root.footer("Run 'dronebee COMMAND --help' for a command's options; 'dronebee GROUP' lists a group's commands.\n\n" +
              filesHelp() + "\n" + exitCodesHelp());
}

const CLI::App* selected(const CLI::App& root) {
  const CLI::App* app = &root;
  while (!app->get_subcommands().empty()) app = app->get_subcommands().front();
  return app;
}

std::string commandName(const CLI::App* app) {
  std::string name;
  for (; app; app = app->get_parent()) name = app->get_name() + (name.empty() ? "" : " " + name);
  return name;
}

/// What to say about `arg`, which no option, positional or sub-command of `app` took.
std::string describeUnknown(const CLI::App& app, const std::string& arg) {
  const std::string name = commandName(&app);
  const bool has_subcommands = !app.get_subcommands([](const CLI::App*) { return true; }).empty();
  if (arg.size() > 1 && arg[0] == '-' && arg != "--") {
    const std::string key = arg.substr(0, arg.find('='));
    const bool is_long = key.rfind("--", 0) == 0;
    std::vector<std::string> names;
    for (const CLI::Option* o : app.get_options()) {
      for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
      if (!is_long)
        for (const std::string& n : o->get_snames()) names.push_back("-" + n);
    }
    std::string bare = key.substr(key.find_first_not_of('-'));
    std::vector<std::string> bare_names;
    bare_names.reserve(names.size());
    for (const std::string& n : names) bare_names.push_back(n.substr(n.find_first_not_of('-')));
    std::string msg = name + ": unknown option " + key;
    if (auto near = nearestName(bare, bare_names)) {
      const auto i = std::find(bare_names.begin(), bare_names.end(), *near) - bare_names.begin();
      msg += "; did you mean " + names[static_cast<std::size_t>(i)] + "?";
    }
    return msg;
  }
  if (has_subcommands) {
    std::vector<std::string> words;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      words.push_back(sub->get_name());
    std::string msg = name + ": unknown command '" + arg + "'";
    if (auto near = nearestName(arg, words)) msg += "; did you mean '" + *near + "'?";
    return msg;
  }
  return name + ": unexpected argument '" + arg + "'";
}

/// The first argument nothing took, described, along the chain of selected commands.
std::optional<std::string> unknownArgument(const CLI::App& root) {
  for (const CLI::App* app = &root; app;) {
    const std::vector<std::string> left = app->remaining();
    if (!left.empty()) return describeUnknown(*app, left.front());
    const auto subs = app->get_subcommands();
    app = subs.empty() ? nullptr : subs.front();
  }
  return std::nullopt;
}

int usageError(const std::string& message, const CLI::App& app) {
  std::cerr << message << "\nRun '" << commandName(&app) << " --help' for its usage.\n";
  return kExitUsage;
}

int runCli(std::vector<std::string> args) {
  CommandTree tree;
  build(tree);
  CLI::App& root = tree.root;
  if (args.empty()) {
    std::cerr << root.help();
    return kExitUsage;
  }
  if (args.front() == "help") {  // `dronebee help [COMMAND...]`, as `dronebee [COMMAND...] --help`
    args.erase(args.begin());
    args.emplace_back("--help");
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  try {
    root.parse(args);
  } catch (const CLI::CallForHelp&) {
    std::cout << root.help();  // the help of the command selected
    return kExitSuccess;
  } catch (const CLI::ParseError& e) {
    // A mistyped option explains a missing one ("--out is required" after "--ot DIR"): name it first.
    if (auto unknown = unknownArgument(root)) return usageError(*unknown, *selected(root));
    return usageError(commandName(selected(root)) + ": " + e.what(), *selected(root));
  }
  if (auto unknown = unknownArgument(root)) return usageError(*unknown, *selected(root));
  const CLI::App* command = selected(root);
  const auto run = tree.runs.find(command);
  if (run == tree.runs.end()) {  // a group without its sub-command: what it has
    std::cerr << root.help();
    return kExitUsage;
  }
  const std::string name = commandName(command);
  try {
    return run->second();
  } catch (const CliError& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return kExitUsage;
  }
}

}  // namespace
}  // namespace dronebee::apps

int main(int argc, char** argv) {
#ifdef DRONEBEE_SOURCE_DIR
  dronebee::runtime::setSourceTreeDir(DRONEBEE_SOURCE_DIR);
#endif
  return dronebee::apps::runCli(std::vector<std::string>(argv + 1, argv + argc));
}
