// Groot2 'B' requests: the main tree's blackboard under the main tree's ID, subtrees under their
// paths, unknown names left out, entries never written as null (BT.CPP's publisher).
#include <gtest/gtest.h>

#ifdef AIRET_BT_HAS_GROOT2
#include <nlohmann/json.hpp>

#include "groot2_client.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

TEST(Groot2Blackboard, MainTreeUnderItsNameAndSubtreesUnderTheirPaths) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"MainTree\">"
      "<BehaviorTree ID=\"Inner\"><Script code=\"y := 'in'\"/></BehaviorTree>"
      "<BehaviorTree ID=\"MainTree\"><Fallback><Sequence><Script code=\"x := 5\"/>"
      "<SubTree ID=\"Inner\" name=\"grasp\"/><SubTree ID=\"Inner\"/></Sequence>"
      "<SetBlackboard output_key=\"o\" value=\"{never}\"/></Fallback></BehaviorTree></root>");
  unsigned port = 0;
  auto publisher = startPublisher(tree, port);
  ASSERT_TRUE(publisher);
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  Groot2Client client(port);
  // Unnamed SubTree: BT.CPP's path ID::uid (Fallback 1, Sequence 2, Script 3, SubTree 4, its
  // Script 5, SubTree 6).
  auto b = client.request('B', std::string("MainTree;grasp;Inner::6;nope"));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].size(), 22u);
  const auto bb = nlohmann::json::from_msgpack(b[1]);
  EXPECT_EQ(bb["MainTree"]["x"], 5);
  EXPECT_TRUE(bb["MainTree"].contains("never"));
  EXPECT_TRUE(bb["MainTree"]["never"].is_null());
  EXPECT_EQ(bb["grasp"]["y"], "in");
  EXPECT_EQ(bb["Inner::6"]["y"], "in");
  EXPECT_FALSE(bb.contains("nope"));
  EXPECT_EQ(bb.size(), 3u);
  const auto empty = nlohmann::json::from_msgpack(client.request('B', std::string())[1]);
  EXPECT_TRUE(empty.empty());
}
#endif
