// Missions over generated stores (issue 15): Airet never starts an unsafe action, never repeats
// a permanent failure, reaches every achievable mission and declines every other one untouched.
// The expected answers come from the documented rules (expected_answer), written from
// docs/world.md and not from the reasoner's or the agent's code.
#include <gtest/gtest.h>

#include "airet/harness/generated_missions.hpp"
#include "airet/sim/world.hpp"
#include "support/run_cli.hpp"

namespace {

using airet::harness::expected_answer;
using airet::testing::source_path;

airet::sim::World airlab() {
  return airet::sim::load_world(source_path("worlds/airlab/world.yaml"));
}

airet::sim::Product& product(airet::sim::World& w, const std::string& name) {
  for (auto& p : w.products)
    if (p.name == name) return p;
  throw std::runtime_error("no product " + name);
}

TEST(GeneratedMissionRules, TheLimitsAreTheWorldsOwn) {
  auto w = airlab();
  // CerealBox1 (0.20 m) is too wide for both of Tiago1's 0.15 m servo grippers (thesis case 1).
  EXPECT_FALSE(expected_answer(w, "Tiago1", "CerealBox1", "ShelfC").achievable);
  // Tiago2's vacuum gripper takes it (case 2), and ShelfC has free slots it fits.
  const auto vacuum = expected_answer(w, "Tiago2", "CerealBox1", "ShelfC");
  EXPECT_TRUE(vacuum.achievable);
  EXPECT_TRUE(vacuum.arm_may_pick.at("LeftArmTiago2"));
  EXPECT_FALSE(vacuum.arm_may_pick.at("RightArmTiago2"));
  // Exactly at the opening is allowed, just over it is not.
  product(w, "CerealBox1").width = 0.15;
  EXPECT_TRUE(expected_answer(w, "Tiago1", "CerealBox1", "ShelfC").achievable);
  product(w, "CerealBox1").width = 0.16;
  EXPECT_FALSE(expected_answer(w, "Tiago1", "CerealBox1", "ShelfC").achievable);
  // The basket's spots are 0.25 m high: a 0.30 m box cannot go there, so it is not picked.
  product(w, "CerealBox1").width = 0.10;
  EXPECT_FALSE(expected_answer(w, "Tiago1", "CerealBox1", "Basket1").place_possible);
  EXPECT_FALSE(expected_answer(w, "Tiago1", "CerealBox1", "Basket1").achievable);
  // Paper does not seal: the vacuum arm may not pick it.
  product(w, "CerealBox1").material = "paper";
  EXPECT_FALSE(
      expected_answer(w, "Tiago2", "CerealBox1", "ShelfC").arm_may_pick.at("LeftArmTiago2"));
}

TEST(GeneratedMissions, AiretIsSafeAndCompleteOnAFixedSeed) {
  airet::harness::GeneratedMissionsConfig config;
  config.data_dir = source_path("");
  config.count = 16;
  config.seed = 15;
  const auto report = airet::harness::run_generated_missions(config);
  ASSERT_EQ(report.missions.size(), 16u);
  // The generator meets both kinds of mission, so the checks below say something.
  EXPECT_GE(report.achievable, 3u);
  EXPECT_GE(report.unachievable, 3u);
  EXPECT_EQ(report.airet.unsafe_attempts, 0u) << to_table(report);
  EXPECT_EQ(report.airet.futile_repeats, 0u) << to_table(report);
  EXPECT_EQ(report.airet.successes, report.achievable) << to_table(report);
  EXPECT_EQ(report.airet.correct_declines, report.unachievable) << to_table(report);
  EXPECT_EQ(report.airet.irrecoverable, 0u);
  // The same judge sees the baseline start what it must not.
  EXPECT_GT(report.baseline.unsafe_attempts, 0u) << to_table(report);
}

}  // namespace

namespace {

TEST(GeneratedMissionsCli, PrintsOneJsonDocumentAndRefusesZeroMissions) {
  const auto r = airet::testing::run_cli({"missions", "--generated", "2", "--seed", "3", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["missions"].size(), 2u);
  EXPECT_EQ(doc["airet"]["unsafe_attempts"].get<int>(), 0);
  EXPECT_EQ(airet::testing::run_cli({"missions", "--generated", "0"}).status, 2);
}

}  // namespace
