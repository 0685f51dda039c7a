// TryCatch with catch_on_halt: on halt the try children are halted first, the catch child runs
// while TryCatch is still RUNNING, and TryCatch goes IDLE last (the order loggers see in BT.CPP).
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

TEST(TryCatchHalt, TransitionOrderOnHalt) {
  resetBoard();
  BehaviorTreeFactory f;
  registerTestNodes(f);
  auto t = f.createTreeFromText(
      wrap("<TryCatch name=\"tc\" catch_on_halt=\"true\"><TestAction name=\"work\"/>"
           "<AlwaysSuccess name=\"cleanup\"/></TryCatch>"));
  EXPECT_EQ(t.tickOnce(), NodeStatus::RUNNING);
  std::vector<std::string> log;
  t.addObserver([&](auto, const TreeNode& n, NodeStatus from, NodeStatus to) {
    log.push_back(n.name() + ":" + toStr(from) + ">" + toStr(to));
  });
  t.haltTree();
  const std::vector<std::string> expected = {"work:RUNNING>IDLE", "cleanup:IDLE>SUCCESS",
                                             "cleanup:SUCCESS>IDLE", "tc:RUNNING>IDLE"};
  EXPECT_EQ(log, expected);
  EXPECT_EQ(board().halts["work"], 1);
}
