// The baseline flavour reproduces the reference selection loop: reference-baseline.md §7.4 (the
// MATLAB example.m loop, with belief filtering) and §7.5 A–E (the ROS server, beliefs reset on
// every call).
#include <map>

#include <gtest/gtest.h>

#include "airet/inference/action_selection.hpp"

using namespace airet::inference;

namespace {

// A symbolic world: an action's effects (main effect only, plus "place also frees the hand")
// are applied after the call that chose it, as in the reference runs.
struct World {
  std::map<std::string, bool> truth;
  void apply(const Domain& d, const Decision& dec) {
    if (!dec.action || dec.status != Status::Running) return;
    const ActionTemplate& a = d.actions[*dec.action];
    truth[a.effects.front().predicate] = a.effects.front().value;
    if (a.name == "place") truth["isHolding"] = false;
  }
};

Goal goal(const std::string& predicate, bool value) {
  return Goal{{{predicate, value, {}}}};
}

SelectorOptions baseline_options() {
  SelectorOptions o;
  o.flavour = Flavour::Baseline;
  return o;
}

Vector v2(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}

}  // namespace

TEST(BaselineTraces, A_StockShelfNominal) {
  const Domain d = baseline_tiago_domain();
  ActionSelector sel(d, baseline_options());
  World w{{{"isHolding", false},
           {"isReachable", false},
           {"isAt", false},
           {"isSpotEmpty", true},
           {"isPlacedAt", false}}};
  Decision dec = sel.decide(goal("isHolding", true), w.truth);
  EXPECT_EQ(dec.status, Status::Running);
  EXPECT_EQ(dec.action_name, "moveMPC");
  EXPECT_EQ(sel.baseline_preferences()[1], v2(2, 0));
  w.apply(d, dec);
  dec = sel.decide(goal("isHolding", true), w.truth);
  EXPECT_EQ(dec.action_name, "pick");
  EXPECT_EQ(sel.baseline_preferences()[1], v2(0, 0));  // push retired
  EXPECT_EQ(sel.baseline_preferences()[0], v2(1, 0));  // goal restored
  w.apply(d, dec);
  dec = sel.decide(goal("isHolding", true), w.truth);
  EXPECT_EQ(dec.status, Status::Success);
  EXPECT_EQ(dec.action_name, "idle");
  w.truth["isReachable"] = false;
  dec = sel.decide(goal("isAt", true), w.truth);
  EXPECT_EQ(dec.action_name, "moveBase");
  w.apply(d, dec);
  EXPECT_EQ(sel.decide(goal("isAt", true), w.truth).status, Status::Success);
  dec = sel.decide(goal("isPlacedAt", true), w.truth);
  EXPECT_EQ(dec.action_name, "place");
  w.apply(d, dec);
  EXPECT_EQ(sel.decide(goal("isPlacedAt", true), w.truth).status, Status::Success);
}

TEST(BaselineTraces, B_DroppedObjectDuringPlacement) {
  const Domain d = baseline_tiago_domain();
  ActionSelector sel(d, baseline_options());
  World w{{{"isHolding", false},
           {"isReachable", false},
           {"isAt", true},
           {"isSpotEmpty", true},
           {"isPlacedAt", false}}};
  const Goal g = goal("isPlacedAt", true);
  Decision dec = sel.decide(g, w.truth);
  EXPECT_EQ(dec.action_name, "moveMPC");
  EXPECT_EQ(sel.baseline_preferences()[0], v2(2, 0));
  EXPECT_EQ(sel.baseline_preferences()[1], v2(2, 0));
  EXPECT_EQ(sel.baseline_preferences()[4], v2(1, 0));
  w.apply(d, dec);
  dec = sel.decide(g, w.truth);
  EXPECT_EQ(dec.action_name, "pick");
  EXPECT_EQ(sel.baseline_preferences()[4], v2(0, 0));  // the goal is masked meanwhile
  w.apply(d, dec);
  dec = sel.decide(g, w.truth);
  EXPECT_EQ(dec.action_name, "place");
  // Defect (§4): every action carries the goal's parameters, whichever sub-goal it serves.
  w.apply(d, dec);
  EXPECT_EQ(sel.decide(g, w.truth).status, Status::Success);
}

