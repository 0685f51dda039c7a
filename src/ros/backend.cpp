// The ROS robot backend: skills as action goals, perception and faults from topics, wall clock.
#include "airet/ros/backend.hpp"

#include "airet/error.hpp"
#include "parameters.hpp"

#include <actionlib/client/simple_action_client.h>
#include <airet_msgs/Perception.h>
#include <airet_msgs/SkillAction.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

namespace airet::ros {

namespace {

using SkillClient = actionlib::SimpleActionClient<airet_msgs::SkillAction>;
using MoveClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;
using GoalState = actionlib::SimpleClientGoalState;
constexpr const char* kMoveBase = "move_base_msgs/MoveBaseAction";
constexpr const char* kSkill = "airet_msgs/SkillAction";

// The causes as static strings (SkillStatus::cause is a view of static storage).
std::string_view known_cause(const std::string& text, std::set<std::string>& others) {
  namespace c = skills::cause;
  for (std::string_view k :
       {c::cancelled, c::invalid_request, c::busy, c::arm_does_not_move, c::base_does_not_move,
        c::gripper_failed, c::gripper_overheated, c::not_reachable, c::hand_not_free,
        c::not_holding, c::object_not_graspable, c::object_tipped, c::grip_failed,
        c::object_dropped, c::object_broken, c::target_occupied, c::does_not_fit,
        c::nothing_to_push, c::no_room_to_push})
    if (k == text) return k;
  return *others.insert(text).first;  // a backend-specific code, kept for the backend's life
}

}  // namespace

BackendOptions backend_options_from(XmlRpc::XmlRpcValue& tree, const std::string& where,
                                    BackendOptions o) {
  using XmlRpc::XmlRpcValue;
  if (tree.getType() != XmlRpcValue::TypeStruct) return o;
  const auto get = [&](const char* name, auto& value) {
    (void)take(tree, name, where + "/" + name, value);
  };
  get("skill_namespace", o.skill_namespace);
  get("fault_topic", o.fault_topic);
  get("repair_topic", o.repair_topic);
  get("perception_topic", o.perception_topic);
  get("frame_id", o.frame_id);
  get("server_wait_s", o.server_wait_s);
  get("sync_timeout_s", o.sync_timeout_s);
  if (tree.hasMember("skills") && tree["skills"].getType() == XmlRpcValue::TypeStruct)
    for (auto& [name, v] : tree["skills"]) {
      const std::string at = where + "/skills/" + name;
      SkillBinding b = o.skills.count(name) ? o.skills[name] : SkillBinding{};
      (void)take(v, "action", at + "/action", b.action);
      (void)take(v, "type", at + "/type", b.type);
      if (b.type != kMoveBase && b.type != kSkill)
        throw airet::Error(at + "/type: '" + b.type + "' is not " + kMoveBase + " or " + kSkill,
                           "parameter");
      o.skills[name] = b;
    }
  if (tree.hasMember("locations") && tree["locations"].getType() == XmlRpcValue::TypeStruct)
    for (auto& [name, v] : tree["locations"]) {
      const std::string at = where + "/locations/" + name;
      if (v.getType() != XmlRpcValue::TypeArray || v.size() != 3)
        throw airet::Error(at + ": expected [x, y, yaw]", "parameter");
      std::array<double, 3> pose{};
      for (int i = 0; i < 3; ++i) {
        if (v[i].getType() == XmlRpcValue::TypeInt)
          pose[static_cast<std::size_t>(i)] = static_cast<int>(v[i]);
        else if (v[i].getType() == XmlRpcValue::TypeDouble)
          pose[static_cast<std::size_t>(i)] = static_cast<double>(v[i]);
        else
          throw airet::Error(at + ": expected [x, y, yaw] numbers", "parameter");
      }
      o.locations[name] = pose;
    }
  return o;
}

BackendOptions read_backend_parameters(::ros::NodeHandle& nh, BackendOptions o) {
  auto tree = parameter_tree(nh);  // one call to the parameter server
  return backend_options_from(tree, nh.getNamespace(), std::move(o));
}

struct RosBackend::Impl {
  struct Running {
    std::string client;  // key into the client maps; empty: idle (the backend's own)
    bool move = false;
    skills::SkillStatus status;
    // The goal ended (done callback); its result's stamp (0: none) and when it was seen (wall).
    bool ended = false;
    double result_stamp = 0;
    std::chrono::steady_clock::time_point ended_seen;
  };

