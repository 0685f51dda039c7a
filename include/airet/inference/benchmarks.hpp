#pragma once
// The models timed by `airet bench aif` and bench/inference (not tests: no timing assertions).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "airet/inference/model.hpp"

namespace airet::inference {

struct BenchmarkCase {
  std::string name;
  std::function<void()> run;  // one step (infer states + policies + action) or one decision
  std::size_t default_samples = 200;
};

// 3 factors of 5, 6, 8 states (controls 2, 3, 1 = 6 joint actions) with `modalities` (2: 5 and 6
// outcomes; 3: 5, 6 and 8 outcomes), dense random A and B from a fixed seed.
GenerativeModel factorial_benchmark_model(int modalities, std::uint64_t seed = 1);

// A retail-store model: robot situation (8 states) under 8 actions, object status (3 states,
// uncontrolled), two modalities (situation 8 outcomes, gripper 3 outcomes).
GenerativeModel retail_benchmark_model();

std::vector<BenchmarkCase> benchmark_cases();

}  // namespace airet::inference
