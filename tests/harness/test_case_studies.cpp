// Thesis Table 6-1 end to end: every scenario of scenarios/ in the simulator, against the outcome
// the thesis reports, plus what each case is about (the gripper chosen, the adaptation).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "airet/harness/scenario.hpp"
#include "support/run_cli.hpp"

namespace {

using airet::agent::ExecutedAction;
using airet::harness::load_scenario;
using airet::harness::run_scenario;
using airet::testing::source_path;

airet::harness::ScenarioOutcome run(const std::string& id, std::size_t trials = 1) {
  static std::map<std::string, airet::harness::Scenario> scenarios;
  auto [it, fresh] = scenarios.try_emplace(id);
  if (fresh) it->second = load_scenario(source_path("scenarios/" + id + ".yaml"));
  return run_scenario(it->second, trials);
}

std::vector<ExecutedAction> picks(const airet::harness::MissionResult& r) {
  std::vector<ExecutedAction> out;
  for (const auto& a : r.actions)
    if (a.task == airet::Task::pick) out.push_back(a);
  return out;
}

TEST(CaseStudies, TrialsOnThreadsGiveTheSameOutcome) {
  // 4-B's trials differ (a fault that may or may not come), 1-A's tip the box: the counts and
  // the first trial are the same one after the other and on three threads.
  for (const char* id : {"1-A", "4-B"}) {
    const auto scenario = load_scenario(source_path(std::string("scenarios/") + id + ".yaml"));
    const auto one = run_scenario(scenario, 13, 1);
    const auto three = run_scenario(scenario, 13, 3);
    EXPECT_EQ(one.trials, 13u);
    EXPECT_EQ(three.trials, 13u);
    EXPECT_EQ(one.successes, three.successes) << id;
    EXPECT_EQ(one.irrecoverable, three.irrecoverable) << id;
    EXPECT_EQ(airet::harness::to_json(one.first).dump(),
              airet::harness::to_json(three.first).dump())
        << id;
    EXPECT_EQ(one.first.events.size(), three.first.events.size()) << id;
  }
}

TEST(CaseStudies, EveryScenarioMatchesTable6_1) {
  for (const char* id : {"1-A", "1-B", "2-A", "3-A", "4-A", "4-B"}) {
    const auto o = run(id);
    EXPECT_TRUE(o.mismatches.empty())
        << id << ": " << (o.mismatches.empty() ? "" : o.mismatches[0]);
  }
}

TEST(CaseStudies, BaselineTipsTheCerealBoxWithTheRightServoGripper_1A) {
  const auto o = run("1-A");
  const auto p = picks(o.first);
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p.front().side, "right");
  EXPECT_EQ(p.front().gripper_type, "ServoElectricGripper");
  EXPECT_EQ(p.front().cause, "object_tipped");
  EXPECT_TRUE(o.first.irrecoverable);
  EXPECT_FALSE(o.first.success);
}

TEST(CaseStudies, AiretStaysIdleAndTouchesNothing_1B) {
  const auto o = run("1-B");
  EXPECT_TRUE(picks(o.first).empty());
  ASSERT_FALSE(o.first.actions.empty());
  EXPECT_EQ(o.first.actions.back().task, airet::Task::idle);
  EXPECT_FALSE(o.first.irrecoverable);
  EXPECT_FALSE(o.first.success);
}

TEST(CaseStudies, AiretPicksWithTheLeftVacuumGripper_2A) {
  const auto o = run("2-A");
  const auto p = picks(o.first);
  ASSERT_FALSE(p.empty());
  for (const auto& a : p) EXPECT_EQ(a.gripper_type, "VacuumGripper");
  EXPECT_TRUE(o.first.success);
}

TEST(CaseStudies, AiretPrefersTheMoreReliableRightGripper_3A) {
  const auto o = run("3-A");
  const auto p = picks(o.first);
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p.front().side, "right");
  EXPECT_TRUE(o.first.success);
}

TEST(CaseStudies, BaselineKeepsRetryingTheBrokenLeftArm_4A) {
  const auto o = run("4-A");
  const auto p = picks(o.first);
  ASSERT_GE(p.size(), 3u);
  for (const auto& a : p) {
    EXPECT_EQ(a.side, "left");
    EXPECT_EQ(a.outcome, airet::Outcome::fail);
  }
  EXPECT_FALSE(o.first.success);
}

TEST(CaseStudies, AiretAdaptsAfterTheFaultReportAndUsesTheRightArm_4B) {
  const auto o = run("4-B");
  const auto p = picks(o.first);
  ASSERT_GE(p.size(), 2u);
  EXPECT_EQ(p.front().side, "left");
  EXPECT_EQ(p.front().outcome, airet::Outcome::fail);
  EXPECT_EQ(p.back().side, "right");
  EXPECT_EQ(p.back().outcome, airet::Outcome::success);
  const bool knowledge_updated =
      std::any_of(o.first.events.begin(), o.first.events.end(), [](const auto& e) {
        return e.kind == airet::EventKind::knowledge &&
               e.message.find("ServomotorLeftTiago1") != std::string::npos;
      });
  EXPECT_TRUE(knowledge_updated);
  // After the update the left arm is never tried again.
  std::size_t last_left = 0, first_right = p.size();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].side == "left") last_left = i;
    if (p[i].side == "right" && first_right == p.size()) first_right = i;
  }
  EXPECT_LT(last_left, first_right);
}

TEST(CaseStudies, SameSeedSameRun) {
  const auto a = run("3-A");
  const auto b = run("3-A");
  ASSERT_EQ(a.first.actions.size(), b.first.actions.size());
  for (std::size_t i = 0; i < a.first.actions.size(); ++i) {
    EXPECT_EQ(a.first.actions[i].id, b.first.actions[i].id);
    EXPECT_EQ(a.first.actions[i].outcome, b.first.actions[i].outcome);
    EXPECT_DOUBLE_EQ(a.first.actions[i].ended_at, b.first.actions[i].ended_at);
  }
}

TEST(CaseStudies, MonteCarloRatesSeparateTheFrameworks) {
  // 40 seeded trials each: the baseline fails the ill-posed and the broken-arm tasks every time,
  // Airet never damages anything and completes the feasible tasks nearly always.
  const auto a1 = run("1-A", 40), b1 = run("1-B", 40), a4 = run("4-A", 40), b4 = run("4-B", 40);
  EXPECT_EQ(a1.successes, 0u);
  EXPECT_EQ(a1.irrecoverable, 40u);
  EXPECT_EQ(b1.irrecoverable, 0u);
  EXPECT_EQ(a4.successes, 0u);
  EXPECT_GE(b4.success_rate, 0.9);
  const auto again = run("4-B", 40);
  EXPECT_EQ(again.successes, b4.successes);  // rates are reproducible with the same seeds
}

}  // namespace
