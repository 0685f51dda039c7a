// airet_ros over real ROS transport: a private rosmaster, the node as a child process, this test
// as the client. The numbers are the thesis's (case 2, case 4).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <thread>
#include <vector>

#include <airet_msgs/Decision.h>
#include <airet_msgs/GetKnowledge.h>
#include <airet_msgs/KnowledgeChange.h>
#include <airet_msgs/Reason.h>
#include <airet_msgs/ReportFault.h>
#include <airet_msgs/ReportRepair.h>
#include <airet_msgs/SetKnowledge.h>
#include <ros/callback_queue.h>
#include <std_msgs/String.h>
#include <boost/make_shared.hpp>

#include "airet/ros/core.hpp"
#include "inline_queue.hpp"
#include "ros_fixture.hpp"

namespace {

using airet::testing::RosGraph;

[[maybe_unused]] ::testing::Environment* const kRosEnvironment =
    ::testing::AddGlobalTestEnvironment(new airet::testing::RosEnvironment);

// Waits until `done` holds, up to 10 s.
template <typename Predicate>
bool eventually(Predicate done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

airet_msgs::Reason reason(const std::string& node, const std::string& robot,
                          const std::string& task, const std::string& object) {
  airet_msgs::Reason srv;
  srv.request.robot = robot;
  srv.request.task = task;
  srv.request.object = object;
  EXPECT_TRUE(ros::service::call("/" + node + "/reason", srv)) << "the call itself failed";
  return srv;
}

const airet_msgs::CandidateAction* find_side(const airet_msgs::Reason& srv, const char* side) {
  for (const auto& a : srv.response.actions)
    if (a.side == side) return &a;
  return nullptr;
}

class RosNode : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    graph = airet::testing::ros_graph();
    ASSERT_NE(graph, nullptr);
    auto& node = graph->start_node("airet");
    ASSERT_TRUE(graph->wait_ready("airet", node)) << graph->log_of("airet");
  }
  void SetUp() override { ASSERT_NE(graph, nullptr); }
  static RosGraph* graph;
};
RosGraph* RosNode::graph = nullptr;

TEST_F(RosNode, ReasonAnswersCase2WithTypedContent) {
  const auto srv = reason("airet", "Tiago2", "pick", "CerealBox1");
  ASSERT_TRUE(srv.response.ok) << srv.response.error;
  ASSERT_EQ(srv.response.actions.size(), 2u);
  const auto& vac = srv.response.actions[0];
  EXPECT_EQ(vac.id, "PickVacBoxTiago2Left");
  EXPECT_EQ(vac.action_type, "PickVacBox");
  EXPECT_EQ(vac.gripper_type, "VacuumGripper");
  EXPECT_TRUE(vac.feasible);
  EXPECT_NEAR(vac.prior, 0.876826, 5e-6);  // thesis case 2: ten factors, E ≈ 0.877
  // The factors explain E: each node once, their product is the prior.
  ASSERT_FALSE(vac.factors.empty());
  double product = 1.0;
  for (const auto& f : vac.factors) product *= f.value;
  EXPECT_NEAR(product, vac.prior, 1e-12);
  // The servo gripper (max width 0.15 m) cannot hold the 0.20 m cereal box.
  const auto& servo = srv.response.actions[1];
  EXPECT_FALSE(servo.feasible);
  ASSERT_FALSE(servo.violations.empty());
  EXPECT_TRUE(servo.violations[0].has_value && servo.violations[0].has_limit);
  EXPECT_GT(servo.violations[0].value, servo.violations[0].limit);
  EXPECT_DOUBLE_EQ(srv.response.idle_prior, 1.0);
}

