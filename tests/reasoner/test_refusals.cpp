// What the reasoner must refuse beyond the thesis cases (issue 15): a pick whose target cannot take
// the product, components out of service, requirements in the wrong arm, no action type, one
// broken network, an occupied or empty hand, a material suction does not seal on.
#include <gtest/gtest.h>

#include <algorithm>

#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;

namespace {

reasoner::Query with_target(reasoner::Query q, const std::string& target) {
  q.target = target;
  return q;
}

reasoner::Query place(const std::string& robot, const std::string& object,
                      const std::string& target) {
  reasoner::Query q;
  q.robot = robot;
  q.task = reasoner::Task::place;
  q.object = object;
  q.target = target;
  return q;
}

bool names(const reasoner::Action& a, const std::string& constraint) {
  return std::any_of(a.violations.begin(), a.violations.end(),
                     [&](const reasoner::Violation& v) { return v.constraint == constraint; });
}

knowledge::Value res(knowledge::KnowledgeBase& kb, const std::string& name) {
  return knowledge::Value::resource(kb.require(name));
}

}  // namespace

TEST(ReasonerRefusals, PickWithATargetChecksEveryDimensionOfTheTarget) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  // Without a target the vacuum pick of the cereal box is feasible (thesis case 2) ...
  EXPECT_TRUE(action_on(r.reason(pick("Tiago2", "CerealBox1")), "left").feasible);
  // ... but it is 0.30 m tall and Basket1 has 0.25 m: never pick what cannot be put away.
  const auto a = action_on(r.reason(with_target(pick("Tiago2", "CerealBox1"), "Basket1")), "left");
  EXPECT_FALSE(a.feasible);
  EXPECT_TRUE(a.decidable);
  EXPECT_TRUE(names(a, "TargetHeightFit"));
  EXPECT_EQ(a.prior, r.options().infeasible_prior);
  // Every dimension: a product too deep for the shelf.
  kb.set(kb.require("TomatoBox1"), kb.require("airet:depth"), knowledge::Value::number(0.45));
  const auto deep =
      action_on(r.reason(with_target(pick("Tiago1", "TomatoBox1"), "ShelfA")), "right");
  EXPECT_FALSE(deep.feasible);
  EXPECT_TRUE(names(deep, "TargetDepthFit"));
  EXPECT_TRUE(names(deep, "TargetHasAFreeSlotThatFits"));
}

TEST(ReasonerRefusals, PickWithATargetNeedsAFreeSlotThatFits) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  // ShelfA: A1 holds CerealBox1, A2 holds Milk1, A3 is free.
  EXPECT_TRUE(
      action_on(r.reason(with_target(pick("Tiago1", "TomatoBox1"), "ShelfA")), "right").feasible);
  kb.set(kb.require("ShelfA3"), kb.require("airet:occupiedBy"), res(kb, "TeaBox1"));
  const auto full =
      action_on(r.reason(with_target(pick("Tiago1", "TomatoBox1"), "ShelfA")), "right");
  EXPECT_FALSE(full.feasible);
  ASSERT_TRUE(names(full, "TargetHasAFreeSlotThatFits"));
  const auto& v = *std::find_if(full.violations.begin(), full.violations.end(), [](const auto& x) {
    return x.constraint == "TargetHasAFreeSlotThatFits";
  });
  EXPECT_EQ(v.kind, "FreeSlotFit");
  EXPECT_NE(v.message.find("ShelfA3 holds TeaBox1"), std::string::npos) << v.message;
  // A free slot that is too small does not count either; exactly the slot's size fits (at most).
  kb.remove(kb.require("ShelfA3"), kb.require("airet:occupiedBy"), res(kb, "TeaBox1"));
  kb.set(kb.require("ShelfA3"), kb.require("airet:height"), knowledge::Value::number(0.14));
  EXPECT_FALSE(
      action_on(r.reason(with_target(pick("Tiago1", "TomatoBox1"), "ShelfA")), "right").feasible);
  kb.set(kb.require("ShelfA3"), kb.require("airet:height"), knowledge::Value::number(0.15));
  EXPECT_TRUE(
      action_on(r.reason(with_target(pick("Tiago1", "TomatoBox1"), "ShelfA")), "right").feasible);
  // The product's own slot counts as free: picking it frees it.
  kb.set(kb.require("ShelfA3"), kb.require("airet:occupiedBy"), res(kb, "TeaBox1"));
  EXPECT_FALSE(
      action_on(r.reason(with_target(pick("Tiago1", "Milk1"), "ShelfB1")), "right").feasible);
  EXPECT_TRUE(
      action_on(r.reason(with_target(pick("Tiago1", "Milk1"), "ShelfA2")), "right").feasible);
  // A place states no slots: not decidable, never feasible.
  kb.clear(kb.require("ShelfC"), kb.require("airet:hasSlot"));
  const auto unknown = action_on(r.reason(place("Tiago1", "TomatoBox1", "ShelfC")), "right");
  EXPECT_FALSE(unknown.feasible);
  EXPECT_FALSE(unknown.decidable);
}

