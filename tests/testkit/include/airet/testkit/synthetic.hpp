#pragma once
// Generated stores of a requested size, in Turtle, for benchmarks and scale tests (one place for
// all of them, each under its own name).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace airet::testkit {

// About `triples` asserted triples: a class tree, typed individuals with numeric dimensions,
// part-of links and labels (airet: TBox terms, lab: individuals). The knowledge room's load and
// lookup benchmarks.
[[nodiscard]] std::string synthetic_triples_turtle(std::size_t triples);

// Store-shaped: `tbox` (the Airet ontology's Turtle, e.g. ontology/airet.ttl) followed by
// generated robots (arms, grippers, components with health, parts), priors over plans (the
// Bayesian-network nodes of each arm and gripper) and products (dimensions, mass, material),
// like worlds/airlab, until about `triples` triples in all.
[[nodiscard]] std::string synthetic_airlab_store_turtle(std::size_t triples, std::string_view tbox);

// A generated store in the shape of worlds/airlab, for the reasoner at scale: `robots` dual-arm
// TIAGo++ robots (left gripper vacuum or servo-electric by turn, right servo-electric), each arm
// with its four components and prior nodes, action individuals for every usable pick, place and
// move, and `products` boxes and cylinders of varied size. Load it together with ontology/ (the
// TBox and the constraints). Names: gen:Robot<i>, gen:Product<j> (prefix
// http://purl.org/airet/generated#).
[[nodiscard]] std::string synthetic_reasoner_store_turtle(std::size_t products, std::size_t robots,
                                                          std::uint32_t seed = 1);

// `nodes` extra prior nodes under the left arm of worlds/airlab's Tiago1 (lab:E_Big0 …), each with
// two sub-factors: a DAG in which every node but the first two is shared by two parents. Loaded
// over the AIR-lab store, it measures the prior's cost in the size of one action's network.
[[nodiscard]] std::string synthetic_prior_network_turtle(std::size_t nodes);

}  // namespace airet::testkit
