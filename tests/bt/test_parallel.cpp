// Parallel thresholds and ParallelAll.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

namespace {
struct ParallelTest : ::testing::Test {
  BehaviorTreeFactory factory;
  void SetUp() override {
    resetBoard();
    registerTestNodes(factory);
  }
  Tree make(const std::string& body) { return factory.createTreeFromText(wrap(body)); }
};
}  // namespace

TEST_F(ParallelTest, DefaultNeedsAllSuccessesAndFailsOnFirstFailure) {
  auto tree = make("<Parallel><TestAction name=\"A\"/><TestAction name=\"B\"/></Parallel>");
  board().result["A"] = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(board().ticks["A"], 1);  // completed children are not ticked again
  board().result["B"] = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);

  auto tree2 = make("<Parallel><AlwaysFailure/><TestAction name=\"C\"/></Parallel>");
  EXPECT_EQ(tree2.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(board().ticks["C"], 0);  // failure_count=1 reached after the first child
}

TEST_F(ParallelTest, SuccessCountThresholdHaltsTheOthers) {
  auto tree = make(
      "<Parallel success_count=\"1\" failure_count=\"2\"><TestAction "
      "name=\"A\"/><AlwaysSuccess/></Parallel>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(board().halts["A"], 1);
}

TEST_F(ParallelTest, FailsWhenSuccessIsNoLongerPossible) {
  auto tree = make(
      "<Parallel success_count=\"2\" "
      "failure_count=\"3\"><AlwaysFailure/><AlwaysFailure/><TestAction name=\"A\"/></Parallel>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(ParallelTest, ThresholdAboveChildCountIsAnError) {
  auto tree = make("<Parallel success_count=\"3\"><AlwaysSuccess/></Parallel>");
  EXPECT_THROW(tree.tickOnce(), LogicError);
}

TEST_F(ParallelTest, ParallelAllWaitsForEveryChild) {
  auto tree = make(
      "<ParallelAll max_failures=\"2\"><AlwaysFailure/><TestAction "
      "name=\"A\"/><AlwaysSuccess/></ParallelAll>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  board().result["A"] = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // 1 failure < 2
  auto tree2 = make("<ParallelAll><AlwaysFailure/><AlwaysSuccess/></ParallelAll>");
  EXPECT_EQ(tree2.tickOnce(), NodeStatus::FAILURE);  // max_failures=1
}
