// The scripted backend on its own: scripted outcomes in order, effects, fault signals, cancel.
#include <gtest/gtest.h>

#include "airet/skills/scripted_backend.hpp"

namespace {

using namespace airet::skills;

TEST(ScriptedBackend, SkillsEndAsScriptedInOrder) {
  ScriptedBackend robot;
  robot.script("pick",
               {ScriptedOutcome{false, "grip_failed", 2, {}},
                ScriptedOutcome{true, "", 3, {{{Predicate::is_holding, "Cup", "L"}, true}}}});
  const auto first = robot.start(SkillRequest("pick").with("arm", "L"));
  EXPECT_EQ(robot.status(first).state, SkillState::running);
  EXPECT_EQ(robot.next_skill_end(), 2.0);
  robot.wait_until(2.0);
  EXPECT_EQ(robot.status(first).state, SkillState::failed);
  EXPECT_EQ(robot.status(first).cause, cause::grip_failed);
  const auto second = robot.start(SkillRequest("pick"));
  EXPECT_FALSE(robot.observe({Predicate::is_holding, "Cup", ""}).value);
  robot.wait(3.0);
  EXPECT_EQ(robot.status(second).state, SkillState::succeeded);
  EXPECT_TRUE(robot.observe({Predicate::is_holding, "Cup", ""}).value);
  EXPECT_TRUE(robot.observe({Predicate::is_holding, "Cup", "L"}).value);
  EXPECT_FALSE(robot.observe({Predicate::is_holding, "Cup", "R"}).value);
  EXPECT_FALSE(robot.next_skill_end().has_value());
  // Nothing scripted any more: success after 1 s.
  const auto third = robot.start(SkillRequest("pick"));
  robot.wait(1.0);
  EXPECT_EQ(robot.status(third).state, SkillState::succeeded);
  EXPECT_EQ(robot.started_count("pick"), 3u);
}

TEST(ScriptedBackend, IdleLastsItsDurationAndCanBeCancelled) {
  ScriptedBackend robot;
  const auto idle = robot.start(SkillRequest("idle").with("duration", "1.5"));
  EXPECT_EQ(robot.next_skill_end(), 1.5);
  EXPECT_TRUE(robot.cancel(idle));
  EXPECT_EQ(robot.status(idle).state, SkillState::cancelled);
  EXPECT_FALSE(robot.cancel(idle));
  const auto bad = robot.start(SkillRequest("idle").with("duration", "soon"));
  EXPECT_EQ(robot.status(bad).cause, cause::invalid_request);
  EXPECT_THROW((void)robot.status(999), std::out_of_range);
}

TEST(ScriptedBackend, FaultSignalsArriveWhenTheirTimeHasCome) {
  ScriptedBackend robot;
  robot.report_fault({"MotorA", airet::FaultKind::failed, 1.0, 5.0});
  EXPECT_TRUE(robot.poll_fault_signals().empty());
  robot.wait(5.0);
  const auto signals = robot.poll_fault_signals();
  ASSERT_EQ(signals.size(), 1u);
  EXPECT_EQ(signals[0].component, "MotorA");
  EXPECT_TRUE(robot.poll_fault_signals().empty());
}

}  // namespace
