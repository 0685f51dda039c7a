// The agent with no simulator: the Airet nodes and the decision loop drive a scripted backend
// (skills end as a script says). What the agent does is asserted through what it asked the
// backend to do.
#include <gtest/gtest.h>

#include <algorithm>

#include "airet/agent/agent.hpp"
#include "airet/agent/robot.hpp"
#include "airet/agent/strategy.hpp"
#include "airet/knowledge/knowledge_base.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "airet/skills/scripted_backend.hpp"
#include "support/run_cli.hpp"

namespace {

using airet::agent::Agent;
using airet::agent::AgentOptions;
using airet::bt::NodeStatus;
using airet::skills::Fact;
using airet::skills::Predicate;
using airet::skills::ScriptedBackend;
using airet::skills::ScriptedOutcome;
using airet::testing::source_path;

// A pick tree of its own (the thesis's Figure 4-5 shape) so that the test reads on its own.
constexpr const char* kPickTree = R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <UpdateKnowledge/>
      <Reason robot="{robot}" task="pick" object="{object}" priors="{priors}"/>
      <Fallback>
        <IsHolding object="{object}"/>
        <DesiredState predicate="isHolding" object="{object}" priors="{priors}"/>
      </Fallback>
    </ReactiveSequence>
  </BehaviorTree>
</root>)";

AgentOptions pick(const std::string& robot, const std::string& object) {
  AgentOptions o;
  o.tree_xml = kPickTree;
  o.robot = robot;
  o.blackboard["object"] = object;
  o.time_budget_s = 120;
  return o;
}

airet::agent::RobotConfiguration two_servo_arms() {
  return {"Robby",
          {{"LeftArm", "left", "LeftGrip", "ServoElectricGripper"},
           {"RightArm", "right", "RightGrip", "ServoElectricGripper"}}};
}

ScriptedOutcome holds(const std::string& object, double duration = 4) {
  return {true, "", duration, {{{Predicate::is_holding, object, ""}, true}}};
}

std::vector<std::string> arms_of_picks(const ScriptedBackend& robot) {
  std::vector<std::string> arms;
  for (const auto& r : robot.started())
    if (r.skill == "pick") arms.emplace_back(r.parameter("arm").value_or(""));
  return arms;
}

struct AirLab {
  airet::knowledge::KnowledgeBase kb = airet::knowledge::KnowledgeBase::load(
      {source_path("ontology/airet.ttl"), source_path("ontology/airet-constraints.ttl"),
       source_path("worlds/airlab")});
  airet::reasoner::Reasoner reasoner{kb};
};

TEST(ScriptedAgent, BaselinePicksWithTheFirstArmOfItsDeclaredOrder) {
  ScriptedBackend robot;
  robot.set_fact({Predicate::is_reachable, "Cup1", ""}, true);
  robot.script("pick", holds("Cup1"));
  airet::agent::BaselineStrategy baseline(two_servo_arms(), {"right", "left"});
  Agent agent(robot, baseline, pick("Robby", "Cup1"));
  const auto outcome = agent.run();
  EXPECT_EQ(outcome.status, NodeStatus::SUCCESS);
  EXPECT_EQ(arms_of_picks(robot), std::vector<std::string>{"RightArm"});
  ASSERT_EQ(agent.log().actions().size(), 1u);
  EXPECT_EQ(agent.log().actions()[0].outcome, airet::Outcome::success);
  // The log describes the action with the declared arm's description, whole.
  const airet::reasoner::ActionDescription& done = agent.log().actions()[0];
  EXPECT_EQ(done.id, "pickRight");
  EXPECT_EQ(done.action_type, "");
  EXPECT_EQ(done.arm, "RightArm");
  EXPECT_EQ(done.side, "right");
  EXPECT_EQ(done.gripper, "RightGrip");
  EXPECT_EQ(done.gripper_type, "ServoElectricGripper");
}

