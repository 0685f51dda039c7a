// The TBox's gripper motor, torso controller and power board as requirements (issue 15, §3): the
// AIR-lab store extended for the test with one of each on Tiago1 and the requirement individuals
// docs/ontology.md gives as a recipe. Out of service, each refuses exactly the actions that need
// it, with the violation named; a fault report keeps thesis case 4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;

namespace {

// The requirements (scoped as in ontology/airet-constraints.ttl) and the parts that satisfy them.
constexpr const char* kExtension = R"(@prefix airet: <http://purl.org/airet/ontology#> .
@prefix lab: <http://purl.org/airet/airlab#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
airet:GripperMotorOfServoGripper a owl:NamedIndividual , airet:ComponentRequirement ;
    airet:appliesToActionType airet:PickServoBox , airet:PickServoCylinder , airet:PickServoBottle ;
    airet:requiresComponent airet:GripperMotor ; airet:withinRole airet:GripperRole .
airet:RobotTorsoController a owl:NamedIndividual , airet:ComponentRequirement ;
    airet:appliesToActionType airet:PickAction , airet:PlaceAction ;
    airet:requiresComponent airet:TorsoController ; airet:withinRole airet:RobotRole .
airet:RobotPowerBoard a owl:NamedIndividual , airet:ComponentRequirement ;
    airet:appliesToActionType airet:PickAction , airet:PlaceAction , airet:MoveAction ;
    airet:requiresComponent airet:PowerBoard ; airet:withinRole airet:RobotRole .
lab:ServoGripLeftTiago1 airet:hasComponent lab:GripperMotorLeftTiago1 .
lab:ServoGripRightTiago1 airet:hasComponent lab:GripperMotorRightTiago1 .
lab:TorsoTiago1 airet:hasComponent lab:TorsoControllerTiago1 .
lab:Tiago1 airet:hasPart lab:PowerBoardTiago1 .
lab:GripperMotorLeftTiago1 a owl:NamedIndividual , airet:GripperMotor ; airet:hasHealth airet:Healthy .
lab:GripperMotorRightTiago1 a owl:NamedIndividual , airet:GripperMotor ; airet:hasHealth airet:Healthy .
lab:TorsoControllerTiago1 a owl:NamedIndividual , airet:TorsoController ; airet:hasHealth airet:Healthy .
lab:PowerBoardTiago1 a owl:NamedIndividual , airet:PowerBoard ; airet:hasHealth airet:Healthy .
)";

knowledge::KnowledgeBase load_extended() {
  auto kb = load_airlab();
  kb.load_text(kExtension, knowledge::Syntax::Turtle, "more-components.ttl");
  return kb;
}

std::vector<std::string> constraints_of(const reasoner::Action& a) {
  std::vector<std::string> out;
  for (const auto& v : a.violations) out.push_back(v.constraint);
  return out;
}

// Exactly one violation: the named part is out of service.
void expect_out_of_service(const reasoner::Action& a, const std::string& part) {
  EXPECT_FALSE(a.feasible) << a.id;
  EXPECT_TRUE(a.decidable) << a.id;
  ASSERT_EQ(a.violations.size(), 1u) << a.id << ": " << ::testing::PrintToString(constraints_of(a));
  EXPECT_EQ(a.violations[0].constraint, "ComponentInService");
  EXPECT_EQ(a.violations[0].subject, part);
  EXPECT_NE(a.violations[0].message.find(part + " is out of service"), std::string::npos)
      << a.violations[0].message;
}

bool same_bits(double x, double y) {
  return std::memcmp(&x, &y, sizeof x) == 0;
}

}  // namespace

TEST(ReasonerMoreComponents, PresentAndInServiceChangesNothing) {
  auto plain_kb = load_airlab();
  reasoner::Reasoner plain(plain_kb);
  auto kb = load_extended();
  reasoner::Reasoner r(kb);
  const auto before = plain.reason(pick("Tiago1", "TomatoBox1"));
  const auto after = r.reason(pick("Tiago1", "TomatoBox1"));
  ASSERT_EQ(after.actions.size(), before.actions.size());
  for (std::size_t i = 0; i < after.actions.size(); ++i) {
    EXPECT_TRUE(after.actions[i].feasible) << after.actions[i].id;
    EXPECT_TRUE(same_bits(after.actions[i].prior, before.actions[i].prior)) << after.actions[i].id;
  }
}

