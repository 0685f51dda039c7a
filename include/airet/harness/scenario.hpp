#pragma once
// Case-study scenarios (thesis Table 6-1): a YAML file naming the framework, robot, task, tree,
// world and knowledge, and the outcome the thesis reports. docs/scenarios.md describes the format.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/harness/mission.hpp"
#include "airet/vocabulary.hpp"

namespace airet::harness {

// An action the scenario expects, matched field by field (absent or empty fields match anything).
struct ExpectedAction {
  std::optional<Task> task;
  std::string side, gripper_type;
  std::optional<Outcome> outcome;
};

struct Expectation {
  std::optional<std::string> result;  // "success" | "fail"
  std::optional<bool> irrecoverable;
  std::optional<ExpectedAction> first_action;
  std::optional<ExpectedAction> last_action;
};

struct Scenario {
  std::filesystem::path file;
  std::string id;  // "1-A"
  std::string title;
  std::string task;  // "pick CerealBox1"
  std::uint64_t seed = 1;
  MissionConfig mission;
  Expectation expect;
};

// Throws airet::Error "FILE:LINE: what" (kind "scenario") for a malformed scenario: unknown or
// duplicate keys, missing values, a list where one value belongs, a framework, task or robot that
// does not exist, files that are not there, a file over 1 MiB. World errors are sim::WorldError.
Scenario load_scenario(const std::filesystem::path& file);
// Every *.yaml in the folder, sorted by id.
std::vector<Scenario> load_scenarios(const std::filesystem::path& folder);

struct ScenarioOutcome {
  const Scenario* scenario = nullptr;
  MissionResult first;  // the first (seeded) trial, with its events
  std::size_t trials = 0;
  std::size_t successes = 0;
  std::size_t irrecoverable = 0;
  double success_rate = 0;
  std::vector<std::string> mismatches;  // where the first trial differs from the expectation
};

// Runs `trials` seeded trials (seeds seed, seed+1, …) and compares the first with the expectation.
// The trials after the first run on `jobs` threads (0: one per hardware thread); they are
// independent, so the outcome is the same for any number of threads.
ScenarioOutcome run_scenario(const Scenario& scenario, std::size_t trials, std::size_t jobs = 1);

// The `airet cases --json` document (ARCHITECTURE/issue contract).
nlohmann::ordered_json cases_json(const std::vector<ScenarioOutcome>& outcomes);
// A readable version of Table 6-1; a first trial that meets its `expect` reads "as Table 6-1" for
// the thesis's scenarios, "as expected" for anyone else's.
std::string cases_table(const std::vector<ScenarioOutcome>& outcomes, bool thesis_scenarios = true);

}  // namespace airet::harness