  explicit Impl(BackendOptions o) : options(std::move(o)) {
    nh.setCallbackQueue(&queue);
    faults = nh.subscribe<std_msgs::String>(
        options.fault_topic, 100, [this](const std_msgs::String::ConstPtr& m) {
          std::lock_guard lock(mutex);
          fault_signals.push_back({m->data, airet::FaultKind::failed, 1.0, now()});
          ++faults_received;
          wake_locked();
        });
    repairs = nh.subscribe<std_msgs::String>(
        options.repair_topic, 100, [this](const std_msgs::String::ConstPtr& m) {
          std::lock_guard lock(mutex);
          fault_signals.push_back({m->data, airet::FaultKind::recovered, 1.0, now()});
          ++repairs_received;
          wake_locked();
        });
    perception = nh.subscribe<airet_msgs::Perception>(
        options.perception_topic, 100, [this](const airet_msgs::Perception::ConstPtr& m) {
          std::lock_guard lock(mutex);
          for (const auto& seen : m->observations)
            observations[seen.predicate + '\n' + seen.subject + '\n' + seen.argument] = {
                seen.value != 0, seen.confidence};
          perception_stamp = std::max(perception_stamp, m->stamp.toSec());
          faults_counted = std::max(faults_counted, m->faults_published);
          repairs_counted = std::max(repairs_counted, m->repairs_published);
          if (held > 0) wake_locked();
        });
    spinner = std::make_unique<::ros::AsyncSpinner>(1, &queue);
    spinner->start();
    epoch = ros_time();
  }

  static double ros_time() { return ::ros::Time::now().toSec(); }
  double now() const { return ros_time() - epoch; }

  void wake_locked() {
    woken = true;
    wake.notify_all();
  }

  // Has perception caught up with a result stamped `stamp` (robot time)? Under `mutex`.
  bool caught_up(double stamp) const {
    return perception_stamp >= stamp && faults_received >= faults_counted &&
           repairs_received >= repairs_counted;
  }

  SkillBinding binding(const std::string& skill) const {
    if (const auto it = options.skills.find(skill); it != options.skills.end()) return it->second;
    if (skill == "move" || skill == "move_base") return {"/move_base", kMoveBase};
    return {options.skill_namespace + "/" + skill, kSkill};
  }

  // Waits for the server; false when it does not appear in time.
  template <typename Client>
  Client* client(std::map<std::string, std::unique_ptr<Client>>& clients, const std::string& name) {
    auto& c = clients[name];
    if (!c) c = std::make_unique<Client>(nh, name, false);
    return c->waitForServer(::ros::Duration(options.server_wait_s)) ? c.get() : nullptr;
  }

  // The done callback of skill `id`: runs on the spinner thread.
  void on_done(skills::SkillId id, double stamp) {
    std::lock_guard lock(mutex);
    done[id] = stamp;
    wake_locked();
  }

  move_base_msgs::MoveBaseGoal move_goal(const skills::SkillRequest& request) const {
    move_base_msgs::MoveBaseGoal goal;
    std::string where;
    for (const char* key : {"location", "place", "target", "to"})
      if (const auto v = request.parameter(key)) {
        where = std::string(*v);
        break;
      }
    goal.target_pose.header.stamp = ::ros::Time::now();
    if (const auto it = options.locations.find(where); it != options.locations.end()) {
      goal.target_pose.header.frame_id = options.frame_id;
      goal.target_pose.pose.position.x = it->second[0];
      goal.target_pose.pose.position.y = it->second[1];
      goal.target_pose.pose.orientation.z = std::sin(it->second[2] / 2);
      goal.target_pose.pose.orientation.w = std::cos(it->second[2] / 2);
    } else {
      goal.target_pose.header.frame_id = where;
      goal.target_pose.pose.orientation.w = 1.0;
    }
    return goal;
  }

