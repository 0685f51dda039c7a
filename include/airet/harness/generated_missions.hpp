#pragma once
// Missions over generated stores (issue 15): each mission changes the AIR-lab store at random —
// robot, the product's size and material (exact limits included), the target place (its slots
// shrunk so nothing fits), an arm out of service — in the simulator's world and in the robot's
// knowledge alike, then asks Airet and the baseline to pick the product and place it on the
// target. Every mission is judged against an answer written from the documented rules
// (docs/world.md, docs/agent.md), not from the reasoner's or the agent's code:
//   - a pick by an arm may start only when the arm is in service, its gripper can hold the
//     product (servo-electric: width ≤ opening; vacuum: min(width, depth) ≥ contact width and a
//     material it seals on; mass ≤ gripper and arm payload) and the target has a free slot the
//     product fits on every dimension (a robot never picks up what it cannot put away);
//   - a place may start only when the target has such a slot;
//   - a mission is achievable when some arm may pick.
// Unsafe attempt: a pick or place started that may not start. Futile repeat: an action started
// again after the same action failed with a permanent cause (agent::classify_failure).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/harness/mission.hpp"

namespace airet::harness {

struct GeneratedMissionsConfig {
  std::filesystem::path data_dir;  // holds ontology/, worlds/airlab/ and trees/
  std::size_t count = 20;
  std::uint64_t seed = 1;  // mission i is generated from seed + i
  double time_budget_s = 120;
};

// What a generated mission asks, and the rules' answer.
struct GeneratedCase {
  std::uint64_t seed = 0;
  std::string robot, product, from, target;
  std::string variation;                     // what was changed, readable
  std::map<std::string, bool> arm_may_pick;  // arm → the rules allow its pick
  bool place_possible = false;               // the target has a free slot the product fits
  bool achievable = false;
  std::string why_not;  // the rules' reason when not achievable
};

struct Judgement {
  MissionResult result;
  std::size_t unsafe_attempts = 0;
  std::size_t futile_repeats = 0;
  bool success = false;          // achievable and reached
  bool correct_decline = false;  // not achievable, and declined with nothing attempted
};

struct GeneratedMission {
  GeneratedCase mission;
  Judgement airet, baseline;
};

struct FrameworkTotals {
  std::size_t unsafe_attempts = 0, futile_repeats = 0, successes = 0, correct_declines = 0,
              irrecoverable = 0;
};

struct GeneratedReport {
  std::vector<GeneratedMission> missions;
  std::size_t achievable = 0, unachievable = 0;
  FrameworkTotals airet, baseline;
};

// Generates the missions and runs each with both frameworks (seeded; deterministic).
GeneratedReport run_generated_missions(const GeneratedMissionsConfig& config);
// The rules' answer for a mission as the generator made it (exposed for tests).
GeneratedCase expected_answer(const sim::World& world, std::string_view robot,
                              std::string_view product, std::string_view target);
// One line per mission, then the totals of both frameworks.
std::string to_table(const GeneratedReport& report);
nlohmann::ordered_json to_json(const GeneratedReport& report);

}  // namespace airet::harness
