// Conformance: subtrees and their blackboards, includes, XML syntax and build-time tree checks.
#include <filesystem>
#include <fstream>

#include "bt_core/decorators/subtree_node.hpp"
#include "tests/bt_core/bt_fixture.hpp"

namespace dronebee::bt::testing {
namespace {

using S = NodeStatus;

TEST_F(BtTest, SubTreeRemapsAPortOntoAParentKey) {
  auto tree =
      build(R"(<Sequence><Script code="goal := 3"/><SubTree ID="Child" target="{goal}" out="{result}"/></Sequence>)",
            R"(<BehaviorTree ID="Child"><Script code="out := target * 10"/></BehaviorTree>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("result"), 30);
}

TEST_F(BtTest, SubTreeBlackboardIsIsolatedWithoutRemap) {
  auto tree = build(R"(<Sequence><Script code="x := 1"/><SubTree ID="Child"/></Sequence>)",
                    R"(<BehaviorTree ID="Child"><Script code="x := 'inner'"/></BehaviorTree>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);  // no type clash: two different entries
  EXPECT_EQ(tree.rootBlackboard()->get<int>("x"), 1);
}

TEST_F(BtTest, AutoremapSharesEveryKeyWithTheParent) {
  auto tree = build(R"(<Sequence><Script code="n := 1"/><SubTree ID="Child" _autoremap="true"/></Sequence>)",
                    R"(<BehaviorTree ID="Child"><Script code="n += 1; made := 'here'"/></BehaviorTree>)");
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n"), 2);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("made"), "here");
}

TEST_F(BtTest, AtPrefixReachesTheRootBlackboardFromAnyDepth) {
  auto tree = build(R"(<SubTree ID="A"/>)", R"(<BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
      <BehaviorTree ID="B"><Script code="@deep := 7"/></BehaviorTree>)");
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("deep"), 7);
}

TEST_F(BtTest, SubTreeLiteralPortIsTypedByTheNodesThatUseIt) {
  auto tree = build(R"(<SubTree ID="Child" n="2"/>)",
                    R"(<BehaviorTree ID="Child"><Async name="a" ticks="{n}"/></BehaviorTree>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::SUCCESS);
}

TEST_F(BtTest, SubTreeTypeConflictsAcrossTheRemapAreBuildErrors) {
  EXPECT_THROW(build(R"(<Sequence><Async ticks="{k}"/><SubTree ID="C" v="{k}"/></Sequence>)",
                     R"(<BehaviorTree ID="C"><Probe result="{v}"/></BehaviorTree>)"),
               BuildError);
}

TEST_F(BtTest, SubTreeMissingARequiredRemapIsABuildError) {
  const std::string model =
      R"(<TreeNodesModel><SubTree ID="Child"><input_port name="target"/></SubTree></TreeNodesModel>
      <BehaviorTree ID="Child"><Script code="x := target"/></BehaviorTree>)";
  try {
    build(R"(<SubTree ID="Child"/>)", model);
    FAIL();
  } catch (const BuildError& e) {
    EXPECT_NE(e.message().find("required port 'target'"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(build(R"(<SubTree ID="Child" target="{t}"/>)", model));
}

TEST_F(BtTest, RecursiveSubTreesAreABuildError) {
  try {
    build(R"(<SubTree ID="A"/>)", R"(<BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
        <BehaviorTree ID="B"><SubTree ID="A"/></BehaviorTree>)");
    FAIL();
  } catch (const BuildError& e) {
    EXPECT_NE(e.message().find("recursive subtree: Main -> A -> B -> A"), std::string::npos) << e.what();
  }
}

TEST_F(BtTest, SubTreePathsNameTheInstance) {
  auto tree = build(R"(<Sequence><SubTree ID="Child" name="first"/><SubTree ID="Child" name="second"/></Sequence>)",
                    R"(<BehaviorTree ID="Child"><Probe name="leaf"/></BehaviorTree>)");
  EXPECT_NE(tree.findNode("Main/Sequence/first/leaf"), nullptr);
  EXPECT_NE(tree.findNode("Main/Sequence/second/leaf"), nullptr);
  tick(tree);
  EXPECT_EQ(ticks("leaf"), 2);
}

TEST_F(BtTest, ExplicitAndCompactSyntaxAreEquivalent) {
  auto a = build(R"(<Sequence><Action ID="Probe" name="p"/><Condition ID="Flag" value="true"/></Sequence>)");
  EXPECT_EQ(tick(a), S::SUCCESS);
  EXPECT_EQ(ticks("p"), 1);
  EXPECT_THROW(build(R"(<Condition ID="Probe"/>)"), BuildError);  // Probe is an Action
}

TEST_F(BtTest, IncludePathsAreRelativeToTheIncludingFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("dronebee_include_test_" + std::to_string(::getpid()));
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "main.xml") << R"(<root BTCPP_format="4" main_tree_to_execute="Main">
      <include path="sub/child.xml"/>
      <BehaviorTree ID="Main"><SubTree ID="Child"/></BehaviorTree></root>)";
  std::ofstream(dir / "sub" / "child.xml") << R"(<root BTCPP_format="4"><include path="leaf.xml"/>
      <BehaviorTree ID="Child"><SubTree ID="Leaf"/></BehaviorTree></root>)";
  std::ofstream(dir / "sub" / "leaf.xml") << R"(<root BTCPP_format="4"><include path="child.xml"/>
      <BehaviorTree ID="Leaf"><Probe name="deep"/></BehaviorTree></root>)";  // a cycle loads once
  auto tree = factory.createTreeFromFile((dir / "main.xml").string());
  EXPECT_EQ(tree.tickOnce(), S::SUCCESS);
  EXPECT_EQ(ticks("deep"), 1);
  fs::remove_all(dir);
}

TEST_F(BtTest, MalformedXmlNamesTheLine) {
  try {
    factory.createTreeFromText(
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n<Sequence>\n</BehaviorTree>\n</root>");
    FAIL();
  } catch (const BuildError& e) {
    EXPECT_GT(e.line(), 0);
    EXPECT_NE(e.message().find("malformed XML"), std::string::npos) << e.what();
  }
}

TEST_F(BtTest, UnknownNodeSuggestsTheNearestNames) {
  try {
    build(R"(<Sequence><Sequnce/></Sequence>)");
    FAIL();
  } catch (const BuildError& e) {
    EXPECT_NE(e.message().find("unknown node 'Sequnce'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("'Sequence'"), std::string::npos) << e.what();
  }
}

TEST_F(BtTest, WrongChildCountsAreBuildErrors) {
  EXPECT_THROW(build(R"(<Inverter><Probe/><Probe/></Inverter>)"), BuildError);
  EXPECT_THROW(build(R"(<Inverter/>)"), BuildError);
  EXPECT_THROW(build(R"(<Sequence/>)"), BuildError);
  EXPECT_THROW(build(R"(<Probe><Probe/></Probe>)"), BuildError);
  EXPECT_THROW(build(R"(<IfThenElse><Probe/></IfThenElse>)"), BuildError);
  EXPECT_THROW(build(R"(<Switch2 variable="x" case_1="a" case_2="b"><Probe/><Probe/></Switch2>)"), BuildError);
}

TEST_F(BtTest, DocumentLevelMistakesAreBuildErrors) {
  EXPECT_THROW(
      factory.createTreeFromText(R"(<root BTCPP_format="3"><BehaviorTree ID="M"><Probe/></BehaviorTree></root>)"),
      BuildError);
  EXPECT_THROW(factory.createTreeFromText(
                   R"(<root main_tree_to_execute="Nope"><BehaviorTree ID="M"><Probe/></BehaviorTree></root>)"),
               BuildError);
  EXPECT_THROW(factory.createTreeFromText(R"(<root><BehaviorTree ID="M"><Probe/><Probe/></BehaviorTree></root>)"),
               BuildError);
  EXPECT_THROW(
      factory.createTreeFromText(
          R"(<root><BehaviorTree ID="M"><Probe/></BehaviorTree><BehaviorTree ID="M"><Probe/></BehaviorTree></root>)"),
      BuildError);
  EXPECT_THROW(factory.createTreeFromText(R"(<notroot/>)"), BuildError);
  EXPECT_THROW(factory.createTreeFromText(R"(<root><include path="/does/not/exist.xml"/></root>)"), BuildError);
}

TEST_F(BtTest, DeclaredButUnimplementedNodesNeedAMockOrValidationMode) {
  const std::string xml = wrap(
      R"(<Hover altitude="1.0"/>)",
      R"(<TreeNodesModel><Action ID="Hover"><input_port name="altitude" type="double"/></Action></TreeNodesModel>)");
  EXPECT_THROW(factory.createTreeFromText(xml), BuildError);
  factory.allowUnimplementedNodes(true);
  auto tree = factory.createTreeFromText(xml);
  EXPECT_THROW(tree.tickOnce(), NodeError);  // a placeholder never pretends to fly
  // Its declared ports are still checked.
  EXPECT_THROW(
      factory.createTreeFromText(wrap(
          R"(<Hover altitude="high"/>)",
          R"(<TreeNodesModel><Action ID="Hover"><input_port name="altitude" type="double"/></Action></TreeNodesModel>)")),
      BuildError);
}

}  // namespace
}  // namespace dronebee::bt::testing
