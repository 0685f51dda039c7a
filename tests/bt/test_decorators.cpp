// Inverter, ForceSuccess/Failure, Retry, Repeat, KeepRunningUntilFailure, RunOnce, Precondition,
// Timeout, Delay, SkipUnlessUpdated, WaitValueUpdate.
#include <gtest/gtest.h>

#include <thread>

#include "helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

namespace {
struct DecoratorTest : ::testing::Test {
  BehaviorTreeFactory factory;
  void SetUp() override {
    resetBoard();
    registerTestNodes(factory);
  }
  Tree make(const std::string& body) { return factory.createTreeFromText(wrap(body)); }
  NodeStatus runOnce(const std::string& body) { return make(body).tickOnce(); }
};
}  // namespace

TEST_F(DecoratorTest, InverterAndForce) {
  EXPECT_EQ(runOnce("<Inverter><AlwaysSuccess/></Inverter>"), NodeStatus::FAILURE);
  EXPECT_EQ(runOnce("<Inverter><AlwaysFailure/></Inverter>"), NodeStatus::SUCCESS);
  EXPECT_EQ(runOnce("<ForceSuccess><AlwaysFailure/></ForceSuccess>"), NodeStatus::SUCCESS);
  EXPECT_EQ(runOnce("<ForceFailure><AlwaysSuccess/></ForceFailure>"), NodeStatus::FAILURE);
  EXPECT_EQ(runOnce("<Inverter><AlwaysSuccess _skipIf=\"true\"/></Inverter>"), NodeStatus::SKIPPED);
}

TEST_F(DecoratorTest, RetryYieldsBetweenAttempts) {
  auto tree = make(
      "<RetryUntilSuccessful num_attempts=\"3\"><Script code=\"n := n + "
      "1\"/></RetryUntilSuccessful>");
  tree.rootBlackboard()->set("n", 0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  auto failing = make(
      "<RetryUntilSuccessful num_attempts=\"3\"><Sequence><Script code=\"n += "
      "1\"/><AlwaysFailure/></Sequence></RetryUntilSuccessful>");
  failing.rootBlackboard()->set("n", 0);
  EXPECT_EQ(failing.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(failing.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(failing.tickExactlyOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(failing.rootBlackboard()->get<int>("n").value(), 3);
}

TEST_F(DecoratorTest, RepeatCountsSuccessesAndStopsOnFailure) {
  auto tree = make("<Repeat num_cycles=\"4\"><Script code=\"n += 1\"/></Repeat>");
  tree.rootBlackboard()->set("n", 0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n").value(), 4);
  EXPECT_EQ(runOnce("<Repeat num_cycles=\"4\"><AlwaysFailure/></Repeat>"), NodeStatus::FAILURE);
  EXPECT_EQ(runOnce("<Repeat num_cycles=\"0\"><AlwaysFailure/></Repeat>"), NodeStatus::SUCCESS);
}

TEST_F(DecoratorTest, KeepRunningUntilFailure) {
  auto tree = make(
      "<KeepRunningUntilFailure><ScriptCondition code=\"(n += 1) &lt; "
      "3\"/></KeepRunningUntilFailure>");
  tree.rootBlackboard()->set("n", 0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(DecoratorTest, RunOnceSkipsOrRepeatsTheFirstResult) {
  auto tree =
      make("<Sequence><RunOnce><Script code=\"n += 1\"/></RunOnce><AlwaysSuccess/></Sequence>");
  tree.rootBlackboard()->set("n", 0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n").value(), 1);
  auto t2 = make("<RunOnce then_skip=\"false\"><AlwaysFailure/></RunOnce>");
  EXPECT_EQ(t2.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(t2.tickOnce(), NodeStatus::FAILURE);
  auto t3 = make("<RunOnce><AlwaysFailure/></RunOnce>");
  EXPECT_EQ(t3.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(t3.tickOnce(), NodeStatus::SKIPPED);
}

TEST_F(DecoratorTest, PreconditionChecksOnlyBeforeTheChildStarts) {
  auto tree =
      make("<Precondition if=\"go\" else=\"SKIPPED\"><TestAction name=\"A\"/></Precondition>");
  tree.rootBlackboard()->set("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  tree.rootBlackboard()->set("go", true);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.rootBlackboard()->set("go", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // running child keeps going
  EXPECT_EQ(runOnce("<Precondition if=\"1 &gt; 2\"><AlwaysSuccess/></Precondition>"),
            NodeStatus::FAILURE);
}

TEST_F(DecoratorTest, TimeoutHaltsASlowChild) {
  auto tree = make("<Timeout msec=\"20\"><TestAction name=\"A\"/></Timeout>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(board().halts["A"], 1);
}

TEST_F(DecoratorTest, DelayWaitsBeforeTickingTheChild) {
  auto tree = make("<Delay delay_msec=\"20\"><AlwaysSuccess/></Delay>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(DecoratorTest, SkipUnlessUpdatedAndWaitValueUpdate) {
  auto tree = make(
      "<Sequence><SkipUnlessUpdated entry=\"{v}\"><Script code=\"seen += "
      "1\"/></SkipUnlessUpdated></Sequence>");
  auto bb = tree.rootBlackboard();
  bb->set("seen", 0);
  bb->set("v", 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  bb->set("v", 2);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->get<int>("seen").value(), 2);
  auto wait = make("<WaitValueUpdate entry=\"{w}\"><AlwaysSuccess/></WaitValueUpdate>");
  wait.rootBlackboard()->set("w", 1);
  EXPECT_EQ(wait.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(wait.tickOnce(), NodeStatus::RUNNING);
}
