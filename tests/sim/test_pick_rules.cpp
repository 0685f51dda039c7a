// One test per outcome rule of pick (and of place's drop), probabilistic ones against binomial
// bounds with fixed seeds.
#include <gtest/gtest.h>

#include "sim_support.hpp"

using namespace airet::sim;
using namespace airet::sim::testing;
using airet::skills::SkillState;
namespace cause = airet::skills::cause;

namespace {
Simulator at_shelf(const std::string& text = tiny_world, std::uint64_t seed = 7) {
  Simulator sim = tiny_sim(text, seed);
  EXPECT_EQ(sim.execute(move_base("Shelf")).state, SkillState::succeeded);
  return sim;
}

// Repeats pick (and puts the object back on success) `n` times; returns the successes.
int pick_rate(Simulator& sim, const std::string& arm, const std::string& object,
              const std::string& slot, int n) {
  int ok = 0;
  for (int i = 0; i < n; ++i) {
    const auto s = sim.execute(pick(arm, object));
    if (s.state == SkillState::succeeded) {
      ++ok;
      EXPECT_EQ(sim.execute(place(arm, slot)).state, SkillState::succeeded);
    } else {
      EXPECT_EQ(s.cause, cause::grip_failed);
      EXPECT_EQ(sim.pose_of(object), Pose::upright);  // a failed grasp leaves it standing
    }
  }
  return ok;
}
}  // namespace

TEST(PickRules, ServoGripperPicksAnObjectThatFits) {
  Simulator sim = at_shelf();
  const auto s = sim.execute(pick("ServoArm", "Small"));
  EXPECT_EQ(s.state, SkillState::succeeded);
  EXPECT_DOUBLE_EQ(s.finishes_at - s.started_at, 6.0);
  EXPECT_EQ(sim.held_by("ServoArm"), "Small");
  EXPECT_EQ(sim.pose_of("Small"), Pose::held);
  EXPECT_EQ(sim.slot_of("Small"), "");
}

TEST(PickRules, ServoGripperClosingOnATooWideObjectTipsItIrrecoverably) {
  Simulator sim = at_shelf();
  const auto s = sim.execute(pick("ServoArm", "Wide"));  // 0.20 m > 0.15 m opening
  EXPECT_EQ(s.state, SkillState::failed);
  EXPECT_EQ(s.cause, cause::object_tipped);
  EXPECT_EQ(sim.pose_of("Wide"), Pose::tipped);
  EXPECT_EQ(sim.slot_of("Wide"), "S1");
  // Lying down it can be picked by nothing, not even the vacuum gripper.
  EXPECT_EQ(sim.execute(pick("VacArm", "Wide")).cause, cause::object_not_graspable);
  EXPECT_EQ(sim.execute(pick("ServoArm", "Wide")).cause, cause::object_not_graspable);
}

TEST(PickRules, TooWideTipProbabilityIsARule) {
  const std::string t =
      replace_in(tiny_world, "rules: {", "rules: {servo_too_wide_tip_probability: 0.0, ");
  Simulator sim = at_shelf(t);
  const auto s = sim.execute(pick("ServoArm", "Wide"));
  EXPECT_EQ(s.cause, cause::grip_failed);
  EXPECT_EQ(sim.pose_of("Wide"), Pose::upright);
}

TEST(PickRules, ServoSuccessFollowsTheGrippersTrueReliability) {
  const std::string t = replace_in(tiny_world, "payload: 1.5, success_probability: 1.0}",
                                   "payload: 1.5, success_probability: 0.8}");
  Simulator sim = at_shelf(t, 11);
  const int n = 3000;
  const int ok = pick_rate(sim, "ServoArm", "Small", "S2", n);
  EXPECT_TRUE(within_binomial(ok, n, 0.8)) << ok;
}

TEST(PickRules, VacuumHoldsAWideBoxButLessOftenNarrowCurvedOrPorousSurfaces) {
  // Vacuum nominal 0.9; factors narrow 0.2, cylinder 0.6, porous 0.3 (the defaults).
  const std::string t = replace_in(tiny_world, "          success_probability: 1.0\n",
                                   "          success_probability: 0.9\n");
  const int n = 3000;
  {
    Simulator sim = at_shelf(t, 21);
    EXPECT_TRUE(within_binomial(pick_rate(sim, "VacArm", "Wide", "S1", n), n, 0.9));
  }
  {
    Simulator sim = at_shelf(t, 22);  // plastic cylinder: curved and not in holds_surfaces
    EXPECT_TRUE(within_binomial(pick_rate(sim, "VacArm", "Bottle", "S3", n), n, 0.9 * 0.6 * 0.3));
  }
  {
    const std::string narrow = replace_in(
        t, "width: 0.10, depth: 0.06, height: 0.15, mass: 0.4, material: cardboard, slot: S2",
        "width: 0.10, depth: 0.03, height: 0.15, mass: 0.4, material: cardboard, slot: S2");
    Simulator sim = at_shelf(narrow, 23);
    EXPECT_TRUE(within_binomial(pick_rate(sim, "VacArm", "Small", "S2", n), n, 0.9 * 0.2));
  }
  {
    const std::string porous = replace_in(t, "mass: 0.4, material: cardboard, slot: S2",
                                          "mass: 0.4, material: paper, slot: S2");
    Simulator sim = at_shelf(porous, 24);
    EXPECT_TRUE(within_binomial(pick_rate(sim, "VacArm", "Small", "S2", n), n, 0.9 * 0.3));
  }
}

