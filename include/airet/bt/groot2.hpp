#pragma once
// Groot2 live monitor (BehaviorTree.CPP's Groot2Publisher protocol 2): ZeroMQ REP on
// tcp://*:PORT and PUB on PORT+1. Serves the tree XML ('T'), node statuses ('S'), blackboards
// ('B', msgpack), recording ('r') and transitions ('t'). Breakpoint hooks are not supported and
// are answered with an error. Available when the room is built with cppzmq
// (AIRET_BT_HAS_GROOT2 is then defined).
#include <cstdint>
#include <memory>

#include "airet/bt/factory.hpp"

namespace airet::bt {

class Groot2Publisher {
 public:
  explicit Groot2Publisher(Tree& tree, unsigned port = 1667);
  ~Groot2Publisher();
  Groot2Publisher(const Groot2Publisher&) = delete;
  Groot2Publisher& operator=(const Groot2Publisher&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace airet::bt
