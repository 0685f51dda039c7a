#include <gtest/gtest.h>

#include "airet/bt/blackboard.hpp"

using namespace airet::bt;

TEST(Blackboard, TypedSetAndGet) {
  auto bb = Blackboard::create();
  bb->set("n", 3);
  bb->set("x", 2.5);
  bb->set("s", std::string("hello"));
  EXPECT_EQ(bb->get<int>("n").value(), 3);
  EXPECT_DOUBLE_EQ(bb->get<double>("n").value(), 3.0);
  EXPECT_DOUBLE_EQ(bb->get<double>("x").value(), 2.5);
  EXPECT_FALSE(bb->get<int>("x"));  // 2.5 is not an int
  EXPECT_EQ(bb->get<std::string>("s").value(), "hello");
  EXPECT_FALSE(bb->get<int>("missing"));
}

TEST(Blackboard, TypeOfAnEntryDoesNotChange) {
  auto bb = Blackboard::create();
  bb->set("n", 3);
  bb->set("n", 4L);  // safe numeric cast is fine
  EXPECT_EQ(bb->get<int>("n").value(), 4);
  bb->set("n", std::string("5"));  // a string is converted with the entry's converter
  EXPECT_EQ(bb->get<int>("n").value(), 5);
  EXPECT_THROW(bb->set("n", std::string("five")), LogicError);
}

TEST(Blackboard, RemappingAutoremapAndRoot) {
  auto root = Blackboard::create();
  auto child = Blackboard::create(root);
  child->addSubtreeRemapping("target", "goal");
  child->set("target", std::string("shelf"));
  EXPECT_EQ(root->get<std::string>("goal").value(), "shelf");
  EXPECT_FALSE(root->getEntry("target"));

  root->set("shared", 1);
  EXPECT_FALSE(child->getEntry("shared"));
  child->enableAutoRemapping(true);
  EXPECT_TRUE(child->getEntry("shared"));
  child->set("_private", 7);  // keys starting with '_' are never autoremapped
  EXPECT_FALSE(root->getEntry("_private"));

  auto grandchild = Blackboard::create(child);
  grandchild->set("@top", 9);
  EXPECT_EQ(root->get<int>("top").value(), 9);
}

TEST(Blackboard, UnsetAndKeys) {
  auto bb = Blackboard::create();
  bb->set("b", 1);
  bb->set("a", 2);
  EXPECT_EQ(bb->getKeys(), (std::vector<std::string>{"a", "b"}));
  bb->unset("a");
  EXPECT_EQ(bb->getKeys(), (std::vector<std::string>{"b"}));
}

TEST(Blackboard, AnyConversions) {
  EXPECT_EQ(Any(7).cast<std::string>(), "7");
  EXPECT_EQ(Any(1.5).cast<std::string>(), "1.500000");
  EXPECT_EQ(Any(true).toString(), "true");
  EXPECT_EQ(Any(std::string("12")).cast<int>(), 12);
  EXPECT_THROW(Any(-1).cast<unsigned>(), RuntimeError);
  EXPECT_EQ(convertFromString<std::vector<int>>("1;2;3"), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(convertFromString<NodeStatus>("SKIPPED"), NodeStatus::SKIPPED);
  EXPECT_THROW(convertFromString<int>("1.5"), RuntimeError);
}
