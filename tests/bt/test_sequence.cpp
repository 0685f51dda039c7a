// Sequence, SequenceWithMemory, ReactiveSequence and AsyncSequence.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

namespace {
struct SequenceTest : ::testing::Test {
  BehaviorTreeFactory factory;
  void SetUp() override {
    resetBoard();
    registerTestNodes(factory);
  }
  Tree make(const std::string& body) { return factory.createTreeFromText(wrap(body)); }
};
}  // namespace

TEST_F(SequenceTest, SequenceResumesAtTheRunningChild) {
  auto tree = make(
      "<Sequence><Script code=\"n := (n == 0) ? 1 : n + 1\"/><TestAction name=\"A\"/></Sequence>");
  tree.rootBlackboard()->set("n", 0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  // The script is not re-run while A is running.
  EXPECT_DOUBLE_EQ(tree.rootBlackboard()->get<double>("n").value(), 1);
  board().result["A"] = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(board().ticks["A"], 3);
}

TEST_F(SequenceTest, FailureResetsAndRestartsFromTheFirstChild) {
  auto tree = make("<Sequence><TestAction name=\"A\"/><TestAction name=\"B\"/></Sequence>");
  board().result["A"] = NodeStatus::SUCCESS;
  board().result["B"] = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(board().ticks["A"], 2);
}

TEST_F(SequenceTest, SequenceWithMemoryDoesNotRetickSucceededChildren) {
  auto tree = make(
      "<SequenceWithMemory><TestAction name=\"A\"/><TestAction name=\"B\"/></SequenceWithMemory>");
  board().result["A"] = NodeStatus::SUCCESS;
  board().result["B"] = NodeStatus::FAILURE;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(board().ticks["A"], 1);
  EXPECT_EQ(board().ticks["B"], 2);
}

TEST_F(SequenceTest, ReactiveSequenceReticksConditionsAndHaltsRunningChild) {
  auto tree = make(
      "<ReactiveSequence><ScriptCondition code=\"ok\"/><TestAction "
      "name=\"A\"/></ReactiveSequence>");
  tree.rootBlackboard()->set("ok", true);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.rootBlackboard()->set("ok", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(board().halts["A"], 1);
  EXPECT_EQ(board().ticks["A"], 2);
}

TEST_F(SequenceTest, AllSkippedChildrenMakeTheSequenceSkipped) {
  auto tree = make(
      "<Sequence><AlwaysSuccess _skipIf=\"true\"/><AlwaysFailure _skipIf=\"true\"/></Sequence>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  auto tree2 = make("<Sequence><AlwaysSuccess _skipIf=\"true\"/><AlwaysSuccess/></Sequence>");
  EXPECT_EQ(tree2.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(SequenceTest, AsyncSequenceYieldsAfterEachChild) {
  const std::string body =
      "<AsyncSequence><Script code=\"a := 1\"/><Script code=\"b := 2\"/><Script code=\"c := "
      "3\"/></AsyncSequence>";
  auto tree = make(body);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_TRUE(tree.rootBlackboard()->getEntry("a"));
  EXPECT_FALSE(tree.rootBlackboard()->getEntry("b"));
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  // tickOnce re-ticks at once after a wake-up signal: one call is enough.
  auto tree2 = make(body);
  EXPECT_EQ(tree2.tickOnce(), NodeStatus::SUCCESS);
}
