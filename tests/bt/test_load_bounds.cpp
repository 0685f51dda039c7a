// Loading is bounded on any input: SubTree chains deeper than the factory's depth bound and
// SubTree fan-outs that would exceed its node cap are refused at load time with FILE:LINE,
// before anything is instantiated (no stack overflow, no memory exhaustion).
#include <gtest/gtest.h>

#include <string>

#include "airet/bt/factory.hpp"
#include "load_helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

namespace {
// T0 -> T1 -> ... -> T(n-1), one tree per line (line k + 2 holds Tk), the last one a leaf.
std::string chain(int n) {
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n";
  for (int k = 0; k < n; ++k) {
    xml += "<BehaviorTree ID=\"T" + std::to_string(k) + "\">";
    xml += k + 1 < n ? "<SubTree ID=\"T" + std::to_string(k + 1) + "\"/>" : "<AlwaysSuccess/>";
    xml += "</BehaviorTree>\n";
  }
  return xml + "</root>";
}
// Every tree calls the next one twice: 2^levels leaves with the SubTrees expanded.
std::string fanOut(int levels) {
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n";
  for (int k = 0; k < levels; ++k) {
    const std::string next = "<SubTree ID=\"T" + std::to_string(k + 1) + "\"/>";
    xml += "<BehaviorTree ID=\"T" + std::to_string(k) + "\"><Sequence>" + next + next +
           "</Sequence></BehaviorTree>\n";
  }
  return xml + "<BehaviorTree ID=\"T" + std::to_string(levels) +
         "\"><AlwaysSuccess/></BehaviorTree>\n</root>";
}
}  // namespace

TEST(LoadBounds, TenThousandNestedSubTreesAreRefusedNotOverflowed) {
  BehaviorTreeFactory f;
  const std::string err = loadError(f, chain(10000));
  // T0's SubTree is at depth 1, so T512's root is the first node at depth 513 (line 514).
  EXPECT_EQ(err.rfind("<text>:514:", 0), 0u) << err;
  EXPECT_NE(err.find("deeper than 512"), std::string::npos) << err;
}

TEST(LoadBounds, DepthBoundIsConfigurable) {
  BehaviorTreeFactory f;
  EXPECT_EQ(f.maxTreeDepth(), BehaviorTreeFactory::kDefaultMaxTreeDepth);
  // A chain of 10 trees has depth 10 (nine SubTree nodes and the leaf).
  f.setMaxTreeDepth(10);
  EXPECT_EQ(f.createTreeFromText(chain(10)).tickOnce(), NodeStatus::SUCCESS);
  f.setMaxTreeDepth(9);
  EXPECT_NE(loadError(f, chain(10)).find("deeper than 9"), std::string::npos);
}

TEST(LoadBounds, ExponentialFanOutStopsAtTheNodeCap) {
  BehaviorTreeFactory f;
  EXPECT_EQ(f.maxTreeNodes(), 65535u);
  const std::string err = loadError(f, fanOut(30));  // 2^30 leaves if expanded
  EXPECT_NE(err.find("more than 65535 nodes"), std::string::npos) << err;
  EXPECT_EQ(err.rfind("<text>:", 0), 0u) << err;
  EXPECT_NE(err.rfind("<text>:0:", 0), 0u) << err;
}

TEST(LoadBounds, NodeCapIsConfigurableAndExact) {
  // fanOut(2): T2 = 1 node; T1 = Sequence + 2 x (SubTree + T2) = 5; T0 = 1 + 2 x (1 + 5) = 13.
  BehaviorTreeFactory f;
  f.setMaxTreeNodes(13);
  auto tree = f.createTreeFromText(fanOut(2));
  EXPECT_EQ(tree.nodes().size(), 13u);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  f.setMaxTreeNodes(12);
  EXPECT_NE(loadError(f, fanOut(2)).find("more than 12 nodes"), std::string::npos);
  f.setMaxTreeNodes(1000000);  // clamped to the 16-bit uid range
  EXPECT_EQ(f.maxTreeNodes(), 65535u);
}
