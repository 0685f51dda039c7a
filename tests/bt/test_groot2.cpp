// Groot2 publisher: a ZeroMQ REQ client asks for the tree and the statuses (protocol 2).
#include <gtest/gtest.h>

#ifdef AIRET_BT_HAS_GROOT2
#include <unistd.h>

#include <zmq.hpp>
#include <zmq_addon.hpp>

#include <nlohmann/json.hpp>

#include "airet/bt/groot2.hpp"

using namespace airet::bt;

namespace {
std::vector<std::string> request(zmq::socket_t& req, char type, const std::string& arg = "") {
  std::string head{static_cast<char>(2), type, 7, 0, 0, 0};
  std::vector<zmq::const_buffer> parts{zmq::buffer(head)};
  if (!arg.empty()) parts.push_back(zmq::buffer(arg));
  zmq::send_multipart(req, parts);
  std::vector<zmq::message_t> reply;
  EXPECT_TRUE(zmq::recv_multipart(req, std::back_inserter(reply)));
  std::vector<std::string> out;
  for (auto& m : reply) out.push_back(m.to_string());
  return out;
}
}  // namespace

TEST(Groot2, ServesTreeStatusAndBlackboard) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Sequence><Script code=\"x := 5\"/>"
      "<AlwaysSuccess/></Sequence></BehaviorTree></root>");
  const unsigned port = 20000 + static_cast<unsigned>(::getpid() % 20000) * 2;
  Groot2Publisher publisher(tree, port);
  tree.tickOnce();
  zmq::context_t ctx;
  zmq::socket_t req(ctx, zmq::socket_type::req);
  req.set(zmq::sockopt::rcvtimeo, 3000);
  req.connect("tcp://127.0.0.1:" + std::to_string(port));

  auto t = request(req, 'T');
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].size(), 22u);  // 6-byte header + 16-byte tree UUID
  EXPECT_EQ(t[0][1], 'T');
  EXPECT_NE(t[1].find("_uid=\"2\""), std::string::npos);

  auto s = request(req, 'S');
  ASSERT_EQ(s.size(), 2u);
  ASSERT_EQ(s[1].size(), 9u);  // 3 nodes x 3 bytes
  // After a completed tick every node is IDLE again, reported as 10 + SUCCESS.
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(static_cast<int>(s[1][i * 3 + 2]), 12);

  auto b = request(req, 'B', "M");
  ASSERT_EQ(b.size(), 2u);
  auto bb = nlohmann::json::from_msgpack(b[1]);
  EXPECT_EQ(bb["M"]["x"], 5);  // the main tree under its ID

  auto bad = request(req, 'I', "{}");
  EXPECT_EQ(bad[0], "error");
}
#endif
