// LoopInt / LoopDouble / LoopString with queue="{entry}" where the entry holds a ;-separated
// string (written by a script or from C++): the string is parsed once, then consumed.
#include <gtest/gtest.h>

#include "airet/bt/factory.hpp"

using namespace airet::bt;

namespace {
NodeStatus runToEnd(Tree& t) {
  NodeStatus s = NodeStatus::RUNNING;
  for (int i = 0; i < 20 && s == NodeStatus::RUNNING; ++i) s = t.tickOnce();
  return s;
}
}  // namespace

TEST(LoopStringQueue, ScriptWrittenStringFeedsLoopInt) {
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Sequence>"
      "<Script code=\"q := '1;2;3'; sum := 0\"/>"
      "<LoopInt queue=\"{q}\" value=\"{x}\"><Script code=\"sum += x\"/></LoopInt>"
      "</Sequence></BehaviorTree></root>");
  EXPECT_EQ(runToEnd(t), NodeStatus::SUCCESS);
  EXPECT_EQ(t.rootBlackboard()->get<int>("sum").value(), 6);
}

TEST(LoopStringQueue, CppStringFeedsLoopDoubleAndLoopString) {
  BehaviorTreeFactory f;
  auto bb = Blackboard::create();
  bb->set("q", std::string("0.5;1.5"));
  bb->set("words", std::string("pick;place"));
  auto t = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Sequence>"
      "<Script code=\"sum := 0.0; all := ''\"/>"
      "<LoopDouble queue=\"{q}\" value=\"{x}\"><Script code=\"sum += x\"/></LoopDouble>"
      "<LoopString queue=\"{words}\" value=\"{w}\"><Script code=\"all := all .. w\"/></LoopString>"
      "</Sequence></BehaviorTree></root>",
      bb);
  EXPECT_EQ(runToEnd(t), NodeStatus::SUCCESS);
  EXPECT_EQ(bb->getAny("sum").toString(), "2.000000");
  EXPECT_EQ(bb->get<std::string>("all").value(), "pickplace");
}
