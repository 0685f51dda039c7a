#pragma once
// `airet demo`: the stocking mission in the AIR-lab store, narrated as it goes (which task, which
// action and why, the E values), ending with a summary.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/harness/mission.hpp"

namespace airet::harness {

struct DemoResult {
  bool completed = false;  // the mission ran to its end
  MissionResult mission;
  std::vector<std::string> stocked;   // products placed on their shelf
  std::vector<std::string> declined;  // products the robot refused to touch
  std::vector<std::string> adapted;   // knowledge updates that changed the plan
  double wall_ms = 0;
};

// The demo's mission, with files under `root` (the repository).
MissionConfig demo_mission(const std::filesystem::path& root);

// Runs it; narrates on `progress` when given.
DemoResult run_demo(const std::filesystem::path& root, std::ostream* progress);
nlohmann::ordered_json demo_json(const DemoResult& result);

}  // namespace airet::harness