TEST(ScriptedAgent, TheBackendDecidesWhenTheAgentWakesUp) {
  ScriptedBackend robot;
  robot.set_fact({Predicate::is_reachable, "Cup1", ""}, true);
  robot.script("pick", holds("Cup1", 7.0));
  airet::agent::BaselineStrategy baseline(two_servo_arms(), {"left", "right"});
  Agent agent(robot, baseline, pick("Robby", "Cup1"));
  const auto outcome = agent.run();
  // One tick starts the pick, the backend waits until it ends (7 s), the next tick sees it done.
  EXPECT_EQ(outcome.status, NodeStatus::SUCCESS);
  EXPECT_EQ(outcome.ticks, 2u);
  EXPECT_DOUBLE_EQ(outcome.elapsed_s, 7.0);
  EXPECT_EQ(arms_of_picks(robot), std::vector<std::string>{"LeftArm"});
}

TEST(ScriptedAgent, AFailedSkillIsRetriedAndTheBudgetEndsARunningTree) {
  ScriptedBackend robot;
  robot.set_fact({Predicate::is_reachable, "Cup1", ""}, true);
  robot.script("pick",
               std::vector<ScriptedOutcome>(100, ScriptedOutcome{false, "grip_failed", 2, {}}));
  airet::agent::BaselineStrategy baseline(two_servo_arms());
  auto options = pick("Robby", "Cup1");
  options.time_budget_s = 30;
  Agent agent(robot, baseline, options);
  const auto outcome = agent.run();
  EXPECT_NE(outcome.status, NodeStatus::SUCCESS);
  EXPECT_LE(outcome.elapsed_s, 30.0);
  EXPECT_GE(robot.started_count("pick"), 2u);
  // Every pick failed as scripted, but the last one, cancelled when the budget ran out.
  const auto& actions = agent.log().actions();
  ASSERT_FALSE(actions.empty());
  for (std::size_t i = 0; i + 1 < actions.size(); ++i)
    if (actions[i].task == airet::Task::pick) {
      EXPECT_EQ(actions[i].cause, "grip_failed");
    }
  EXPECT_TRUE(actions.back().cause == "grip_failed" || actions.back().cause == "cancelled");
}

TEST(ScriptedAgent, AiretChoosesTheGripperTheKnowledgeAllows) {
  AirLab lab;  // case 2-A without the simulator: only the vacuum gripper fits CerealBox1
  ScriptedBackend robot;
  robot.set_fact({Predicate::is_reachable, "CerealBox1", ""}, true);
  robot.script("pick", holds("CerealBox1"));
  airet::agent::AiretStrategy airet(lab.reasoner);
  Agent agent(robot, airet, pick("Tiago2", "CerealBox1"));
  EXPECT_EQ(agent.run().status, NodeStatus::SUCCESS);
  ASSERT_EQ(agent.log().actions().size(), 1u);
  EXPECT_EQ(agent.log().actions()[0].gripper_type, "VacuumGripper");
  EXPECT_EQ(agent.log().actions()[0].side, "left");
}

TEST(ScriptedAgent, TheLogDescribesAnActionAsTheReasonerDid) {
  AirLab lab;  // case 2-A: the executed action carries the reasoner's description, whole
  airet::reasoner::Query query;
  query.robot = "Tiago2";
  query.task = airet::Task::pick;
  query.object = "CerealBox1";
  const auto answer = lab.reasoner.reason(query);
  const auto chosen = std::find_if(answer.actions.begin(), answer.actions.end(),
                                   [](const auto& a) { return a.feasible; });
  ASSERT_NE(chosen, answer.actions.end());
  ScriptedBackend robot;
  robot.set_fact({Predicate::is_reachable, "CerealBox1", ""}, true);
  robot.script("pick", holds("CerealBox1"));
  airet::agent::AiretStrategy airet(lab.reasoner);
  Agent agent(robot, airet, pick("Tiago2", "CerealBox1"));
  EXPECT_EQ(agent.run().status, NodeStatus::SUCCESS);
  ASSERT_EQ(agent.log().actions().size(), 1u);
  const airet::reasoner::ActionDescription& done = agent.log().actions()[0];
  EXPECT_EQ(done.id, chosen->id);
  EXPECT_EQ(done.action_type, chosen->action_type);
  EXPECT_FALSE(done.action_type.empty());
  EXPECT_EQ(done.arm, chosen->arm);
  EXPECT_EQ(done.side, chosen->side);
  EXPECT_EQ(done.gripper, chosen->gripper);
  EXPECT_EQ(done.gripper_type, chosen->gripper_type);
}

