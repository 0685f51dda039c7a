// LoopInt / LoopDouble / LoopString / LoopBool queues.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

namespace {
struct LoopTest : ::testing::Test {
  BehaviorTreeFactory factory;
  Tree make(const std::string& body) { return factory.createTreeFromText(wrap(body)); }
};
}  // namespace

TEST_F(LoopTest, StaticQueueOneElementPerTick) {
  auto tree = make(
      "<Sequence><Script code=\"sum := 0\"/><LoopInt queue=\"1;2;3\" value=\"{x}\"><Script "
      "code=\"sum += x\"/></LoopInt></Sequence>");
  int ticks = 0;
  NodeStatus s;
  do {
    s = tree.tickOnce();
    ++ticks;
  } while (s == NodeStatus::RUNNING && ticks < 10);
  EXPECT_EQ(s, NodeStatus::SUCCESS);
  EXPECT_EQ(ticks, 4);  // three elements, then the empty queue gives if_empty
  EXPECT_EQ(tree.rootBlackboard()->get<int>("sum").value(), 6);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("x").value(), 3);
}

TEST_F(LoopTest, BlackboardQueueIsConsumedAndFailureStops) {
  auto tree = make(
      "<LoopDouble queue=\"{q}\" value=\"{x}\"><ScriptCondition code=\"x &lt; 2\"/></LoopDouble>");
  auto q = std::make_shared<std::deque<double>>(std::deque<double>{0.5, 1.5, 2.5, 3.5});
  tree.rootBlackboard()->set("q", q);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(q->size(), 1u);
}

TEST_F(LoopTest, EmptyQueueReturnsIfEmpty) {
  EXPECT_EQ(
      make(
          "<LoopString queue=\"\" if_empty=\"FAILURE\" value=\"{s}\"><AlwaysSuccess/></LoopString>")
          .tickOnce(),
      NodeStatus::FAILURE);
  EXPECT_EQ(
      make(
          "<LoopString queue=\"\" if_empty=\"SKIPPED\" value=\"{s}\"><AlwaysSuccess/></LoopString>")
          .tickOnce(),
      NodeStatus::SKIPPED);
}

TEST_F(LoopTest, StringQueueFromSetBlackboard) {
  auto tree = make(
      "<Sequence><SetBlackboard output_key=\"items\" value=\"a;b\"/><Script code=\"all := ''\"/>"
      "<LoopString queue=\"{items}\" value=\"{it}\"><Script code=\"all := all .. "
      "it\"/></LoopString></Sequence>");
  NodeStatus s;
  int ticks = 0;
  do {
    s = tree.tickOnce();
  } while (s == NodeStatus::RUNNING && ++ticks < 10);
  EXPECT_EQ(s, NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("all").value(), "ab");
}

TEST_F(LoopTest, LoopBoolWritesTypedValues) {
  auto tree = make("<LoopBool queue=\"true;false\" value=\"{b}\"><AlwaysSuccess/></LoopBool>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.rootBlackboard()->getAny("b").toString(), "true");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.rootBlackboard()->getAny("b").toString(), "false");
}

TEST_F(LoopTest, LiteralQueueRestartsEachTimeTheLoopStarts) {
  auto tree = make(
      "<Sequence><Script code=\"sum := 0\"/><Repeat num_cycles=\"2\"><LoopInt queue=\"1;2;3;\" "
      "value=\"{x}\"><Script code=\"sum += x\"/></LoopInt></Repeat></Sequence>");
  NodeStatus s;
  int ticks = 0;
  do {
    s = tree.tickOnce();
  } while (s == NodeStatus::RUNNING && ++ticks < 20);
  EXPECT_EQ(s, NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("sum").value(), 12);
}
