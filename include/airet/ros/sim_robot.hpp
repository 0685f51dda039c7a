#pragma once
// A simulated ROS robot: the retail simulator (sim room) behind the ROS interfaces the ROS robot
// backend drives (docs/ros.md, "The simulated ROS robot"), so that tree → RosBackend → action
// servers → simulator → perception topic → fault topic → knowledge update → next decision runs
// over real ROS transport.
//   actions   <skill_namespace>/{pick,place,push,move_to_reach} (airet_msgs/SkillAction),
//             <move_base_action> (move_base_msgs/MoveBaseAction: a location by frame or position)
//   topics    <perception_topic> (airet_msgs/Perception: what changed, every step),
//             <fault_topic> (std_msgs/String: the component fault detection reports),
//             <repair_topic> (std_msgs/String: a component back in service, e.g. a gripper
//             whose overheating shutdown ended: the simulator's "recovered" signal),
//             /clock (rosgraph_msgs/Clock: 1 s + the simulated time, for nodes with
//             /use_sim_time; ROS time 0 would mean "no time yet")
// Simulated time advances `step_s` per step, `rate` times faster than the wall clock. It stands
// at 0 until the first goal arrives when `start_paused` (a mission then starts at time 0, as in
// `airet run`). Everything runs on the thread that spins the node handle's queue. C++17.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <ros/node_handle.h>

namespace airet::ros {

struct SimRobotOptions {
  std::string world;  // world file (YAML, docs/world.md)
  std::string robot = "Tiago1";
  std::optional<std::uint64_t> seed;  // default: the world's
  double rate = 1.0;                  // simulated seconds per wall second
  double step_s = 0.05;               // simulated seconds per step
  bool start_paused = true;
  bool publish_clock = true;
  std::string skill_namespace = "/airet_robot";
  std::string move_base_action = "/move_base";
  std::string perception_topic = "/airet_robot/perception";
  std::string fault_topic = "/airet/faults";
  std::string repair_topic = "/airet/repairs";
};

// The options with the parameters found under `nh` (the node's private namespace) over
// `defaults`. Throws airet::Error (kind "parameter") for a value out of range.
SimRobotOptions read_sim_parameters(::ros::NodeHandle& nh, SimRobotOptions defaults);

class SimRobot {
 public:
  // Loads the world (throws airet::Error naming file and line) and starts the servers.
  SimRobot(::ros::NodeHandle nh, const SimRobotOptions& options);
  ~SimRobot();
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  double now() const;  // simulated seconds

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace airet::ros
