// Issue 15, the agent's part: picks and places keep hand contents and slot occupancy true in the
// knowledge (journalled), failures repeating cannot change are never retried, transient ones
// only within the bound, and a pick meant for an impossible place is declined untouched.
#include <gtest/gtest.h>

#include <filesystem>

#include "airet/agent/agent.hpp"
#include "airet/agent/hand_and_slots.hpp"
#include "airet/agent/retry.hpp"
#include "airet/agent/strategy.hpp"
#include "airet/knowledge/knowledge_base.hpp"
#include "airet/knowledge/vocabulary.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "airet/skills/scripted_backend.hpp"
#include "support/run_cli.hpp"

namespace {

using airet::agent::Agent;
using airet::agent::AgentOptions;
using airet::bt::NodeStatus;
using airet::knowledge::KnowledgeBase;
using airet::knowledge::TermId;
using airet::skills::Predicate;
using airet::skills::ScriptedBackend;
using airet::skills::ScriptedOutcome;
using airet::testing::source_path;

constexpr const char* kPickAndPlaceTree = R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <ReactiveSequence>
        <UpdateKnowledge/>
        <Reason robot="{robot}" task="pick" object="{object}" target="{target}" priors="{pick}"/>
        <Fallback>
          <IsHolding object="{object}"/>
          <DesiredState predicate="isHolding" object="{object}" priors="{pick}"/>
        </Fallback>
      </ReactiveSequence>
      <ReactiveSequence>
        <UpdateKnowledge/>
        <Reason robot="{robot}" task="place" object="{object}" target="{target}" priors="{place}"/>
        <Fallback>
          <IsPlacedAt object="{object}" target="{target}"/>
          <DesiredState predicate="isPlacedAt" object="{object}" target="{target}" priors="{place}"/>
        </Fallback>
      </ReactiveSequence>
    </Sequence>
  </BehaviorTree>
</root>)";

constexpr const char* kPickTree = R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <UpdateKnowledge/>
      <Reason robot="{robot}" task="pick" object="{object}" priors="{pick}"/>
      <Fallback>
        <IsHolding object="{object}"/>
        <DesiredState predicate="isHolding" object="{object}" priors="{pick}"/>
      </Fallback>
    </ReactiveSequence>
  </BehaviorTree>
</root>)";

struct AirLab {
  KnowledgeBase kb = KnowledgeBase::load({source_path("ontology/airet.ttl"),
                                          source_path("ontology/airet-constraints.ttl"),
                                          source_path("worlds/airlab")});
  airet::reasoner::Reasoner reasoner{kb};

  TermId airet(const std::string& local) {
    return kb.iri(std::string(airet::knowledge::vocab::airet) + local);
  }
  std::string held_by(const std::string& arm) {
    const TermId what = kb.object(kb.require(arm), airet("holds"));
    return what == airet::knowledge::kNoTerm ? "" : std::string(kb.local_name(what));
  }
  std::string occupant(const std::string& slot) {
    const TermId what = kb.object(kb.require(slot), airet("occupiedBy"));
    return what == airet::knowledge::kNoTerm ? "" : std::string(kb.local_name(what));
  }
};

AgentOptions mission(const char* tree, const std::string& object, const std::string& target) {
  AgentOptions o;
  o.tree_xml = tree;
  o.robot = "Tiago1";
  o.blackboard["object"] = object;
  if (!target.empty()) o.blackboard["target"] = target;
  o.time_budget_s = 200;
  return o;
}

std::size_t picks_by(const ScriptedBackend& robot, const std::string& arm) {
  std::size_t n = 0;
  for (const auto& r : robot.started())
    if (r.skill == "pick" && r.parameter("arm").value_or("") == arm) ++n;
  return n;
}

ScriptedBackend reachable(const std::string& object, const std::string& place) {
  ScriptedBackend robot;
  robot.set_fact({Predicate::is_reachable, object, ""}, true);
  robot.set_fact({Predicate::is_at, place, ""}, true);
  return robot;
}