TEST(ScriptedAgent, AiretDeclinesAnIllPosedTaskWithoutTouchingTheRobot) {
  AirLab lab;  // case 1-B: Tiago1's servo grippers open 0.15 m, the box is 0.20 m wide
  ScriptedBackend robot;
  robot.set_fact({Predicate::is_reachable, "CerealBox1", ""}, true);
  airet::agent::AiretStrategy airet(lab.reasoner);
  Agent agent(robot, airet, pick("Tiago1", "CerealBox1"));
  EXPECT_EQ(agent.run().status, NodeStatus::FAILURE);
  EXPECT_EQ(robot.started_count("pick"), 0u);
  ASSERT_FALSE(agent.log().actions().empty());
  EXPECT_EQ(agent.log().actions().back().outcome, airet::Outcome::declined);
}

TEST(ScriptedAgent, AFaultReportChangesTheNextChoice) {
  AirLab lab;  // case 4 without the simulator: the servomotor of the arm in use is reported failed
  ScriptedBackend robot;
  robot.set_fact({Predicate::is_reachable, "TomatoBox1", ""}, true);
  robot.script("pick", ScriptedOutcome{false, "arm_does_not_move", 3, {}});
  robot.script("pick", holds("TomatoBox1"));
  robot.report_fault({"ServomotorRightTiago1", airet::FaultKind::failed, 1.0, 2.0});
  airet::agent::AiretStrategy airet(lab.reasoner);
  Agent agent(robot, airet, pick("Tiago1", "TomatoBox1"));
  EXPECT_EQ(agent.run().status, NodeStatus::SUCCESS);
  const auto arms = arms_of_picks(robot);
  ASSERT_EQ(arms.size(), 2u);
  EXPECT_EQ(arms[0], "RightArmTiago1");  // the reasoner's first choice (thesis case 3)
  EXPECT_EQ(arms[1], "LeftArmTiago1");
  const auto& events = agent.log().events();
  EXPECT_TRUE(std::any_of(events.begin(), events.end(),
                          [](const auto& e) { return e.kind == airet::EventKind::knowledge; }));
}

TEST(ScriptedAgent, RunsOnTheWallClockToo) {
  ScriptedBackend robot(ScriptedBackend::Clock::wall);
  robot.set_fact({Predicate::is_reachable, "Cup1", ""}, true);
  robot.script("pick", holds("Cup1", 0.02));
  airet::agent::BaselineStrategy baseline(two_servo_arms());
  Agent agent(robot, baseline, pick("Robby", "Cup1"));
  const auto outcome = agent.run();
  EXPECT_EQ(outcome.status, NodeStatus::SUCCESS);
  EXPECT_GE(outcome.elapsed_s, 0.02);
}

TEST(RobotConfiguration, ComesFromTheKnowledge) {
  AirLab lab;
  const auto robot = airet::agent::configuration_from_knowledge(lab.kb, "Tiago2");
  ASSERT_EQ(robot.arms.size(), 2u);
  std::vector<std::string> types;
  for (const auto& arm : robot.arms) {
    EXPECT_TRUE(arm.side == "left" || arm.side == "right") << arm.side;
    EXPECT_FALSE(arm.gripper.empty());
    types.push_back(arm.gripper_type);
  }
  EXPECT_NE(std::find(types.begin(), types.end(), "VacuumGripper"), types.end());
  EXPECT_THROW((void)airet::agent::configuration_from_knowledge(lab.kb, "Tiago9"), std::exception);
}

TEST(Strategies, EachHasItsOwnSelectorType) {
  AirLab lab;
  airet::agent::AiretStrategy airet(lab.reasoner);
  airet::agent::BaselineStrategy baseline(two_servo_arms());
  const auto domain = airet::inference::thesis_pick_domain();
  EXPECT_NE(dynamic_cast<airet::agent::AiretSelector*>(airet.make_selector(domain).get()), nullptr);
  EXPECT_NE(dynamic_cast<airet::agent::BaselineSelector*>(baseline.make_selector(domain).get()),
            nullptr);
  EXPECT_FALSE(
      airet.on_fault({"Nothing", airet::FaultKind::overheated, 1.0, 0.0}).knowledge_changed);
  EXPECT_FALSE(baseline.on_fault({"ServomotorLeftTiago1", airet::FaultKind::failed, 1.0, 0.0})
                   .knowledge_changed);
}

}  // namespace
