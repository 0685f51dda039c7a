#pragma once
// A generated store in the shape of worlds/airlab, for benchmarks at scale: `robots` dual-arm
// TIAGo++ robots (left gripper vacuum or servo-electric by turn, right servo-electric), each arm
// with its four components and prior nodes, action individuals for every usable pick, place and
// move, and `products` boxes and cylinders of varied size. Load it together with ontology/ (the
// TBox and the constraints). Names: gen:Robot<i>, gen:Product<j> (prefix
// http://purl.org/airet/generated#).
#include <cstddef>
#include <cstdint>
#include <string>

namespace airet::reasoner {

[[nodiscard]] std::string synthetic_store_turtle(std::size_t products, std::size_t robots,
                                                 std::uint32_t seed = 1);

}  // namespace airet::reasoner
