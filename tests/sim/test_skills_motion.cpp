// Base motion, idling, cancellation, busy resources and invalid requests.
#include <gtest/gtest.h>

#include "sim_support.hpp"

using namespace airet::sim;
using namespace airet::sim::testing;
using airet::skills::Predicate;
using airet::skills::SkillRequest;
using airet::skills::SkillState;
namespace cause = airet::skills::cause;

TEST(MoveBase, TakesTravelTimeAndArrives) {
  Simulator sim = tiny_sim();
  EXPECT_EQ(sim.robot_location(), "Home");
  const auto id = sim.start(move_base("Shelf"));
  EXPECT_EQ(sim.status(id).state, SkillState::running);
  EXPECT_DOUBLE_EQ(sim.status(id).finishes_at, 11.0);  // 5 m at 0.5 m/s + 1 s settle
  EXPECT_EQ(sim.robot_location(), "");                 // on the way
  EXPECT_FALSE(sim.truth({Predicate::is_at, "Home", ""}));
  sim.advance(10.9);
  EXPECT_EQ(sim.status(id).state, SkillState::running);
  sim.advance(0.1);
  EXPECT_EQ(sim.status(id).state, SkillState::succeeded);
  EXPECT_TRUE(sim.truth({Predicate::is_at, "Shelf", ""}));
  EXPECT_DOUBLE_EQ(sim.now(), 11.0);
}

TEST(MoveToReach, GoesToWhereTheObjectIsAndMakesItReachable) {
  Simulator sim = tiny_sim();
  EXPECT_FALSE(sim.truth({Predicate::is_reachable, "Small", ""}));
  const auto s = sim.execute(SkillRequest("move_to_reach").with("object", "Small"));
  EXPECT_EQ(s.state, SkillState::succeeded);
  EXPECT_DOUBLE_EQ(s.finishes_at, 13.0);  // travel 10 + settle 1 + align 2
  EXPECT_TRUE(sim.truth({Predicate::is_reachable, "Small", ""}));
  EXPECT_TRUE(sim.truth({Predicate::is_reachable, "Small", "VacArm"}));
  EXPECT_FALSE(sim.truth({Predicate::is_reachable, "Top", ""}));  // too high for the torso
}

TEST(Idle, WaitsTheGivenDuration) {
  Simulator sim = tiny_sim();
  EXPECT_DOUBLE_EQ(sim.execute(SkillRequest("idle")).finishes_at, 1.0);
  const auto s = sim.execute(SkillRequest("idle").with("duration", "2.5"));
  EXPECT_EQ(s.state, SkillState::succeeded);
  EXPECT_DOUBLE_EQ(s.finishes_at, 3.5);
}

TEST(Cancel, StopsAMoveOnTheWayWithoutArriving) {
  Simulator sim = tiny_sim();
  const auto id = sim.start(move_base("Shelf"));
  sim.advance(4);
  EXPECT_TRUE(sim.cancel(id));
  EXPECT_EQ(sim.status(id).state, SkillState::cancelled);
  EXPECT_EQ(sim.status(id).cause, cause::cancelled);
  EXPECT_DOUBLE_EQ(sim.status(id).finishes_at, 4.0);
  sim.advance(20);
  EXPECT_EQ(sim.status(id).state, SkillState::cancelled);  // no late completion
  EXPECT_EQ(sim.robot_location(), "");
  EXPECT_FALSE(sim.cancel(id));  // already over
  // The base is free again and can be sent elsewhere.
  EXPECT_EQ(sim.execute(move_base("Home")).state, SkillState::succeeded);
}

TEST(Cancel, ACancelledPickHasNoEffect) {
  Simulator sim = tiny_sim();
  sim.execute(move_base("Shelf"));
  const auto id = sim.start(pick("ServoArm", "Wide"));  // would tip the box over at the end
  sim.advance(5.9);
  EXPECT_TRUE(sim.cancel(id));
  sim.advance(10);
  EXPECT_EQ(sim.pose_of("Wide"), Pose::upright);
  EXPECT_EQ(sim.held_by("ServoArm"), "");
  EXPECT_FALSE(sim.cancel(id + 100));  // never issued
}

