// Thesis case 4-B end to end over ROS: the airet_ros node runs the case's tree (RunMission) with
// its own reasoner on the ROS robot backend, against airet_ros_sim (the simulator behind action
// servers and topics) on simulated time (/clock). The left servomotor fails; the simulated fault
// detection publishes it on /airet/faults; the knowledge is updated; the right arm picks. The
// executed actions must equal those of the in-process run of the same scenario (`airet run`).
#include <gtest/gtest.h>

#include <actionlib/client/simple_action_client.h>
#include <airet_msgs/Decision.h>
#include <airet_msgs/KnowledgeChange.h>
#include <airet_msgs/Perception.h>
#include <airet_msgs/Reason.h>
#include <airet_msgs/RunMissionAction.h>
#include <airet_msgs/SkillAction.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ros_fixture.hpp"

namespace {

using airet::testing::RosGraph;
using json = nlohmann::json;
using MissionClient = actionlib::SimpleActionClient<airet_msgs::RunMissionAction>;

[[maybe_unused]] ::testing::Environment* const kRosEnvironment =
    ::testing::AddGlobalTestEnvironment(new airet::testing::RosEnvironment);

const std::string kSource = AIRET_SOURCE_DIR;
const std::string kWorld = kSource + "/worlds/airlab/world-left-servomotor-fault.yaml";
const std::string kTree = kSource + "/trees/pick-left-then-right.xml";
// The knowledge of scenarios/4-B.yaml.
const std::vector<std::string> kKnowledge = {kSource + "/ontology/airet.ttl",
                                             kSource + "/ontology/airet-constraints.ttl",
                                             kSource + "/worlds/airlab"};

// What a program prints on stdout (stderr dropped); "" when it cannot run.
std::string output_of(const std::string& command) {
  std::string out;
  if (FILE* p = ::popen((command + " 2>/dev/null").c_str(), "r")) {
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, p)) > 0) out.append(buffer, n);
    ::pclose(p);
  }
  return out;
}

bool topic_exists(const std::string& name) {
  ros::master::V_TopicInfo topics;
  if (!ros::master::getTopics(topics)) return false;
  for (const auto& t : topics)
    if (t.name == name) return true;
  return false;
}

class RosMission : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    graph = airet::testing::ros_graph();
    ASSERT_NE(graph, nullptr);
    ros::NodeHandle nh;  // this process started on the wall clock, and keeps it
    // The nodes started from now on take their time from /clock, which the simulator publishes.
    ros::param::set("/use_sim_time", true);
    sim = &graph->start_process("sim", {AIRET_ROS_SIM, "--world", kWorld, "--robot", "Tiago1",
                                        "--seed", "1", "_rate:=10", "_step_s:=0.1", "__name:=sim"});
    std::vector<std::string> argv{AIRET_ROS_NODE};
    for (const auto& k : kKnowledge) argv.insert(argv.end(), {"--kb", k});
    argv.insert(argv.end(), {"__name:=airet", "_journal:=" + (graph->dir() / "j").string(),
                             "_robot/sync_timeout_s:=60"});
    node = &graph->start_process("airet", argv);
    ASSERT_TRUE(graph->wait_ready("airet", *node)) << graph->log_of("airet");
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!topic_exists("/airet_robot/perception") && !sim->exited() &&
           std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(topic_exists("/airet_robot/perception")) << graph->log_of("sim");
  }
  void SetUp() override { ASSERT_NE(graph, nullptr); }

  static RosGraph* graph;
  static airet::testing::ChildProcess* sim;
  static airet::testing::ChildProcess* node;
};
RosGraph* RosMission::graph = nullptr;
airet::testing::ChildProcess* RosMission::sim = nullptr;
airet::testing::ChildProcess* RosMission::node = nullptr;

// The fields of an executed action that the case-study table and the thesis compare.
std::vector<std::string> action_lines(const json& actions) {
  std::vector<std::string> out;
  for (const auto& a : actions)
    out.push_back(a.value("task", "") + " " + a.value("action_id", "") + " " + a.value("side", "") +
                  " " + a.value("gripper_type", "") + " " + a.value("outcome", "") + " " +
                  a.value("cause", ""));
  return out;
}

// E of every action of the decisions that started something, in order: "action=E".
std::vector<std::string> decision_priors(const json& events) {
  std::vector<std::string> out;
  for (const auto& e : events) {
    if (e.value("kind", "") != "decision" || !e.contains("data") || !e["data"].contains("actions"))
      continue;
    std::string line = e["data"].value("chosen", "") + ":";
    for (const auto& a : e["data"]["actions"]) {
      char prior[32];
      std::snprintf(prior, sizeof prior, "%.4f", a.value("E", 0.0));
      line += " " + a.value("action", "") + "=" + prior;
    }
    out.push_back(line);
  }
  return out;
}