TEST(HandsAndSlots, APickAndAPlaceKeepTheKnowledgeTrue) {
  AirLab lab;
  ASSERT_EQ(lab.occupant("ShelfB1"), "TomatoBox1");
  ASSERT_EQ(lab.occupant("ShelfA3"), "");
  auto robot = reachable("TomatoBox1", "ShelfA");
  robot.script("pick", {true, "", 4, {{{Predicate::is_holding, "TomatoBox1", ""}, true}}});
  robot.script("place", {true,
                         "",
                         3,
                         {{{Predicate::is_holding, "TomatoBox1", ""}, false},
                          {{Predicate::is_placed_at, "TomatoBox1", "ShelfA"}, true}}});
  airet::agent::AiretStrategy airet(lab.reasoner);
  Agent agent(robot, airet, mission(kPickAndPlaceTree, "TomatoBox1", "ShelfA"));
  ASSERT_EQ(agent.run().status, NodeStatus::SUCCESS);
  const auto& actions = agent.log().actions();
  ASSERT_EQ(actions.size(), 2u);
  const std::string arm = actions[0].arm;
  // After the place: the hand is known empty, the product stands in the first free slot of
  // ShelfA that it fits (A1 and A2 are taken), and its old slot is free.
  EXPECT_EQ(lab.held_by(arm), "NothingHeld");
  EXPECT_EQ(lab.occupant("ShelfB1"), "");
  EXPECT_EQ(lab.occupant("ShelfA3"), "TomatoBox1");
  bool told = false;
  for (const auto& e : agent.log().events())
    told |= e.kind == airet::EventKind::knowledge &&
            e.message.find("ShelfA3 occupied by TomatoBox1") != std::string::npos;
  EXPECT_TRUE(told);
}

TEST(HandsAndSlots, AHeldProductMakesTheNextPickOfThatArmInfeasible) {
  AirLab lab;
  auto robot = reachable("TomatoBox1", "ShelfB");
  robot.script("pick", {true, "", 4, {{{Predicate::is_holding, "TomatoBox1", ""}, true}}});
  airet::agent::AiretStrategy airet(lab.reasoner);
  Agent agent(robot, airet, mission(kPickTree, "TomatoBox1", ""));
  ASSERT_EQ(agent.run().status, NodeStatus::SUCCESS);
  const std::string arm = agent.log().actions().at(0).arm;
  EXPECT_EQ(lab.held_by(arm), "TomatoBox1");
  EXPECT_EQ(lab.occupant("ShelfB1"), "");
  airet::reasoner::Query q{"Tiago1", airet::reasoner::Task::pick, "TeaBox1", std::nullopt, {}};
  const auto answer = lab.reasoner.reason(q);
  for (const auto& a : answer.actions) {
    if (a.arm != arm) continue;
    EXPECT_FALSE(a.feasible) << a.id;
    bool hand = false;
    for (const auto& v : a.violations) hand |= v.constraint == "HandFreeToPick";
    EXPECT_TRUE(hand) << a.id;
  }
}

TEST(HandsAndSlots, UpdatesAreJournalled) {
  const auto journal = std::filesystem::temp_directory_path() / "airet-hands-journal.log";
  std::filesystem::remove(journal);
  std::string arm;
  {
    AirLab lab;
    lab.kb.open_journal(journal);
    auto robot = reachable("TomatoBox1", "ShelfB");
    robot.script("pick", {true, "", 4, {{{Predicate::is_holding, "TomatoBox1", ""}, true}}});
    airet::agent::AiretStrategy airet(lab.reasoner);
    Agent agent(robot, airet, mission(kPickTree, "TomatoBox1", ""));
    ASSERT_EQ(agent.run().status, NodeStatus::SUCCESS);
    arm = agent.log().actions().at(0).arm;
  }
  AirLab fresh;
  ASSERT_EQ(fresh.held_by(arm), "");
  EXPECT_GT(fresh.kb.replay_journal(journal), 0u);
  EXPECT_EQ(fresh.held_by(arm), "TomatoBox1");
  EXPECT_EQ(fresh.occupant("ShelfB1"), "");
  std::filesystem::remove(journal);
}

TEST(RetryRules, CausesAreClassified) {
  using airet::agent::classify_failure;
  using airet::agent::FailureKind;
  for (const char* c : {"does_not_fit", "hand_not_free", "not_holding", "target_occupied",
                        "object_tipped", "object_dropped", "invalid_request"})
    EXPECT_EQ(classify_failure(c), FailureKind::Permanent) << c;
  for (const char* c : {"grip_failed", "gripper_overheated", "busy", "arm_does_not_move",
                        "not_reachable", "something_new"})
    EXPECT_EQ(classify_failure(c), FailureKind::Transient) << c;
  EXPECT_EQ(classify_failure("cancelled"), FailureKind::NotAFailure);
}

TEST(RetryRules, AHandThatIsNotFreeIsNeverRetried) {
  AirLab lab;
  auto robot = reachable("TomatoBox1", "ShelfB");
  robot.script("pick",
               std::vector<ScriptedOutcome>(60, ScriptedOutcome{false, "hand_not_free", 2, {}}));
  airet::agent::AiretStrategy airet(lab.reasoner);
  Agent agent(robot, airet, mission(kPickTree, "TomatoBox1", ""));
  EXPECT_EQ(agent.run().status, NodeStatus::FAILURE);  // declined, long before the budget
  // Each arm tried once: the failure bars that arm's picks, the other arm is tried, then idle.
  EXPECT_EQ(picks_by(robot, "LeftArmTiago1"), 1u);
  EXPECT_EQ(picks_by(robot, "RightArmTiago1"), 1u);
  EXPECT_EQ(agent.log().actions().back().outcome, airet::Outcome::declined);
}