TEST_F(RosNode, FaultOnTheTopicIsJournalledAndChangesCase4) {
  ros::NodeHandle nh;
  std::mutex m;
  std::vector<airet_msgs::KnowledgeChange> changes;
  auto sub = nh.subscribe<airet_msgs::KnowledgeChange>(
      "/airet/knowledge_changes", 10, [&](const airet_msgs::KnowledgeChange::ConstPtr& c) {
        std::lock_guard lock(m);
        changes.push_back(*c);
      });
  auto pub = nh.advertise<std_msgs::String>("/airet/faults", 1);
  ASSERT_TRUE(eventually([&] { return pub.getNumSubscribers() > 0; }));

  const auto before = reason("airet", "Tiago1", "pick", "TomatoBox1");
  ASSERT_TRUE(before.response.ok) << before.response.error;
  ASSERT_NE(find_side(before, "left"), nullptr);
  EXPECT_GT(find_side(before, "left")->prior, 0.5);

  std_msgs::String fault;
  fault.data = "ServomotorLeftTiago1";
  pub.publish(fault);
  ASSERT_TRUE(eventually([&] {
    std::lock_guard lock(m);
    for (const auto& c : changes)
      if (c.subject == "ServomotorLeftTiago1" && c.cause == "fault_topic") return true;
    return false;
  })) << graph->log_of("airet");

  const auto after = reason("airet", "Tiago1", "pick", "TomatoBox1");
  ASSERT_TRUE(after.response.ok) << after.response.error;
  EXPECT_NEAR(find_side(after, "left")->prior, 0.0259, 5e-4);  // thesis case 4
  EXPECT_GT(find_side(after, "right")->prior, 0.37);           // above idle: the right arm picks

  // Journalled: a node started afresh on the same journal knows the fault.
  auto& second = graph->start_node("airet_restarted");
  ASSERT_TRUE(graph->wait_ready("airet_restarted", second)) << graph->log_of("airet_restarted");
  const auto replayed = reason("airet_restarted", "Tiago1", "pick", "TomatoBox1");
  ASSERT_TRUE(replayed.response.ok) << replayed.response.error;
  EXPECT_DOUBLE_EQ(find_side(replayed, "left")->prior, find_side(after, "left")->prior);
}

TEST_F(RosNode, BadRequestsGetAnErrorResponse) {
  const auto robot = reason("airet", "Tiago9", "pick", "CerealBox1");
  EXPECT_FALSE(robot.response.ok);
  EXPECT_EQ(robot.response.error_kind, "query");
  EXPECT_NE(robot.response.error.find("Tiago9"), std::string::npos) << robot.response.error;
  EXPECT_TRUE(robot.response.actions.empty());

  const auto task = reason("airet", "Tiago2", "grab", "CerealBox1");
  EXPECT_FALSE(task.response.ok);
  EXPECT_NE(task.response.error.find("grab"), std::string::npos) << task.response.error;

  airet_msgs::ReportFault unknown;
  unknown.request.component = "NoSuchServomotor";
  ASSERT_TRUE(ros::service::call("/airet/report_fault", unknown));
  EXPECT_FALSE(unknown.response.ok);

  // And the node still serves a good request.
  const auto good = reason("airet", "Tiago2", "pick", "CerealBox1");
  EXPECT_TRUE(good.response.ok) << good.response.error;
}

TEST_F(RosNode, DecisionsArePublished) {
  ros::NodeHandle nh;
  std::mutex m;
  std::vector<airet_msgs::Decision> decisions;
  auto sub = nh.subscribe<airet_msgs::Decision>("/airet/decisions", 10,
                                                [&](const airet_msgs::Decision::ConstPtr& d) {
                                                  std::lock_guard lock(m);
                                                  decisions.push_back(*d);
                                                });
  ASSERT_TRUE(eventually([&] { return sub.getNumPublishers() > 0; }));
  (void)reason("airet", "Tiago2", "pick", "CerealBox1");
  ASSERT_TRUE(eventually([&] {
    std::lock_guard lock(m);
    return !decisions.empty();
  }));
  std::lock_guard lock(m);
  EXPECT_EQ(decisions[0].source, "reason");
  EXPECT_EQ(decisions[0].robot, "Tiago2");
  EXPECT_EQ(decisions[0].chosen, "PickVacBoxTiago2Left");
  EXPECT_NEAR(decisions[0].chosen_prior, 0.876826, 5e-6);
  EXPECT_EQ(decisions[0].actions.size(), 2u);
}

