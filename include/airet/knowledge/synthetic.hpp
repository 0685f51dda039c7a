#pragma once
// Generated stores of a requested size, for benchmarks and scale tests, in Turtle.
#include <cstddef>
#include <string>
#include <string_view>

namespace airet::knowledge {

// About `triples` asserted triples: a class tree, typed individuals with numeric dimensions,
// part-of links and labels (airet: TBox terms, lab: individuals).
[[nodiscard]] std::string synthetic_store_turtle(std::size_t triples);

// Store-shaped: `tbox` (the Airet ontology's Turtle, e.g. ontology/airet.ttl) followed by
// generated robots (arms, grippers, components with health, parts), priors over plans (the
// Bayesian-network nodes of each arm and gripper) and products (dimensions, mass, material),
// like worlds/airlab, until about `triples` triples in all.
[[nodiscard]] std::string synthetic_airlab_store_turtle(std::size_t triples, std::string_view tbox);

}  // namespace airet::knowledge
