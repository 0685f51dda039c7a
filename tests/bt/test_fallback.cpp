// Fallback, ReactiveFallback and AsyncFallback.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

namespace {
struct FallbackTest : ::testing::Test {
  BehaviorTreeFactory factory;
  void SetUp() override {
    resetBoard();
    registerTestNodes(factory);
  }
  Tree make(const std::string& body) { return factory.createTreeFromText(wrap(body)); }
};
}  // namespace

TEST_F(FallbackTest, FirstSuccessWins) {
  auto tree =
      make("<Fallback><AlwaysFailure/><TestAction name=\"A\"/><TestAction name=\"B\"/></Fallback>");
  board().result["A"] = NodeStatus::SUCCESS;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(board().ticks["B"], 0);
}

TEST_F(FallbackTest, AllFailGivesFailureAndAllSkippedGivesSkipped) {
  EXPECT_EQ(make("<Fallback><AlwaysFailure/><AlwaysFailure/></Fallback>").tickOnce(),
            NodeStatus::FAILURE);
  EXPECT_EQ(make("<Fallback><AlwaysFailure _skipIf=\"1\"/></Fallback>").tickOnce(),
            NodeStatus::SKIPPED);
}

TEST_F(FallbackTest, ReactiveFallbackHaltsTheRunningChildWhenAnEarlierOneSucceeds) {
  auto tree = make(
      "<ReactiveFallback><ScriptCondition code=\"done\"/><TestAction "
      "name=\"A\"/></ReactiveFallback>");
  tree.rootBlackboard()->set("done", false);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.rootBlackboard()->set("done", true);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(board().halts["A"], 1);
}

TEST_F(FallbackTest, AsyncFallbackYieldsAfterEachFailure) {
  auto tree =
      make("<AsyncFallback><AlwaysFailure/><AlwaysFailure/><AlwaysSuccess/></AsyncFallback>");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
}