TEST(PickRules, PayloadExceededSlipsAndDropsAndAFragileObjectBreaks) {
  // Small weighs 1.2 kg: over the vacuum's 1.0 kg, under the arm's 2.0 kg.
  const std::string heavy =
      replace_in(tiny_world, "height: 0.15, mass: 0.4, material: cardboard, slot: S2",
                 "height: 0.15, mass: 1.2, material: cardboard, slot: S2");
  int dropped = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    Simulator sim = at_shelf(heavy, 1000 + i);
    const auto s = sim.execute(pick("VacArm", "Small"));
    if (s.cause == cause::object_dropped) {
      ++dropped;
      EXPECT_EQ(sim.pose_of("Small"), Pose::tipped);
    } else {
      EXPECT_EQ(s.state, SkillState::succeeded);
    }
  }
  EXPECT_TRUE(within_binomial(dropped, n, 0.9)) << dropped;

  const std::string fragile = replace_in(heavy, "mass: 1.2, material: cardboard, slot: S2",
                                         "mass: 1.2, material: cardboard, fragile: true, slot: S2");
  const std::string always =
      replace_in(fragile, "rules: {", "rules: {payload_slip_probability: 1.0, ");
  Simulator sim = at_shelf(always);
  EXPECT_EQ(sim.execute(pick("VacArm", "Small")).cause, cause::object_broken);
  EXPECT_EQ(sim.pose_of("Small"), Pose::broken);
  // Within the servo gripper's 1.5 kg it holds.
  Simulator servo = at_shelf(always);
  EXPECT_EQ(servo.execute(pick("ServoArm", "Small")).state, SkillState::succeeded);
}

TEST(PickRules, AFailedServomotorMeansTheArmDoesNotMove) {
  const std::string t = replace_in(tiny_world, "{name: ServoMotor, kind: servomotor}",
                                   "{name: ServoMotor, kind: servomotor, health: failed}");
  Simulator sim = at_shelf(t);
  const auto s = sim.execute(pick("ServoArm", "Small"));
  EXPECT_EQ(s.state, SkillState::failed);
  EXPECT_EQ(s.cause, cause::arm_does_not_move);
  EXPECT_DOUBLE_EQ(s.finishes_at - s.started_at, 3.0);  // given up after arm_stall
  EXPECT_EQ(sim.pose_of("Small"), Pose::upright);
  EXPECT_EQ(sim.slot_of("Small"), "S2");
  // The other arm is unaffected.
  EXPECT_EQ(sim.execute(pick("VacArm", "Small")).state, SkillState::succeeded);
}

TEST(PickRules, AFailedGripperComponentFailsTheGrasp) {
  const std::string t = replace_in(tiny_world, "{name: Pump, kind: vacuum_pump}",
                                   "{name: Pump, kind: vacuum_pump, health: failed}");
  Simulator sim = at_shelf(t);
  EXPECT_EQ(sim.execute(pick("VacArm", "Small")).cause, cause::gripper_failed);
}

TEST(PickRules, AnOverheatedGripperShutsDownAndRecoversAfterCoolDown) {
  const std::string t = replace_in(
      tiny_world, "payload: 1.5, success_probability: 1.0}",
      "payload: 1.5, success_probability: 1.0,\n              overheat: {heat_per_grip: 1, "
      "cooling_per_second: 0, shutdown_at: 3, cooldown: 100}}");
  Simulator sim = at_shelf(t);
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(sim.execute(pick("ServoArm", "Small")).state, SkillState::succeeded);
    ASSERT_EQ(sim.execute(place("ServoArm", "S2")).state, SkillState::succeeded);
  }
  const auto hot = sim.execute(pick("ServoArm", "Small"));  // third grasp: heat 3 → shutdown
  EXPECT_EQ(hot.cause, cause::gripper_overheated);
  EXPECT_TRUE(sim.gripper_shut_down("ServoArm"));
  auto signals = sim.poll_fault_signals();
  ASSERT_EQ(signals.size(), 1u);
  EXPECT_EQ(signals[0].component, "Servo");
  EXPECT_EQ(signals[0].kind, airet::FaultKind::overheated);
  EXPECT_EQ(sim.execute(pick("ServoArm", "Small")).cause, cause::gripper_overheated);
  sim.advance_to(hot.finishes_at + 100.0);
  EXPECT_FALSE(sim.gripper_shut_down("ServoArm"));
  signals = sim.poll_fault_signals();
  ASSERT_EQ(signals.size(), 1u);
  EXPECT_EQ(signals[0].kind, airet::FaultKind::recovered);
  EXPECT_DOUBLE_EQ(signals[0].time, hot.finishes_at + 100.0);
  EXPECT_EQ(sim.execute(pick("ServoArm", "Small")).state, SkillState::succeeded);
}

