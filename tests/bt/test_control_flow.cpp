// IfThenElse, WhileDoElse, Switch2..6 and TryCatch.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

namespace {
struct ControlFlowTest : ::testing::Test {
  BehaviorTreeFactory factory;
  void SetUp() override {
    resetBoard();
    registerTestNodes(factory);
  }
  Tree make(const std::string& body) { return factory.createTreeFromText(wrap(body)); }
};
}  // namespace

TEST_F(ControlFlowTest, IfThenElse) {
  auto t = make(
      "<IfThenElse><ScriptCondition code=\"c\"/><Script code=\"r := 'then'\"/><Script code=\"r := "
      "'else'\"/></IfThenElse>");
  t.rootBlackboard()->set("c", true);
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t.rootBlackboard()->get<std::string>("r").value(), "then");
  t.rootBlackboard()->set("c", false);
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t.rootBlackboard()->get<std::string>("r").value(), "else");
  EXPECT_EQ(make("<IfThenElse><AlwaysFailure/><AlwaysSuccess/></IfThenElse>").tickOnce(),
            NodeStatus::FAILURE);
}

TEST_F(ControlFlowTest, WhileDoElseIsReactiveAndHaltsTheOtherBranch) {
  auto t = make(
      "<WhileDoElse><ScriptCondition code=\"c\"/><TestAction name=\"Do\"/><TestAction "
      "name=\"Else\"/></WhileDoElse>");
  t.rootBlackboard()->set("c", true);
  EXPECT_EQ(t.tickOnce(), NodeStatus::RUNNING);
  t.rootBlackboard()->set("c", false);
  EXPECT_EQ(t.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(board().halts["Do"], 1);
  EXPECT_EQ(board().ticks["Else"], 1);
}

TEST_F(ControlFlowTest, SwitchMatchesStringsNumbersAndDefault) {
  const std::string body =
      "<Switch3 variable=\"{v}\" case_1=\"1\" case_2=\"red\" case_3=\"2.5\">"
      "<Script code=\"r := 1\"/><Script code=\"r := 2\"/><Script code=\"r := 3\"/><Script code=\"r "
      ":= 0\"/></Switch3>";
  auto t = make(body);
  auto bb = t.rootBlackboard();
  bb->set("v", std::string("red"));
  t.tickOnce();
  EXPECT_EQ(bb->get<int>("r").value(), 2);
  bb->set("v", std::string("1"));
  t.tickOnce();
  EXPECT_EQ(bb->get<int>("r").value(), 1);
  bb->set("v", std::string("2.50"));
  t.tickOnce();
  EXPECT_EQ(bb->get<int>("r").value(), 3);
  bb->set("v", std::string("blue"));
  t.tickOnce();
  EXPECT_EQ(bb->get<int>("r").value(), 0);
}

TEST_F(ControlFlowTest, TryCatchRunsTheCatchChildOnFailure) {
  auto ok = make("<TryCatch><Script code=\"a := 1\"/><Script code=\"caught := 1\"/></TryCatch>");
  EXPECT_EQ(ok.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_FALSE(ok.rootBlackboard()->getEntry("caught"));
  auto bad = make(
      "<TryCatch><Script code=\"a := 1\"/><AlwaysFailure/><Script code=\"caught := "
      "1\"/></TryCatch>");
  EXPECT_EQ(bad.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(bad.rootBlackboard()->get<int>("caught").value(), 1);
}