TEST_F(RosNode, KnowledgeServicesReadAndWrite) {
  airet_msgs::ReportFault fault;
  fault.request.component = "ServomotorRightTiago1";
  ASSERT_TRUE(ros::service::call("/airet/report_fault", fault));
  ASSERT_TRUE(fault.response.ok) << fault.response.error;

  airet_msgs::GetKnowledge get;
  get.request.subject = "ServomotorRightTiago1";
  get.request.property = "airet:hasHealth";
  ASSERT_TRUE(ros::service::call("/airet/get_knowledge", get));
  ASSERT_TRUE(get.response.ok) << get.response.error;
  ASSERT_EQ(get.response.facts.size(), 1u);
  EXPECT_EQ(get.response.facts[0].value, "airet:Failed");
  EXPECT_EQ(get.response.version, fault.response.version);

  airet_msgs::ReportRepair repair;
  repair.request.component = "ServomotorRightTiago1";
  ASSERT_TRUE(ros::service::call("/airet/report_repair", repair));
  ASSERT_TRUE(repair.response.ok) << repair.response.error;
  EXPECT_GT(repair.response.version, fault.response.version);
  ASSERT_TRUE(ros::service::call("/airet/get_knowledge", get));
  ASSERT_EQ(get.response.facts.size(), 1u);
  EXPECT_EQ(get.response.facts[0].value, "airet:Healthy");

  airet_msgs::SetKnowledge set;
  set.request.subject = "ServomotorRightTiago1";
  set.request.property = "airet:hasHealth";
  set.request.value = "airet:Healthy";
  ASSERT_TRUE(ros::service::call("/airet/set_knowledge", set));
  ASSERT_TRUE(set.response.ok) << set.response.error;
  EXPECT_FALSE(set.response.changed);  // already healthy
  set.request.value = "NotAName";
  ASSERT_TRUE(ros::service::call("/airet/set_knowledge", set));
  EXPECT_FALSE(set.response.ok);
}

// As `airet kb set` and airetd's PUT /v1/knowledge: an update that would make `airet kb check`
// fail is refused, nothing is written, and the refusal names the check.
TEST_F(RosNode, SetKnowledgeRefusesWhatKbCheckWouldReject) {
  airet_msgs::GetKnowledge get;
  get.request.subject = "E_ServomotorLeftTiago2";
  get.request.property = "airet:valuePriorPlan";
  ASSERT_TRUE(ros::service::call("/airet/get_knowledge", get));
  ASSERT_TRUE(get.response.ok) << get.response.error;
  ASSERT_EQ(get.response.facts.size(), 1u);
  const auto before = get.response.facts[0].value;

  airet_msgs::SetKnowledge set;
  set.request.subject = "E_ServomotorLeftTiago2";
  set.request.property = "airet:valuePriorPlan";
  set.request.value = "1.5";  // a prior outside [0, 1]
  ASSERT_TRUE(ros::service::call("/airet/set_knowledge", set));
  EXPECT_FALSE(set.response.ok);
  EXPECT_NE(set.response.error.find("kb check"), std::string::npos) << set.response.error;
  EXPECT_NE(set.response.error.find("nothing was written"), std::string::npos);
  EXPECT_FALSE(set.response.changed);

  ASSERT_TRUE(ros::service::call("/airet/get_knowledge", get));
  ASSERT_EQ(get.response.facts.size(), 1u);
  EXPECT_EQ(get.response.facts[0].value, before);  // unchanged

  set.request.value = "0.5";  // in range: accepted
  ASSERT_TRUE(ros::service::call("/airet/set_knowledge", set));
  ASSERT_TRUE(set.response.ok) << set.response.error;
  EXPECT_TRUE(set.response.changed);
  // Back as it was (the fact is shown as a Turtle literal, "0.996"^^xsd:double, or a number).
  set.request.value = before.substr(before[0] == '"' ? 1 : 0, before.find('"', 1) - 1);
  ASSERT_TRUE(ros::service::call("/airet/set_knowledge", set));
  ASSERT_TRUE(set.response.ok) << set.response.error;
}

