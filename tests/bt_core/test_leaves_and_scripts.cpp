// Conformance: built-in leaves, pre/post conditions and the scripting language.
#include "bt_core/script/script.hpp"
#include "bt_core/script/syntax_error.hpp"
#include "tests/bt_core/bt_fixture.hpp"

namespace dronebee::bt::testing {
namespace {

using S = NodeStatus;

TEST_F(BtTest, AlwaysSuccessAndAlwaysFailure) {
  auto t1 = build("<AlwaysSuccess/>");
  EXPECT_EQ(tick(t1), S::SUCCESS);
  auto t2 = build("<AlwaysFailure/>");
  EXPECT_EQ(tick(t2), S::FAILURE);
}

TEST_F(BtTest, ScriptEvaluatesArithmeticWithPrecedenceAndTypes) {
  auto tree = build(
      R"(<Script code="a := 2 + 3 * 4; b := (2 + 3) * 4; c := 7 / 2; d := 8 / 2; e := -a + 1.5; f := 0x10 | 1"/>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  auto bb = tree.rootBlackboard();
  EXPECT_EQ(bb->get<int>("a"), 14);
  EXPECT_EQ(bb->get<int>("b"), 20);
  EXPECT_DOUBLE_EQ(*bb->get<double>("c"), 3.5);
  EXPECT_EQ(bb->get<int>("d"), 4);
  EXPECT_DOUBLE_EQ(*bb->get<double>("e"), -12.5);
  EXPECT_EQ(bb->get<int>("f"), 17);
}

TEST_F(BtTest, ScriptStringsComparisonsLogicAndTernary) {
  auto tree = build(
      R"(<Script code="s := 'apple' .. '_' .. 3; big := 5 > 3 && !(2 == 3); t := big ? 'yes' : 'no'; cmp := 'a' < 'b'"/>)");
  tick(tree);
  auto bb = tree.rootBlackboard();
  EXPECT_EQ(bb->get<std::string>("s"), "apple_3");
  EXPECT_EQ(bb->get<bool>("big"), true);
  EXPECT_EQ(bb->get<std::string>("t"), "yes");
  EXPECT_EQ(bb->get<bool>("cmp"), true);
}

TEST_F(BtTest, ScriptLogicShortCircuitsSoAMissingVariableIsNotRead) {
  auto tree = build(R"(<ScriptCondition code="false && undefined_var > 3"/>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
}

TEST_F(BtTest, ScriptCompoundAssignment) {
  auto tree =
      build(R"(<Sequence><Script code="n := 10; n += 5; n -= 3; n *= 2; n /= 4; s := 'ab'; s += 'cd'"/></Sequence>)");
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n"), 6);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("s"), "abcd");
}

TEST_F(BtTest, ScriptUsesRegisteredEnums) {
  factory.registerScriptingEnum("HOVERING", 3);
  auto tree =
      build(R"(<Sequence><Script code="phase := HOVERING"/><ScriptCondition code="phase == HOVERING"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("phase"), 3);
}

TEST_F(BtTest, ScriptUnknownVariableFailsWithTheNodePath) {
  auto tree = build(R"(<Sequence><ScriptCondition name="check" code="missing > 1"/></Sequence>)");
  try {
    tick(tree);
    FAIL();
  } catch (const NodeError& e) {
    EXPECT_EQ(e.path(), "Main/Sequence/check");
    EXPECT_NE(e.message().find("unknown variable 'missing'"), std::string::npos) << e.what();
  }
}

TEST_F(BtTest, ScriptPlainAssignmentNeedsAnExistingVariable) {
  auto tree = build(R"(<Script code="x = 1"/>)");
  EXPECT_THROW(tick(tree), NodeError);
  auto ok = build(R"(<Script code="x := 1; x = 2"/>)");
  tick(ok);
  EXPECT_EQ(ok.rootBlackboard()->get<int>("x"), 2);
}

TEST_F(BtTest, ScriptRefusesToChangeAVariablesType) {
  auto tree = build(R"(<Script code="x := 1; x := 'text'"/>)");
  try {
    tick(tree);
    FAIL();
  } catch (const NodeError& e) {
    EXPECT_NE(e.message().find("change its type"), std::string::npos) << e.what();
  }
}

TEST_F(BtTest, ScriptWritesThroughTypedPortEntries) {
  auto tree = build(R"(<Sequence><Async name="a" ticks="{n}"/><Script code="n := n + 1"/></Sequence>)");
  tree.rootBlackboard()->set("n", 0);
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n"), 1);
  auto bad = build(R"(<Sequence><Async ticks="{n}"/><Script code="n := 'many'"/></Sequence>)");
  bad.rootBlackboard()->set("n", 0);
  EXPECT_THROW(tick(bad), NodeError);
}

// A string port reads a number a script assigned as BT.CPP's Any prints it (std::to_string).
class Say final : public SyncActionNode {
 public:
  Say(const std::string& name, NodeConfig config, std::vector<std::string>* said)
      : SyncActionNode(name, std::move(config)), said_(said) {}
  static PortsList providedPorts() { return {InputPort<std::string>("text", "what to say")}; }

 protected:
  NodeStatus tick() override {
    said_->push_back(getInput<std::string>("text").value());
    return NodeStatus::SUCCESS;
  }

 private:
  std::vector<std::string>* said_;
};

TEST_F(BtTest, ScriptIntegerAssignedToAStringKeyBecomesItsText) {
  std::vector<std::string> said;
  factory.registerNodeType<Say>("Say", &said);
  auto tree = build(R"(<Sequence><Script code="a := 3; b := -42; c := 7 * 6"/>
      <Say text="{a}"/><Say text="{b}"/><Say text="{c}"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(said, (std::vector<std::string>{"3", "-42", "42"}));
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("a"), "3");
}

TEST_F(BtTest, ScriptDoubleAssignedToAStringKeyBecomesStdToStringText) {
  std::vector<std::string> said;
  factory.registerNodeType<Say>("Say", &said);
  // std::to_string prints six decimals: 3.5 is "3.500000", 0.1 + 0.2 is "0.300000"
  auto tree = build(R"(<Sequence><Script code="a := 3.5; b := 0.1 + 0.2; c := 7 / 2; d := -1.25e-3"/>
      <Say text="{a}"/><Say text="{b}"/><Say text="{c}"/><Say text="{d}"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(said, (std::vector<std::string>{"3.500000", "0.300000", "3.500000", "-0.001250"}));
}

TEST_F(BtTest, ScriptKeepsReadingTheNumberItStoredInAStringKey) {
  // BT.CPP keeps the number in the entry: arithmetic and comparisons on it go on working.
  std::vector<std::string> said;
  factory.registerNodeType<Say>("Say", &said);
  auto tree = build(R"(<Sequence><Script code="n := 3; n := n + 1; n += 1; half := n / 2"/>
      <ScriptCondition code="n == 5 && half == 2.5"/><Say text="{n}"/><Say text="{half}"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(said, (std::vector<std::string>{"5", "2.500000"}));
}

TEST_F(BtTest, ScriptStringsAndBoolsIntoStringKeysAreUnchanged) {
  std::vector<std::string> said;
  factory.registerNodeType<Say>("Say", &said);
  auto tree = build(R"(<Sequence><Script code="n := 3; n := 'three'"/><Say text="{n}"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(said, (std::vector<std::string>{"three"}));
  // a string value is text to scripts too (as in BT.CPP): no number is made of it
  auto text = build(R"(<Sequence><SetBlackboard value="3" output_key="{n}"/><Script code="m := n .. 'x'"/>
      <Say text="{n}"/></Sequence>)");
  EXPECT_EQ(tick(text), S::SUCCESS);
  EXPECT_EQ(text.rootBlackboard()->get<std::string>("m"), "3x");
  auto sum = build(R"(<Sequence><SetBlackboard value="3" output_key="{n}"/><Script code="m := n + 1"/>
      <Say text="{n}"/></Sequence>)");
  EXPECT_THROW(tick(sum), NodeError);
  auto flag = build(R"(<Sequence><Script code="n := true"/><Say text="{n}"/></Sequence>)");
  EXPECT_THROW(tick(flag), NodeError);
}

TEST_F(BtTest, ScriptSyntaxErrorIsABuildErrorWithLine) {
  try {
    build("<Sequence>\n<Script code=\"x := (1 + \"/>\n</Sequence>");
    FAIL();
  } catch (const BuildError& e) {
    EXPECT_EQ(e.line(), 4);  // wrap() puts the body on line 3
    EXPECT_NE(e.message().find("expression expected"), std::string::npos) << e.what();
  }
}

TEST_F(BtTest, SetBlackboardWritesLiteralsAndCopiesEntries) {
  auto tree = build(R"(<Sequence><SetBlackboard value="42" output_key="answer"/>
      <SetBlackboard value="{answer}" output_key="copy"/><SetBlackboard value="3" output_key="{t}"/>
      <Async name="a" ticks="{t}"/></Sequence>)");
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("answer"), 42);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("copy"), 42);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("t"), 3);
}

TEST_F(BtTest, SleepIsRunningUntilTheClockHasAdvanced) {
  auto tree = build(R"(<Sleep msec="200"/>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree, 199), S::RUNNING);
  EXPECT_EQ(tick(tree, 1), S::SUCCESS);
}

TEST_F(BtTest, SkipIfSkipsTheNodeWhichStaysIdle) {
  auto tree = build(R"(<Sequence><Probe name="p" _skipIf="skip"/><Probe name="q"/></Sequence>)");
  tree.rootBlackboard()->set("skip", true);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("p"), 0);
  EXPECT_EQ(tree.findNode("Main/Sequence/p")->status(), S::IDLE);
  for (const auto& t : recorder.transitions()) EXPECT_NE(t.path, "Main/Sequence/p");
}

TEST_F(BtTest, SuccessIfAndFailureIfDecideWithoutTicking) {
  auto tree = build(
      R"(<Sequence><Probe name="a" result="FAILURE" _successIf="true"/><Probe name="b" _failureIf="1 == 1"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(ticks("a"), 0);
  EXPECT_EQ(ticks("b"), 0);
}

TEST_F(BtTest, WhileConditionHaltsARunningNodeWhenItTurnsFalse) {
  auto tree = build(R"(<Async name="a" ticks="9" _while="keep" _onHalted="halted := true"/>)");
  tree.rootBlackboard()->set("keep", true);
  EXPECT_EQ(tick(tree), S::RUNNING);
  tree.rootBlackboard()->set("keep", false);
  EXPECT_EQ(tick(tree), S::SKIPPED);
  EXPECT_EQ(halts("a"), 1);
  EXPECT_EQ(tree.rootBlackboard()->get<bool>("halted"), true);
}

TEST_F(BtTest, PostConditionScriptsRunOnTheMatchingResult) {
  auto tree = build(R"(<Sequence>
      <Probe _onSuccess="ok := 1" _post="post := 'a'"/>
      <Probe result="FAILURE" _onFailure="bad := 1" _onSuccess="never := 1" _post="post := post .. 'b'"/></Sequence>)");
  tick(tree);
  auto bb = tree.rootBlackboard();
  EXPECT_EQ(bb->get<int>("ok"), 1);
  EXPECT_EQ(bb->get<int>("bad"), 1);
  EXPECT_FALSE(bb->get<int>("never").has_value());
  EXPECT_EQ(bb->get<std::string>("post"), "ab");
}

TEST_F(BtTest, PostConditionsDoNotRunWhileRunning) {
  auto tree = build(R"(<Async ticks="1" _post="done := true"/>)");
  tick(tree);
  EXPECT_FALSE(tree.rootBlackboard()->get<bool>("done").has_value());
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<bool>("done"), true);
}

TEST_F(BtTest, ScriptStringsAreCappedSoDoublingCannotExhaustMemory) {
  // Found by libFuzzer: 30 doublings of a 5-byte string would need 5 GiB.
  std::string code = "s := 'apple'";
  for (int i = 0; i < 30; ++i) code += "; s := s .. s";
  auto tree = build("<Script code=\"" + code + "\"/>");
  try {
    tick(tree);
    FAIL();
  } catch (const NodeError& e) {
    EXPECT_NE(e.message().find("string longer than"), std::string::npos) << e.what();
  }
  auto compound = build(R"(<Script code="s := 'ab'; s += s; s += s"/>)");
  tick(compound);
  EXPECT_EQ(compound.rootBlackboard()->get<std::string>("s"), "abababab");
}

TEST_F(BtTest, ScriptSyntaxCheckRejectsMalformedCode) {
  for (const char* bad : {"", "1 +", "x := ", "(1", "'open", "a b", "3 = 4", "x := 1 ? 2", "@"}) {
    EXPECT_THROW(Script::checkSyntax(bad), script::ScriptSyntaxError) << bad;
  }
  for (const char* good : {"x := 1", "a; b; c", "@root_key := 2", "x := y ? 1 : 2", "1e3 + .5"}) {
    EXPECT_NO_THROW(Script::checkSyntax(good)) << good;
  }
}

}  // namespace
}  // namespace dronebee::bt::testing
