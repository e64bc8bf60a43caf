#include "tests/fuzz/fuzz_targets.hpp"

#include <string>

#include "bt_core/factory.hpp"
#include "bt_core/script/script.hpp"
#include "bt_core/script/syntax_error.hpp"

namespace dronebee::fuzz {

void fuzzTreeXml(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  bt::BehaviorTreeFactory factory;
  factory.allowUnimplementedNodes(true);
  factory.registerSimpleAction("Act", [](bt::TreeNode&) { return bt::NodeStatus::SUCCESS; },
                               {bt::InputPort<int>("n", 1, "a number"), bt::OutputPort<double>("out", "a real")});
  try {
    factory.registerBehaviorTreeFromText(xml, "fuzz.xml");
    for (const std::string& id : factory.registeredBehaviorTrees()) {
      try {
        bt::Tree tree = factory.createTree(id);
      } catch (const bt::BuildError&) {
      }
    }
  } catch (const bt::BuildError&) {
  }
}

void fuzzScript(const std::uint8_t* data, std::size_t size) {
  const std::string code(reinterpret_cast<const char*>(data), size);
  auto bb = bt::Blackboard::create();
  bb->set("x", 3);
  bb->set("y", 2.5);
  bb->set<std::string>("s", "apple");
  bb->set("b", true);
  bt::EnumTable enums{{"RED", 1}, {"GREEN", 2}};
  try {
    auto script = bt::Script::compile(code, *bb, &enums);
    script->evaluate();
  } catch (const bt::script::ScriptSyntaxError&) {
  } catch (const bt::RuntimeError&) {
  }
}

void fuzzScriptEvaluation(const std::uint8_t* data, std::size_t size) {
  const std::string code(reinterpret_cast<const char*>(data), size);
  auto bb = bt::Blackboard::create();
  bb->set<int>("i", 7);
  bb->set<unsigned>("u", 3u);
  bb->set<std::int64_t>("l", INT64_MAX - 1);
  bb->set<float>("f", 1.5f);
  bb->set<double>("d", -2.25);
  bb->set<bool>("b", false);
  bb->set<std::string>("s", "pear");
  bb->set<bt::NodeStatus>("st", bt::NodeStatus::SUCCESS);
  bb->set("x", 3);
  bt::EnumTable enums{{"RED", 1}, {"BIG", INT64_MAX}};
  std::shared_ptr<const bt::Script> script;
  try {
    script = bt::Script::compile(code, *bb, &enums);
  } catch (const bt::script::ScriptSyntaxError&) {
    return;
  }
  for (int round = 0; round < 8; ++round) {
    try {
      script->evaluateBool();
    } catch (const bt::RuntimeError&) {
    }
  }
  for (const char* key : {"i", "u", "l", "f", "d", "b", "s", "st", "x"}) {
    try {
      (void)bb->get<int>(key);
    } catch (const bt::RuntimeError&) {
    }
    try {
      (void)bb->get<double>(key);
    } catch (const bt::RuntimeError&) {
    }
  }
}

}  // namespace dronebee::fuzz
