#pragma once
// A skills::RobotBackend over ROS 1: the Airet agent drives a ROS robot unchanged (docs/ros.md).
//   skills      one action client per skill name: move_base_msgs/MoveBaseAction for navigation,
//               airet_msgs/SkillAction for the rest (names and types configurable per robot)
//   perception  the latest airet_msgs/Observation per (predicate, subject, argument) on a topic
//   faults      std_msgs/String component names on the fault topic
//   time        the wall clock; wait() sleeps while the callbacks run on the backend's own thread
// C++17 (see core.hpp). One skill at a time per action client: a second one started while the
// first runs fails with cause busy.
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
  std::string perception_topic = "/airet_robot/perception";
  std::string frame_id = "map";
  // move targets by name: x, y (m), yaw (rad) in frame_id. A name not listed is sent as the pose
  // (0, 0, 0) in the frame of that name (a robot that keeps named goals as frames).
  std::map<std::string, std::array<double, 3>> locations;
  double server_wait_s = 5.0;  // how long start() waits for an action server to appear
};

// Options with the parameters under `nh` (e.g. ~robot) over `defaults`: skills/<name>/action,
// skills/<name>/type, skill_namespace, fault_topic, perception_topic, frame_id,
// locations/<name> ([x, y, yaw]), server_wait_s.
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
  double now() const override;
  void wait(double seconds) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace airet::ros