TEST_F(RosMission, Case4BOverRosEqualsTheInProcessRun) {
  ros::NodeHandle nh;
  std::mutex mutex;
  std::vector<std::string> faults, changed;
  auto fault_sub =
      nh.subscribe<std_msgs::String>("/airet/faults", 10, [&](const std_msgs::String::ConstPtr& m) {
        std::lock_guard lock(mutex);
        faults.push_back(m->data);
      });
  auto change_sub = nh.subscribe<airet_msgs::KnowledgeChange>(
      "/airet/knowledge_changes", 100, [&](const airet_msgs::KnowledgeChange::ConstPtr& m) {
        std::lock_guard lock(mutex);
        changed.push_back(m->subject + " (" + m->cause + ")");
      });

  std::vector<airet_msgs::Decision> decided;
  auto decision_sub = nh.subscribe<airet_msgs::Decision>(
      "/airet/decisions", 100, [&](const airet_msgs::Decision::ConstPtr& m) {
        std::lock_guard lock(mutex);
        decided.push_back(*m);
      });
  {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (decision_sub.getNumPublishers() == 0 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_GT(decision_sub.getNumPublishers(), 0u);
  }

  MissionClient client("/airet/run_mission", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(20)));
  airet_msgs::RunMissionGoal goal;
  goal.tree = kTree;
  goal.robot = "Tiago1";
  goal.blackboard = {"object=TomatoBox1"};
  goal.timeout_s = 90;  // scenarios/4-B.yaml: time_budget
  std::atomic<int> feedbacks{0};
  std::atomic<unsigned> last_tick{0};
  client.sendGoal(goal, MissionClient::SimpleDoneCallback(), MissionClient::SimpleActiveCallback(),
                  [&](const airet_msgs::RunMissionFeedbackConstPtr& f) {
                    ++feedbacks;
                    last_tick = f->status.ticks;
                  });
  // Reason calls all the while: answered between ticks (inline when the core is free, else on
  // the node's reason thread), and never holding up the mission.
  std::atomic<bool> mission_done{false};
  std::atomic<int> answered{0}, refused{0};
  std::thread asking([&] {
    auto reason_client = nh.serviceClient<airet_msgs::Reason>("/airet/reason", true);
    airet_msgs::Reason q;
    q.request.robot = "Tiago2";
    q.request.task = "pick";
    q.request.object = "CerealBox1";
    while (!mission_done) {
      if (reason_client.call(q) && q.response.ok)
        ++answered;
      else
        ++refused;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  const bool finished = client.waitForResult(ros::Duration(180));
  mission_done = true;
  asking.join();
  EXPECT_GT(answered.load(), 0);  // how many fit depends on the machine; none may be refused
  EXPECT_EQ(refused.load(), 0);
  ASSERT_TRUE(finished) << graph->log_of("airet") << graph->log_of("sim");
  const auto result = client.getResult();
  ASSERT_TRUE(result->ok) << result->error;
  EXPECT_EQ(result->status, "SUCCESS");
  EXPECT_GT(feedbacks.load(), 0);  // feedback per tick
  EXPECT_LE(last_tick.load(), result->ticks);
  const auto ros_run = json::parse(result->report_json);

  // The in-process run of the same scenario: the simulator and the reasoner in one process.
  std::string command = std::string(AIRET_CLI) + " run --tree " + kTree + " --world " + kWorld +
                        " --robot Tiago1 --object TomatoBox1 --seed 1 --time-budget 90 --json";
  for (const auto& k : kKnowledge) command += " --kb " + k;
  const auto text = output_of(command + " --trace " + (graph->dir() / "trace.jsonl").string());
  ASSERT_FALSE(text.empty()) << command;
  const auto in_process = json::parse(text).at("runs").at(0);
  EXPECT_EQ(in_process.at("status"), "SUCCESS");

  // The actions: the same sequence, the thesis's (left fails, then the right arm picks).
  const auto over_ros = action_lines(ros_run.at("actions"));
  EXPECT_EQ(over_ros, action_lines(in_process.at("actions")));
  std::vector<json> picks;  // the table's actions: base motions left out
  for (const auto& a : ros_run.at("actions"))
    if (a.value("task", "") == "pick") picks.push_back(a);
  ASSERT_GE(picks.size(), 2u);
  const auto& first = picks.front();
  const auto& last = picks.back();
  EXPECT_EQ(first.value("side", ""), "left");
  EXPECT_EQ(first.value("outcome", ""), "fail");
  EXPECT_EQ(last.value("side", ""), "right");
  EXPECT_EQ(last.value("outcome", ""), "success");

  // The decisions' E values: the same as in process.
  std::vector<json> trace;
  {
    std::ifstream in(graph->dir() / "trace.jsonl");
    for (std::string line; std::getline(in, line);) trace.push_back(json::parse(line));
  }
  // Every decision that started an action has the same E values; an idle decision's too, except
  // where it falls relative to the pick's knowledge update: over ROS a skill's result waits for the
  // perception stamped after it (RosBackend's sync), so under a slow build (ASan) an idle decision
  // can be taken before the right arm's hand is known full. Its choice must still be the same.
  const auto ros_priors = decision_priors(ros_run.at("events"));
  const auto in_process_priors = decision_priors(json(trace));
  EXPECT_GE(ros_priors.size(), 3u);  // reach, left pick, right pick at least
  ASSERT_EQ(ros_priors.size(), in_process_priors.size());
  for (std::size_t i = 0; i < ros_priors.size(); ++i) {
    const auto chosen = ros_priors[i].substr(0, ros_priors[i].find(':'));
    EXPECT_EQ(chosen, in_process_priors[i].substr(0, in_process_priors[i].find(':'))) << i;
    if (chosen != "idle") {
      EXPECT_EQ(ros_priors[i], in_process_priors[i]) << i;
    }
  }

  // Each decision of the mission went out on ~decisions (source "mission"), in the report's
  // order, with the E of the chosen action and the Reason answer it was made on.
  // (a choice of the selector, or a decline: the robot stays idle; not the retry verdicts).
  std::vector<json> chosen_in_report;
  for (const auto& e : ros_run.at("events")) {
    if (e.value("kind", "") != "decision" || !e.contains("data")) continue;
    if (e["data"].contains("chosen")) {
      chosen_in_report.push_back(e["data"]);
    } else if (e["data"].value("outcome", "") == "declined") {
      chosen_in_report.push_back(
          {{"chosen", ""}, {"status", "FAILURE"}, {"reason", e.value("message", "")}});
    }
  }
  ASSERT_GE(chosen_in_report.size(), 3u);
  {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    for (;;) {
      {
        std::lock_guard lock(mutex);
        if (decided.size() >= chosen_in_report.size()) break;
      }
      if (std::chrono::steady_clock::now() > until) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  std::lock_guard lock(mutex);
  std::vector<airet_msgs::Decision> from_mission;
  for (const auto& d : decided)
    if (d.source == "mission") from_mission.push_back(d);
  ASSERT_EQ(from_mission.size(), chosen_in_report.size());
  bool left_pick_seen = false;
  for (std::size_t i = 0; i < from_mission.size(); ++i) {
    const auto& d = from_mission[i];
    const auto& r = chosen_in_report[i];
    EXPECT_EQ(d.robot, "Tiago1");
    EXPECT_EQ(d.chosen, r.value("chosen", "")) << i;
    EXPECT_EQ(d.status, r.value("status", "")) << i;
    EXPECT_EQ(d.reason, r.value("reason", "")) << i;
    for (const auto& a : r.value("actions", json::array()))
      if (a.value("action", "") == d.chosen) {
        EXPECT_DOUBLE_EQ(d.chosen_prior, a.value("E", -1.0)) << i;
      }
    if (d.task == "pick") {
      EXPECT_EQ(d.object, "TomatoBox1") << i;
      EXPECT_FALSE(d.actions.empty()) << i;  // the Reason answer it was made on
    }
    for (const auto& a : d.actions) {
      if (a.id == d.chosen && a.side == "left" && d.task == "pick") left_pick_seen = true;
      // The mission's answer (reason --json) carries no network-only E: "not known", never 0.
      EXPECT_TRUE(std::isnan(a.reliability)) << i << ' ' << a.id;
    }
  }
  EXPECT_TRUE(left_pick_seen);  // the first pick: the left arm, before its servomotor is known

  // The fault went over the topic, and the knowledge follows: the left arm's E is now ≈ 0.0259,
  // and the right arm, which holds the box, cannot pick it again.
  {
    EXPECT_NE(std::find(faults.begin(), faults.end(), "ServomotorLeftTiago1"), faults.end());
    EXPECT_NE(
        std::find_if(changed.begin(), changed.end(),
                     [](const std::string& c) { return c.rfind("ServomotorLeftTiago1", 0) == 0; }),
        changed.end());
  }
  airet_msgs::Reason srv;
  srv.request.robot = "Tiago1";
  srv.request.task = "pick";
  srv.request.object = "TomatoBox1";
  ASSERT_TRUE(ros::service::call("/airet/reason", srv));
  ASSERT_TRUE(srv.response.ok) << srv.response.error;
  for (const auto& a : srv.response.actions) {
    if (a.side == "left") {
      EXPECT_NEAR(a.prior, 0.0259, 5e-4) << a.id;
    } else if (a.side == "right") {
      EXPECT_FALSE(a.feasible) << a.id;
    }
  }
}

// The simulated robot tells a recovery on its repair topic: a gripper that overheated (shut
// down mid-grasp) is back after its cooldown, as the simulator's "recovered" signal, counted in
// its Perception messages (repairs_published) for the backend's sync.
TEST_F(RosMission, SimulatedRobotPublishesARecoveryOnTheRepairTopic) {
  using SkillClient = actionlib::SimpleActionClient<airet_msgs::SkillAction>;
  // The store of the thesis, with a left gripper that shuts down at its first grasp for 1 s.
  std::string world;
  {
    std::ifstream in(kSource + "/worlds/airlab/world.yaml");
    world.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string hot = "shutdown_at: 4.0, cooldown: 120";
  const auto at = world.find(hot);
  ASSERT_NE(at, std::string::npos) << "worlds/airlab/world.yaml changed: adapt this test";
  world.replace(at, hot.size(), "shutdown_at: 1.0, cooldown: 1.0");
  const auto file = graph->dir() / "world-hot-gripper.yaml";
  std::ofstream(file) << world;

  ros::NodeHandle nh;
  std::mutex mutex;
  std::vector<std::string> repaired;
  std::uint32_t counted = 0;
  auto repair_sub =
      nh.subscribe<std_msgs::String>("/hot/repairs", 10, [&](const std_msgs::String::ConstPtr& m) {
        std::lock_guard lock(mutex);
        repaired.push_back(m->data);
      });
  auto perception_sub = nh.subscribe<airet_msgs::Perception>(
      "/hot/perception", 100, [&](const airet_msgs::Perception::ConstPtr& m) {
        std::lock_guard lock(mutex);
        counted = std::max(counted, m->repairs_published);
      });
  // A second simulated robot beside the mission's, on its own names and without /clock.
  auto& hot_sim = graph->start_process(
      "hot_sim",
      {AIRET_ROS_SIM, "--world", file.string(), "--robot", "Tiago1", "--seed", "1", "_rate:=10",
       "_step_s:=0.1", "_publish_clock:=false", "__name:=hot_sim", "_skill_namespace:=/hot",
       "_move_base_action:=/hot/move_base", "_perception_topic:=/hot/perception",
       "_fault_topic:=/hot/faults", "_repair_topic:=/hot/repairs"});
  SkillClient reach("/hot/move_to_reach", true), pick("/hot/pick", true);
  ASSERT_TRUE(reach.waitForServer(ros::Duration(20))) << graph->log_of("hot_sim");
  ASSERT_TRUE(pick.waitForServer(ros::Duration(20))) << graph->log_of("hot_sim");
  {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (repair_sub.getNumPublishers() == 0 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_GT(repair_sub.getNumPublishers(), 0u);
  }
  airet_msgs::SkillGoal goal;
  goal.skill = "move_to_reach";
  goal.keys = {"object"};
  goal.values = {"TomatoBox1"};
  reach.sendGoal(goal);
  ASSERT_TRUE(reach.waitForResult(ros::Duration(60))) << graph->log_of("hot_sim");
  ASSERT_TRUE(reach.getResult()->success) << reach.getResult()->cause;
  goal.skill = "pick";
  goal.keys = {"object", "arm"};
  goal.values = {"TomatoBox1", "LeftArmTiago1"};
  pick.sendGoal(goal);
  ASSERT_TRUE(pick.waitForResult(ros::Duration(60))) << graph->log_of("hot_sim");
  EXPECT_FALSE(pick.getResult()->success);
  EXPECT_EQ(pick.getResult()->cause, "gripper_overheated");
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (;;) {
    {
      std::lock_guard lock(mutex);
      if (!repaired.empty() && counted >= 1) break;
    }
    ASSERT_LT(std::chrono::steady_clock::now(), until) << graph->log_of("hot_sim");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::lock_guard lock(mutex);
  EXPECT_EQ(repaired, std::vector<std::string>{"ServoGripLeftTiago1"});
  EXPECT_EQ(counted, 1u);
  EXPECT_FALSE(hot_sim.exited());
}

TEST_F(RosMission, RunMissionRefusesATreeThatDoesNotLoad) {
  MissionClient client("/airet/run_mission", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(20)));
  airet_msgs::RunMissionGoal goal;
  goal.tree = kSource + "/trees/no-such-tree.xml";
  goal.robot = "Tiago1";
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(60)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_FALSE(client.getResult()->ok);
  EXPECT_NE(client.getResult()->error.find("no-such-tree.xml"), std::string::npos)
      << client.getResult()->error;
  goal.tree = kTree;
  goal.blackboard = {"no equals sign"};
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(60)));
  EXPECT_FALSE(client.getResult()->ok);
  EXPECT_NE(client.getResult()->error.find("key=value"), std::string::npos);
}

}  // namespace
