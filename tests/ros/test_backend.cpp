// The ROS robot backend against action servers and topics of a stand-in robot in this process.
#include <gtest/gtest.h>

#include <actionlib/server/simple_action_server.h>
#include <airet_msgs/Perception.h>
#include <airet_msgs/SkillAction.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <std_msgs/String.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "airet/ros/backend.hpp"
#include "ros_fixture.hpp"

namespace {

namespace sk = airet::skills;
using SkillServer = actionlib::SimpleActionServer<airet_msgs::SkillAction>;
using MoveServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

template <typename Predicate>
bool eventually(Predicate done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// A robot that picks anything but "Heavy" (grip fails), holds "Forever" until cancelled, and
// drives wherever it is sent.
class StandInRobot {
 public:
  StandInRobot()
      : pick_(
            nh_, "/test_robot/pick", [this](const auto& goal) { execute_pick(goal); }, false),
        move_(
            nh_, "/test_robot/move_base", [this](const auto& goal) { execute_move(goal); }, false) {
    pick_.start();
    move_.start();
  }
  std::vector<airet_msgs::SkillGoal> picks() {
    std::lock_guard lock(mutex_);
    return picks_;
  }
  std::vector<move_base_msgs::MoveBaseGoal> moves() {
    std::lock_guard lock(mutex_);
    return moves_;
  }

 private:
  void execute_pick(const airet_msgs::SkillGoalConstPtr& goal) {
    std::string object;
    for (std::size_t i = 0; i < goal->keys.size(); ++i)
      if (goal->keys[i] == "object") object = goal->values[i];
    {
      std::lock_guard lock(mutex_);
      picks_.push_back(*goal);
    }
    airet_msgs::SkillResult result;
    if (object == "Forever") {
      while (!pick_.isPreemptRequested() && ros::ok())
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      pick_.setPreempted();
    } else if (object == "Stamped") {  // ended at robot time 1000 s
      result.success = true;
      result.stamp = ros::Time(1000.0);
      pick_.setSucceeded(result);
    } else if (object == "Heavy") {
      result.cause = "grip_failed";
      pick_.setAborted(result);
    } else {
      result.success = true;
      pick_.setSucceeded(result);
    }
  }
  void execute_move(const move_base_msgs::MoveBaseGoalConstPtr& goal) {
    {
      std::lock_guard lock(mutex_);
      moves_.push_back(*goal);
    }
    move_.setSucceeded();
  }

  ros::NodeHandle nh_;
  std::mutex mutex_;
  std::vector<airet_msgs::SkillGoal> picks_;
  std::vector<move_base_msgs::MoveBaseGoal> moves_;
  SkillServer pick_;
  MoveServer move_;
};

class RosBackendTest : public ::testing::Test {
 protected:
  static airet::ros::BackendOptions options() {
    airet::ros::BackendOptions o;
    o.skill_namespace = "/test_robot";
    o.skills["move"] = {"/test_robot/move_base", "move_base_msgs/MoveBaseAction"};
    o.locations["Shelf1"] = {1.5, 2.0, 0.0};
    o.fault_topic = "/test_robot/faults";
    o.repair_topic = "/test_robot/repairs";
    o.perception_topic = "/test_robot/perception";
    o.server_wait_s = 0.5;
    o.sync_timeout_s = 30;  // the sync test publishes perception itself, however slowly
    return o;
  }
  void SetUp() override { ASSERT_NE(airet::testing::ros_graph(), nullptr); }
  sk::SkillStatus finish(sk::SkillId id) {
    EXPECT_TRUE(eventually([&] { return sk::is_terminal(backend.status(id).state); }));
    return backend.status(id);
  }
  StandInRobot robot;
  airet::ros::RosBackend backend{options()};
};

TEST_F(RosBackendTest, SkillsAreActionGoals) {
  const auto ok = finish(backend.start(
      sk::SkillRequest("pick").with("arm", "LeftArmTiago1").with("object", "CerealBox1")));
  EXPECT_EQ(ok.state, sk::SkillState::succeeded);
  ASSERT_EQ(robot.picks().size(), 1u);
  EXPECT_EQ(robot.picks()[0].skill, "pick");
  EXPECT_EQ(robot.picks()[0].keys, (std::vector<std::string>{"arm", "object"}));
  EXPECT_EQ(robot.picks()[0].values, (std::vector<std::string>{"LeftArmTiago1", "CerealBox1"}));

  const auto failed = finish(backend.start(sk::SkillRequest("pick").with("object", "Heavy")));
  EXPECT_EQ(failed.state, sk::SkillState::failed);
  EXPECT_EQ(failed.cause, sk::cause::grip_failed);

  const auto moved = finish(backend.start(sk::SkillRequest("move").with("location", "Shelf1")));
  EXPECT_EQ(moved.state, sk::SkillState::succeeded);
  ASSERT_EQ(robot.moves().size(), 1u);
  EXPECT_EQ(robot.moves()[0].target_pose.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(robot.moves()[0].target_pose.pose.position.x, 1.5);
  EXPECT_DOUBLE_EQ(robot.moves()[0].target_pose.pose.position.y, 2.0);
}

TEST_F(RosBackendTest, CancelAndBusyAndNoServer) {
  const auto id = backend.start(sk::SkillRequest("pick").with("object", "Forever"));
  ASSERT_TRUE(eventually([&] { return robot.picks().size() == 1; }));
  EXPECT_EQ(backend.status(id).state, sk::SkillState::running);
  const auto second = backend.status(backend.start(sk::SkillRequest("pick")));
  EXPECT_EQ(second.state, sk::SkillState::failed);
  EXPECT_EQ(second.cause, sk::cause::busy);
  EXPECT_TRUE(backend.cancel(id));
  EXPECT_EQ(backend.status(id).state, sk::SkillState::cancelled);
  EXPECT_FALSE(backend.cancel(id));

  const auto none = backend.status(backend.start(sk::SkillRequest("dance")));
  EXPECT_EQ(none.state, sk::SkillState::failed);
  EXPECT_EQ(none.cause, sk::cause::invalid_request);
}

TEST_F(RosBackendTest, PerceptionAndFaultsFromTopics) {
  ros::NodeHandle nh;
  auto faults = nh.advertise<std_msgs::String>("/test_robot/faults", 1);
  auto seen = nh.advertise<airet_msgs::Perception>("/test_robot/perception", 1);
  ASSERT_TRUE(
      eventually([&] { return faults.getNumSubscribers() > 0 && seen.getNumSubscribers() > 0; }));
  const sk::PerceptionQuery holding{sk::Predicate::is_holding, "CerealBox1", "LeftArmTiago1"};
  EXPECT_DOUBLE_EQ(backend.observe(holding).confidence, 0.5);  // nothing seen yet

  airet_msgs::Observation o;
  o.predicate = "isHolding";
  o.subject = "CerealBox1";
  o.argument = "LeftArmTiago1";
  o.value = true;
  o.confidence = 0.9;
  airet_msgs::Perception batch;
  batch.observations.push_back(o);
  seen.publish(batch);
  std_msgs::String fault;
  fault.data = "ServomotorLeftTiago1";
  faults.publish(fault);

  ASSERT_TRUE(eventually([&] { return backend.observe(holding).value; }));
  EXPECT_DOUBLE_EQ(backend.observe(holding).confidence, 0.9);
  std::vector<sk::FaultSignal> signals;
  ASSERT_TRUE(eventually([&] {
    for (auto& s : backend.poll_fault_signals()) signals.push_back(s);
    return !signals.empty();
  }));
  EXPECT_EQ(signals[0].component, "ServomotorLeftTiago1");
  EXPECT_EQ(signals[0].kind, airet::FaultKind::failed);
  EXPECT_TRUE(backend.poll_fault_signals().empty());  // each signal once

  const double t0 = backend.now();
  backend.wait(0.05);
  EXPECT_GE(backend.now() - t0, 0.05);  // the wall clock
}

// An ended skill is held until perception has caught up with its end: a Perception message
// stamped at or after the result, with every fault report it counts received.
TEST_F(RosBackendTest, EndedSkillWaitsForPerceptionToCatchUp) {
  ros::NodeHandle nh;
  auto faults = nh.advertise<std_msgs::String>("/test_robot/faults", 1);
  auto seen = nh.advertise<airet_msgs::Perception>("/test_robot/perception", 10);
  ASSERT_TRUE(
      eventually([&] { return faults.getNumSubscribers() > 0 && seen.getNumSubscribers() > 0; }));
  const auto id = backend.start(sk::SkillRequest("pick").with("object", "Stamped"));
  ASSERT_TRUE(eventually([&] { return robot.picks().size() == 1; }));
  airet_msgs::Perception batch;
  batch.stamp = ros::Time(999.0);  // older than the result
  seen.publish(batch);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(backend.status(id).state, sk::SkillState::running);
  batch.stamp = ros::Time(1000.0);
  batch.faults_published = 1;  // a fault report not received yet
  seen.publish(batch);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(backend.status(id).state, sk::SkillState::running);
  std_msgs::String fault;
  fault.data = "ServomotorLeftTiago1";
  faults.publish(fault);
  EXPECT_EQ(finish(id).state, sk::SkillState::succeeded);
  EXPECT_EQ(backend.poll_fault_signals().size(), 1u);  // seen with the outcome, not after it
}

// A repair or recovery on the repair topic is the agent's "recovered" signal (the strategy then
// reports the repair, as in process), and it counts in the perception sync as fault reports do.
TEST_F(RosBackendTest, RepairsFromTheRepairTopicAndTheirSync) {
  ros::NodeHandle nh;
  auto repairs = nh.advertise<std_msgs::String>("/test_robot/repairs", 1);
  auto seen = nh.advertise<airet_msgs::Perception>("/test_robot/perception", 10);
  ASSERT_TRUE(
      eventually([&] { return repairs.getNumSubscribers() > 0 && seen.getNumSubscribers() > 0; }));
  const auto id = backend.start(sk::SkillRequest("pick").with("object", "Stamped"));
  ASSERT_TRUE(eventually([&] { return robot.picks().size() == 1; }));
  airet_msgs::Perception batch;
  batch.stamp = ros::Time(1000.0);
  batch.repairs_published = 1;  // a repair report not received yet
  seen.publish(batch);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(backend.status(id).state, sk::SkillState::running);
  std_msgs::String repaired;
  repaired.data = "ServoGripLeftTiago1";
  repairs.publish(repaired);
  EXPECT_EQ(finish(id).state, sk::SkillState::succeeded);
  const auto signals = backend.poll_fault_signals();
  ASSERT_EQ(signals.size(), 1u);
  EXPECT_EQ(signals[0].component, "ServoGripLeftTiago1");
  EXPECT_EQ(signals[0].kind, airet::FaultKind::recovered);
}

// The backend robot's own skill "idle" waits without any server; move_base goes to /move_base.
TEST_F(RosBackendTest, IdleIsTheBackendsOwnAndEndsOnTime) {
  backend.reset_clock();
  const auto id = backend.start(sk::SkillRequest("idle").with("duration", "0.2"));
  EXPECT_EQ(backend.status(id).state, sk::SkillState::running);
  ASSERT_TRUE(backend.next_skill_end().has_value());
  EXPECT_NEAR(*backend.next_skill_end(), 0.2, 0.1);
  backend.wait_until(*backend.next_skill_end());
  EXPECT_EQ(backend.status(id).state, sk::SkillState::succeeded);
  EXPECT_GE(backend.now(), 0.2);
  EXPECT_FALSE(backend.next_skill_end().has_value());
  const auto bad = backend.status(backend.start(sk::SkillRequest("idle").with("duration", "x")));
  EXPECT_EQ(bad.cause, sk::cause::invalid_request);
}

}  // namespace
