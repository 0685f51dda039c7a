#include <gtest/gtest.h>

#include "sim_support.hpp"

using namespace airet::sim;
using namespace airet::sim::testing;
using airet::skills::Predicate;
using airet::skills::SkillRequest;
using airet::skills::SkillState;

namespace {
// A mission with every kind of randomness: grasp reliability, noisy perception, random faults.
std::string trace(const World& w, std::uint64_t seed) {
  Simulator sim(w, "Tiago1", seed);
  std::string out;
  const char* objects[] = {"TomatoBox1", "YoghurtBottle1", "Hagelslag1", "TeaBox1"};
  for (int round = 0; round < 20; ++round) {
    const std::string object = objects[round % 4];
    const std::string arm = round % 3 ? "RightArmTiago1" : "LeftArmTiago1";
    sim.execute(SkillRequest("move_to_reach").with("object", object));
    const auto s = sim.execute(pick(arm, object));
    out += std::string(s.cause) + ";";
    out += sim.observe({Predicate::is_holding, object, ""}).value ? 'H' : 'h';
    if (s.state == SkillState::succeeded) {
      sim.execute(move_base("Basket1"));
      out += std::string(sim.execute(place(arm, "Basket1")).cause) + ";";
      sim.execute(move_base("Basket1"));
      sim.execute(pick(arm, object));
      sim.execute(SkillRequest("move_to_reach").with("object", object));
    }
    for (const auto& f : sim.poll_fault_signals())
      out += f.component + "@" + std::to_string(f.time);
  }
  return out + std::to_string(sim.now());
}
}  // namespace

TEST(Determinism, SameSeedSameRunDifferentSeedDifferentRun) {
  const World w = parse_world(
      replace_in(airet::testing::read_file_text(airlab()), "perception:\n  noise: 0.0\n",
                 "perception:\n  noise: 0.1\nfaults:\n  - {component: ServomotorRightTiago1, rate: "
                 "0.002}\n"),
      airlab());
  const std::string a = trace(w, 42);
  EXPECT_EQ(a, trace(w, 42));
  int differing = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) differing += trace(w, seed) != a;
  EXPECT_GE(differing, 4);
}

TEST(Determinism, ACopiedSimulatorContinuesIdentically) {
  const World w = load_world(airlab("world-noisy.yaml"));
  Simulator sim(w, "Tiago1", 5);
  sim.execute(SkillRequest("move_to_reach").with("object", "TomatoBox1"));
  Simulator copy = sim;
  for (Simulator* s : {&sim, &copy}) s->execute(pick("LeftArmTiago1", "TomatoBox1"));
  EXPECT_EQ(sim.held_by("LeftArmTiago1"), copy.held_by("LeftArmTiago1"));
  for (int i = 0; i < 50; ++i)
    EXPECT_EQ(sim.observe({Predicate::is_at, "ShelfB", ""}).value,
              copy.observe({Predicate::is_at, "ShelfB", ""}).value);
}

TEST(Determinism, ResetRestoresTheInitialTruthAndReplaysASeed) {
  const World w = load_world(airlab("world-left-servomotor-fault.yaml"));
  Simulator sim(w, "Tiago1", 8);
  auto episode = [&] {
    std::string out;
    sim.execute(SkillRequest("move_to_reach").with("object", "CerealBox1"));
    out += std::string(sim.execute(pick("RightArmTiago1", "CerealBox1")).cause) + ";";
    sim.execute(SkillRequest("move_to_reach").with("object", "Milk1"));
    out += std::string(sim.execute(pick("RightArmTiago1", "Milk1")).cause) + ";";
    out += std::string(sim.execute(pick("LeftArmTiago1", "Milk1")).cause) + ";";
    for (const auto& f : sim.poll_fault_signals()) out += f.component;
    return out;
  };
  const std::string first = episode();
  EXPECT_EQ(sim.pose_of("CerealBox1"), Pose::tipped);
  sim.reset(8);
  EXPECT_DOUBLE_EQ(sim.now(), 0.0);
  EXPECT_EQ(sim.pose_of("CerealBox1"), Pose::upright);
  EXPECT_EQ(sim.slot_of("Milk1"), "ShelfA2");
  EXPECT_EQ(sim.robot_location(), "Home");
  EXPECT_EQ(sim.health_of("ServomotorLeftTiago1"), Health::failed);  // the fault recurs at t = 0
  EXPECT_EQ(episode(), first);
  EXPECT_EQ(sim.execute(SkillRequest("idle")).state, SkillState::succeeded);
}
