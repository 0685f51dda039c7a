// Script booleans and comparison results are doubles, as BT.CPP stores them (a later dump prints
// 1.000000 / 0.000000); integer literals stay integers.
#include <gtest/gtest.h>

#include "airet/bt/factory.hpp"
#include "airet/bt/script.hpp"

using namespace airet::bt;

TEST(ScriptNumbers, BooleansAndComparisonsAreDoubles) {
  ScriptEnvironment env{Blackboard::create(), std::make_shared<ScriptingEnums>()};
  runScript("t := true; f := false; lt := 1 < 2; ne := 1 != 1; n := 3; neg := !n", env);
  auto text = [&](const std::string& key) { return env.vars->getAny(key).toString(); };
  EXPECT_EQ(text("t"), "1.000000");
  EXPECT_EQ(text("f"), "0.000000");
  EXPECT_EQ(text("lt"), "1.000000");
  EXPECT_EQ(text("ne"), "0.000000");
  EXPECT_EQ(text("n"), "3");
  EXPECT_EQ(text("neg"), "0.000000");
  EXPECT_TRUE(env.vars->getAny("t").isNumber());
  EXPECT_FALSE(env.vars->getAny("t").isIntegral());
}

TEST(ScriptNumbers, TrueStillDrivesConditionsAndBoolPorts) {
  BehaviorTreeFactory f;
  bool seen = false;
  f.registerSimpleAction("Grip",
                         [&](TreeNode& self) {
                           seen = self.getInput<bool>("close").value();
                           return NodeStatus::SUCCESS;
                         },
                         {InputPort<bool>("close")});
  auto t = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Sequence>"
      "<Script code=\"ok := true; c := true\"/><ScriptCondition code=\"ok\"/>"
      "<Grip close=\"{c}\" _skipIf=\"!ok\"/></Sequence></BehaviorTree></root>");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_TRUE(seen);
}
