// Hard constraints are knowledge: evaluated from the individuals the Turtle files hold.
#include <gtest/gtest.h>

#include <fstream>

#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;

namespace {

const char* kPrefixes = R"(@prefix airet: <http://purl.org/airet/ontology#> .
@prefix lab: <http://purl.org/airet/airlab#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
)";

// The AIR-lab store plus one extra Turtle file with `body`.
knowledge::KnowledgeBase load_with(const std::string& name, const std::string& body) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("airet-reasoner-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".ttl");
  std::ofstream(file) << kPrefixes << body;
  auto paths = airlab_paths();
  paths.push_back(file);
  auto kb = knowledge::KnowledgeBase::load(paths);
  std::filesystem::remove_all(dir);
  return kb;
}

reasoner::Query place(const std::string& object, const std::string& target) {
  reasoner::Query q;
  q.robot = "Tiago1";
  q.task = reasoner::Task::place;
  q.object = object;
  q.target = target;
  return q;
}

const char* kClearance = R"(
airet:ShelfClearance a owl:Class ; rdfs:subClassOf airet:EnvironmentConstraint .
airet:clearance a owl:DatatypeProperty ; rdfs:range xsd:double .
airet:ObjectBelowShelfClearance a owl:NamedIndividual , airet:ShelfClearance ;
    airet:appliesToActionType airet:PlaceAction ;
    airet:quantityRole airet:ObjectRole ; airet:quantityProperty airet:height ;
    airet:comparator airet:AtMost ;
    airet:limitRole airet:TargetRole ; airet:limitProperty airet:clearance .
lab:ShelfB airet:clearance "0.25"^^xsd:double .
)";

}  // namespace

TEST(ReasonerConstraints, NewConstraintKindFromATurtleFileAlone) {
  {
    auto kb = load_airlab();
    reasoner::Reasoner r(kb);
    const auto answer = r.reason(place("CerealBox1", "ShelfB"));  // fits ShelfB's free height
    for (const auto& a : answer.actions) EXPECT_TRUE(a.feasible) << a.id;
  }
  auto kb = load_with("clearance", kClearance);
  reasoner::Reasoner r(kb);
  const auto tall = r.reason(place("CerealBox1", "ShelfB"));
  ASSERT_EQ(tall.actions.size(), 2u);
  for (const auto& a : tall.actions) {
    EXPECT_FALSE(a.feasible) << a.id;
    ASSERT_EQ(a.violations.size(), 1u);
    EXPECT_EQ(a.violations[0].constraint, "ObjectBelowShelfClearance");
    EXPECT_EQ(a.violations[0].kind, "ShelfClearance");
    EXPECT_DOUBLE_EQ(*a.violations[0].value,
                     kb.number(kb.require("CerealBox1"), kb.require("airet:height")).value());
    EXPECT_GT(*a.violations[0].value, 0.25);
    EXPECT_DOUBLE_EQ(*a.violations[0].limit, 0.25);
  }
  const auto small = r.reason(place("TomatoBox1", "ShelfB"));  // lower than 0.25 m
  for (const auto& a : small.actions) EXPECT_TRUE(a.feasible) << a.id;
  // ShelfA states no clearance: not decidable, naming the constraint and the property.
  const auto unknown = r.reason(place("TomatoBox1", "ShelfA"));
  for (const auto& a : unknown.actions) {
    EXPECT_FALSE(a.feasible);
    EXPECT_FALSE(a.decidable);
    EXPECT_EQ(a.prior, r.options().infeasible_prior);
    ASSERT_EQ(a.violations.size(), 1u);
    EXPECT_EQ(a.violations[0].missing, "airet:clearance");
    EXPECT_NE(a.violations[0].message.find("ObjectBelowShelfClearance"), std::string::npos);
    EXPECT_NE(a.violations[0].message.find("ShelfA"), std::string::npos);
  }
}

TEST(ReasonerConstraints, MissingPropertyIsNotDecidableNeverFeasible) {
  auto kb = load_airlab();
  kb.clear(kb.require("CerealBox1"), kb.require("airet:mass"));
  reasoner::Reasoner r(kb);
  const auto& vacuum = action_on(r.reason(pick("Tiago2", "CerealBox1")), "left");
  EXPECT_FALSE(vacuum.feasible);
  EXPECT_FALSE(vacuum.decidable);
  EXPECT_LT(vacuum.prior, 1e-9);
  EXPECT_GT(vacuum.reliability, 0.8);  // the network alone would have said 0.877
  ASSERT_FALSE(vacuum.violations.empty());
  for (const auto& v : vacuum.violations) {
    EXPECT_EQ(v.missing, "airet:mass");
    EXPECT_EQ(v.subject, "CerealBox1");
    EXPECT_FALSE(v.value.has_value());
  }
}

