// `dronebee tree validate | run | models | print`: mission trees without a drone.
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "apps/option_checks.hpp"
#include "apps/tree_session.hpp"
#include "bt_core/factory.hpp"
#include "bt_core/loggers/console_logger.hpp"
#include "bt_core/loggers/jsonl_trace_logger.hpp"
#include "bt_core/model_export.hpp"
#include "bt_core/tree_printer.hpp"
#include "runtime/data_files.hpp"

namespace dronebee::apps {
namespace {

using bt::BehaviorTreeFactory;
using bt::BuildError;
using bt::NodeStatus;

struct ValidateOptions {
  std::vector<std::string> files;
  bool quiet = false;
};

int validate(const ValidateOptions& o) {
  int failures = 0;
  for (const std::string& given : o.files) {
    BehaviorTreeFactory factory;
    factory.allowUnimplementedNodes(true);  // leaves declared in <TreeNodesModel> are fine here
    try {
      const std::string file = runtime::findDataFile(given);
      factory.registerBehaviorTreeFromFile(file);
      // Each tree built as few times as it can be (a chain of subtrees once, not once per
      // reference), so validating a deep file costs what building it once does.
      const BehaviorTreeFactory::Validation v = factory.validateTrees();
      for (const auto& w : v.warnings) std::cerr << file << ": warning: " << w << "\n";
      if (!o.quiet) std::cout << file << ": OK (" << v.trees << " trees, " << v.nodes << " nodes as instantiated)\n";
    } catch (const std::runtime_error& e) {  // a BuildError, or a file found nowhere
      std::cerr << e.what() << "\n";
      ++failures;
    }
  }
  return failures ? kExitFailure : kExitSuccess;
}

CommandRun defineValidate(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  app.add_option("FILE", o->files, "tree XML files")->default_str("")->required();
  app.add_flag("--quiet", o->quiet, "print only errors and warnings");
  return [o] { return validate(*o); };
}

struct RunOptions {
  TreeSessionOptions session;
  std::string trace;
  bool quiet = false;
  bool show_idle = false;
};

int run(const RunOptions& o) {
  TreeSession session;
  try {
    session.load(o.session);
  } catch (const BuildError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  }
  bt::Tree& tree = session.tree;
  for (const auto& w : tree.warnings()) std::cerr << "warning: " << w << "\n";

  bt::ConsoleLogger console(std::cout, o.show_idle);
  if (!o.quiet) tree.addObserver(console);
  std::ofstream trace_file;
  std::unique_ptr<bt::JsonlTraceLogger> trace;
  if (!o.trace.empty()) {
    trace_file = openOutputFile(o.trace);
    trace = std::make_unique<bt::JsonlTraceLogger>(trace_file);
    tree.addObserver(*trace);
  }

  NodeStatus status = NodeStatus::RUNNING;
  try {
    status = session.tickUntilDone();
  } catch (const bt::NodeError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  }
  const double t = bt::toSeconds(session.clock->now());
  if (status == NodeStatus::RUNNING) {
    tree.haltTree();
    std::cerr << "error: still RUNNING after " << o.session.max_ticks << " ticks (" << t << " s of clock); halted\n";
    return kExitUsage;
  }
  std::cout << "result: " << bt::toString(status) << " after " << tree.tickCount() << " ticks, " << t
            << " s of clock\n";
  return status == NodeStatus::SUCCESS ? kExitSuccess : kExitFailure;
}

CommandRun defineRun(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  addTreeSessionOptions(app, o->session);
  app.add_option("--trace", o->trace, "write one JSON line per status change (OUT.jsonl)")->check(checks::outputFile());
  app.add_flag("--quiet", o->quiet, "no transitions on the console");
  app.add_flag("--show-idle", o->show_idle, "print transitions to IDLE too");
  return [o] { return run(*o); };
}

struct ModelsOptions {
  std::vector<std::string> files;
  bool builtin = false;
};

CommandRun defineModels(CLI::App& app) {
  auto o = std::make_shared<ModelsOptions>();
  app.add_option("FILE", o->files, "tree XML files whose <TreeNodesModel> to include")->default_str("");
  app.add_flag("--builtin", o->builtin, "include the built-in nodes' models");
  return [o] {
    BehaviorTreeFactory factory;
    for (const std::string& file : o->files) factory.registerBehaviorTreeFromFile(runtime::findDataFile(file));
    std::cout << bt::writeTreeNodesModel(factory, o->builtin);
    return kExitSuccess;
  };
}

struct PrintOptions {
  std::string file;
  std::string tree;
};

int print(const PrintOptions& o) {
  BehaviorTreeFactory factory;
  factory.allowUnimplementedNodes(true);
  try {
    factory.registerBehaviorTreeFromFile(runtime::findDataFile(o.file));
    bt::printTree(factory.createTree(o.tree.empty() ? factory.mainTreeId() : o.tree), std::cout);
  } catch (const std::runtime_error& e) {  // a BuildError, or a file found nowhere
    std::cerr << e.what() << "\n";
    return kExitFailure;
  }
  return kExitSuccess;
}

CommandRun definePrint(CLI::App& app) {
  auto o = std::make_shared<PrintOptions>();
  app.add_option("FILE", o->file, "the tree XML")->required();
  app.add_option("--tree", o->tree, "the BehaviorTree ID to print (default: the file's main tree)");
  return [o] { return print(*o); };
}

DRONEBEE_REGISTER_COMMAND(Command{{"tree", "validate"},
                                  "check trees when they are built: errors as file:line: error: ... (exit 1)",
                                  &defineValidate});
DRONEBEE_REGISTER_COMMAND(Command{
    {"tree", "run"}, "tick a tree on a simulated clock; exit 0 SUCCESS, 1 FAILURE, 2 error", &defineRun});
DRONEBEE_REGISTER_COMMAND(Command{
    {"tree", "models"}, "write the node models as a <TreeNodesModel> for Groot2", &defineModels});
DRONEBEE_REGISTER_COMMAND(Command{{"tree", "print"}, "outline of a tree with its ports", &definePrint});

}  // namespace
}  // namespace dronebee::apps
