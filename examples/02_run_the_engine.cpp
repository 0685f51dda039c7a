// Example 02 — run the discrete active-inference engine on a generative model (the JSON format
// of `airet aif`, pymdp's conventions): infer the state, evaluate the policies, choose an action.
//
//   ./02_run_the_engine [DATA_DIR]     (reads DATA_DIR/examples/models/pick_or_idle.json)
#include <cstdio>
#include <filesystem>

#include "airet/inference/io.hpp"

int main(int argc, char** argv) {
  const std::filesystem::path data = argc > 1 ? argv[1] : ".";

  // 1. A model file holds A, B, C, D (and optionally E), the parameters and the observations.
  //    Loading validates every array and names the offending one ("A[0][:][1]: ...").
  const auto file =
      airet::inference::load_model_file((data / "examples/models/pick_or_idle.json").string());

  // 2. Feed the observation sequence through an engine, step by step.
  const auto result = airet::inference::run(file);

  // 3. Each step: the belief over the first state factor, the policy posterior, the action.
  for (std::size_t t = 0; t < result.steps.size(); ++t) {
    const auto& step = result.steps[t];
    std::printf("step %zu: q(s) = [", t);
    for (Eigen::Index i = 0; i < step.qs[0].size(); ++i)
      std::printf("%s%.3f", i ? ", " : "", step.qs[0][i]);
    std::printf("]  q(pi) = [");
    for (Eigen::Index i = 0; i < step.posterior.q_pi.size(); ++i)
      std::printf("%s%.3f", i ? ", " : "", step.posterior.q_pi[i]);
    std::printf("]  action = %d\n", step.choice.action[0]);
  }
  return 0;
}
