// The Airet flavour: thesis §4-3 habits, and the baseline defects of reference-baseline.md §9
// fixed (each test names the defect).
#include <chrono>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "airet/inference/action_selection.hpp"

using namespace airet::inference;

namespace {

Goal goal(const std::string& predicate, bool value, Bindings params = {}) {
  return Goal{{{predicate, value, std::move(params)}}};
}

// Runs decide() against a world that applies the chosen action's effects (all of them) at once,
// and returns the sequence of distinct actions until the selector stops running.
struct Episode {
  std::vector<std::string> actions;
  Status final_status = Status::Running;
  int calls = 0;
};

Episode run_episode(ActionSelector& sel, const Goal& g, std::map<std::string, bool> world,
                    int max_calls = 60) {
  Episode ep;
  for (; ep.calls < max_calls; ++ep.calls) {
    const Decision dec = sel.decide(g, world);
    if (dec.status != Status::Running) {
      ep.final_status = dec.status;
      break;
    }
    if (ep.actions.empty() || ep.actions.back() != dec.action_name)
      ep.actions.push_back(dec.action_name);
    for (const Literal& e : sel.domain().actions[*dec.action].effects) world[e.predicate] = e.value;
  }
  return ep;
}

const std::vector<double> kHoldingNotReachableYes{0.0, 1.0};  // thesis snapshot beliefs

}  // namespace

TEST(AiretHabits, IdleAndPickCrossNearThirtySevenPercent) {
  const Domain d = thesis_pick_domain();
  const std::vector<Literal> want{{"isHolding", true, {}}};
  const std::vector<double> E{1.0, 0.0, 0.0, 0.5};  // idle prior 1 (reasoner), place 0.5
  const auto crossing = habit_crossing(d, want, kHoldingNotReachableYes, E, {1, 2}, 0);
  ASSERT_TRUE(crossing.has_value());
  EXPECT_NEAR(*crossing, 0.37, 0.005);  // Figure 4-7's purple asterisk (e^-1 with gamma = 1)
  std::vector<double> grid;
  for (int i = 0; i <= 100; ++i) grid.push_back(i / 100.0);
  for (const HabitSweepPoint& p : sweep_habit(d, want, kHoldingNotReachableYes, E, {1, 2}, grid)) {
    EXPECT_EQ(p.chosen, p.prior < *crossing ? 0u : 1u) << p.prior;  // ties: first index (left)
    EXPECT_LT(p.q_pi[3], p.q_pi[0]);                                // place is always below idle
  }
}

TEST(AiretHabits, GammaMovesTheThreshold) {
  const Domain d = thesis_pick_domain();
  SelectorOptions o;
  o.gamma = 2.0;
  const auto c = habit_crossing(d, {{"isHolding", true, {}}}, kHoldingNotReachableYes,
                                {1.0, 0.0, 0.0, 0.5}, {1, 2}, 0, o);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(*c, std::exp(-2.0), 1e-6);
}

TEST(AiretSelector, InfeasiblePickChoosesIdleAndFails) {
  // Thesis case 1-B: the reasoner sets both picks to ~0, the robot stays idle; the task fails.
  ActionSelector sel(thesis_pick_domain());
  const Decision dec = sel.decide(
      goal("isHolding", true), {{"isHolding", false}, {"isReachable", true}}, {1.0, 0.0, 0.0, 0.5});
  EXPECT_EQ(dec.status, Status::Failure);
  EXPECT_EQ(dec.action_name, "idle");
  EXPECT_GT(dec.q_pi[0], 0.5);
}

TEST(AiretSelector, ReasonerPriorsChooseTheArm) {
  // Thesis case 4: left servomotor failed (E ~ 0.026) -> the right arm is chosen.
  ActionSelector sel(thesis_pick_domain());
  const Decision dec =
      sel.decide(goal("isHolding", true), {{"isHolding", false}, {"isReachable", true}},
                 {1.0, 0.026, 0.85, 0.5});
  EXPECT_EQ(dec.status, Status::Running);
  EXPECT_EQ(dec.action_name, "pickRight");
  EXPECT_EQ(dec.parameters.at("arm"), "right");
}

