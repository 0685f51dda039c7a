#pragma once
// Groot2 live monitor (BehaviorTree.CPP's Groot2Publisher, protocol 2): ZeroMQ REP on PORT and
// PUB on PORT+1. Serves the tree XML ('T'), node statuses ('S'), blackboards ('B', msgpack of
// JSON, the main tree under its ID), recording ('r') and transitions ('t', µs since the recording
// started), and breakpoint hooks ('I' insert/replace, 'R' remove, 'U' unlock, 'D' dump, 'A' remove
// all, 'X' disable all; breakpoint reached = 'N' on the PUB socket). Hooks are disabled after 5 s
// without any request (Groot2 went away), as in BT.CPP.
//
// The sockets bind to 127.0.0.1 by default. Breakpoints let a client change what the tree does,
// so listening on other interfaces (bind_address "*" or an interface address) is an explicit
// choice. Available when the room is built with cppzmq (AIRET_BT_HAS_GROOT2 is then defined).
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "airet/bt/factory.hpp"

namespace airet::bt {

class Groot2Publisher {
 public:
  explicit Groot2Publisher(Tree& tree, unsigned port = 1667,
                           const std::string& bind_address = "127.0.0.1");
  ~Groot2Publisher();
  Groot2Publisher(const Groot2Publisher&) = delete;
  Groot2Publisher& operator=(const Groot2Publisher&) = delete;

  // Hooks are disabled when no request came for this long (default 5 s).
  void setMaxHeartbeatDelay(std::chrono::milliseconds delay);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace airet::bt
