#include "airet/agent/robot.hpp"

#include "airet/knowledge/vocabulary.hpp"

namespace airet::agent {
namespace {

knowledge::TermId airet_term(const knowledge::KnowledgeBase& kb, std::string_view local) {
  std::string iri(knowledge::vocab::airet);
  iri += local;
  return kb.find_iri(iri);
}

}  // namespace

RobotConfiguration configuration_from_knowledge(const knowledge::KnowledgeBase& kb,
                                                std::string_view robot) {
  RobotConfiguration out;
  out.robot = std::string(robot);
  const knowledge::TermId robot_id = kb.require(robot);
  const auto has_arm = airet_term(kb, "hasArm");
  const auto has_gripper = airet_term(kb, "hasGripper");
  const auto side = airet_term(kb, "side");
  const auto gripper_class = airet_term(kb, "Gripper");
  if (has_arm == knowledge::kNoTerm) return out;  // knowledge without the Airet vocabulary
  for (const knowledge::TermId arm : kb.objects(robot_id, has_arm)) {
    ArmDescription a;
    a.arm = std::string(kb.local_name(arm));
    if (side != knowledge::kNoTerm) a.side = kb.text(arm, side).value_or("");
    const knowledge::TermId gripper =
        has_gripper != knowledge::kNoTerm ? kb.object(arm, has_gripper) : knowledge::kNoTerm;
    if (gripper != knowledge::kNoTerm) {
      a.gripper = std::string(kb.local_name(gripper));
      for (const knowledge::TermId type : kb.most_specific_types(gripper)) {
        if (gripper_class != knowledge::kNoTerm && kb.is_subclass_of(type, gripper_class)) {
          a.gripper_type = std::string(kb.local_name(type));
          break;
        }
      }
    }
    out.arms.push_back(std::move(a));
  }
  return out;
}

}  // namespace airet::agent
