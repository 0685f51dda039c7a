// The thesis case studies (§5-2) and the §4-5-1 example on the AIR-lab store.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;

namespace {

double product_of_factors(const reasoner::Action& a) {
  double p = 1;
  for (const auto& f : a.factors) p *= f.value;
  return p;
}

}  // namespace

TEST(ReasonerGolden, Case1ServoGrippersCannotPickTheWideCerealBox) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  const auto answer = r.reason(pick("Tiago1", "CerealBox1"));
  ASSERT_EQ(answer.actions.size(), 2u);
  for (const auto& a : answer.actions) {
    EXPECT_FALSE(a.feasible) << a.id;
    EXPECT_TRUE(a.decidable) << a.id;
    EXPECT_EQ(a.gripper_type, "ServoElectricGripper");
    EXPECT_EQ(a.prior, r.options().infeasible_prior);
    EXPECT_LT(a.prior, 1e-9);
    ASSERT_EQ(a.violations.size(), 1u) << a.id;
    EXPECT_EQ(a.violations[0].kind, "MaxGripWidth");
    EXPECT_DOUBLE_EQ(*a.violations[0].value, 0.20);
    EXPECT_DOUBLE_EQ(*a.violations[0].limit, 0.15);
    EXPECT_EQ(a.violations[0].subject, "CerealBox1");
  }
  EXPECT_EQ(answer.idle_prior, 1.0);
}

TEST(ReasonerGolden, Case2VacuumPickOfCerealBoxIs0877) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  const auto answer = r.reason(pick("Tiago2", "CerealBox1"));
  ASSERT_EQ(answer.actions.size(), 2u);
  const auto& vacuum = action_on(answer, "left");
  EXPECT_EQ(vacuum.id, "PickVacBoxTiago2Left");
  EXPECT_EQ(vacuum.action_type, "PickVacBox");
  EXPECT_EQ(vacuum.gripper_type, "VacuumGripper");
  EXPECT_TRUE(vacuum.feasible);
  // Thesis §5-2-2: ten factors.
  const double thesis = 0.996 * 0.996 * 0.99 * 0.998 * 0.98 * 0.96 * 0.99 * 0.99 * 0.99 * 0.98;
  EXPECT_NEAR(vacuum.prior, thesis, 1e-12);
  EXPECT_NEAR(vacuum.prior, 0.877, 5e-4);
  std::multiset<double> non_trivial;
  for (const auto& f : vacuum.factors)
    if (f.value < 1.0) non_trivial.insert(f.value);
  EXPECT_EQ(non_trivial.size(), 10u);
  EXPECT_EQ(non_trivial,
            (std::multiset<double>{0.996, 0.996, 0.99, 0.998, 0.98, 0.96, 0.99, 0.99, 0.99, 0.98}));
  const auto& servo = action_on(answer, "right");
  EXPECT_EQ(servo.gripper_type, "ServoElectricGripper");
  EXPECT_FALSE(servo.feasible);
  EXPECT_LT(servo.prior, 1e-9);
  EXPECT_EQ(servo.violations.at(0).kind, "MaxGripWidth");
}

TEST(ReasonerGolden, Section451VacuumGripperPickingACylinderIs085) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  const auto answer = r.reason(pick("Tiago2", "YoghurtBottle1"));
  const auto& vacuum = action_on(answer, "left");
  EXPECT_EQ(vacuum.action_type, "PickVacCylinder");
  EXPECT_TRUE(vacuum.feasible);  // 0.07 m wide >= the vacuum gripper's 0.04 m
  EXPECT_NEAR(vacuum.prior, 0.85, 0.005);
  EXPECT_NEAR(vacuum.prior, product_of_factors(vacuum), 1e-12);  // a tree: Eq. 4-1 holds
}

TEST(ReasonerGolden, Case3RightServoGripperPreferredForTheYoghurt) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  const auto answer = r.reason(pick("Tiago1", "YoghurtBottle1"));
  const auto& left = action_on(answer, "left");
  const auto& right = action_on(answer, "right");
  EXPECT_TRUE(left.feasible);
  EXPECT_TRUE(right.feasible);
  EXPECT_EQ(left.action_type, "PickServoCylinder");
  EXPECT_GT(right.prior, left.prior);
  EXPECT_GT(left.prior, 0.37);
}

TEST(ReasonerGolden, Case4FailedLeftServomotorDropsTheLeftPickBelowIdleThreshold) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  const auto before = r.reason(pick("Tiago1", "TomatoBox1"));
  r.report_fault("ServomotorLeftTiago1");
  const auto after = r.reason(pick("Tiago1", "TomatoBox1"));
  const auto& left = action_on(after, "left");
  EXPECT_TRUE(left.feasible);  // improbable, not impossible: the prior says how likely
  EXPECT_NEAR(left.prior, 0.026, 0.001);
  EXPECT_LT(left.prior, 0.37);
  // 0.03 replaces 0.996 and nothing else changes.
  EXPECT_NEAR(left.prior, action_on(before, "left").prior / 0.996 * 0.03, 1e-12);
  bool seen = false;
  for (const auto& f : left.factors)
    if (f.node == "ServomotorLeftTiago1") {
      EXPECT_EQ(f.value, 0.03);
      EXPECT_EQ(f.parent, "LeftArmTiago1");
      seen = true;
    }
  EXPECT_TRUE(seen);
  EXPECT_EQ(action_on(after, "right").prior, action_on(before, "right").prior);
  EXPECT_GT(action_on(after, "right").prior, 0.37);
}

TEST(ReasonerGolden, SharedBatteryOfTheMoveActionCountedOnce) {
  // MoveBaseTiago1 -> E_MobileBaseTiago1 -> battery and E_NavigationTiago1 -> battery.
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  reasoner::Query q;
  q.robot = "Tiago1";
  q.task = reasoner::Task::move;
  q.object = "ShelfA";
  const auto answer = r.reason(q);
  ASSERT_EQ(answer.actions.size(), 1u);
  const auto& move = answer.actions[0];
  EXPECT_TRUE(move.feasible);
  std::map<std::string, int> seen;
  for (const auto& f : move.factors) ++seen[f.node];
  ASSERT_EQ(seen.count("BatteryTiago1"), 1u);
  EXPECT_EQ(seen["BatteryTiago1"], 1);
  // Exact: every node once. The naive tree product (Eq. 4-1 along each branch) counts the
  // battery twice and is lower by its value.
  EXPECT_NEAR(move.prior, product_of_factors(move), 1e-12);
  double battery = 0;
  for (const auto& f : move.factors)
    if (f.node == "BatteryTiago1") battery = f.value;
  ASSERT_GT(battery, 0);
  ASSERT_LT(battery, 1);
  const double naive = product_of_factors(move) * battery;
  EXPECT_GT(move.prior - naive, 1e-4);
}