TEST(ReasonerRefusals, OutOfServiceIsNotAFaultReport) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  // A fault report keeps thesis case 4: the left pick stays possible with a low E.
  r.report_fault("ServomotorLeftTiago1");
  const auto reported = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_TRUE(action_on(reported, "left").feasible);
  EXPECT_NEAR(action_on(reported, "left").prior, 0.0259, 5e-5);
  // Known out of service: infeasible although the servomotor has a prior node.
  r.report_out_of_service("ServomotorLeftTiago1");
  EXPECT_EQ(kb.object(kb.require("ServomotorLeftTiago1"), kb.require("airet:hasHealth")),
            kb.require("airet:OutOfService"));
  const auto out = r.reason(pick("Tiago1", "TomatoBox1"));
  const auto left = action_on(out, "left");
  EXPECT_FALSE(left.feasible);
  ASSERT_TRUE(names(left, "ComponentInService"));
  EXPECT_EQ(left.prior, r.options().infeasible_prior);
  EXPECT_TRUE(action_on(out, "right").feasible);
  EXPECT_NEAR(action_on(out, "right").prior, 0.8858, 5e-5);
  r.report_repair("ServomotorLeftTiago1");
  EXPECT_TRUE(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").feasible);
  // A robot-level part: the head camera out of service stops every pick of that robot.
  r.report_out_of_service("HeadCameraTiago1");
  for (const auto& a : r.reason(pick("Tiago1", "TomatoBox1")).actions) {
    EXPECT_FALSE(a.feasible) << a.id;
    EXPECT_TRUE(names(a, "ComponentInService")) << a.id;
  }
}

TEST(ReasonerRefusals, OutOfServiceComponentKnownOnlyByItsPriorNodeRefusesToo) {
  // No requirement names the torso; its prior node sits in both arms' networks.
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  r.report_out_of_service("TorsoTiago1");
  const auto answer = r.reason(pick("Tiago1", "TomatoBox1"));
  ASSERT_FALSE(answer.actions.empty());
  for (const auto& a : answer.actions) {
    EXPECT_FALSE(a.feasible) << a.id;
    EXPECT_TRUE(names(a, "ComponentInService")) << a.id;
  }
  // A fault report on it only lowers E (thesis case 4's rule).
  r.report_repair("TorsoTiago1");
  r.report_fault("TorsoTiago1");
  EXPECT_TRUE(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "right").feasible);
}

TEST(ReasonerRefusals, ArmRequirementsMustBePartsOfThatArm) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  // The left arm loses its components; the right arm's servomotor must not stand in for them.
  kb.clear(kb.require("LeftArmTiago1"), kb.require("airet:hasComponent"));
  const auto answer = r.reason(pick("Tiago1", "TomatoBox1"));
  const auto left = action_on(answer, "left");
  EXPECT_FALSE(left.feasible);
  EXPECT_TRUE(names(left, "ArmServomotor"));
  EXPECT_TRUE(names(left, "ArmHardwareController"));
  EXPECT_TRUE(names(left, "ArmSoftwareController"));
  for (const auto& v : left.violations) EXPECT_EQ(v.kind, "ComponentRequirement");
  EXPECT_TRUE(action_on(answer, "right").feasible);
  // Robot-level: without a camera on the robot no pick starts.
  kb.clear(kb.require("Tiago2"), kb.require("airet:hasPart"));
  kb.set(kb.require("Tiago2"), kb.require("airet:hasPart"), res(kb, "TorsoTiago2"));
  for (const auto& a : r.reason(pick("Tiago2", "TomatoBox1")).actions)
    EXPECT_TRUE(names(a, "RobotCamera")) << a.id;
}

