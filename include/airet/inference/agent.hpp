#pragma once
// The perception-action step loop of pymdp's Agent (v0.0.7.1, VANILLA inference):
// infer_states(o_t) -> [learning] -> infer_policies() -> sample_action().
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "airet/inference/control.hpp"
#include "airet/inference/model.hpp"

namespace airet::inference {

enum class Learn { A, B, D };

struct StepResult {
  std::vector<Vector> qs;
  int fpi_iterations = 0;
  PolicyPosterior posterior;
  ActionChoice choice;
};

class Agent {
 public:
  // Validates the model (throws ModelError); policies default to the full enumeration.
  Agent(GenerativeModel model, Params params, std::optional<std::vector<Policy>> policies = {},
        std::set<Learn> learn = {});
  Agent(const Agent&) = delete;  // the evaluator refers to model_
  Agent& operator=(const Agent&) = delete;

  // One step. Learning (if enabled) happens after state inference and before planning: A from
  // o_t, B from the previous action and posterior (from step 1 on), D from the first posterior.
  StepResult step(const std::vector<int>& obs);

  // Overrides the action the next prior is propagated with (the action "taken" in the world).
  void set_action(const std::vector<int>& action);

  void reset();  // back to D, no previous action

  const GenerativeModel& model() const { return model_; }
  const Params& params() const { return params_; }
  const std::vector<Policy>& policies() const { return evaluator_.policies(); }
  const std::optional<std::vector<int>>& last_action() const { return action_; }

 private:
  GenerativeModel model_;
  Params params_;
  std::set<Learn> learn_;
  PolicyEvaluator evaluator_;
  std::mt19937_64 rng_;
  std::vector<Vector> qs_;
  std::optional<std::vector<int>> action_;
  std::size_t steps_ = 0;
};

}  // namespace airet::inference