TEST(ReasonerConstraints, VacuumGripperPayloadAndMinimumWidth) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  const auto& milk = action_on(r.reason(pick("Tiago2", "Milk1")), "left");  // 1.05 kg > 1.0 kg
  EXPECT_FALSE(milk.feasible);
  ASSERT_EQ(milk.violations.size(), 1u);
  EXPECT_EQ(milk.violations[0].kind, "MaxGripWeight");
  EXPECT_DOUBLE_EQ(*milk.violations[0].value,
                   kb.number(kb.require("Milk1"), kb.require("airet:mass")).value());
  EXPECT_GT(*milk.violations[0].value, *milk.violations[0].limit);
  kb.set(kb.require("TeaBox1"), kb.require("airet:width"), knowledge::Value::number(0.03));
  const auto& thin = action_on(r.reason(pick("Tiago2", "TeaBox1")), "left");
  EXPECT_FALSE(thin.feasible);
  ASSERT_EQ(thin.violations.size(), 1u);
  EXPECT_EQ(thin.violations[0].kind, "MinGripWidth");
  EXPECT_DOUBLE_EQ(*thin.violations[0].limit, 0.04);
}

TEST(ReasonerConstraints, NoActionTypeForThisGripperAndShape) {
  auto kb = load_with("sphere", R"(
airet:SphereProduct a owl:Class ; rdfs:subClassOf airet:Product .
lab:Orange1 a owl:NamedIndividual , airet:SphereProduct ;
    airet:width "0.08"^^xsd:double ; airet:height "0.08"^^xsd:double ;
    airet:depth "0.08"^^xsd:double ; airet:mass "0.2"^^xsd:double .
)");
  reasoner::Reasoner r(kb);
  const auto answer = r.reason(pick("Tiago1", "Orange1"));
  ASSERT_EQ(answer.actions.size(), 2u);
  for (const auto& a : answer.actions) {
    EXPECT_FALSE(a.feasible);
    EXPECT_TRUE(a.action_type.empty());
    ASSERT_FALSE(a.violations.empty());
    EXPECT_EQ(a.violations[0].kind, "NoActionType");
    EXPECT_TRUE(a.id.empty()) << a.id;
    EXPECT_NE(a.violations[0].message.find("SphereProduct"), std::string::npos);
  }
}

TEST(ReasonerConstraints, FailedPartWithoutPriorNodeMakesTheActionInfeasible) {
  auto kb = load_with("camera", R"(
lab:WristCameraLeftTiago1 a owl:NamedIndividual , airet:Sensor .
lab:LeftArmTiago1 airet:hasComponent lab:WristCameraLeftTiago1 .
)");
  reasoner::Reasoner r(kb);
  EXPECT_TRUE(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").feasible);
  r.report_fault("WristCameraLeftTiago1");
  const auto answer = r.reason(pick("Tiago1", "TomatoBox1"));
  const auto& left = action_on(answer, "left");
  EXPECT_FALSE(left.feasible);
  ASSERT_EQ(left.violations.size(), 1u);
  EXPECT_EQ(left.violations[0].constraint, "ComponentHealthy");
  EXPECT_EQ(left.violations[0].subject, "WristCameraLeftTiago1");
  EXPECT_TRUE(action_on(answer, "right").feasible);
}

TEST(ReasonerConstraints, IncompleteConstraintIsRejectedWithFileAndLine) {
  auto kb = load_with("broken", R"(
airet:Broken a owl:NamedIndividual , airet:MaxGripWidth ;
    airet:appliesToActionType airet:PickAction ;
    airet:quantityRole airet:ObjectRole ; airet:quantityProperty airet:width ;
    airet:limitRole airet:GripperRole ; airet:limitProperty airet:gripMaxWidth .
)");
  reasoner::Reasoner r(kb);
  try {
    (void)r.reason(pick("Tiago1", "TomatoBox1"));
    FAIL() << "expected KnowledgeError";
  } catch (const knowledge::KnowledgeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken.ttl:"), std::string::npos) << what;
    EXPECT_NE(what.find("comparator"), std::string::npos) << what;
  }
}
