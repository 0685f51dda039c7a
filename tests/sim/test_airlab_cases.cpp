// Table 6-1 of the thesis: the outcomes the simulated truth of the AIR-lab store must produce.
#include <gtest/gtest.h>

#include "sim_support.hpp"

using namespace airet::sim;
using namespace airet::sim::testing;
using airet::skills::Predicate;
using airet::skills::SkillRequest;
using airet::skills::SkillState;
namespace cause = airet::skills::cause;

namespace {
airet::skills::SkillStatus reach_and_pick(Simulator& sim, const std::string& arm,
                                          const std::string& object) {
  EXPECT_EQ(sim.execute(SkillRequest("move_to_reach").with("object", object)).state,
            SkillState::succeeded);
  EXPECT_TRUE(sim.observe({Predicate::is_reachable, object, arm}).value);
  return sim.execute(pick(arm, object));
}
}  // namespace

TEST(AirlabCases, Case1A_ServoGripperTipsTheCerealBoxIrrecoverably) {
  Simulator sim = Simulator::from_file(airlab(), "Tiago1", 1);
  const auto s = reach_and_pick(sim, "RightArmTiago1", "CerealBox1");
  EXPECT_EQ(s.cause, cause::object_tipped);
  EXPECT_TRUE(sim.observe({Predicate::is_tipped, "CerealBox1", ""}).value);
  // Irrecoverable: no arm of either robot can pick it any more.
  EXPECT_EQ(sim.execute(pick("LeftArmTiago1", "CerealBox1")).cause, cause::object_not_graspable);
  EXPECT_FALSE(sim.observe({Predicate::is_holding, "CerealBox1", ""}).value);
}

TEST(AirlabCases, Case2A_TheVacuumGripperPicksTheCerealBox) {
  int ok = 0;
  const World w = load_world(airlab());
  const int n = 500;
  for (int seed = 0; seed < n; ++seed) {
    Simulator sim(w, "Tiago2", seed);
    ok += reach_and_pick(sim, "LeftArmTiago2", "CerealBox1").state == SkillState::succeeded;
  }
  EXPECT_TRUE(within_binomial(ok, n, 0.96)) << ok;  // the vacuum gripper's true reliability
  Simulator sim(w, "Tiago2", 3);
  EXPECT_EQ(reach_and_pick(sim, "RightArmTiago2", "CerealBox1").cause, cause::object_tipped);
}

TEST(AirlabCases, Case3A_BothArmsCanPickTheYoghurtButTheRightIsMoreReliable) {
  const World w = load_world(airlab());
  const int n = 1000;
  int left = 0, right = 0;
  for (int seed = 0; seed < n; ++seed) {
    Simulator a(w, "Tiago1", seed);
    left += reach_and_pick(a, "LeftArmTiago1", "YoghurtBottle1").state == SkillState::succeeded;
    Simulator b(w, "Tiago1", seed);
    right += reach_and_pick(b, "RightArmTiago1", "YoghurtBottle1").state == SkillState::succeeded;
  }
  EXPECT_TRUE(within_binomial(left, n, 0.80)) << left;
  EXPECT_TRUE(within_binomial(right, n, 0.97)) << right;
  EXPECT_GT(right, left);
}

TEST(AirlabCases, Case4A_TheBrokenLeftArmFailsEveryPickAndIsDetected) {
  Simulator sim = Simulator::from_file(airlab("world-left-servomotor-fault.yaml"), "Tiago1", 1);
  EXPECT_EQ(sim.health_of("ServomotorLeftTiago1"), Health::failed);
  // The baseline keeps trying with the left arm: it never moves.
  const auto first = reach_and_pick(sim, "LeftArmTiago1", "TomatoBox1");
  EXPECT_EQ(first.cause, cause::arm_does_not_move);
  EXPECT_TRUE(sim.poll_fault_signals().empty() || sim.now() >= 10.0);
  const auto second = sim.execute(pick("LeftArmTiago1", "TomatoBox1"));
  EXPECT_EQ(second.cause, cause::arm_does_not_move);
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(sim.execute(pick("LeftArmTiago1", "TomatoBox1")).cause, cause::arm_does_not_move);
  EXPECT_TRUE(sim.observe({Predicate::is_reachable, "TomatoBox1", "LeftArmTiago1"}).value);
  EXPECT_FALSE(sim.observe({Predicate::is_holding, "TomatoBox1", ""}).value);
  EXPECT_TRUE(sim.observe({Predicate::is_upright, "TomatoBox1", ""}).value);
}

TEST(AirlabCases, Case4_FaultDetectionReportsTheServomotorAfterItsDelay) {
  Simulator sim = Simulator::from_file(airlab("world-left-servomotor-fault.yaml"), "Tiago1", 1);
  // Straight to ShelfB (3.16 m → 6.3 s + 1 s + 2 s align = 9.3 s, before the 10 s delay).
  sim.execute(SkillRequest("move_to_reach").with("object", "TomatoBox1"));
  ASSERT_LT(sim.now(), 10.0);
  EXPECT_TRUE(sim.poll_fault_signals().empty());
  sim.execute(pick("LeftArmTiago1", "TomatoBox1"));  // ends at 12.3 s: delay reported at 10 s
  auto signals = sim.poll_fault_signals();
  ASSERT_EQ(signals.size(), 1u);
  EXPECT_EQ(signals[0].component, "ServomotorLeftTiago1");
  EXPECT_EQ(signals[0].kind, airet::FaultKind::failed);
  EXPECT_DOUBLE_EQ(signals[0].time, 10.0);
  EXPECT_DOUBLE_EQ(signals[0].confidence, 0.95);
}

TEST(AirlabCases, Case4B_TheRightArmStillPicksTheTomatoBox) {
  const World w = load_world(airlab("world-left-servomotor-fault.yaml"));
  int ok = 0;
  const int n = 300;
  for (int seed = 0; seed < n; ++seed) {
    Simulator sim(w, "Tiago1", seed);
    EXPECT_EQ(reach_and_pick(sim, "LeftArmTiago1", "TomatoBox1").cause, cause::arm_does_not_move);
    ok += sim.execute(pick("RightArmTiago1", "TomatoBox1")).state == SkillState::succeeded;
  }
  EXPECT_TRUE(within_binomial(ok, n, 0.97)) << ok;
}

TEST(AirlabCases, EveryProductStartsWithinReachOfItsPlace) {
  const World w = load_world(airlab());
  for (const char* robot : {"Tiago1", "Tiago2"})
    for (const Product& p : w.products) {
      Simulator sim(w, robot, 1);
      sim.execute(SkillRequest("move_to_reach").with("object", p.name));
      EXPECT_TRUE(sim.truth({Predicate::is_reachable, p.name, ""})) << robot << " " << p.name;
    }
}
