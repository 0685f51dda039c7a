// Loading parity with BehaviorTree.CPP 4.10: what it accepts loads (a single unnamed tree, explicit
// forms of another element kind), what it refuses is refused (reserved and malformed names, bad
// port names, duplicate SubTree paths).
#include <gtest/gtest.h>

#include "airet/bt/factory.hpp"
#include "load_helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

TEST(BtcppLoading, SingleTreeWithoutIdLoadsWithAWarning) {
  BehaviorTreeFactory f;
  ::testing::internal::CaptureStderr();
  auto t = f.createTreeFromText("<root>\n<BehaviorTree>\n<AlwaysFailure/></BehaviorTree></root>");
  const std::string warning = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(t.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(f.registeredBehaviorTrees(), std::vector<std::string>{"BehaviorTree_0"});
  EXPECT_NE(warning.find("<text>:2: warning"), std::string::npos) << warning;
  const std::string two =
      "<root><BehaviorTree><AlwaysSuccess/></BehaviorTree>\n"
      "<BehaviorTree><AlwaysSuccess/></BehaviorTree></root>";
  EXPECT_NE(loadError(two).find("without attribute [ID]"), std::string::npos);
  // BT.CPP's VerifyXML counts every element under <root>: a model makes the ID mandatory too.
  const std::string with_model =
      "<root><BehaviorTree><AlwaysSuccess/></BehaviorTree>\n"
      "<TreeNodesModel><Action ID=\"Move\"/></TreeNodesModel></root>";
  EXPECT_EQ(loadError(with_model).rfind("<text>:1:", 0), 0u) << loadError(with_model);
}

TEST(BtcppLoading, ReservedAndMalformedTreeNamesAreRefused) {
  for (const std::string id : {"Root", "root", "My Tree", "pick.place", "a/b"}) {
    const std::string err = loadError("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"" + id +
                                      "\"><AlwaysSuccess/></BehaviorTree></root>");
    EXPECT_EQ(err.rfind("<text>:2:", 0), 0u) << id << " -> " << err;
  }
  const std::string model = loadError(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
      "<TreeNodesModel>\n<Action ID=\"Open gripper\"/></TreeNodesModel></root>");
  EXPECT_EQ(model.rfind("<text>:3:", 0), 0u) << model;
  BehaviorTreeFactory f;
  auto tick = [](TreeNode&) { return NodeStatus::SUCCESS; };
  EXPECT_THROW(f.registerSimpleAction("Open.Gripper", tick), LogicError);
  EXPECT_NO_THROW(f.registerSimpleAction("Open_Gripper-2", tick));
}

TEST(BtcppLoading, BadPortNamesAreRefused) {
  BehaviorTreeFactory f;
  auto tick = [](TreeNode&) { return NodeStatus::SUCCESS; };
  EXPECT_THROW(f.registerSimpleAction("A", tick, {InputPort<int>("ID")}), LogicError);
  EXPECT_THROW(f.registerSimpleAction("B", tick, {InputPort<int>("2nd")}), LogicError);
  EXPECT_THROW(f.registerSimpleAction("C", tick, {InputPort<int>("max speed")}), LogicError);
  EXPECT_THROW(f.registerSimpleAction("D", tick, {InputPort<int>("name")}), LogicError);
  EXPECT_NO_THROW(f.registerSimpleAction("E", tick, {InputPort<int>("speed_2")}));
  for (const std::string port : {"ID", "1st", "max speed"}) {
    const std::string err = loadError(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
        "<TreeNodesModel><Action ID=\"Move\">\n<input_port name=\"" +
        port + "\"/></Action></TreeNodesModel></root>");
    EXPECT_EQ(err.rfind("<text>:3:", 0), 0u) << port << " -> " << err;
  }
}

TEST(BtcppLoading, DuplicateSubTreePathsAreRefused) {
  const std::string err = loadError(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "<BehaviorTree ID=\"S\"><AlwaysSuccess/></BehaviorTree>\n"
      "<BehaviorTree ID=\"Main\"><Sequence><SubTree ID=\"S\" name=\"grasp\"/>\n"
      "<Fallback><SubTree ID=\"S\" name=\"grasp\"/></Fallback></Sequence></BehaviorTree></root>");
  EXPECT_EQ(err.rfind("<text>:4:", 0), 0u) << err;
  EXPECT_NE(err.find("Duplicate SubTree path \"grasp\""), std::string::npos) << err;
  // Unnamed SubTrees get unique paths (ID::uid).
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">"
      "<BehaviorTree ID=\"S\"><AlwaysSuccess/></BehaviorTree>"
      "<BehaviorTree ID=\"Main\"><Sequence><SubTree ID=\"S\"/><SubTree ID=\"S\"/></Sequence>"
      "</BehaviorTree></root>");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
}

TEST(BtcppLoading, ExplicitFormOfAnotherKindLoads) {
  BehaviorTreeFactory f;
  auto t = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Control ID=\"Sequence\">"
      "<Condition ID=\"AlwaysSuccess\"/><Action ID=\"ScriptCondition\" code=\"x := 2; x == 2\"/>"
      "</Control></BehaviorTree></root>");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t.rootBlackboard()->get<int>("x").value(), 2);
}
