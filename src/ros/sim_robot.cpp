// The simulated ROS robot: the sim room's Simulator behind action servers and topics.
#include "airet/ros/sim_robot.hpp"

#include <cmath>
#include <limits>
#include <list>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include <actionlib/server/action_server.h>
#include <airet_msgs/Perception.h>
#include <airet_msgs/SkillAction.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>

#include "airet/error.hpp"
#include "airet/sim/simulator.hpp"

namespace airet::ros {

namespace {

using SkillServer = actionlib::ActionServer<airet_msgs::SkillAction>;
using MoveServer = actionlib::ActionServer<move_base_msgs::MoveBaseAction>;
namespace sk = airet::skills;

constexpr double kEpoch = 1.0;  // ROS time at simulated time 0 (time_now)

// The skills served as airet_msgs/Skill actions, by the names the agent gives them.
constexpr const char* kSkillNames[] = {"pick", "place", "push", "move_to_reach"};

template <typename T>
void read(::ros::NodeHandle& nh, const std::string& name, T& value) {
  if (nh.hasParam(name) && !nh.getParam(name, value))
    throw airet::Error(nh.resolveName(name) + ": wrong type", "parameter");
}

}  // namespace

SimRobotOptions read_sim_parameters(::ros::NodeHandle& nh, SimRobotOptions o) {
  read(nh, "world", o.world);
  read(nh, "robot", o.robot);
  if (nh.hasParam("seed")) {
    int seed = 0;
    read(nh, "seed", seed);
    if (seed < 0) throw airet::Error(nh.resolveName("seed") + ": must be >= 0", "parameter");
    o.seed = static_cast<std::uint64_t>(seed);
  }
  read(nh, "rate", o.rate);
  read(nh, "step_s", o.step_s);
  read(nh, "start_paused", o.start_paused);
  read(nh, "publish_clock", o.publish_clock);
  read(nh, "skill_namespace", o.skill_namespace);
  read(nh, "move_base_action", o.move_base_action);
  read(nh, "perception_topic", o.perception_topic);
  read(nh, "fault_topic", o.fault_topic);
  read(nh, "repair_topic", o.repair_topic);
  if (o.world.empty())
    throw airet::Error(nh.resolveName("world") + ": no world file given (--world FILE)",
                       "parameter");
  if (!(o.rate > 0) || !std::isfinite(o.rate))
    throw airet::Error(nh.resolveName("rate") + ": must be > 0", "parameter");
  if (!(o.step_s > 0) || !std::isfinite(o.step_s))
    throw airet::Error(nh.resolveName("step_s") + ": must be > 0", "parameter");
  return o;
}

struct SimRobot::Impl {
  struct Query {
    sim::PreparedQuery prepared;
    airet_msgs::Observation message;  // predicate, subject, argument; value/confidence: last sent
    bool sent = false;
  };
  struct Goal {
    sk::SkillId id = 0;
    std::optional<SkillServer::GoalHandle> skill;
    std::optional<MoveServer::GoalHandle> move;
  };

  Impl(::ros::NodeHandle nh_, const SimRobotOptions& o)
      : nh(std::move(nh_)),
        options(o),
        sim(sim::Simulator::from_file(o.world, o.robot, o.seed)),
        paused(o.start_paused) {
    enumerate_queries();
    observe_all();
    perception = nh.advertise<airet_msgs::Perception>(
        options.perception_topic, 100,
        [this](const ::ros::SingleSubscriberPublisher& pub) { pub.publish(full_state()); });
    faults = nh.advertise<std_msgs::String>(options.fault_topic, 100);
    repairs = nh.advertise<std_msgs::String>(options.repair_topic, 100);
    if (options.publish_clock) clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    for (const char* name : kSkillNames) {
      const std::string skill = name;
      auto server = std::make_unique<SkillServer>(
          nh, options.skill_namespace + "/" + skill,
          [this, skill](SkillServer::GoalHandle g) { on_skill_goal(g, skill); },
          [this](SkillServer::GoalHandle g) { on_cancel(g.getGoalID().id); }, false);
      server->start();
      skill_servers.push_back(std::move(server));
    }
    move_server = std::make_unique<MoveServer>(
        nh, options.move_base_action, [this](MoveServer::GoalHandle g) { on_move_goal(g); },
        [this](MoveServer::GoalHandle g) { on_cancel(g.getGoalID().id); }, false);
    move_server->start();
    timer = nh.createWallTimer(::ros::WallDuration(options.step_s / options.rate),
                               [this](const ::ros::WallTimerEvent&) { step(); });
    publish_clock();
  }