TEST(AiretSelector, Defect1_SuccessNeedsEnoughBelief) {
  const Observations none;
  SelectorOptions base;
  base.flavour = Flavour::Baseline;
  ActionSelector baseline(baseline_tiago_domain(), base);
  // Baseline: nothing observed, a uniform belief reads as "true" -> SUCCESS.
  EXPECT_EQ(baseline.decide(goal("isHolding", true), none).status, Status::Success);
  ActionSelector airet(baseline_tiago_domain(true));
  EXPECT_NE(airet.decide(goal("isHolding", true), none).status, Status::Success);
  // One reliable observation of the goal is enough (0.95 >= 0.9).
  airet.reset();
  EXPECT_EQ(airet.decide(goal("isHolding", true), {{"isHolding", true}}).status, Status::Success);
  // A noisy sensor needs two.
  SelectorOptions noisy;
  noisy.observation_reliability = 0.8;
  ActionSelector cautious(baseline_tiago_domain(true), noisy);
  EXPECT_EQ(cautious.decide(goal("isHolding", true), {{"isHolding", true}}).status,
            Status::Running);
  EXPECT_EQ(cautious.decide(goal("isHolding", true), {{"isHolding", true}}).status,
            Status::Success);
}

TEST(AiretSelector, Defect1_UnreachableGoalFails) {
  // Reference §7.5 C: isAt = false while at the location; no action can make it false.
  ActionSelector sel(baseline_tiago_domain(true));
  const Decision dec = sel.decide(goal("isAt", false), {{"isAt", true}, {"isReachable", true}});
  EXPECT_EQ(dec.status, Status::Failure);
  EXPECT_NE(dec.reason.find("no available action"), std::string::npos) << dec.reason;
}

TEST(AiretSelector, Defect2_BeliefsAreFiltered) {
  ActionSelector sel(baseline_tiago_domain(true));
  const Goal g = goal("isPlacedAt", true);
  std::vector<double> p;
  for (int i = 0; i < 3; ++i) p.push_back(sel.decide(g, {{"isAt", true}}).belief[2]);
  EXPECT_GT(p[1], p[0]);  // evidence accumulates (the baseline resets to 0.5833 every call)
  EXPECT_GT(p[2], p[1]);
  // Unobserved predicates keep (and slowly lose) what was learned instead of resetting.
  const double kept = sel.decide(g, {}).belief[2];
  EXPECT_GT(kept, 0.9);
  EXPECT_LT(kept, p[2]);
}

TEST(AiretSelector, Defect7_RepairIsBoundedAndCycleFree) {
  // A precondition nobody can achieve (reference §7.6 never terminates) ...
  Domain d;
  d.predicates = {"isHolding", "isVisible"};
  d.actions = {{"idle", {}, {}, {}, 1.0},
               {"pick", {}, {{"isVisible", true, {}}}, {{"isHolding", true, {}}}, 1.0}};
  ActionSelector sel(d);
  const auto t0 = std::chrono::steady_clock::now();
  Decision dec = sel.decide(goal("isHolding", true), {{"isHolding", false}, {"isVisible", false}});
  EXPECT_EQ(dec.status, Status::Failure);
  // ... and two actions needing each other's effect.
  Domain loop;
  loop.predicates = {"a", "b", "goal"};
  loop.actions = {{"idle", {}, {}, {}, 1.0},
                  {"makeA", {}, {{"b", true, {}}}, {{"a", true, {}}}, 1.0},
                  {"makeB", {}, {{"a", true, {}}}, {{"b", true, {}}}, 1.0},
                  {"finish", {}, {{"a", true, {}}}, {{"goal", true, {}}}, 1.0}};
  ActionSelector cyc(loop);
  dec = cyc.decide(goal("goal", true), {{"a", false}, {"b", false}, {"goal", false}});
  EXPECT_EQ(dec.status, Status::Failure);
  EXPECT_EQ(dec.action_name, "idle");  // never an unbound action
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));
}

