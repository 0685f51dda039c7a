#include <gtest/gtest.h>

#include "sim_support.hpp"

using namespace airet::sim;
using namespace airet::sim::testing;
using airet::skills::Predicate;
using airet::skills::SkillState;

TEST(Perception, EveryPredicateReportsTheTruthWithoutNoise) {
  Simulator sim = tiny_sim();
  auto see = [&](Predicate p, const char* s, const char* a = "") {
    const auto o = sim.observe({p, s, a});
    EXPECT_DOUBLE_EQ(o.confidence, 1.0);
    return o.value;
  };
  EXPECT_TRUE(see(Predicate::is_at, "Home"));
  EXPECT_FALSE(see(Predicate::is_at, "Shelf"));
  EXPECT_FALSE(see(Predicate::is_reachable, "Small"));
  EXPECT_FALSE(see(Predicate::is_holding, ""));
  EXPECT_FALSE(see(Predicate::is_spot_empty, "S2"));
  EXPECT_TRUE(see(Predicate::is_spot_empty, "Tray"));
  EXPECT_FALSE(see(Predicate::is_spot_empty, "Shelf"));  // every shelf slot is full
  EXPECT_TRUE(see(Predicate::is_placed_at, "Small", "S2"));
  EXPECT_TRUE(see(Predicate::is_placed_at, "Small", "Shelf"));
  EXPECT_FALSE(see(Predicate::is_placed_at, "Small", "Tray"));
  EXPECT_TRUE(see(Predicate::is_upright, "Wide"));
  EXPECT_FALSE(see(Predicate::is_tipped, "Wide"));

  sim.execute(move_base("Shelf"));
  EXPECT_TRUE(see(Predicate::is_at, "Shelf"));
  EXPECT_TRUE(see(Predicate::is_reachable, "Small", "ServoArm"));
  ASSERT_EQ(sim.execute(pick("ServoArm", "Small")).state, SkillState::succeeded);
  EXPECT_TRUE(see(Predicate::is_holding, ""));
  EXPECT_TRUE(see(Predicate::is_holding, "Small"));
  EXPECT_TRUE(see(Predicate::is_holding, "Small", "ServoArm"));
  EXPECT_FALSE(see(Predicate::is_holding, "Small", "VacArm"));
  EXPECT_FALSE(see(Predicate::is_holding, "", "left"));
  EXPECT_TRUE(see(Predicate::is_spot_empty, "S2"));
  EXPECT_FALSE(see(Predicate::is_placed_at, "Small", "S2"));
  EXPECT_FALSE(see(Predicate::is_upright, "Small"));  // held
  sim.execute(pick("VacArm", "Wide"));
  sim.execute(place("VacArm", "S1"));
  sim.execute(pick("ServoArm", "Wide"));  // fails: hand not free; Wide stays upright
  EXPECT_TRUE(see(Predicate::is_upright, "Wide"));
}

TEST(Perception, UnknownNamesAreRejected) {
  Simulator sim = tiny_sim();
  EXPECT_THROW(sim.observe({Predicate::is_at, "Moon", ""}), std::invalid_argument);
  EXPECT_THROW(sim.observe({Predicate::is_holding, "Small", "Tentacle"}), std::invalid_argument);
  EXPECT_THROW(sim.observe({Predicate::is_placed_at, "Small", "Home"}), std::invalid_argument);
  EXPECT_THROW(sim.observe({Predicate::is_reachable, "", ""}), std::invalid_argument);
}

TEST(Perception, NoiseFlipsObservationsAtTheConfiguredRate) {
  const std::string t = tiny_with("perception: {noise: 0.1, predicates: {isAt: 0.3}}\n");
  Simulator sim = tiny_sim(t, 5);
  const int n = 20000;
  int wrong_at = 0, wrong_holding = 0;
  for (int i = 0; i < n; ++i) {
    const auto at = sim.observe({Predicate::is_at, "Home", ""});
    wrong_at += !at.value;
    const auto holding = sim.observe({Predicate::is_holding, "", ""});
    wrong_holding += holding.value;
  }
  EXPECT_TRUE(within_binomial(wrong_at, n, 0.3)) << wrong_at;
  EXPECT_TRUE(within_binomial(wrong_holding, n, 0.1)) << wrong_holding;
  EXPECT_DOUBLE_EQ(sim.observe({Predicate::is_at, "Home", ""}).confidence, 0.7);
  EXPECT_TRUE(sim.truth({Predicate::is_at, "Home", ""}));  // the truth itself is not noisy
}

TEST(Perception, LookingDoesNotChangeWhatHappens) {
  // Outcomes and observations draw from separate streams: the same seed gives the same skill
  // outcomes however often perception is asked.
  const std::string t =
      replace_in(tiny_with("perception: {noise: 0.2}\n"), "payload: 1.5, success_probability: 1.0}",
                 "payload: 1.5, success_probability: 0.5}");
  auto outcomes = [&](int looks) {
    Simulator sim = tiny_sim(t, 99);
    sim.execute(move_base("Shelf"));
    std::string trace;
    for (int i = 0; i < 200; ++i) {
      for (int k = 0; k < looks; ++k) sim.observe({Predicate::is_holding, "Small", ""});
      const bool ok = sim.execute(pick("ServoArm", "Small")).state == SkillState::succeeded;
      trace += ok ? '1' : '0';
      if (ok) sim.execute(place("ServoArm", "S2"));
    }
    return trace;
  };
  EXPECT_EQ(outcomes(0), outcomes(3));
}
