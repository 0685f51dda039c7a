#pragma once
// From the reasoner's JSON document (`airet reason --json`, ARCHITECTURE.md) to airet_msgs:
// the same content as typed fields, key for key (docs/ros.md lists the mapping).
#include <vector>

#include <airet_msgs/CandidateAction.h>
#include <nlohmann/json.hpp>

#include "airet/ros/core.hpp"

namespace airet::ros {

std::vector<airet_msgs::CandidateAction> actions_from_json(const nlohmann::ordered_json& doc);
// The same from the plain answer (Core::reason_answer), its strings moved.
std::vector<airet_msgs::CandidateAction> actions_from_answer(ReasonAnswer&& answer);

// The feasible action with the highest prior; nullptr when none is (the robot stays idle).
const airet_msgs::CandidateAction* best_action(
    const std::vector<airet_msgs::CandidateAction>& actions);

}  // namespace airet::ros
