// Groot2 breakpoints, driven by a ZeroMQ client as Groot2 does (BT.CPP's protocol): 'I' inserts a
// hook {enabled, uid, mode 0 = breakpoint / 1 = replace, once, desired_status, position}, the
// ticking thread stops at it and publishes 'N' with the uid, 'U' releases it with a status that
// replaces the tick (SUCCESS/FAILURE) or lets the node tick, 'R'/'A' remove, 'D' dumps.
#include <gtest/gtest.h>

#ifdef AIRET_BT_HAS_GROOT2
#include <future>
#include <thread>

#include <nlohmann/json.hpp>

#include "groot2_client.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

namespace {
const char* kTree =
    "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Sequence>"
    "<Script code=\"a := 1\"/><Script code=\"b := 2\"/></Sequence></BehaviorTree></root>";
std::string hook(int uid, int mode, const std::string& status, bool once = false) {
  return nlohmann::json{{"enabled", true}, {"uid", uid},    {"mode", mode},
                        {"once", once},    {"position", 0}, {"desired_status", status}}
      .dump();
}
bool ok(const std::vector<std::string>& reply) {
  return !reply.empty() && reply[0] != "error";
}
}  // namespace

TEST(Groot2Breakpoints, BreakpointStopsTheTickUntilUnlocked) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(kTree);
  unsigned port = 0;
  auto publisher = startPublisher(tree, port);
  ASSERT_TRUE(publisher);
  Groot2Client client(port);
  zmq::socket_t sub(client.ctx, zmq::socket_type::sub);
  sub.set(zmq::sockopt::subscribe, "");
  sub.set(zmq::sockopt::rcvtimeo, 3000);
  sub.connect("tcp://127.0.0.1:" + std::to_string(port + 1));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the subscription settle

  ASSERT_TRUE(ok(client.request('I', hook(3, 0, "SKIPPED"))));  // uid 3 = "b := 2"
  const auto dump = nlohmann::json::parse(client.request('D')[1]);
  ASSERT_EQ(dump.size(), 1u);
  EXPECT_EQ(dump[0]["uid"], 3);
  EXPECT_EQ(dump[0]["mode"], 0);

  auto ticking = std::async(std::launch::async, [&] { return tree.tickOnce(); });
  std::vector<zmq::message_t> reached;
  ASSERT_TRUE(zmq::recv_multipart(sub, std::back_inserter(reached)));
  ASSERT_EQ(reached.size(), 2u);
  EXPECT_EQ(reached[0].to_string()[1], 'N');
  EXPECT_EQ(reached[1].to_string(), "3");
  EXPECT_EQ(ticking.wait_for(std::chrono::milliseconds(100)), std::future_status::timeout);
  EXPECT_EQ(tree.rootBlackboard()->getAny("a").toString(), "1");

  const std::string unlock = nlohmann::json{
      {"uid", 3},
      {"desired_status", "FAILURE"},
      {"position", 0},
      {"remove_when_done", true}}.dump();
  ASSERT_TRUE(ok(client.request('U', unlock)));
  ASSERT_EQ(ticking.wait_for(std::chrono::seconds(3)), std::future_status::ready);
  EXPECT_EQ(ticking.get(), NodeStatus::FAILURE);  // the tick of "b := 2" was replaced
  EXPECT_TRUE(tree.rootBlackboard()->getAny("b").empty());
  EXPECT_EQ(client.request('D')[1], "[]");  // removed when done
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->getAny("b").toString(), "2");
}

TEST(Groot2Breakpoints, ReplaceRemoveAndErrors) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(kTree);
  unsigned port = 0;
  auto publisher = startPublisher(tree, port);
  ASSERT_TRUE(publisher);
  Groot2Client client(port);
  // Replace "a := 1" by SUCCESS: the node does not tick, the sequence goes on. Inserting a hook
  // for a node that has one updates it ('D' still lists one hook, with the new status).
  ASSERT_TRUE(ok(client.request('I', hook(2, 1, "FAILURE"))));
  ASSERT_TRUE(ok(client.request('I', "[" + hook(2, 1, "SUCCESS") + "]")));
  const auto hooks = nlohmann::json::parse(client.request('D')[1]);
  ASSERT_EQ(hooks.size(), 1u);
  EXPECT_EQ(hooks[0]["uid"], 2);
  EXPECT_EQ(hooks[0]["desired_status"], "SUCCESS");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_TRUE(tree.rootBlackboard()->getAny("a").empty());
  EXPECT_EQ(tree.rootBlackboard()->getAny("b").toString(), "2");
  // Removed: it ticks again.
  ASSERT_TRUE(ok(client.request('R', std::string(R"({"uid": 2, "position": 0})"))));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->getAny("a").toString(), "1");
  // Errors as BT.CPP answers them.
  auto missing = client.request('R', std::string(R"({"uid": 2, "position": 0})"));
  ASSERT_EQ(missing.size(), 2u);
  EXPECT_EQ(missing[0], "error");
  EXPECT_EQ(missing[1], "Node ID not found");
  EXPECT_EQ(client.request('I', hook(99, 1, "SUCCESS"))[0], "error");
  EXPECT_EQ(client.request('I', std::string("{}"))[0], "error");
  // Disabled hooks ('X') let the node tick; 'A' removes them all.
  ASSERT_TRUE(ok(client.request('I', hook(3, 1, "FAILURE"))));
  ASSERT_TRUE(ok(client.request('X')));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  ASSERT_TRUE(ok(client.request('A')));
  EXPECT_EQ(client.request('D')[1], "[]");
}
#endif
