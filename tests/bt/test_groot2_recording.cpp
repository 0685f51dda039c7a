// Groot2 recording: 'r' start answers the start time (µs since the epoch); 't' transitions carry
// microseconds since that start (6 bytes), then the uid and the new status.
#include <gtest/gtest.h>

#ifdef AIRET_BT_HAS_GROOT2
#include <chrono>

#include "groot2_client.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

TEST(Groot2Recording, TimestampsAreMicrosecondsSinceTheStart) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Sequence><AlwaysSuccess/>"
      "<AlwaysSuccess/></Sequence></BehaviorTree></root>");
  unsigned port = 0;
  auto publisher = startPublisher(tree, port);
  ASSERT_TRUE(publisher);
  Groot2Client client(port);
  const auto before = std::chrono::duration_cast<std::chrono::microseconds>(
                          std::chrono::system_clock::now().time_since_epoch())
                          .count();
  auto start = client.request('r', std::string("start"));
  ASSERT_EQ(start.size(), 2u);
  const long long start_us = std::stoll(start[1]);
  EXPECT_GE(start_us, before);
  EXPECT_LT(start_us - before, 60'000'000);
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  auto t = client.request('t');
  ASSERT_EQ(t.size(), 2u);
  // Sequence RUNNING, child SUCCESS x2, Sequence SUCCESS, the children and the root back to IDLE.
  ASSERT_GE(t[1].size(), 9u * 4);
  ASSERT_EQ(t[1].size() % 9, 0u);
  uint64_t previous = 0;
  for (size_t i = 0; i < t[1].size(); i += 9) {
    uint64_t ts = 0;
    for (int b = 0; b < 6; ++b)
      ts |= static_cast<uint64_t>(static_cast<uint8_t>(t[1][i + b])) << (8 * b);
    EXPECT_LT(ts, 60'000'000u) << "transition " << i / 9 << " is not relative to the start";
    EXPECT_GE(ts, previous);
    previous = ts;
  }
  EXPECT_EQ(static_cast<uint8_t>(t[1][6]), 1u);  // first: the root (uid 1) ...
  EXPECT_EQ(static_cast<uint8_t>(t[1][8]), 1u);  // ... becomes RUNNING
  client.request('r', std::string("stop"));
}
#endif
