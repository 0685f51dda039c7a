// The Airet behaviour-tree nodes inside real missions: synchronous success, halting, fault
// handling by mode, and errors in the tree.
#include <gtest/gtest.h>

#include <algorithm>

#include "airet/agent/nodes.hpp"
#include "airet/bt/factory.hpp"
#include "airet/harness/mission.hpp"
#include "support/run_cli.hpp"

namespace {

using airet::harness::Mission;
using airet::harness::MissionConfig;
using airet::harness::Mode;
using airet::testing::source_path;

MissionConfig config(const std::string& tree, Mode mode = Mode::Airet) {
  MissionConfig c;
  c.tree = source_path(tree);
  c.world = source_path("worlds/airlab/world.yaml");
  c.knowledge = {source_path("ontology/airet.ttl"), source_path("ontology/airet-constraints.ttl"),
                 source_path("worlds/airlab")};
  c.mode = mode;
  c.time_budget_s = 120;
  return c;
}

TEST(DesiredState, SucceedsOnTheFirstTickWhenTheStateAlreadyHolds) {
  auto c = config("tests/harness/data/at-home.xml");
  c.blackboard["location"] = "Home";
  const auto r = Mission(c).run(1);
  EXPECT_EQ(r.status, "SUCCESS");
  EXPECT_EQ(r.ticks, 1u);
  EXPECT_TRUE(r.actions.empty());
}

TEST(DesiredState, MovesTheBaseToReachADesiredLocation) {
  auto c = config("tests/harness/data/at-home.xml");
  c.blackboard["location"] = "ShelfB";
  const auto r = Mission(c).run(1);
  EXPECT_EQ(r.status, "SUCCESS");
  ASSERT_EQ(r.actions.size(), 1u);
  EXPECT_EQ(r.actions[0].task, airet::Task::move);
  EXPECT_EQ(r.actions[0].outcome, airet::Outcome::success);
  EXPECT_GT(r.sim_time, 1.0);
}

TEST(DesiredState, HaltingCancelsTheRunningSkill) {
  auto c = config("tests/harness/data/at-home.xml");
  c.blackboard["location"] = "ShelfC";
  const Mission mission(c);
  auto trial = mission.start(1);
  ASSERT_EQ(trial->tick(), airet::bt::NodeStatus::RUNNING);
  const auto r = trial->finish(airet::bt::NodeStatus::RUNNING);
  EXPECT_EQ(r.status, "TIMEOUT");
  ASSERT_EQ(r.actions.size(), 1u);
  EXPECT_EQ(r.actions[0].outcome, airet::Outcome::fail);
  EXPECT_EQ(r.actions[0].cause, "cancelled");
}

// Refused when the mission loads the tree, at the node's line (issue 17), not at tick time.
TEST(DesiredState, AnUnknownPredicateIsAnError) {
  try {
    const Mission mission(config("tests/harness/data/bad-predicate.xml"));
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("bad-predicate.xml:4: error: DesiredState: "
                                         "predicate=\"isFlying\" is not one of"),
              std::string::npos)
        << e.what();
  }
}

TEST(UpdateKnowledge, OnlyAiretTakesFaultReportsIntoAccount) {
  for (auto mode : {Mode::Airet, Mode::Baseline}) {
    auto c = config("trees/pick-left-then-right.xml", mode);
    c.world = source_path("worlds/airlab/world-left-servomotor-fault.yaml");
    c.blackboard["object"] = "TomatoBox1";
    const auto r = Mission(c).run(1);
    const auto fault = std::find_if(r.events.begin(), r.events.end(), [](const auto& e) {
      return e.kind == airet::EventKind::fault || e.kind == airet::EventKind::knowledge;
    });
    ASSERT_NE(fault, r.events.end());
    EXPECT_EQ(fault->kind,
              mode == Mode::Airet ? airet::EventKind::knowledge : airet::EventKind::fault);
  }
}

TEST(Mission, RejectsABrokenTreeBeforeAnyTrial) {
  auto c = config("tests/harness/data/at-home.xml");
  c.tree = source_path("tests/harness/data/missing.xml");
  EXPECT_THROW(Mission{c}, std::exception);
  c = config("tests/harness/data/at-home.xml");
  c.robot = "Tiago9";
  try {
    Mission m(c);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("Tiago9"), std::string::npos);
  }
}

TEST(Nodes, AreRegisteredWithTheirPorts) {
  airet::bt::BehaviorTreeFactory factory;
  airet::agent::AgentContext context;
  airet::agent::register_agent_nodes(factory, context);
  const auto& m = factory.manifests();
  for (const char* id : {"Reason", "DesiredState", "UpdateKnowledge", "IsHolding", "IsReachable",
                         "IsAt", "IsPlacedAt"})
    EXPECT_TRUE(m.contains(id)) << id;
  EXPECT_TRUE(m.at("Reason").ports.contains("priors"));
  EXPECT_TRUE(m.at("DesiredState").ports.contains("predicate"));
  EXPECT_TRUE(m.at("DesiredState").ports.contains("side"));
}

}  // namespace
