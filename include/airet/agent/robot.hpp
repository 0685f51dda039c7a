#pragma once
// The agent's picture of the robot it drives: its arms, their sides and grippers. Airet mode reads
// it from the knowledge base; baseline mode (no knowledge) is given a declared configuration.
// Never the simulator's truth: a real robot has none to offer.
#include <string>
#include <string_view>
#include <vector>

#include "airet/knowledge/knowledge_base.hpp"
#include "airet/reasoner/reasoner.hpp"

namespace airet::agent {

// An arm (its local name, side "left" | "right"), its gripper and the gripper's ontology class.
using reasoner::ArmDescription;

struct RobotConfiguration {
  std::string robot;  // the robot individual, e.g. "Tiago1"
  std::vector<ArmDescription> arms;
};

// The robot's arms as the knowledge states them (airet:hasArm, airet:side, airet:hasGripper and
// the gripper's most specific Gripper class), in the order the knowledge lists them. Throws
// knowledge::UnknownNameError for a robot the knowledge does not describe.
RobotConfiguration configuration_from_knowledge(const knowledge::KnowledgeBase& knowledge,
                                                std::string_view robot);

}  // namespace airet::agent
