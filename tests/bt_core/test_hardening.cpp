// The engine never dies on input: trees, scripts, ports and mock files past what the engine
// accepts (bt_core/limits.hpp) are errors naming the file and line, or the node's path.
#include <cmath>
#include <string>

#include "bt_core/tree_printer.hpp"
#include "tests/bt_core/bt_fixture.hpp"

namespace dronebee::bt::testing {
namespace {

using S = NodeStatus;

/// T0 holds SubTree T1, ..., T(n-1) holds SubTree Tn, Tn holds AlwaysSuccess: one tree per line.
std::string subtreeChain(int n) {
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n";
  for (int i = 0; i < n; ++i)
    xml += "<BehaviorTree ID=\"T" + std::to_string(i) + "\"><SubTree ID=\"T" + std::to_string(i + 1) +
           "\"/></BehaviorTree>\n";
  return xml + "<BehaviorTree ID=\"T" + std::to_string(n) + "\"><AlwaysSuccess/></BehaviorTree>\n</root>\n";
}

std::string flatSum(int terms) {
  std::string code = "x := 1";
  for (int i = 1; i < terms; ++i) code += "+1";
  return code;
}

TEST_F(BtTest, AChainOfFourThousandSubTreesIsABuildErrorNotAStackOverflow) {
  factory.registerBehaviorTreeFromText(subtreeChain(4000), "chain.xml");
  try {
    factory.createTree("T0");
    FAIL() << "built";
  } catch (const BuildError& e) {
    EXPECT_EQ(e.file(), "chain.xml");
    EXPECT_EQ(e.line(), 258);  // the SubTree of T256, the 257th level
    EXPECT_NE(e.message().find("SubTree nesting deeper than 256 levels: T0 -> T1 -> T2 -> ..."), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(factory.validateTrees(), BuildError);
}

TEST_F(BtTest, TwoHundredFiftySixSubTreeLevelsBuildTickAndPrint) {
  factory.registerBehaviorTreeFromText(subtreeChain(256), "chain.xml");
  Tree tree = factory.createTree("T0");
  EXPECT_EQ(tree.nodes().size(), 257u);
  EXPECT_EQ(tree.tickOnce(), S::SUCCESS);
  std::ostringstream out;
  printTree(tree, out);
  EXPECT_NE(out.str().find(std::string(2 * 257, ' ') + "AlwaysSuccess"), std::string::npos);
  tree.haltTree();
}

TEST_F(BtTest, ValidatingAChainBuildsEachTreeOnceNotOncePerReference) {
  factory.registerBehaviorTreeFromText(subtreeChain(200), "chain.xml");
  const auto v = factory.validateTrees();
  EXPECT_EQ(v.trees, 201u);
  EXPECT_EQ(v.nodes, 201u);  // T0 with every level inside it; building each tree on its own: 20301
  EXPECT_TRUE(v.warnings.empty());
}

TEST_F(BtTest, ValidationStillBuildsTreesOnlyReachedThroughACycle) {
  factory.registerBehaviorTreeFromText(wrap("<AlwaysSuccess/>", R"(
      <BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
      <BehaviorTree ID="B"><SubTree ID="A"/></BehaviorTree>)"),
                                       "cycle.xml");
  try {
    factory.validateTrees();
    FAIL() << "validated";
  } catch (const BuildError& e) {
    EXPECT_NE(e.message().find("recursive subtree"), std::string::npos) << e.what();
  }
}

TEST_F(BtTest, ATreeDeeperThanTheDepthLimitIsABuildError) {
  // 20 subtree levels of 60 nested Inverters: 1220 nodes deep, within XML's and SubTree's limits
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"D0\">\n";
  for (int i = 0; i <= 20; ++i) {
    std::string open, close;
    for (int k = 0; k < 60; ++k) {
      open += "<Inverter>";
      close += "</Inverter>";
    }
    const std::string leaf = i < 20 ? "<SubTree ID=\"D" + std::to_string(i + 1) + "\"/>" : "<AlwaysSuccess/>";
    xml += "<BehaviorTree ID=\"D" + std::to_string(i) + "\">" + open + leaf + close + "</BehaviorTree>\n";
  }
  factory.registerBehaviorTreeFromText(xml + "</root>", "deep.xml");
  try {
    factory.createTree("D0");
    FAIL() << "built";
  } catch (const BuildError& e) {
    EXPECT_EQ(e.file(), "deep.xml");
    EXPECT_NE(e.message().find("deeper than 1024 nodes"), std::string::npos) << e.what();
  }
}

TEST_F(BtTest, ATreeOverTheNodeLimitIsReportedWithItsFile) {
  // five levels of ten SubTree references: 10^5 leaves as instantiated
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"F0\">\n";
  for (int i = 0; i < 5; ++i) {
    xml += "<BehaviorTree ID=\"F" + std::to_string(i) + "\"><Sequence>";
    for (int k = 0; k < 10; ++k) xml += "<SubTree ID=\"F" + std::to_string(i + 1) + "\"/>";
    xml += "</Sequence></BehaviorTree>\n";
  }
  factory.registerBehaviorTreeFromText(xml + "<BehaviorTree ID=\"F5\"><AlwaysSuccess/></BehaviorTree></root>",
                                       "fanout.xml");
  try {
    factory.createTree("F0");
    FAIL() << "built";
  } catch (const BuildError& e) {
    EXPECT_EQ(e.file(), "fanout.xml");
    EXPECT_GT(e.line(), 0);
    EXPECT_NE(e.message().find("more than 65535 nodes"), std::string::npos) << e.what();
  }
}

// ---- scripts ----------------------------------------------------------------------------------

std::string scriptError(BtTest& t, Tree& tree) {
  (void)t;
  try {
    tree.tickOnce();
  } catch (const NodeError& e) {
    return e.path() + ": " + e.message();
  }
  return "no error";
}

TEST_F(BtTest, IntegerOverflowInScriptsIsAnErrorWithTheNodePathNeverATrap) {
  const std::pair<const char*, const char*> cases[] = {
      {"z := -9223372036854775807 - 1; q := z / -1", "integer overflow: -9223372036854775808 / -1"},
      {"q := 9223372036854775807 + 1", "integer overflow: 9223372036854775807 + 1"},
      {"q := -9223372036854775807 - 2", "integer overflow"},
      {"q := 4611686018427387904 * 2", "integer overflow"},
      {"z := -9223372036854775807 - 1; q := -z", "integer overflow: -(-9223372036854775808)"},
      {"q := 9223372036854775807; q += 1", "integer overflow"},
      {"q := 5; q /= 0", "integer division by zero"},
      {"q := 1 / 0", "integer division by zero: 1 / 0"},
  };
  for (const auto& [code, expected] : cases) {
    auto tree = build(std::string("<Script code=\"") + code + "\"/>");
    const std::string error = scriptError(*this, tree);
    EXPECT_EQ(error.rfind("Main/Script: script: ", 0), 0u) << code << ": " << error;
    EXPECT_NE(error.find(expected), std::string::npos) << code << ": " << error;
  }
  // in range, integers stay exact (as BT.CPP's doubles are below 2^53)
  auto tree =
      build(R"(<Script code="a := 9223372036854775806 + 1; b := 7 / 2; c := 6 / 3; d := -9223372036854775807 - 1"/>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<std::int64_t>("a"), INT64_MAX);
  EXPECT_EQ(tree.rootBlackboard()->get<double>("b"), 3.5);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("c"), 2);
  EXPECT_EQ(tree.rootBlackboard()->get<std::int64_t>("d"), INT64_MIN);
}

TEST_F(BtTest, AScriptValueOutOfAnIntegerPortsRangeIsRefusedNotWrapped) {
  factory.registerSimpleAction("Count", [](TreeNode& n) { return n.getInput<int>("n") ? S::SUCCESS : S::FAILURE; },
                               {InputPort<int>("n")});
  // {v} is an int entry (the port typed it): the script's store is refused with the node's path
  for (const char* value : {"5000000000", "1e300", "0.0 / 0.0"}) {
    auto tree = build(std::string(R"(<Sequence><Script code="v := )") + value + R"("/><Count n="{v}"/></Sequence>)");
    const std::string error = scriptError(*this, tree);
    EXPECT_EQ(error.rfind("Main/Sequence/Script: cannot assign a value of type ", 0), 0u) << value << ": " << error;
    EXPECT_NE(error.find("to an entry of type int (not of that type, or out of its range)"), std::string::npos)
        << error;
  }
}

TEST_F(BtTest, AFlatSumOfAHundredThousandTermsIsRefusedWhenTheTreeIsBuilt) {
  try {
    build("<Script code=\"" + flatSum(100000) + "\"/>");
    FAIL() << "built";
  } catch (const BuildError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.message().rfind("Script 'Main/Script': script column ", 0), 0u) << e.message().substr(0, 200);
    EXPECT_NE(e.message().find("nested deeper than 512 operations"), std::string::npos) << e.message().substr(0, 200);
  }
  auto tree = build("<Script code=\"" + flatSum(500) + "\"/>");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("x"), 500);
}

// ---- port limits --------------------------------------------------------------------------------

class PortLimitsTest : public BtTest {
 protected:
  PortLimitsTest() {
    factory.registerSimpleAction(
        "Climb",
        [this](TreeNode& n) {
          auto a = n.getInput<double>("altitude");
          why = a ? "" : a.error();
          return a ? S::SUCCESS : S::FAILURE;
        },
        {InputPort<double>("altitude", 1.0, "target altitude [m]").range(0.2, 5.0),
         InputPort<double>("gain", 1.0, "[1/s]"), InputPort<double>("speed", 0.5, "[m/s]").above(0.0),
         InputPort<int>("count", 0, "apples").atLeast(0), InputPort<double>("scale", 1.0, "").finite()});
  }
  std::string buildError(const std::string& body) {
    try {
      build(body);
    } catch (const BuildError& e) {
      return e.what();
    }
    return "built";
  }
  std::string why;
};

TEST_F(PortLimitsTest, LiteralsOutsideAPortsLimitsAreBuildErrorsNamingFileLineNodePortValueAndRange) {
  EXPECT_EQ(buildError(R"(<Climb altitude="nan"/>)"),
            "<text>:3: error: Climb 'Main/Climb': port 'altitude' = 'nan' is not valid: it takes a number in [0.2, 5]");
  EXPECT_NE(buildError(R"(<Climb altitude="7"/>)").find("'7' is not valid: it takes a number in [0.2, 5]"),
            std::string::npos);
  EXPECT_NE(buildError(R"(<Climb speed="0"/>)").find("it takes a number > 0"), std::string::npos);
  EXPECT_NE(buildError(R"(<Climb count="-1"/>)").find("it takes a number >= 0"), std::string::npos);
  EXPECT_NE(buildError(R"(<Climb scale="inf"/>)").find("it takes a finite number"), std::string::npos);
  // NaN is refused by every floating-point port, declared or not; infinity only where declared
  EXPECT_NE(buildError(R"(<Climb gain="NaN"/>)").find("it takes a number (not NaN)"), std::string::npos);
  EXPECT_EQ(buildError(R"(<Climb gain="inf" altitude="5" speed="1e-9" count="0"/>)"), "built");
}

TEST_F(PortLimitsTest, BlackboardValuesAreCheckedWhenReadAndTheLeafFailsWithTheReason) {
  auto tree = build(R"(<Sequence><Script code="alt := 0.0 / 0.0"/><Climb altitude="{alt}"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(
      why, "Main/Sequence/Climb: port 'altitude' reads {alt} = nan, which is not valid: it takes a number in [0.2, 5]");
  auto fine = build(R"(<Sequence><Script code="alt := 2.5"/><Climb altitude="{alt}"/></Sequence>)");
  EXPECT_EQ(tick(fine), S::SUCCESS);
}

TEST_F(BtTest, RepeatAndRetryRefuseNegativeCountsOtherThanForever) {
  for (const char* node : {R"(<Repeat num_cycles="-5"><Probe/></Repeat>)",
                           R"(<RetryUntilSuccessful num_attempts="-2"><Probe/></RetryUntilSuccessful>)"}) {
    try {
      build(node);
      ADD_FAILURE() << node << " built";
    } catch (const BuildError& e) {
      EXPECT_NE(e.message().find("it takes a number >= -1"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(build(R"(<Repeat num_cycles="-1"><Probe/></Repeat>)"));
  // from the blackboard: an error with the node's path when ticked
  auto tree = build(R"(<Sequence><Script code="n := -5"/><Repeat num_cycles="{n}"><Probe/></Repeat></Sequence>)");
  try {
    tick(tree);
    FAIL() << "ticked";
  } catch (const NodeError& e) {
    EXPECT_EQ(e.path(), "Main/Sequence/Repeat");
  }
}

TEST_F(BtTest, RepeatOfABillionSynchronousCyclesYieldsAfterAThousandPerTick) {
  auto tree = build(R"(<Repeat num_cycles="1000000000"><Probe name="p"/></Repeat>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(ticks("p"), 1000);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(ticks("p"), 2000);
  auto short_one = build(R"(<Repeat num_cycles="2500"><Probe name="q"/></Repeat>)");
  EXPECT_EQ(tick(short_one), S::RUNNING);
  EXPECT_EQ(tick(short_one), S::RUNNING);
  EXPECT_EQ(tick(short_one), S::SUCCESS);
  EXPECT_EQ(ticks("q"), 2500);
}

// ---- mocks -------------------------------------------------------------------------------------

TEST_F(BtTest, MockFilesWithUnknownOrDuplicateIdsOrTimesOutOfRangeAreErrors) {
  auto error = [](const std::string& json) -> std::string {
    try {
      MockSet::fromJson(json, "m.json");
    } catch (const BuildError& e) {
      return e.what();
    }
    return "loaded";
  };
  EXPECT_EQ(error(R"({"mocks":[{"id":"Probe"},{"id":"Probe","status":"FAILURE"}]})"),
            "m.json: mocks[1]: error: a second mock for id 'Probe' (the first is mocks[0], which wins): merge them");
  for (const char* bad : {"1e300", "-5", "\"soon\""}) {
    const std::string e = error(std::string(R"({"mocks":[{"id":"Probe","running_ms":)") + bad + "}]}");
    EXPECT_EQ(e.rfind("m.json: mocks[0]: error: \"running_ms\"", 0), 0u) << e;
  }
  EXPECT_NE(error(R"({"mocks":[{"id":"Probe","after_ms":1e300}]})").find("out of range"), std::string::npos);
  EXPECT_NE(error(R"({"mocks":[{"id":"Probe","running_ticks":1e12}]})").find("out of range"), std::string::npos);

  factory.setMocks(std::make_shared<MockSet>(MockSet::fromJson(R"({"mocks":[{"id":"Prob"}]})", "m.json")));
  try {
    build("<Probe/>");
    FAIL() << "built";
  } catch (const BuildError& e) {
    EXPECT_EQ(e.file(), "m.json: mocks[0]");
    EXPECT_NE(e.message().find("\"Prob\" names no node"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("did you mean 'Probe'"), std::string::npos) << e.what();
  }
  factory.setMocks(std::make_shared<MockSet>(MockSet::fromJson(R"({"mocks":[{"id":"Pro*"}]})", "m.json")));
  EXPECT_NO_THROW(build("<Probe/>"));
}

// ---- dataflow ------------------------------------------------------------------------------------

TEST_F(BtTest, ASubTreeBuiltAloneSeesItsParentsOutputPortsAndRemapsAsWriters) {
  factory.registerSimpleAction("Observe", [](TreeNode&) { return S::SUCCESS; },
                               {OutputPort<double>("pose", "{observation_pose}", "where it settled")});
  factory.registerSimpleAction("Back", [](TreeNode&) { return S::SUCCESS; },
                               {InputPort<double>("pose", "{observation_pose}", "where to go"),
                                InputPort<double>("goal", "goal"), InputPort<double>("lost", "read only")});
  factory.registerBehaviorTreeFromText(
      wrap(
          R"(<Sequence><Observe/><Script code="g := 1.0"/><SubTree ID="Pick" goal="{g}" lost="0.5" _autoremap="true"/></Sequence>)",
          R"(<BehaviorTree ID="Pick"><Back goal="{goal}" lost="{lost}"/></BehaviorTree>)"),
      "flow.xml");
  // Pick alone: {observation_pose} has Observe's default output key, {goal} and {lost} are given
  // by the instance
  Tree pick = factory.createTree("Pick");
  EXPECT_TRUE(pick.warnings().empty()) << pick.warnings().front();
  Tree main = factory.createTree("Main");
  EXPECT_TRUE(main.warnings().empty()) << main.warnings().front();
  // a key that nothing writes still warns, alone and in context
  factory.registerBehaviorTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Top"><SubTree ID="Lone" _autoremap="true"/></BehaviorTree>
      <BehaviorTree ID="Lone"><Back pose="{never}" goal="1" lost="2"/></BehaviorTree></root>)",
      "lone.xml");
  EXPECT_EQ(factory.createTree("Lone").warnings().size(), 1u);
  EXPECT_EQ(factory.createTree("Top").warnings().size(), 1u);
}

TEST(HarvestTreeDataflow, TheShippedHarvestTreeValidatesWithoutWarnings) {
  BehaviorTreeFactory factory;
  factory.allowUnimplementedNodes(true);
  factory.registerBehaviorTreeFromFile(std::string(DRONEBEE_SOURCE_DIR) + "/trees/harvest.xml");
  for (const std::string& id : factory.registeredBehaviorTrees()) {
    Tree tree = factory.createTree(id);
    EXPECT_TRUE(tree.warnings().empty()) << id << ": " << tree.warnings().front();
  }
  EXPECT_TRUE(factory.validateTrees().warnings.empty());
}

}  // namespace
}  // namespace dronebee::bt::testing
