// `dronebee tree validate | run | models | print`: mission trees without a drone.
#include <fstream>
#include <iostream>
#include <memory>

#include "apps/command_registry.hpp"
#include "apps/tree_session.hpp"
#include "bt_core/factory.hpp"
#include "bt_core/loggers/console_logger.hpp"
#include "bt_core/loggers/jsonl_trace_logger.hpp"
#include "bt_core/model_export.hpp"
#include "bt_core/tree_printer.hpp"

namespace dronebee::apps {
namespace {

using bt::BehaviorTreeFactory;
using bt::BuildError;
using bt::NodeStatus;

int validate(const CliArgs& args) {
  args.declare({}, {"quiet"});
  if (args.positionals().empty()) throw CliError("give at least one tree file");
  int failures = 0;
  for (const std::string& file : args.positionals()) {
    BehaviorTreeFactory factory;
    factory.allowUnimplementedNodes(true);  // leaves declared in <TreeNodesModel> are fine here
    try {
      factory.registerBehaviorTreeFromFile(file);
      std::size_t nodes = 0;
      std::vector<std::string> warnings;
      for (const std::string& id : factory.registeredBehaviorTrees()) {
        bt::Tree tree = factory.createTree(id);
        nodes += tree.nodes().size();
        for (const auto& w : tree.warnings()) warnings.push_back(id + ": " + w);
      }
      for (const auto& w : warnings) std::cerr << file << ": warning: " << w << "\n";
      if (!args.flag("quiet"))
        std::cout << file << ": OK (" << factory.registeredBehaviorTrees().size() << " trees, " << nodes
                  << " nodes as instantiated)\n";
    } catch (const BuildError& e) {
      std::cerr << e.what() << "\n";
      ++failures;
    }
  }
  return failures ? 1 : 0;
}

int run(const CliArgs& args) {
  args.declare({"mocks", "tick-period-ms", "max-ticks", "trace", "tree"}, {"quiet", "show-idle"});
  TreeSession session;
  try {
    session.load(args);
  } catch (const BuildError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  bt::Tree& tree = session.tree;
  for (const auto& w : tree.warnings()) std::cerr << "warning: " << w << "\n";

  bt::ConsoleLogger console(std::cout, args.flag("show-idle"));
  if (!args.flag("quiet")) tree.addObserver(console);
  std::ofstream trace_file;
  std::unique_ptr<bt::JsonlTraceLogger> trace;
  if (auto path = args.value("trace")) {
    trace_file = openOutputFile(*path);
    trace = std::make_unique<bt::JsonlTraceLogger>(trace_file);
    tree.addObserver(*trace);
  }

  NodeStatus status = NodeStatus::RUNNING;
  try {
    status = session.tickUntilDone();
  } catch (const bt::NodeError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  const double t = bt::toSeconds(session.clock->now());
  if (status == NodeStatus::RUNNING) {
    tree.haltTree();
    std::cerr << "error: still RUNNING after " << session.max_ticks << " ticks (" << t << " s of clock); halted\n";
    return 2;
  }
  std::cout << "result: " << bt::toString(status) << " after " << tree.tickCount() << " ticks, " << t
            << " s of clock\n";
  return status == NodeStatus::SUCCESS ? 0 : 1;
}

int models(const CliArgs& args) {
  args.declare({}, {"builtin"});
  BehaviorTreeFactory factory;
  for (const std::string& file : args.positionals()) factory.registerBehaviorTreeFromFile(file);
  std::cout << bt::writeTreeNodesModel(factory, args.flag("builtin"));
  return 0;
}

int print(const CliArgs& args) {
  args.declare({"tree"}, {});
  if (args.positionals().size() != 1) throw CliError("give exactly one tree file");
  BehaviorTreeFactory factory;
  factory.allowUnimplementedNodes(true);
  try {
    factory.registerBehaviorTreeFromFile(args.positionals()[0]);
    bt::printTree(factory.createTree(args.valueOr("tree", factory.mainTreeId())), std::cout);
  } catch (const BuildError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}

DRONEBEE_REGISTER_COMMAND(Command{{"tree", "validate"}, "FILE... [--quiet]",
                                  "check trees when they are built: errors as file:line: error: ...", &validate});
DRONEBEE_REGISTER_COMMAND(Command{{"tree", "run"},
                                  "FILE [--mocks M.json] [--tick-period-ms P] [--max-ticks N] [--trace OUT.jsonl] [--tree ID] [--quiet]",
                                  "tick a tree on a simulated clock; exit 0 SUCCESS, 1 FAILURE, 2 error", &run});
DRONEBEE_REGISTER_COMMAND(Command{{"tree", "models"}, "[FILE...] [--builtin]",
                                  "write the node models as a <TreeNodesModel> for Groot2", &models});
DRONEBEE_REGISTER_COMMAND(Command{{"tree", "print"}, "FILE [--tree ID]", "outline of a tree with its ports", &print});

}  // namespace
}  // namespace dronebee::apps