  // Every query the agent may ask about this world, resolved once.
  void enumerate_queries() {
    const auto& w = sim.world();
    std::vector<std::string> arms{""}, products, places, slots, locations;
    for (const auto& a : sim.robot().arms) arms.push_back(a.name);
    for (const auto& p : w.products) products.push_back(p.name);
    for (const auto& p : w.places) places.push_back(p.name);
    for (const auto& s : w.slots) slots.push_back(s.name);
    for (const auto& l : w.locations) locations.push_back(l.name);
    const auto add = [&](sk::Predicate p, const std::string& subject, const std::string& arg) {
      Query q;
      try {
        q.prepared = sim.resolve({p, subject, arg});
      } catch (const std::invalid_argument&) {
        return;  // a combination the simulator does not answer
      }
      q.message.predicate = std::string(sk::to_string(p));
      q.message.subject = subject;
      q.message.argument = arg;
      queries.push_back(std::move(q));
    };
    for (const auto& a : arms) {
      add(sk::Predicate::is_holding, "", a);
      for (const auto& p : products) {
        add(sk::Predicate::is_holding, p, a);
        add(sk::Predicate::is_reachable, p, a);
      }
    }
    for (const auto& p : products) {
      add(sk::Predicate::is_upright, p, "");
      add(sk::Predicate::is_tipped, p, "");
      for (const auto& x : places) add(sk::Predicate::is_placed_at, p, x);
      for (const auto& x : slots) add(sk::Predicate::is_placed_at, p, x);
    }
    for (const auto& l : locations) add(sk::Predicate::is_at, l, "");
    for (const auto& x : places) {
      if (w.location_index(x) == sim::no_index) add(sk::Predicate::is_at, x, "");
      add(sk::Predicate::is_spot_empty, x, "");
    }
    for (const auto& s : slots) add(sk::Predicate::is_spot_empty, s, "");
  }

  // Observes every query; returns those whose observation changed.
  std::vector<airet_msgs::Observation> observe_all() {
    std::vector<airet_msgs::Observation> changed;
    const auto stamp = time_now();
    for (auto& q : queries) {
      const auto o = sim.observe(q.prepared);
      if (q.sent && (q.message.value != 0) == o.value && q.message.confidence == o.confidence)
        continue;
      q.sent = true;
      q.message.value = o.value;
      q.message.confidence = o.confidence;
      q.message.stamp = stamp;
      changed.push_back(q.message);
    }
    return changed;
  }

  airet_msgs::Perception full_state() const {
    airet_msgs::Perception m;
    m.stamp = time_now();
    for (const auto& q : queries) m.observations.push_back(q.message);
    m.faults_published = faults_published;
    m.repairs_published = repairs_published;
    return m;
  }

  // ROS time of the simulated time: 1 s later, because ROS time 0 means "no time yet" to nodes
  // on /use_sim_time (an action client waits for a valid time before it starts).
  ::ros::Time time_now() const { return ::ros::Time(kEpoch + std::max(0.0, sim.now())); }

  void publish_clock() {
    if (!options.publish_clock) return;
    rosgraph_msgs::Clock c;
    c.clock = time_now();
    clock.publish(c);
  }

  // One step: time passes, then fault reports, perception and the skills that ended go out in
  // that order (the backend holds an ended skill until perception has caught up with it).
  void step() {
    if (!paused) sim.advance(options.step_s);
    publish_clock();
    for (const auto& f : sim.poll_fault_signals()) {
      std_msgs::String m;
      m.data = f.component;
      if (f.kind == airet::FaultKind::failed) {  // the fault topic carries failures (thesis)
        faults.publish(m);
        ++faults_published;
        ROS_INFO_STREAM("airet_ros_sim: fault detection reports " << f.component << " at "
                                                                  << sim.now() << " s");
      } else if (f.kind == airet::FaultKind::recovered) {  // back in service: the repair topic
        repairs.publish(m);
        ++repairs_published;
        ROS_INFO_STREAM("airet_ros_sim: " << f.component << " recovered at " << sim.now() << " s");
      }  // "overheated" is transient: the knowledge does not change (agent/strategy.cpp)
    }
    airet_msgs::Perception m;
    m.stamp = time_now();
    m.observations = observe_all();
    m.faults_published = faults_published;
    m.repairs_published = repairs_published;
    perception.publish(m);
    for (auto it = goals.begin(); it != goals.end();) {
      const auto status = sim.status(it->id);
      if (status.state == sk::SkillState::running) {
        ++it;
        continue;
      }
      finish(*it, status);
      it = goals.erase(it);
    }
  }