// A repair (or a recovery: a gripper back after an overheating shutdown) published on ~repairs
// makes the component healthy again, journalled like a fault from ~faults.
TEST_F(RosNode, RepairOnTheTopicRestoresTheComponent) {
  ros::NodeHandle nh;
  std::mutex m;
  std::vector<airet_msgs::KnowledgeChange> changes;
  auto sub = nh.subscribe<airet_msgs::KnowledgeChange>(
      "/airet/knowledge_changes", 10, [&](const airet_msgs::KnowledgeChange::ConstPtr& c) {
        std::lock_guard lock(m);
        changes.push_back(*c);
      });
  auto faults = nh.advertise<std_msgs::String>("/airet/faults", 1);
  auto repairs = nh.advertise<std_msgs::String>("/airet/repairs", 1);
  ASSERT_TRUE(eventually([&] {
    return sub.getNumPublishers() > 0 && faults.getNumSubscribers() > 0 &&
           repairs.getNumSubscribers() > 0;
  }));
  const auto changed_by = [&](const char* cause) {
    return eventually([&] {
      std::lock_guard lock(m);
      for (const auto& c : changes)
        if (c.subject == "ServomotorRightTiago1" && c.cause == cause) return true;
      return false;
    });
  };
  const auto before = reason("airet", "Tiago1", "pick", "TomatoBox1");
  ASSERT_TRUE(before.response.ok) << before.response.error;
  ASSERT_NE(find_side(before, "right"), nullptr);

  std_msgs::String component;
  component.data = "ServomotorRightTiago1";
  faults.publish(component);
  ASSERT_TRUE(changed_by("fault_topic")) << graph->log_of("airet");
  const auto failed = reason("airet", "Tiago1", "pick", "TomatoBox1");
  EXPECT_LT(find_side(failed, "right")->prior, 0.1 * find_side(before, "right")->prior);

  repairs.publish(component);
  ASSERT_TRUE(changed_by("repair_topic")) << graph->log_of("airet");
  const auto repaired = reason("airet", "Tiago1", "pick", "TomatoBox1");
  EXPECT_DOUBLE_EQ(find_side(repaired, "right")->prior, find_side(before, "right")->prior);

  std_msgs::String unknown;  // refused with a log line; the node goes on
  unknown.data = "NoSuchGripper";
  repairs.publish(unknown);
  EXPECT_TRUE(eventually([&] {
    return graph->log_of("airet").find("repair report 'NoSuchGripper' refused") !=
           std::string::npos;
  }));
  EXPECT_TRUE(reason("airet", "Tiago2", "pick", "CerealBox1").response.ok);
}

// ~reason runs on roscpp's poll thread only when the core is free: a callback the gate refuses
// goes to the fallback queue (the node's reason thread), and Core::run_if_free refuses while
// another thread has the core (a mission tick), so the poll thread never waits for it.
TEST(RosReasonQueue, InlineWhenTheCoreIsFreeElseTheFallbackQueue) {
  struct Counted : ros::CallbackInterface {
    explicit Counted(std::thread::id& where) : ran_on(where) {}
    CallResult call() override {
      ran_on = std::this_thread::get_id();
      return Success;
    }
    std::thread::id& ran_on;
  };
  ros::CallbackQueue fallback;
  bool free = true;
  airet::ros::InlineQueue queue(&fallback, [&](const std::function<void()>& run) {
    if (!free) return false;
    run();
    return true;
  });
  std::thread::id ran_on;
  queue.addCallback(boost::make_shared<Counted>(ran_on), 1);
  EXPECT_EQ(ran_on, std::this_thread::get_id());  // at once, on the adding thread
  EXPECT_TRUE(fallback.isEmpty());
  free = false;
  ran_on = {};
  queue.addCallback(boost::make_shared<Counted>(ran_on), 1);
  EXPECT_EQ(ran_on, std::thread::id());  // not run
  EXPECT_FALSE(fallback.isEmpty());
  std::thread served([&] { fallback.callAvailable(ros::WallDuration(1.0)); });
  served.join();
  EXPECT_NE(ran_on, std::thread::id());
  EXPECT_NE(ran_on, std::this_thread::get_id());
  queue.addCallback(boost::make_shared<Counted>(ran_on), 7);
  queue.removeByID(7);  // what unadvertising does: nothing of 7 is left to run
  EXPECT_TRUE(fallback.isEmpty());

  airet::ros::CoreOptions options;
  options.kb = {std::string(AIRET_SOURCE_DIR) + "/ontology/airet.ttl",
                std::string(AIRET_SOURCE_DIR) + "/ontology/airet-constraints.ttl",
                std::string(AIRET_SOURCE_DIR) + "/worlds/airlab"};
  options.journal = "none";
  airet::ros::Core core(options);
  std::mutex m;
  std::condition_variable cv;
  bool holding = false, release = false;
  std::thread mission([&] {
    (void)core.run_if_free([&] {
      std::unique_lock lock(m);
      holding = true;
      cv.notify_all();
      cv.wait(lock, [&] { return release; });
    });
  });
  {
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return holding; });
  }
  bool ran = false;
  EXPECT_FALSE(core.run_if_free([&] { ran = true; }));  // the core is taken: refused at once
  EXPECT_FALSE(ran);
  {
    std::lock_guard lock(m);
    release = true;
  }
  cv.notify_all();
  mission.join();
  // Free again, and `run` may call the core (the reason callback does).
  double prior = 0;
  EXPECT_TRUE(core.run_if_free([&] {
    const auto a = core.reason_answer({"Tiago2", "pick", "CerealBox1", "", {}, {}});
    prior = a.actions.at(0).prior;
  }));
  EXPECT_NEAR(prior, 0.876826, 5e-6);
}