TEST(BaselineTraces, C_UnachievableGoalIsAFalseSuccess) {
  ActionSelector sel(baseline_tiago_domain(), baseline_options());
  const Observations obs{{"isHolding", false},
                         {"isReachable", true},
                         {"isAt", true},
                         {"isSpotEmpty", true},
                         {"isPlacedAt", false}};
  const Decision dec = sel.decide(goal("isAt", false), obs);
  EXPECT_EQ(dec.status, Status::Success);  // the reference's defect, reproduced
  EXPECT_EQ(dec.action_name, "idle");
}

TEST(BaselineTraces, D_ConflictSingleArm) {
  const Domain d = baseline_tiago_domain(false, true);
  ActionSelector sel(d, baseline_options());
  World w{{{"isHolding", true},
           {"isReachable", true},
           {"isAt", true},
           {"isSpotEmpty", false},
           {"isPlacedAt", false}}};
  const Goal g = goal("isPlacedAt", true);
  Decision dec = sel.decide(g, w.truth);
  EXPECT_EQ(dec.action_name, "placeOnPlate");
  EXPECT_EQ(sel.baseline_preferences()[0], v2(0, 2));
  EXPECT_EQ(sel.baseline_preferences()[3], v2(2, 0));
  w.apply(d, dec);
  dec = sel.decide(g, w.truth);
  EXPECT_EQ(dec.action_name, "push");
  w.apply(d, dec);
  dec = sel.decide(g, w.truth);
  EXPECT_EQ(dec.action_name, "pick");
  EXPECT_EQ(sel.baseline_preferences()[0], v2(2, 0));
  w.apply(d, dec);
  dec = sel.decide(g, w.truth);
  EXPECT_EQ(dec.action_name, "place");
  w.apply(d, dec);
  EXPECT_EQ(sel.decide(g, w.truth).status, Status::Success);
}

TEST(BaselineTraces, E_ReleaseWithoutPreconditions) {
  ActionSelector sel(baseline_tiago_domain(), baseline_options());
  const Observations obs{{"isHolding", true},
                         {"isReachable", true},
                         {"isAt", true},
                         {"isSpotEmpty", true},
                         {"isPlacedAt", false}};
  EXPECT_EQ(sel.decide(goal("isHolding", false), obs).action_name, "placeOnPlate");
}

TEST(BaselineTraces, MatlabExampleLoopWithBeliefLag) {
  const Domain d = baseline_matlab_domain();
  SelectorOptions o = baseline_options();
  o.baseline_reset_beliefs = false;  // the MATLAB loop filters
  ActionSelector sel(d, o);
  std::map<std::string, bool> world{{"isHolding", false}, {"isReachable", false}, {"isAt", false}};
  std::map<std::string, int> executed;
  std::vector<std::string> chosen;
  Decision dec;
  int epoch = 1;
  for (; epoch <= 45; ++epoch) {
    dec = sel.decide(goal("isHolding", true), world);
    if (dec.status != Status::Running) break;
    chosen.push_back(dec.action_name);
    // The world changes once an action has been carried out for five epochs.
    const ActionTemplate& a = d.actions[*dec.action];
    if (++executed[a.name] == 5) world[a.effects.front().predicate] = a.effects.front().value;
  }
  EXPECT_EQ(dec.status, Status::Success);
  EXPECT_EQ(epoch, 16);
  ASSERT_EQ(chosen.size(), 15u);
  for (int e = 1; e <= 7; ++e) EXPECT_EQ(chosen[e - 1], "moveMPC") << "epoch " << e;
  for (int e = 8; e <= 15; ++e) EXPECT_EQ(chosen[e - 1], "pick") << "epoch " << e;
  EXPECT_NEAR(sel.belief()[0], 0.5448, 5e-5);
}
