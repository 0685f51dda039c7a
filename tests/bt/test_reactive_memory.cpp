// A SequenceWithMemory under a ReactiveSequence: after each child that finished at once it yields
// (RUNNING plus a wake-up), so the reactive siblings before it are re-evaluated between its
// children, as in BT.CPP.
#include <gtest/gtest.h>

#include "airet/bt/factory.hpp"

using namespace airet::bt;

namespace {
const char* kTree =
    "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Sequence>"
    "<Script code=\"checks := 0; done := 0\"/>"
    "<ReactiveSequence><Script code=\"checks += 1\"/>"
    "<SequenceWithMemory><Script code=\"done += 1\"/><Script code=\"done += 1\"/>"
    "<Script code=\"done += 1\"/></SequenceWithMemory></ReactiveSequence>"
    "</Sequence></BehaviorTree></root>";
}

TEST(ReactiveMemory, SiblingsAreReevaluatedBetweenTheInnerChildren) {
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(kTree);
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);  // tickOnce re-ticks after each yield
  EXPECT_EQ(t.rootBlackboard()->get<int>("checks").value(), 3);
  EXPECT_EQ(t.rootBlackboard()->get<int>("done").value(), 3);
}

TEST(ReactiveMemory, ExactlyOnceTicksSeeEachYield) {
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(kTree);
  EXPECT_EQ(t.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(t.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(t.tickExactlyOnce(), NodeStatus::SUCCESS);
}
