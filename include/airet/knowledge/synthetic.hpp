#pragma once
// A generated store of a requested size, for benchmarks and scale tests: a class tree, typed
// individuals with numeric dimensions, part-of links and labels, in Turtle.
#include <cstddef>
#include <string>

namespace airet::knowledge {

// Turtle text of about `triples` asserted triples (airet: TBox terms, lab: individuals).
[[nodiscard]] std::string synthetic_store_turtle(std::size_t triples);

}  // namespace airet::knowledge