// Once a product is damaged the mission is irrecoverable: the other arm must not try it either.
TEST(RetryRules, ADamagedProductIsNotTriedByAnyArm) {
  for (const char* cause : {"object_tipped", "object_broken"}) {
    AirLab lab;
    auto robot = reachable("TomatoBox1", "ShelfB");
    robot.script("pick", std::vector<ScriptedOutcome>(60, ScriptedOutcome{false, cause, 2, {}}));
    airet::agent::AiretStrategy airet(lab.reasoner);
    Agent agent(robot, airet, mission(kPickTree, "TomatoBox1", ""));
    EXPECT_EQ(agent.run().status, NodeStatus::FAILURE) << cause;
    EXPECT_EQ(robot.started_count("pick"), 1u) << cause;
    EXPECT_EQ(agent.log().actions().back().outcome, airet::Outcome::declined) << cause;
    bool told = false;
    for (const auto& e : agent.log().events())
      told |= e.kind == airet::EventKind::decision &&
              e.message.find("TomatoBox1 is damaged") != std::string::npos;
    EXPECT_TRUE(told) << cause;
  }
}

TEST(RetryRules, TheBaselineRetriesWhateverTheCause) {
  auto robot = reachable("Cup1", "Shelf");
  robot.script("pick",
               std::vector<ScriptedOutcome>(60, ScriptedOutcome{false, "hand_not_free", 2, {}}));
  airet::agent::BaselineStrategy baseline(
      {"Robby", {{"LeftArm", "left", "LeftGrip", "ServoElectricGripper"}}});
  auto options = mission(kPickTree, "Cup1", "");
  options.robot = "Robby";
  options.time_budget_s = 30;
  Agent agent(robot, baseline, options);
  agent.run();
  EXPECT_GE(robot.started_count("pick"), 5u);
}

TEST(RetryRules, ATransientFailureIsRetriedWithinTheBound) {
  AirLab lab;
  auto robot = reachable("TomatoBox1", "ShelfB");
  robot.script("pick",
               std::vector<ScriptedOutcome>(60, ScriptedOutcome{false, "grip_failed", 2, {}}));
  airet::agent::AiretStrategy airet(lab.reasoner);
  const std::size_t bound = airet.retry_rules().transient_attempts;
  ASSERT_GE(bound, 2u);
  Agent agent(robot, airet, mission(kPickTree, "TomatoBox1", ""));
  EXPECT_EQ(agent.run().status, NodeStatus::FAILURE);
  EXPECT_EQ(picks_by(robot, "LeftArmTiago1"), bound);
  EXPECT_EQ(picks_by(robot, "RightArmTiago1"), bound);
}

TEST(RetryRules, AMissedGraspThenASuccessIsRetriedOnce) {
  AirLab lab;
  auto robot = reachable("TomatoBox1", "ShelfB");
  robot.script("pick",
               {ScriptedOutcome{false, "grip_failed", 2, {}},
                ScriptedOutcome{true, "", 2, {{{Predicate::is_holding, "TomatoBox1", ""}, true}}}});
  airet::agent::AiretStrategy airet(lab.reasoner);
  Agent agent(robot, airet, mission(kPickTree, "TomatoBox1", ""));
  EXPECT_EQ(agent.run().status, NodeStatus::SUCCESS);
  EXPECT_EQ(robot.started_count("pick"), 2u);
  // Each attempt is narrated as its own decision, in the order it happened.
  std::size_t decisions = 0;
  for (const auto& e : agent.log().events())
    if (e.kind == airet::EventKind::decision && e.message.find("→ Pick") != std::string::npos)
      ++decisions;
  EXPECT_EQ(decisions, 2u);
}

TEST(WholeChain, APickMeantForAnImpossiblePlaceIsDeclinedUntouched) {
  AirLab lab;
  // Basket1's spots become too low for any product: the place is known impossible.
  for (const char* spot : {"Basket1Spot1", "Basket1Spot2"})
    lab.kb.set(lab.kb.require(spot), lab.airet("height"), airet::knowledge::Value::number(0.05));
  auto robot = reachable("TomatoBox1", "Basket1");
  robot.script("pick", {true, "", 4, {{{Predicate::is_holding, "TomatoBox1", ""}, true}}});
  airet::agent::AiretStrategy airet(lab.reasoner);
  Agent agent(robot, airet, mission(kPickAndPlaceTree, "TomatoBox1", "Basket1"));
  EXPECT_EQ(agent.run().status, NodeStatus::FAILURE);
  EXPECT_EQ(robot.started_count("pick"), 0u);
  EXPECT_EQ(robot.started_count("place"), 0u);
  EXPECT_EQ(lab.occupant("ShelfB1"), "TomatoBox1");
}

}  // namespace