TEST(PickRules, CoolingBetweenGraspsPreventsTheShutdown) {
  const std::string t = replace_in(
      tiny_world, "payload: 1.5, success_probability: 1.0}",
      "payload: 1.5, success_probability: 1.0,\n              overheat: {heat_per_grip: 1, "
      "cooling_per_second: 0.1, shutdown_at: 3, cooldown: 100}}");
  Simulator sim = at_shelf(t);
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(sim.execute(pick("ServoArm", "Small")).state, SkillState::succeeded) << i;
    ASSERT_EQ(sim.execute(place("ServoArm", "S2")).state, SkillState::succeeded);
    sim.advance(10);  // 1 heat unit lost between grasps
  }
}

TEST(PickRules, NeedsReachAFreeHandAndAStandingObject) {
  Simulator sim = tiny_sim();
  EXPECT_EQ(sim.execute(pick("ServoArm", "Small")).cause, cause::not_reachable);  // still at Home
  sim.execute(move_base("Shelf"));
  EXPECT_EQ(sim.execute(pick("ServoArm", "Top")).cause, cause::not_reachable);  // 1.9 m: too high
  ASSERT_EQ(sim.execute(pick("ServoArm", "Small")).state, SkillState::succeeded);
  EXPECT_EQ(sim.execute(pick("ServoArm", "Bottle")).cause, cause::hand_not_free);
  EXPECT_EQ(sim.execute(pick("VacArm", "Small")).cause, cause::object_not_graspable);  // held
}

TEST(PlaceRules, PlaceNeedsTheObjectReachAndAFreeFittingSpot) {
  Simulator sim = tiny_sim();
  EXPECT_EQ(sim.execute(place("ServoArm", "T1")).cause, cause::not_holding);
  sim.execute(move_base("Shelf"));
  ASSERT_EQ(sim.execute(pick("ServoArm", "Small")).state, SkillState::succeeded);
  EXPECT_EQ(sim.execute(place("ServoArm", "S3")).cause, cause::target_occupied);
  EXPECT_EQ(sim.execute(place("ServoArm", "T1")).cause, cause::not_reachable);
  EXPECT_TRUE(sim.truth({airet::skills::Predicate::is_holding, "Small", "ServoArm"}));
  sim.execute(move_base("Tray"));
  const auto s = sim.execute(place("ServoArm", "Tray"));  // a place: its first free slot
  EXPECT_EQ(s.state, SkillState::succeeded);
  EXPECT_DOUBLE_EQ(s.finishes_at - s.started_at, 5.0);
  EXPECT_EQ(sim.slot_of("Small"), "T1");
  EXPECT_EQ(sim.pose_of("Small"), Pose::upright);
  EXPECT_EQ(sim.held_by("ServoArm"), "");
}

TEST(PlaceRules, AFailedPlacementDropsTheObject) {
  const std::string t =
      replace_in(tiny_world, "place_success_probability: 1.0", "place_success_probability: 0.0");
  Simulator sim = at_shelf(t);
  ASSERT_EQ(sim.execute(pick("ServoArm", "Small")).state, SkillState::succeeded);
  sim.execute(move_base("Tray"));
  EXPECT_EQ(sim.execute(place("ServoArm", "T1")).cause, cause::object_dropped);
  EXPECT_EQ(sim.pose_of("Small"), Pose::tipped);
  EXPECT_EQ(sim.slot_of("Small"), "T1");
  EXPECT_EQ(sim.held_by("ServoArm"), "");
}

TEST(PushRules, PushClearsASpotByMovingItsOccupantAside) {
  Simulator sim = at_shelf();
  using airet::skills::Predicate;
  using airet::skills::SkillRequest;
  ASSERT_EQ(sim.execute(pick("VacArm", "Small")).state, SkillState::succeeded);  // frees S2
  EXPECT_FALSE(sim.truth({Predicate::is_spot_empty, "S1", ""}));
  const auto s = sim.execute(SkillRequest("push").with("arm", "ServoArm").with("target", "S1"));
  EXPECT_EQ(s.state, SkillState::succeeded);
  EXPECT_DOUBLE_EQ(s.finishes_at - s.started_at, 4.0);
  EXPECT_TRUE(sim.truth({Predicate::is_spot_empty, "S1", ""}));
  EXPECT_EQ(sim.slot_of("Wide"), "S2");
  // Pushing an empty spot has nothing to do and succeeds.
  EXPECT_EQ(sim.execute(SkillRequest("push").with("arm", "ServoArm").with("target", "S1")).state,
            SkillState::succeeded);
  // Every spot full: nowhere to push to.
  ASSERT_EQ(sim.execute(place("VacArm", "S1")).state, SkillState::succeeded);
  EXPECT_EQ(sim.execute(SkillRequest("push").with("arm", "ServoArm").with("target", "S2")).cause,
            cause::no_room_to_push);
  EXPECT_EQ(sim.slot_of("Wide"), "S2");
}
