#pragma once
// A Groot2 client for the tests, following BT.CPP's protocol 2: multipart requests whose first
// part is [protocol=2][type][unique id u32], replies whose first part adds the 16-byte tree UUID.
#ifdef AIRET_BT_HAS_GROOT2
#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>
#include <string>
#include <vector>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "airet/bt/groot2.hpp"

namespace airet::bt::testing {

// Starts a publisher on a free pair of loopback ports (PORT, PORT+1).
inline std::unique_ptr<Groot2Publisher> startPublisher(Tree& tree, unsigned& port,
                                                       const std::string& bind = "127.0.0.1") {
  for (int attempt = 0; attempt < 200; ++attempt) {
    port = 20000 + static_cast<unsigned>((::getpid() * 7 + attempt * 131) % 20000) * 2;
    try {
      return std::make_unique<Groot2Publisher>(tree, port, bind);
    } catch (const RuntimeError&) {
    }
  }
  ADD_FAILURE() << "no free port pair";
  return nullptr;
}

struct Groot2Client {
  zmq::context_t ctx;
  zmq::socket_t req{ctx, zmq::socket_type::req};
  uint32_t next_id = 1;

  explicit Groot2Client(unsigned port, const std::string& host = "127.0.0.1") {
    req.set(zmq::sockopt::rcvtimeo, 3000);
    req.set(zmq::sockopt::linger, 0);
    req.connect("tcp://" + host + ":" + std::to_string(port));
  }
  // Sends one request (with an optional second part) and returns the reply parts.
  std::vector<std::string> request(char type, const std::string* arg = nullptr) {
    std::string head{static_cast<char>(2), type};
    for (int i = 0; i < 4; ++i) head.push_back(static_cast<char>((next_id >> (8 * i)) & 0xFF));
    ++next_id;
    std::vector<zmq::const_buffer> parts{zmq::buffer(head)};
    if (arg) parts.push_back(zmq::buffer(*arg));
    zmq::send_multipart(req, parts);
    std::vector<zmq::message_t> reply;
    EXPECT_TRUE(zmq::recv_multipart(req, std::back_inserter(reply)));
    std::vector<std::string> out;
    for (auto& m : reply) out.push_back(m.to_string());
    return out;
  }
  std::vector<std::string> request(char type, const std::string& arg) {
    return request(type, &arg);
  }
};

}  // namespace airet::bt::testing
#endif
