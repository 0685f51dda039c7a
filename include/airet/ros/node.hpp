#pragma once
// The airet_ros node: one knowledge base and one reasoner served over ROS 1 (docs/ros.md).
//   services  ~reason ~report_fault ~report_repair ~get_knowledge ~set_knowledge (airet_msgs)
//   topic in  ~faults (std_msgs/String: a component name, as fault detection publishes it),
//             ~repairs (std_msgs/String: a component repaired or recovered: healthy again)
//   topics out ~decisions (airet_msgs/Decision), ~knowledge_changes (airet_msgs/KnowledgeChange)
//   action    ~run_mission (airet_msgs/RunMissionAction): a tree run by the Airet agent with this
//             node's reasoner on the ROS robot backend (parameters ~robot/..., backend.hpp)
// Every knowledge update is journalled, so a restarted node starts where the last one stopped.
// Callbacks run on the thread that spins the node handle's queue, except ~reason's (reason_queue
// below). C++17 (see core.hpp).
#include <memory>
#include <string>

#include <ros/node_handle.h>

#include "airet/ros/backend.hpp"
#include "airet/ros/core.hpp"

namespace airet::ros {

struct NodeOptions {
  CoreOptions core;
  std::string fault_topic = "faults";
  std::string repair_topic = "repairs";
  std::string decision_topic = "decisions";
  std::string knowledge_topic = "knowledge_changes";
  int queue_size = 10;
  BackendOptions robot;        // the robot missions drive (parameters ~robot/...)
  double tick_period_s = 0.5;  // of a mission when no skill ends sooner
  // Where ~reason's calls run: "inline" (on roscpp's thread that read the request, when the core
  // is free; else on the node's reason thread), "thread" (the reason thread), "global" (the
  // spinner, with every other callback).
  std::string reason_queue = "inline";
  std::string trace;  // file: each Reason call's callback entry and exit (ns), written at exit
  // The time slice the node's threads ask the kernel for (time_slice.hpp; Linux >= 6.12), so
  // that a request wakes the node at once on a busy machine; 0: the kernel's default.
  double time_slice_us = 100;
};

// The options with every parameter found in the node's private namespace put over `defaults`;
// writes the values in force back, so that `rosparam get /airet` shows them (the ~robot/...
// backend parameters are read, not written back). Throws airet::Error (kind "parameter") naming
// a parameter of the wrong type or out of range.
NodeOptions read_parameters(::ros::NodeHandle& private_nh, NodeOptions defaults);

class AiretNode {
 public:
  // Loads the knowledge and advertises everything on `private_nh` ("~"). Throws airet::Error
  // for knowledge that does not load (naming file and line).
  AiretNode(::ros::NodeHandle private_nh, const NodeOptions& options,
            std::shared_ptr<Preloaded> preloaded = nullptr);
  ~AiretNode();
  AiretNode(const AiretNode&) = delete;
  AiretNode& operator=(const AiretNode&) = delete;

  Core& core();
  // Milliseconds the constructor spent loading the knowledge (and building the reasoner), and
  // advertising the services, topics and the action.
  double load_ms() const;
  double advertise_ms() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace airet::ros
