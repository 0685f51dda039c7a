// SetBlackboard's output_key is an input like any other: "{key}" is indirect (the entry named by
// key's value is written), a literal names the entry itself, as in BT.CPP.
#include <gtest/gtest.h>

#include "airet/bt/factory.hpp"

using namespace airet::bt;

TEST(SetBlackboard, BracedOutputKeyIsIndirect) {
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Sequence>"
      "<Script code=\"target := 'goal'\"/>"
      "<SetBlackboard output_key=\"{target}\" value=\"42\"/>"
      "<SetBlackboard output_key=\"direct\" value=\"{goal}\"/>"
      "</Sequence></BehaviorTree></root>");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  auto bb = t.rootBlackboard();
  EXPECT_EQ(bb->get<std::string>("goal").value(), "42");
  EXPECT_EQ(bb->get<std::string>("target").value(), "goal");  // the pointer itself is unchanged
  EXPECT_EQ(bb->get<std::string>("direct").value(), "42");
}