  void start_clock() {
    if (paused) ROS_INFO_STREAM("airet_ros_sim: first goal: simulated time starts");
    paused = false;
  }

  void on_skill_goal(SkillServer::GoalHandle g, const std::string& server_skill) {
    start_clock();
    const auto goal = g.getGoal();
    sk::SkillRequest request(goal->skill.empty() ? server_skill : goal->skill);
    for (std::size_t i = 0; i < goal->keys.size() && i < goal->values.size(); ++i)
      request.with(goal->keys[i], goal->values[i]);
    g.setAccepted();
    Goal tracked;
    tracked.id = sim.start(request);
    tracked.skill = g;
    ROS_INFO_STREAM("airet_ros_sim: " << request.skill << " started at " << sim.now() << " s");
    track(std::move(tracked));
  }

  void on_move_goal(MoveServer::GoalHandle g) {
    start_clock();
    const auto goal = g.getGoal();
    const auto& w = sim.world();
    std::string where = goal->target_pose.header.frame_id;
    if (w.location_index(where) == sim::no_index && w.place_index(where) == sim::no_index) {
      // A pose: the nearest location.
      double best = std::numeric_limits<double>::infinity();
      for (const auto& l : w.locations) {
        const double d = std::hypot(l.x - goal->target_pose.pose.position.x,
                                    l.y - goal->target_pose.pose.position.y);
        if (d < best) {
          best = d;
          where = l.name;
        }
      }
    }
    g.setAccepted();
    Goal tracked;
    tracked.id = sim.start(sk::SkillRequest("move_base").with("location", where));
    tracked.move = g;
    track(std::move(tracked));
  }

  // A skill refused at once is answered at once; the others when a step sees them end.
  void track(Goal goal) {
    const auto status = sim.status(goal.id);
    if (status.state == sk::SkillState::running)
      goals.push_back(std::move(goal));
    else
      finish(goal, status);
  }

  void finish(Goal& goal, const sk::SkillStatus& status) {
    const std::string text = sim.describe(goal.id);
    if (goal.skill) {
      airet_msgs::SkillResult r;
      r.success = status.state == sk::SkillState::succeeded;
      r.cause = std::string(status.cause);
      r.stamp = time_now();
      if (status.state == sk::SkillState::succeeded)
        goal.skill->setSucceeded(r, text);
      else if (status.state == sk::SkillState::cancelled)
        goal.skill->setCanceled(r, text);
      else
        goal.skill->setAborted(r, text);
    } else if (goal.move) {
      move_base_msgs::MoveBaseResult r;
      if (status.state == sk::SkillState::succeeded)
        goal.move->setSucceeded(r, text);
      else if (status.state == sk::SkillState::cancelled)
        goal.move->setCanceled(r, text);
      else
        goal.move->setAborted(r, text);
    }
  }

  void on_cancel(const std::string& goal_id) {
    for (auto it = goals.begin(); it != goals.end(); ++it) {
      const bool match = (it->skill && it->skill->getGoalID().id == goal_id) ||
                         (it->move && it->move->getGoalID().id == goal_id);
      if (!match) continue;
      (void)sim.cancel(it->id);
      finish(*it, sim.status(it->id));
      goals.erase(it);
      return;
    }
  }

  ::ros::NodeHandle nh;
  SimRobotOptions options;
  sim::Simulator sim;
  bool paused = true;
  std::vector<Query> queries;
  std::uint32_t faults_published = 0;
  std::uint32_t repairs_published = 0;
  std::list<Goal> goals;
  ::ros::Publisher perception, faults, repairs, clock;
  std::vector<std::unique_ptr<SkillServer>> skill_servers;
  std::unique_ptr<MoveServer> move_server;
  ::ros::WallTimer timer;
};

SimRobot::SimRobot(::ros::NodeHandle nh, const SimRobotOptions& options)
    : impl_(std::make_unique<Impl>(std::move(nh), options)) {}
SimRobot::~SimRobot() = default;

double SimRobot::now() const {
  return impl_->sim.now();
}

}  // namespace airet::ros
