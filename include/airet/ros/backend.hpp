#pragma once
// A skills::RobotBackend over ROS 1: the Airet agent drives a ROS robot unchanged (docs/ros.md).
//   skills      one action client per skill name: move_base_msgs/MoveBaseAction for navigation,
//               airet_msgs/SkillAction for the rest (names and types configurable per robot);
//               "idle" is the backend's own (it waits)
//   perception  the latest airet_msgs/Observation per (predicate, subject, argument), from the
//               airet_msgs/Perception messages on a topic
//   faults      std_msgs/String component names on the fault topic (signal "failed") and on
//               the repair topic (signal "recovered": repaired, or back after a shutdown)
//   time        ROS time (the wall clock, or /clock when /use_sim_time is set); wait() sleeps
//               while the callbacks run on the backend's own thread, and returns early when a
//               skill ends or a fault arrives
// A skill that ended is reported as ended only once perception has caught up with its end (a
// Perception message stamped at or after the result's stamp, and every fault report that message
// counts received), or after sync_timeout_s without one: so the agent never decides on
// perception or fault (and repair) reports older than the outcome it reacts to (docs/ros.md).
// C++17 (see core.hpp). One skill at a time per action client: a second one started while the
// first runs fails with cause busy. Not thread-safe: one thread (the agent's) calls it.
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "airet/skills/backend.hpp"

namespace airet::ros {

struct SkillBinding {
  std::string action;  // action server name, e.g. /move_base
  std::string type;    // "move_base_msgs/MoveBaseAction" | "airet_msgs/SkillAction"
};

struct BackendOptions {
  // By skill name. A skill not listed uses <skill_namespace>/<skill> with airet_msgs/SkillAction;
  // "move" defaults to /move_base with move_base_msgs/MoveBaseAction.
  std::map<std::string, SkillBinding> skills;
  std::string skill_namespace = "/airet_robot";
  std::string fault_topic = "/airet/faults";
  std::string repair_topic = "/airet/repairs";
  std::string perception_topic = "/airet_robot/perception";
  std::string frame_id = "map";
  // move targets by name: x, y (m), yaw (rad) in frame_id. A name not listed is sent as the pose
  // (0, 0, 0) in the frame of that name (a robot that keeps named goals as frames).
  std::map<std::string, std::array<double, 3>> locations;
  double server_wait_s = 5.0;   // how long start() waits for an action server to appear
  double sync_timeout_s = 1.0;  // wall seconds an ended skill waits for perception to catch up
};

// Options with the parameters under `nh` (e.g. ~robot) over `defaults`: skills/<name>/action,
// skills/<name>/type, skill_namespace, fault_topic, repair_topic, perception_topic, frame_id,
// locations/<name> ([x, y, yaw]), server_wait_s, sync_timeout_s.
BackendOptions read_backend_parameters(::ros::NodeHandle& nh, BackendOptions defaults);

class RosBackend : public skills::RobotBackend {
 public:
  explicit RosBackend(BackendOptions options);
  ~RosBackend() override;
  RosBackend(const RosBackend&) = delete;
  RosBackend& operator=(const RosBackend&) = delete;

  skills::SkillId start(const skills::SkillRequest& request) override;
  skills::SkillStatus status(skills::SkillId id) const override;
  bool cancel(skills::SkillId id) override;
  // Unseen observations are {false, 0.5}: no information either way.
  skills::Observation observe(const skills::PerceptionQuery& query) override;
  std::vector<skills::FaultSignal> poll_fault_signals() override;
  double now() const override;  // seconds since construction or reset_clock()
  void wait(double seconds) override;
  void wait_until(double time) override;
  std::optional<double> next_skill_end() const override;  // the idle skill's end, if one runs

  // Time 0 is now (a mission starts at time 0, as the agent's time budget expects).
  void reset_clock();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace airet::ros
