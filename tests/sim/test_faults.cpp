// Scheduled and random faults, and fault detection by delay or by failed attempts.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_support.hpp"

using namespace airet::sim;
using namespace airet::sim::testing;
using airet::skills::SkillState;
namespace cause = airet::skills::cause;

TEST(Faults, ScheduledAtATimeBreaksTheComponentThen) {
  Simulator sim = tiny_sim(tiny_with("faults:\n  - {component: ServoMotor, at_time: 20}\n"));
  sim.execute(move_base("Shelf"));                                                 // until t = 11
  ASSERT_EQ(sim.execute(pick("ServoArm", "Small")).state, SkillState::succeeded);  // 11..17
  EXPECT_EQ(sim.health_of("ServoMotor"), Health::healthy);
  const auto id = sim.start(place("ServoArm", "S2"));  // 17..22: the motor dies at 20
  EXPECT_EQ(sim.run(id).cause, cause::arm_does_not_move);
  EXPECT_EQ(sim.health_of("ServoMotor"), Health::failed);
  EXPECT_EQ(sim.held_by("ServoArm"), "Small");  // still in the hand
}

TEST(Faults, ScheduledAtTheNthUseBreaksOnThatUse) {
  Simulator sim = tiny_sim(tiny_with("faults:\n  - {component: ServoMotor, at_use: 3}\n"));
  sim.execute(move_base("Shelf"));
  EXPECT_EQ(sim.execute(pick("ServoArm", "Small")).state, SkillState::succeeded);  // use 1
  EXPECT_EQ(sim.execute(place("ServoArm", "S2")).state, SkillState::succeeded);    // use 2
  EXPECT_EQ(sim.uses_of("ServoMotor"), 2);
  EXPECT_EQ(sim.health_of("ServoMotor"), Health::healthy);
  EXPECT_EQ(sim.execute(pick("ServoArm", "Small")).cause, cause::arm_does_not_move);  // use 3
  EXPECT_EQ(sim.uses_of("ServoMotor"), 3);
  EXPECT_EQ(sim.health_of("ServoMotor"), Health::failed);
}

TEST(Faults, RandomRateGivesExponentialLifetimes) {
  // rate 0.01/s: P(failed by t = 50 s) = 1 − e^−0.5 ≈ 0.3935.
  const std::string t = tiny_with("faults:\n  - {component: Drive, rate: 0.01}\n");
  const World w = parse_world(t, "tiny.yaml");
  const int n = 3000;
  int failed = 0;
  for (int seed = 0; seed < n; ++seed) {
    Simulator sim(w, "Bot", seed);
    sim.advance_to(50);
    failed += sim.health_of("Drive") == Health::failed;
  }
  EXPECT_TRUE(within_binomial(failed, n, 1 - std::exp(-0.5))) << failed;
}

TEST(Faults, RandomPerUseProbability) {
  // Failing on the k-th use or earlier: 1 − (1 − 0.1)^k; after 5 moves ≈ 0.40951.
  const std::string t = tiny_with("faults:\n  - {component: Drive, per_use_probability: 0.1}\n");
  const World w = parse_world(t, "tiny.yaml");
  const int n = 3000;
  int failed = 0;
  for (int seed = 0; seed < n; ++seed) {
    Simulator sim(w, "Bot", seed);
    for (int i = 0; i < 5; ++i) sim.execute(move_base(i % 2 ? "Home" : "Tray"));
    failed += sim.health_of("Drive") == Health::failed;
  }
  EXPECT_TRUE(within_binomial(failed, n, 1 - std::pow(0.9, 5))) << failed;
}

TEST(Faults, FailedBaseDoesNotMove) {
  Simulator sim = tiny_sim(tiny_with("faults:\n  - {component: Drive, at_time: 0}\n"));
  const auto s = sim.execute(move_base("Shelf"));
  EXPECT_EQ(s.cause, cause::base_does_not_move);
  EXPECT_EQ(sim.robot_location(), "Home");
}

TEST(FaultDetection, ReportsAfterTheConfiguredDelay) {
  Simulator sim = tiny_sim(tiny_with("faults:\n  - {component: ServoMotor, at_time: 2}\n"));
  sim.advance_to(6.9);
  EXPECT_TRUE(sim.poll_fault_signals().empty());  // world delay: 5 s
  sim.advance_to(7.0);
  const auto signals = sim.poll_fault_signals();
  ASSERT_EQ(signals.size(), 1u);
  EXPECT_EQ(signals[0].component, "ServoMotor");
  EXPECT_EQ(signals[0].kind, airet::FaultKind::failed);
  EXPECT_DOUBLE_EQ(signals[0].confidence, 0.9);
  EXPECT_DOUBLE_EQ(signals[0].time, 7.0);
  sim.advance(100);
  EXPECT_TRUE(sim.poll_fault_signals().empty());  // reported once
}

TEST(FaultDetection, WhicheverComesFirstDelayOrAttempts) {
  // The fault's own detection inherits the world's 5 s delay and adds an attempt count.
  Simulator sim = tiny_sim(tiny_with(
      "faults:\n  - component: ServoMotor\n    at_time: 0\n    detection: {failed_attempts: 2, "
      "confidence: 0.8}\n"));
  sim.execute(move_base("Shelf"));  // t = 11: the delay has passed first
  auto signals = sim.poll_fault_signals();
  ASSERT_EQ(signals.size(), 1u);
  EXPECT_DOUBLE_EQ(signals[0].time, 5.0);
  EXPECT_DOUBLE_EQ(signals[0].confidence, 0.8);
  sim.execute(pick("ServoArm", "Small"));
  sim.execute(pick("ServoArm", "Small"));
  EXPECT_TRUE(sim.poll_fault_signals().empty());
}

TEST(FaultDetection, AttemptCountAloneWhenNoDelay) {
  const std::string t =
      replace_in(tiny_world, "detection: {delay: 5.0, failed_attempts: 0, confidence: 0.9}",
                 "detection: {failed_attempts: 2, confidence: 0.8}");
  Simulator sim = tiny_sim(t + "faults:\n  - {component: ServoMotor, at_time: 0}\n");
  sim.execute(move_base("Shelf"));
  sim.advance(1000);
  EXPECT_TRUE(sim.poll_fault_signals().empty());  // never detected while unused
  EXPECT_EQ(sim.execute(pick("ServoArm", "Small")).cause, cause::arm_does_not_move);
  EXPECT_TRUE(sim.poll_fault_signals().empty());
  const auto second = sim.execute(pick("ServoArm", "Small"));
  const auto signals = sim.poll_fault_signals();
  ASSERT_EQ(signals.size(), 1u);
  EXPECT_EQ(signals[0].component, "ServoMotor");
  EXPECT_DOUBLE_EQ(signals[0].confidence, 0.8);
  EXPECT_DOUBLE_EQ(signals[0].time, second.finishes_at);
  // A working arm's failures (a missed grasp) are not blamed on its healthy parts.
  EXPECT_EQ(sim.execute(pick("VacArm", "Top")).cause, cause::not_reachable);
  EXPECT_TRUE(sim.poll_fault_signals().empty());
}

TEST(Faults, BreakingAComponentByHandWorksLikeAFault) {
  Simulator sim = tiny_sim();
  sim.fail_component("VacMotor");
  EXPECT_EQ(sim.health_of("VacMotor"), Health::failed);
  sim.execute(move_base("Shelf"));
  EXPECT_EQ(sim.execute(pick("VacArm", "Small")).cause, cause::arm_does_not_move);
  EXPECT_THROW(sim.fail_component("Nope"), std::invalid_argument);
}