TEST(Resources, TwoArmsWorkAtOnceButNotWhileTheBaseMoves) {
  Simulator sim = tiny_sim();
  sim.execute(move_base("Shelf"));
  const auto a = sim.start(pick("ServoArm", "Small"));
  const auto b = sim.start(pick("VacArm", "Wide"));
  EXPECT_EQ(sim.status(b).state, SkillState::running);
  EXPECT_EQ(sim.execute(pick("ServoArm", "Bottle")).cause, cause::busy);
  EXPECT_EQ(sim.execute(move_base("Home")).cause, cause::busy);
  sim.run(a);
  sim.run(b);
  EXPECT_EQ(sim.held_by("ServoArm"), "Small");
  EXPECT_EQ(sim.held_by("VacArm"), "Wide");
  const auto m = sim.start(move_base("Home"));
  EXPECT_EQ(sim.execute(place("ServoArm", "S2")).cause, cause::busy);
  EXPECT_EQ(sim.run(m).state, SkillState::succeeded);
}

TEST(Requests, InvalidRequestsFailAtOnceWithAReason) {
  Simulator sim = tiny_sim();
  auto expect_invalid = [&](const SkillRequest& r, const std::string& fragment) {
    const auto id = sim.start(r);
    EXPECT_EQ(sim.status(id).state, SkillState::failed);
    EXPECT_EQ(sim.status(id).cause, cause::invalid_request);
    EXPECT_NE(sim.describe(id).find(fragment), std::string::npos) << sim.describe(id);
  };
  expect_invalid(SkillRequest("fly"), "unknown skill 'fly'");
  expect_invalid(SkillRequest("pick").with("arm", "ServoArm"), "missing 'object'");
  expect_invalid(pick("TentacleArm", "Small"), "'TentacleArm'");
  expect_invalid(pick("ServoArm", "Small").with("speed", "fast"), "unknown parameter 'speed'");
  expect_invalid(pick("ServoArm", "Small").with("gripper", "Vac"), "not on arm ServoArm");
  expect_invalid(pick("ServoArm", "Small").with("robot", "Tiago9"), "drives Bot");
  expect_invalid(SkillRequest("idle").with("duration", "-1"), "duration");
  expect_invalid(move_base("Small"), "unsuitable");
  EXPECT_DOUBLE_EQ(sim.now(), 0.0);
  EXPECT_THROW(sim.status(9999), std::out_of_range);
}

TEST(Requests, ArmsMayBeNamedBySideAndSkillsByTheirThesisNames) {
  Simulator sim = tiny_sim();
  EXPECT_EQ(sim.execute(SkillRequest("MoveBase").with("location", "Shelf")).state,
            SkillState::succeeded);
  EXPECT_EQ(sim.execute(SkillRequest("Pick").with("arm", "right").with("object", "Small")).state,
            SkillState::succeeded);
  EXPECT_EQ(sim.held_by("ServoArm"), "Small");
}

TEST(Requests, PreparedRequestsBehaveLikeNamedOnes) {
  Simulator sim = tiny_sim();
  sim.execute(move_base("Shelf"));
  const PreparedSkill p = sim.prepare(pick("ServoArm", "Small"));
  EXPECT_TRUE(p.error.empty());
  EXPECT_EQ(p.kind, SkillKind::pick);
  EXPECT_EQ(sim.run(sim.start(p)).state, SkillState::succeeded);
  EXPECT_EQ(sim.held_by("right"), "Small");
}

TEST(Robots, UnknownRobotIsRejected) {
  EXPECT_THROW(Simulator(parse_world(tiny_world, "tiny.yaml"), "Tiago9"), std::invalid_argument);
}

TEST(Backend, TheSimulatorIsARobotBackend) {
  Simulator sim = tiny_sim();
  airet::skills::RobotBackend& robot = sim;
  const auto id = robot.start(move_base("Tray"));  // 1 m: 2 s + 1 s settle
  robot.wait(2.5);
  EXPECT_DOUBLE_EQ(robot.now(), 2.5);
  EXPECT_EQ(robot.status(id).state, SkillState::running);
  robot.wait(0.5);
  EXPECT_EQ(robot.status(id).state, SkillState::succeeded);
  EXPECT_TRUE(robot.observe({Predicate::is_at, "Tray", ""}).value);
  EXPECT_TRUE(robot.poll_fault_signals().empty());
}
