// The Groot2 monitor listens on loopback unless told otherwise: another socket can still take the
// same port on 127.0.0.2, which a wildcard bind ("*", BT.CPP's default) would hold.
#include <gtest/gtest.h>

#ifdef AIRET_BT_HAS_GROOT2
#include "groot2_client.hpp"
#include "support/run_cli.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

namespace {
bool canBind(zmq::context_t& ctx, const std::string& endpoint) {
  zmq::socket_t s(ctx, zmq::socket_type::rep);
  s.set(zmq::sockopt::linger, 0);
  try {
    s.bind(endpoint);
    return true;
  } catch (const zmq::error_t&) {
    return false;
  }
}
const char* kTree =
    "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree></root>";
}  // namespace

TEST(Groot2Bind, LoopbackByDefault) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(kTree);
  unsigned port = 0;
  auto publisher = startPublisher(tree, port);
  ASSERT_TRUE(publisher);
  zmq::context_t ctx;
  EXPECT_TRUE(canBind(ctx, "tcp://127.0.0.2:" + std::to_string(port)));
  EXPECT_FALSE(canBind(ctx, "tcp://127.0.0.1:" + std::to_string(port)));
  Groot2Client client(port);
  EXPECT_EQ(client.request('T').size(), 2u);
}

TEST(Groot2Bind, EveryInterfaceIsAnExplicitChoice) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(kTree);
  unsigned port = 0;
  auto publisher = startPublisher(tree, port, "*");
  ASSERT_TRUE(publisher);
  zmq::context_t ctx;
  EXPECT_FALSE(canBind(ctx, "tcp://127.0.0.2:" + std::to_string(port)));
  auto help = airet::testing::run_cli({"bt", "run", "--help"});
  EXPECT_NE(help.out.find("--groot2-bind"), std::string::npos);
}
#endif
