#pragma once
// The `airet aif` JSON model file (ARCHITECTURE.md) and the JSON report of a run.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/inference/agent.hpp"

namespace airet::inference {

struct ModelFile {
  GenerativeModel model;
  Params params;
  std::optional<std::vector<Policy>> policies;
  std::vector<std::vector<int>> obs;                           // [step][modality]
  std::optional<std::vector<std::vector<int>>> actions_taken;  // [step][factor]
  std::set<Learn> learn;
};

// Parses and validates a model document. Errors are ModelError with the JSON path of the
// offending value ("A[1][:][0][2]: column sums to 0.93, not 1").
ModelFile parse_model(const nlohmann::json& doc);

// Reads FILE; errors are std::runtime_error "FILE: <path>: <problem>" (parse errors with the line).
ModelFile load_model_file(const std::string& path);

struct RunResult {
  std::vector<Policy> policies;
  std::vector<StepResult> steps;
  std::vector<std::vector<int>> actions_taken;  // the action each step propagated with
};

// Runs the observation sequence through an Agent.
RunResult run(const ModelFile& file);

// {"policies": ..., "steps": [{"qs", "fpi_iterations", "neg_efe", "q_pi", "action_marginals",
//  "p_actions", "p_policies", "action", "action_taken"}]}
nlohmann::json to_json(const RunResult& result);

}  // namespace airet::inference