  BackendOptions options;
  std::atomic<double> epoch{0};
  ::ros::NodeHandle nh;
  ::ros::CallbackQueue queue;
  std::unique_ptr<::ros::AsyncSpinner> spinner;
  ::ros::Subscriber faults, repairs, perception;
  std::map<std::string, std::unique_ptr<SkillClient>> skill_clients;
  std::map<std::string, std::unique_ptr<MoveClient>> move_clients;
  std::map<std::string, skills::SkillId> busy;  // client → the skill it runs
  mutable std::map<skills::SkillId, Running> running;
  mutable std::set<std::string> other_causes;
  skills::SkillId next_id = 1;
  mutable std::mutex mutex;  // guards what the callbacks write (below)
  std::condition_variable wake;
  bool woken = false;
  std::vector<skills::FaultSignal> fault_signals;
  std::map<std::string, skills::Observation> observations;
  std::map<skills::SkillId, double> done;  // skills whose goal ended → the result's stamp
  double perception_stamp = -1;            // the latest Perception message's stamp
  std::uint32_t faults_counted = 0;        // faults_published in the latest Perception
  std::uint32_t faults_received = 0;       // messages received on the fault topic
  std::uint32_t repairs_counted = 0;       // repairs_published in the latest Perception
  std::uint32_t repairs_received = 0;      // messages received on the repair topic
  mutable int held = 0;                    // ended skills waiting for perception
};

RosBackend::RosBackend(BackendOptions options)
    : impl_(std::make_unique<Impl>(std::move(options))) {}
RosBackend::~RosBackend() {
  impl_->spinner->stop();
}

skills::SkillId RosBackend::start(const skills::SkillRequest& request) {
  auto& im = *impl_;
  const auto id = im.next_id++;
  Impl::Running r;
  r.status.started_at = im.now();
  const auto fail = [&](std::string_view cause) {
    r.status.state = skills::SkillState::failed;
    r.status.cause = cause;
    r.status.finishes_at = r.status.started_at;
    im.running[id] = r;
    return id;
  };
  if (request.skill == "idle") {  // waiting is the backend's own skill
    double duration = 1.0;
    if (const auto d = request.parameter("duration")) {
      try {
        duration = std::stod(std::string(*d));
      } catch (const std::exception&) {
        return fail(skills::cause::invalid_request);
      }
    }
    r.status.finishes_at = r.status.started_at + std::max(0.0, duration);
    im.running[id] = r;
    return id;
  }
  const auto b = im.binding(request.skill);
  r.client = b.action;
  r.move = b.type == kMoveBase;
  if (const auto it = im.busy.find(b.action);
      it != im.busy.end() && !skills::is_terminal(status(it->second).state))
    return fail(skills::cause::busy);
  if (r.move) {
    auto* c = im.client(im.move_clients, b.action);
    if (!c) return fail(skills::cause::invalid_request);
    c->sendGoal(im.move_goal(request),
                [&im, id](const GoalState&, const move_base_msgs::MoveBaseResultConstPtr&) {
                  im.on_done(id, 0.0);  // move_base's result has no stamp
                });
  } else {
    auto* c = im.client(im.skill_clients, b.action);
    if (!c) return fail(skills::cause::invalid_request);
    airet_msgs::SkillGoal goal;
    goal.skill = request.skill;
    for (const auto& [k, v] : request.parameters) {
      goal.keys.push_back(k);
      goal.values.push_back(v);
    }
    c->sendGoal(goal, [&im, id](const GoalState&, const airet_msgs::SkillResultConstPtr& result) {
      im.on_done(id, result ? result->stamp.toSec() : 0.0);
    });
  }
  im.running[id] = r;
  im.busy[b.action] = id;
  return id;
}

skills::SkillStatus RosBackend::status(skills::SkillId id) const {
  auto& im = *impl_;
  auto& r = im.running.at(id);
  if (skills::is_terminal(r.status.state)) return r.status;
  if (r.client.empty()) {  // idle
    if (im.now() >= r.status.finishes_at) r.status.state = skills::SkillState::succeeded;
    return r.status;
  }
  if (im.busy.at(r.client) != id) return r.status;  // superseded: cannot happen (busy check)
  {
    std::lock_guard lock(im.mutex);
    const auto d = im.done.find(id);
    if (d == im.done.end()) return r.status;  // the goal still runs
    if (!r.ended) {
      r.ended = true;
      r.result_stamp = d->second;
      r.ended_seen = std::chrono::steady_clock::now();
      ++im.held;
    }
    const bool timed_out = std::chrono::steady_clock::now() - r.ended_seen >
                           std::chrono::duration<double>(im.options.sync_timeout_s);
    if (r.result_stamp > 0 && !im.caught_up(r.result_stamp) && !timed_out) return r.status;
    im.done.erase(d);
    --im.held;
  }
  const GoalState state =
      r.move ? im.move_clients.at(r.client)->getState() : im.skill_clients.at(r.client)->getState();
  switch (state.state_) {
    case GoalState::SUCCEEDED:
      r.status.state = skills::SkillState::succeeded;
      break;
    case GoalState::PREEMPTED:
    case GoalState::RECALLED:
      r.status.state = skills::SkillState::cancelled;
      r.status.cause = skills::cause::cancelled;
      break;
    default: {  // ABORTED, REJECTED, LOST (PENDING and ACTIVE cannot follow the done callback)
      r.status.state = skills::SkillState::failed;
      std::string cause = r.move ? "base_does_not_move" : "";
      if (!r.move)
        if (const auto result = im.skill_clients.at(r.client)->getResult()) cause = result->cause;
      r.status.cause = known_cause(cause.empty() ? "invalid_request" : cause, im.other_causes);
    }
  }
  r.status.finishes_at = im.now();
  return r.status;
}

bool RosBackend::cancel(skills::SkillId id) {
  auto& im = *impl_;
  if (skills::is_terminal(status(id).state)) return false;
  auto& r = im.running.at(id);
  if (r.client.empty()) {
  } else if (r.move) {
    im.move_clients.at(r.client)->cancelGoal();
  } else {
    im.skill_clients.at(r.client)->cancelGoal();
  }
  {
    std::lock_guard lock(im.mutex);
    if (r.ended) --im.held;
    im.done.erase(id);
  }
  r.status.state = skills::SkillState::cancelled;
  r.status.cause = skills::cause::cancelled;
  r.status.finishes_at = im.now();
  return true;
}

skills::Observation RosBackend::observe(const skills::PerceptionQuery& q) {
  std::lock_guard lock(impl_->mutex);
  const auto key = std::string(skills::to_string(q.predicate)) + '\n' + std::string(q.subject) +
                   '\n' + std::string(q.argument);
  const auto it = impl_->observations.find(key);
  return it == impl_->observations.end() ? skills::Observation{false, 0.5} : it->second;
}

std::vector<skills::FaultSignal> RosBackend::poll_fault_signals() {
  std::lock_guard lock(impl_->mutex);
  return std::exchange(impl_->fault_signals, {});
}

double RosBackend::now() const {
  return impl_->now();
}

void RosBackend::wait(double seconds) {
  if (seconds > 0) wait_until(now() + seconds);
}

void RosBackend::wait_until(double time) {
  auto& im = *impl_;
  std::unique_lock lock(im.mutex);
  im.woken = false;
  // Polls ROS time (it may be /clock's) every 2 ms of wall time; a skill ending, a fault report
  // or (while an ended skill waits for it) perception wakes it earlier.
  while (!im.woken && im.now() < time && ::ros::ok())
    im.wake.wait_for(lock, std::chrono::milliseconds(2));
}

std::optional<double> RosBackend::next_skill_end() const {
  std::optional<double> next;
  for (const auto& [id, r] : impl_->running)
    if (r.client.empty() && !skills::is_terminal(r.status.state) &&
        r.status.finishes_at > impl_->now() && (!next || r.status.finishes_at < *next))
      next = r.status.finishes_at;
  return next;
}

void RosBackend::reset_clock() {
  impl_->epoch = Impl::ros_time();
}

}  // namespace airet::ros