TEST(ReasonerRefusals, NoActionTypeNoActionAndNoInventedId) {
  auto kb = load_airlab();
  kb.load_text(R"(@prefix airet: <http://purl.org/airet/ontology#> .
@prefix lab: <http://purl.org/airet/airlab#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
airet:SphereProduct a owl:Class ; rdfs:subClassOf airet:Product .
lab:Orange1 a owl:NamedIndividual , airet:SphereProduct ;
    airet:width "0.08"^^xsd:double ; airet:height "0.08"^^xsd:double ;
    airet:depth "0.08"^^xsd:double ; airet:mass "0.2"^^xsd:double .
)",
               knowledge::Syntax::Turtle, "sphere.ttl");
  reasoner::Reasoner r(kb);
  const auto answer = r.reason(pick("Tiago2", "Orange1"));
  ASSERT_EQ(answer.actions.size(), 2u);
  for (const auto& a : answer.actions) {
    EXPECT_FALSE(a.feasible);
    EXPECT_TRUE(a.id.empty()) << a.id;
    EXPECT_TRUE(a.action_type.empty());
    ASSERT_FALSE(a.violations.empty());
    EXPECT_EQ(a.violations[0].constraint, "NoActionType");
    EXPECT_EQ(a.violations[0].kind, "NoActionType");
    EXPECT_EQ(a.prior, r.options().infeasible_prior);
  }
  EXPECT_TRUE(reasoner::to_json(answer)["actions"][0]["id"].is_null());
}

// The newcomer's mistake of issue 17: the left vacuum arm's cylinder pick retyped for a servo
// gripper. The vacuum type still fits, but no individual of it exists: the arm is refused (its E
// used to come from a made-up action without the product's factor, and beat the right arm's).
TEST(ReasonerRefusals, NoActionIndividualNoMadeUpAction) {
  auto kb = load_airlab();
  const auto type = kb.require("rdf:type");
  kb.remove(kb.require("PickVacCylinderTiago2Left"), type, res(kb, "airet:PickVacCylinder"));
  kb.add(kb.require("PickVacCylinderTiago2Left"), type, res(kb, "airet:PickServoCylinder"));
  reasoner::Reasoner r(kb);
  const auto answer = r.reason(pick("Tiago2", "YoghurtBottle1"));
  ASSERT_EQ(answer.actions.size(), 2u);
  const auto& left = answer.actions[0];
  EXPECT_EQ(left.side, "left");
  EXPECT_FALSE(left.feasible);
  EXPECT_TRUE(left.id.empty()) << left.id;
  EXPECT_TRUE(names(left, "NoActionIndividual"));
  EXPECT_EQ(left.prior, r.options().infeasible_prior);
  EXPECT_NE(answer.actions[1].id, "PickVacCylinderTiago2Left");
}

TEST(ReasonerRefusals, ACycleUnderOneArmLeavesTheOtherArmAnswered) {
  auto kb = load_airlab();
  kb.load_text(R"(@prefix airet: <http://purl.org/airet/ontology#> .
@prefix lab: <http://purl.org/airet/airlab#> .
lab:E_ServomotorLeftTiago1 airet:hasPriorOverPlans lab:E_LeftArmTiago1 .
)",
               knowledge::Syntax::Turtle, "cycle.ttl");
  reasoner::Reasoner r(kb);
  const auto answer = r.reason(pick("Tiago1", "TomatoBox1"));
  const auto left = action_on(answer, "left");
  EXPECT_FALSE(left.feasible);
  EXPECT_FALSE(left.decidable);
  ASSERT_TRUE(names(left, "PriorNetwork"));
  EXPECT_NE(left.violations.back().message.find("cycle"), std::string::npos);
  EXPECT_NE(left.violations.back().message.find("E_LeftArmTiago1"), std::string::npos);
  EXPECT_NE(left.violations.back().message.find("cycle.ttl"), std::string::npos);
  const auto right = action_on(answer, "right");
  EXPECT_TRUE(right.feasible);
  EXPECT_NEAR(right.prior, 0.8858, 5e-5);
}

