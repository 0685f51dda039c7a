// The Bayesian network of prior nodes: shared nodes, evidence, cycles, bad values.
#include <gtest/gtest.h>

#include <map>

#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;

namespace {

// One power supply behind both the left arm and the left gripper of Tiago1 (reached twice by the
// left picks), and behind the right arm too.
const char* kSharedPower = R"(@prefix airet: <http://purl.org/airet/ontology#> .
@prefix lab: <http://purl.org/airet/airlab#> .
@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
lab:E_PowerTiago1 a airet:PriorOverPlans ; airet:valuePriorPlan "0.9"^^xsd:double .
lab:E_LeftArmTiago1 airet:hasPriorOverPlans lab:E_PowerTiago1 .
lab:E_ServoGripLeftTiago1 airet:hasPriorOverPlans lab:E_PowerTiago1 .
lab:E_RightArmTiago1 airet:hasPriorOverPlans lab:E_PowerTiago1 .
)";

knowledge::KnowledgeBase load_shared_power() {
  auto kb = load_airlab();
  kb.load_text(kSharedPower, knowledge::Syntax::Turtle, "shared-power.ttl");
  return kb;
}

double value_of(const reasoner::Action& a, const std::string& node) {
  for (const auto& f : a.factors)
    if (f.node == node) return f.value;
  throw std::runtime_error("no factor " + node);
}

double product(const reasoner::Action& a) {
  double p = 1;
  for (const auto& f : a.factors) p *= f.value;
  return p;
}

}  // namespace

TEST(ReasonerNetwork, SharedNodeCountedOnceUnlikeTheNaiveTreeProduct) {
  auto kb = load_shared_power();
  reasoner::Reasoner r(kb);
  const auto& left = action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left");
  std::map<std::string, int> count;
  for (const auto& f : left.factors) ++count[f.node];
  EXPECT_EQ(count["PowerTiago1"], 1);
  EXPECT_NEAR(left.prior, product(left), 1e-12);
  // Eq. 4-1 applied branch by branch multiplies the power supply in twice.
  const double naive = product(left) * 0.9;
  EXPECT_NEAR(left.prior / naive, 1 / 0.9, 1e-9);
}

TEST(ReasonerNetwork, ObservedFailedRightArmMakesTheSharedSupplySuspect) {
  auto kb = load_shared_power();
  reasoner::Reasoner r(kb);
  const auto plain = r.reason(pick("Tiago1", "TomatoBox1"));
  auto q = pick("Tiago1", "TomatoBox1");
  q.evidence.push_back({"RightArmTiago1", false});
  const auto observed = r.reason(q);
  const auto& left = action_on(observed, "left");
  // Exact answer: L = b·l, R = b·r over independent factors; P(L | not R) = b·l·(1 − r)/(1 − b·r).
  const double b = 0.9;
  const double l = product(action_on(plain, "left")) / b;
  const auto& right_plain = action_on(plain, "right");
  double r_rest = 1;  // the right arm's own factors (its network minus gripper and product nodes)
  for (const auto& f : right_plain.factors)
    if (f.parent == "RightArmTiago1" && f.node != "PowerTiago1") r_rest *= f.value;
  r_rest *= value_of(right_plain, "RightArmTiago1");
  const double expected = b * l * (1 - r_rest) / (1 - b * r_rest);
  EXPECT_NEAR(left.prior, expected, 1e-12);
  EXPECT_LT(left.prior, action_on(plain, "left").prior);
  // The right pick needs the right arm, observed failed.
  EXPECT_EQ(action_on(observed, "right").reliability, 0.0);
  EXPECT_EQ(action_on(observed, "right").prior, r.options().infeasible_prior);  // never ln 0
  // Without a shared node the observation would change nothing for the left arm.
  auto kb2 = load_airlab();
  reasoner::Reasoner r2(kb2);
  EXPECT_NEAR(action_on(r2.reason(q), "left").prior,
              action_on(r2.reason(pick("Tiago1", "TomatoBox1")), "left").prior, 1e-12);
}

TEST(ReasonerNetwork, CycleAmongPriorNodesIsNamed) {
  auto kb = load_airlab();
  kb.load_text(R"(@prefix airet: <http://purl.org/airet/ontology#> .
@prefix lab: <http://purl.org/airet/airlab#> .
lab:E_ServomotorLeftTiago1 airet:hasPriorOverPlans lab:E_LeftArmTiago1 .
)",
               knowledge::Syntax::Turtle, "cycle.ttl");
  reasoner::Reasoner r(kb);
  // The left arm's network is broken: that action is undecidable, the query still answers.
  const auto& left = action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left");
  EXPECT_FALSE(left.decidable);
  ASSERT_FALSE(left.violations.empty());
  const std::string what = left.violations.back().message;
  EXPECT_NE(what.find("cycle"), std::string::npos) << what;
  EXPECT_NE(what.find("E_LeftArmTiago1"), std::string::npos) << what;
  EXPECT_NE(what.find("E_ServomotorLeftTiago1"), std::string::npos) << what;
}

TEST(ReasonerNetwork, PriorOutsideUnitIntervalMakesTheActionUndecidable) {
  auto kb = load_airlab();
  kb.set(kb.require("E_ServomotorLeftTiago1"), kb.require("airet:valuePriorPlan"),
         knowledge::Value::number(1.5));
  reasoner::Reasoner r(kb);
  const auto answer = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_FALSE(action_on(answer, "left").decidable);
  EXPECT_FALSE(action_on(answer, "left").feasible);
  EXPECT_TRUE(action_on(answer, "right").feasible);
}

TEST(ReasonerNetwork, FactorsNameComponentsAndFirstParents) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  const auto& vacuum = action_on(r.reason(pick("Tiago2", "CerealBox1")), "left");
  std::map<std::string, std::string> parent;
  for (const auto& f : vacuum.factors) parent[f.node] = f.parent;
  EXPECT_EQ(parent["LeftArmTiago2"], "PickVacBoxTiago2Left");
  EXPECT_EQ(parent["ServomotorLeftTiago2"], "LeftArmTiago2");
  EXPECT_EQ(parent["VacuumGripTiago2"], "PickVacBoxTiago2Left");
}