TEST(AiretSelector, Defect5_ParametersAreBoundToTheSubGoal) {
  Domain d = baseline_tiago_domain(true);
  for (ActionTemplate& a : d.actions) {
    if (a.name == "place")
      for (Literal& pre : a.preconditions)
        if (pre.predicate == "isHolding") pre.parameters = {{"object", "$object"}};
    if (a.name == "pick")
      for (Literal& pre : a.preconditions) pre.parameters = {{"object", "$object"}};
  }
  const Goal g = goal("isPlacedAt", true, {{"object", "CerealBox1"}, {"location", "Shelf2"}});
  const Observations dropped{{"isHolding", false},
                             {"isReachable", false},
                             {"isAt", true},
                             {"isSpotEmpty", true},
                             {"isPlacedAt", false}};
  ActionSelector sel(d);
  Decision dec = sel.decide(g, dropped);
  EXPECT_EQ(dec.action_name, "moveMPC");
  EXPECT_EQ(dec.parameters.at("object"), "CerealBox1");
  EXPECT_EQ(dec.parameters.count("location"), 0u);  // not the placement pose
  EXPECT_EQ(dec.desires.size(), 3u);                // goal, {isHolding}, {isReachable}
  SelectorOptions base;
  base.flavour = Flavour::Baseline;
  ActionSelector ref(d, base);
  dec = ref.decide(g, dropped);
  EXPECT_EQ(dec.action_name, "moveMPC");
  EXPECT_EQ(dec.parameters.at("location"), "Shelf2");  // the baseline's defect
}

TEST(AiretSelector, SideEffectsArePredicted) {
  ActionSelector sel(baseline_tiago_domain(true));
  const Goal g = goal("isPlacedAt", true);
  Decision dec = sel.decide(g, {{"isHolding", true}, {"isSpotEmpty", true}, {"isPlacedAt", false}});
  ASSERT_EQ(dec.action_name, "place");
  const double before = dec.belief[0];
  dec = sel.decide(g, {});  // nothing observed: the running place is believed to free the hand
  EXPECT_LT(dec.belief[0], before - 0.2);
}

TEST(AiretSelector, ConflictTraceTerminatesInOrder) {
  ActionSelector sel(baseline_tiago_domain(true, true));
  const Episode ep = run_episode(sel, goal("isPlacedAt", true),
                                 {{"isHolding", true},
                                  {"isReachable", true},
                                  {"isAt", true},
                                  {"isSpotEmpty", false},
                                  {"isPlacedAt", false}});
  EXPECT_EQ(ep.final_status, Status::Success);
  EXPECT_EQ(ep.actions, (std::vector<std::string>{"placeOnPlate", "push", "pick", "place"}));
}

TEST(AiretSelector, PickTaskFromScratch) {
  ActionSelector sel(baseline_tiago_domain(true));
  const Episode ep = run_episode(sel, goal("isHolding", true),
                                 {{"isHolding", false},
                                  {"isReachable", false},
                                  {"isAt", false},
                                  {"isSpotEmpty", true},
                                  {"isPlacedAt", false}});
  EXPECT_EQ(ep.final_status, Status::Success);
  EXPECT_EQ(ep.actions, (std::vector<std::string>{"moveMPC", "pick"}));
}

TEST(AiretSelector, RejectsBadInput) {
  ActionSelector sel(thesis_pick_domain());
  EXPECT_THROW(sel.decide(goal("isFlying", true), {}), std::invalid_argument);
  EXPECT_THROW(sel.decide(goal("isHolding", true), {}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(sel.decide(goal("isHolding", true), {}, {1.0, -1.0, 1.0, 1.0}),
               std::invalid_argument);
  Domain no_idle = thesis_pick_domain();
  no_idle.actions.erase(no_idle.actions.begin());
  EXPECT_THROW(ActionSelector{no_idle}, std::invalid_argument);
}