TEST(ReasonerRefusals, ALeafWithoutAValueMakesThatActionUndecidable) {
  auto kb = load_airlab();
  kb.load_text(R"(@prefix airet: <http://purl.org/airet/ontology#> .
@prefix lab: <http://purl.org/airet/airlab#> .
lab:E_WristLeftTiago1 a airet:PriorOverPlans .
lab:E_LeftArmTiago1 airet:hasPriorOverPlans lab:E_WristLeftTiago1 .
)",
               knowledge::Syntax::Turtle, "novalue.ttl");
  reasoner::Reasoner r(kb);
  const auto answer = r.reason(pick("Tiago1", "TomatoBox1"));
  const auto left = action_on(answer, "left");
  EXPECT_FALSE(left.decidable);
  EXPECT_FALSE(left.feasible);
  ASSERT_TRUE(names(left, "PriorNetwork"));
  EXPECT_EQ(left.violations.back().missing, "airet:valuePriorPlan");
  EXPECT_NE(left.violations.back().message.find("E_WristLeftTiago1"), std::string::npos);
  EXPECT_TRUE(action_on(answer, "right").feasible);
}

TEST(ReasonerRefusals, HandContents) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  // Unknown hand contents refuse nothing (the thesis cases state none).
  EXPECT_TRUE(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").feasible);
  kb.set(kb.require("LeftArmTiago1"), kb.require("airet:holds"), res(kb, "TeaBox1"));
  const auto pick_answer = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_FALSE(action_on(pick_answer, "left").feasible);
  EXPECT_TRUE(names(action_on(pick_answer, "left"), "HandFreeToPick"));
  EXPECT_TRUE(action_on(pick_answer, "right").feasible);
  // Known empty: picks are fine, a place is not.
  kb.set(kb.require("RightArmTiago1"), kb.require("airet:holds"), res(kb, "NothingHeld"));
  EXPECT_TRUE(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "right").feasible);
  const auto placed = r.reason(place("Tiago1", "TeaBox1", "ShelfB"));
  EXPECT_TRUE(action_on(placed, "left").feasible);  // it holds the tea box
  EXPECT_FALSE(action_on(placed, "right").feasible);
  EXPECT_TRUE(names(action_on(placed, "right"), "HandHoldsTheObjectToPlace"));
  // Holding another product: that place is refused too.
  EXPECT_FALSE(action_on(r.reason(place("Tiago1", "TomatoBox1", "ShelfB")), "left").feasible);
}

TEST(ReasonerRefusals, VacuumSealsOnlyItsMaterialsAndOnTheSmallerFace) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  EXPECT_TRUE(action_on(r.reason(pick("Tiago2", "TeaBox1")), "left").feasible);
  kb.set(kb.require("TeaBox1"), kb.require("airet:hasMaterial"), res(kb, "Paper"));
  const auto paper = action_on(r.reason(pick("Tiago2", "TeaBox1")), "left");
  EXPECT_FALSE(paper.feasible);
  EXPECT_TRUE(names(paper, "VacuumGripperSealsMaterial"));
  kb.set(kb.require("TeaBox1"), kb.require("airet:hasMaterial"), res(kb, "Cardboard"));
  // 0.14 m wide but only 0.03 m deep: the cup seals on the smaller face.
  kb.set(kb.require("TeaBox1"), kb.require("airet:depth"), knowledge::Value::number(0.03));
  const auto thin = action_on(r.reason(pick("Tiago2", "TeaBox1")), "left");
  EXPECT_FALSE(thin.feasible);
  ASSERT_TRUE(names(thin, "VacuumGripperMinWidth"));
  EXPECT_DOUBLE_EQ(*thin.violations.at(0).value, 0.03);
  // A product without a material: not decidable for suction.
  kb.clear(kb.require("TeaBox1"), kb.require("airet:hasMaterial"));
  kb.set(kb.require("TeaBox1"), kb.require("airet:depth"), knowledge::Value::number(0.07));
  const auto unknown = action_on(r.reason(pick("Tiago2", "TeaBox1")), "left");
  EXPECT_FALSE(unknown.decidable);
  EXPECT_EQ(unknown.violations.at(0).missing, "airet:hasMaterial");
}