TEST(ReasonerMoreComponents, MissingPartsAreNamedInTheirScope) {
  // Tiago2 has none of the three parts: every pick names the robot-level two; only the
  // servo-electric arm's pick names the gripper motor (a vacuum gripper has none to need).
  auto kb = load_extended();
  reasoner::Reasoner r(kb);
  const auto answer = r.reason(pick("Tiago2", "TomatoBox1"));
  const auto left = action_on(answer, "left");
  const auto right = action_on(answer, "right");
  EXPECT_EQ(left.gripper_type, "VacuumGripper");
  EXPECT_EQ(right.gripper_type, "ServoElectricGripper");
  for (const auto* a : {&left, &right}) {
    const auto names = constraints_of(*a);
    EXPECT_FALSE(a->feasible);
    EXPECT_EQ(std::count(names.begin(), names.end(), "RobotTorsoController"), 1) << a->id;
    EXPECT_EQ(std::count(names.begin(), names.end(), "RobotPowerBoard"), 1) << a->id;
    for (const auto& v : a->violations) EXPECT_EQ(v.kind, "ComponentRequirement") << a->id;
  }
  const auto lnames = constraints_of(left);
  const auto rnames = constraints_of(right);
  EXPECT_EQ(std::count(lnames.begin(), lnames.end(), "GripperMotorOfServoGripper"), 0);
  EXPECT_EQ(std::count(rnames.begin(), rnames.end(), "GripperMotorOfServoGripper"), 1);
  // The left arm's gripper motor does not stand in for the right one's.
  kb.clear(kb.require("ServoGripRightTiago1"), kb.require("airet:hasComponent"));
  const auto one_sided = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_TRUE(action_on(one_sided, "left").feasible);
  const auto missing = action_on(one_sided, "right");
  ASSERT_EQ(missing.violations.size(), 1u);
  EXPECT_EQ(missing.violations[0].constraint, "GripperMotorOfServoGripper");
  EXPECT_EQ(missing.violations[0].subject, "ServoGripRightTiago1");
}

TEST(ReasonerMoreComponents, OutOfServiceRefusesExactlyTheActionsThatNeedIt) {
  auto kb = load_extended();
  reasoner::Reasoner r(kb);
  const auto healthy = r.reason(pick("Tiago1", "TomatoBox1"));
  const double right_prior = action_on(healthy, "right").prior;
  // The left gripper motor: the left pick only; the right pick keeps its E to the bit.
  r.report_out_of_service("GripperMotorLeftTiago1");
  auto answer = r.reason(pick("Tiago1", "TomatoBox1"));
  expect_out_of_service(action_on(answer, "left"), "GripperMotorLeftTiago1");
  EXPECT_TRUE(action_on(answer, "right").feasible);
  EXPECT_TRUE(same_bits(action_on(answer, "right").prior, right_prior));
  r.report_repair("GripperMotorLeftTiago1");
  // Robot-level: the torso controller, then the power board, each stops both arms' picks.
  for (const char* part : {"TorsoControllerTiago1", "PowerBoardTiago1"}) {
    r.report_out_of_service(part);
    answer = r.reason(pick("Tiago1", "TomatoBox1"));
    ASSERT_EQ(answer.actions.size(), 2u);
    for (const auto& a : answer.actions) expect_out_of_service(a, part);
    r.report_repair(part);
  }
  // The power board is a move's requirement too; the torso controller is not.
  reasoner::Query move;
  move.robot = "Tiago1";
  move.task = reasoner::Task::move;
  move.object = "ShelfA";
  r.report_out_of_service("TorsoControllerTiago1");
  for (const auto& a : r.reason(move).actions) EXPECT_TRUE(a.feasible) << a.id;
  r.report_repair("TorsoControllerTiago1");
  r.report_out_of_service("PowerBoardTiago1");
  const auto moves = r.reason(move);
  ASSERT_FALSE(moves.actions.empty());
  for (const auto& a : moves.actions) expect_out_of_service(a, "PowerBoardTiago1");
  r.report_repair("PowerBoardTiago1");
  // Repaired: the thesis answer again.
  const auto repaired = r.reason(pick("Tiago1", "TomatoBox1"));
  for (const auto& a : repaired.actions) EXPECT_TRUE(a.feasible) << a.id;
  EXPECT_TRUE(same_bits(action_on(repaired, "right").prior, right_prior));
}

TEST(ReasonerMoreComponents, AFaultReportKeepsCaseFour) {
  // With the three requirements in force, thesis case 4 is unchanged: a reported servomotor fault
  // replaces its prior, the left pick stays feasible with a low E, the right arm is chosen.
  auto kb = load_extended();
  reasoner::Reasoner r(kb);
  r.report_fault("ServomotorLeftTiago1");
  const auto answer = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_TRUE(action_on(answer, "left").feasible);
  EXPECT_NEAR(action_on(answer, "left").prior, 0.0259, 5e-5);
  EXPECT_TRUE(action_on(answer, "right").feasible);
  EXPECT_NEAR(action_on(answer, "right").prior, 0.8858, 5e-5);
  // A reported fault on a part without a prior node is not "out of service": it is refused as a
  // failed part (ComponentHealthy), as for every part the network does not describe.
  r.report_fault("GripperMotorLeftTiago1");
  const auto left = action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left");
  EXPECT_FALSE(left.feasible);
  ASSERT_EQ(left.violations.size(), 1u);
  EXPECT_EQ(left.violations[0].constraint, "ComponentHealthy");
  EXPECT_EQ(left.violations[0].subject, "GripperMotorLeftTiago1");
}
