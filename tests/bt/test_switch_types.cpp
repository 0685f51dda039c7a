// Switch2..6 with an entry that is not a string: compared as strings, then as numbers (042
// matches 42), as BT.CPP does.
#include <gtest/gtest.h>

#include "airet/bt/factory.hpp"

using namespace airet::bt;

namespace {
std::string switchTree(const std::string& init) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Sequence><Script code=\"" + init +
         "\"/><Switch2 variable=\"{mode}\" case_1=\"7\" case_2=\"042\">"
         "<Script code=\"hit := 1\"/><Script code=\"hit := 2\"/><Script code=\"hit := 3\"/>"
         "</Switch2></Sequence></BehaviorTree></root>";
}
}  // namespace

TEST(SwitchTypes, IntegerEntryMatchesNumerically) {
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(switchTree("mode := 42"));
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t.rootBlackboard()->get<int>("hit").value(), 2);
}

TEST(SwitchTypes, DoubleAndStringEntries) {
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(switchTree("mode := 7.0"));
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t.rootBlackboard()->get<int>("hit").value(), 1);
  auto u = f.createTreeFromText(switchTree("mode := 'other'"));
  EXPECT_EQ(u.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(u.rootBlackboard()->get<int>("hit").value(), 3);  // the default child
}