TEST_F(RosNode, BadParameterStopsTheNodeWithStatus1) {
  auto& node = graph->start_node("airet_bad", {"_idle_prior:=2.0"});
  const auto status = node.wait_exit(std::chrono::seconds(20));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 1);
  EXPECT_NE(graph->log_of("airet_bad").find("idle_prior"), std::string::npos)
      << graph->log_of("airet_bad");
  auto& queue = graph->start_node("airet_bad_queue", {"_reason_queue:=sometimes"});
  const auto queue_status = queue.wait_exit(std::chrono::seconds(20));
  ASSERT_TRUE(queue_status.has_value());
  EXPECT_EQ(*queue_status, 1);
  EXPECT_NE(graph->log_of("airet_bad_queue").find("reason_queue"), std::string::npos)
      << graph->log_of("airet_bad_queue");
}

}  // namespace

namespace {

// The generated Python messages, through the ROS command-line tools as a user calls them.
TEST_F(RosNode, RosserviceCallAnswers) {
  const auto out = graph->dir() / "rosservice.out";
  const std::string command =
      "bash -c 'source " + std::string(AIRET_ROS_SETUP) +
      " && rosservice call /airet/reason \"{robot: Tiago2, task: pick, object: CerealBox1}\"' >" +
      out.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(status, 0) << text;
  EXPECT_NE(text.find("ok: True"), std::string::npos) << text;
  EXPECT_NE(text.find("PickVacBoxTiago2Left"), std::string::npos) << text;
  EXPECT_NE(text.find("prior: 0.8768"), std::string::npos) << text;
}

}  // namespace

namespace {

// The launch file: roslaunch finds the package through setup.bash and reads its parameters.
TEST(RosLaunch, LaunchFileDeclaresTheNodeAndItsDefaults) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("airet-roslaunch-" + std::to_string(::getpid()) + ".out");
  const std::string command =
      "bash -c 'source " + std::string(AIRET_ROS_SETUP) +
      " && roslaunch --dump-params airet_ros airet.launch journal:=none' >" + out.string() +
      " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(out);
  ASSERT_EQ(status, 0) << text;
  EXPECT_NE(text.find("/airet/journal: none"), std::string::npos) << text;
  EXPECT_NE(text.find("/airet/default_failed_prior: 0.03"), std::string::npos) << text;
  EXPECT_NE(text.find("/airet/fault_topic: faults"), std::string::npos) << text;
}

// The simulated robot's launch file: simulated time, the simulator and the node (includes
// airet.launch).
TEST(RosLaunch, SimLaunchFileRunsTheNodeOnTheSimulatedRobot) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("airet-roslaunch-sim-" + std::to_string(::getpid()) + ".out");
  const std::string command = "bash -c 'source " + std::string(AIRET_ROS_SETUP) +
                              " && roslaunch --dump-params airet_ros sim.launch' >" + out.string() +
                              " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(out);
  ASSERT_EQ(status, 0) << text;
  EXPECT_NE(text.find("/use_sim_time: true"), std::string::npos) << text;
  EXPECT_NE(text.find("/sim/rate: 10.0"), std::string::npos) << text;
  EXPECT_NE(text.find("/airet/journal: none"), std::string::npos) << text;
}

}  // namespace
