#pragma once
// The airet_ros node: one knowledge base and one reasoner served over ROS 1 (docs/ros.md).
//   services  ~reason ~report_fault ~report_repair ~get_knowledge ~set_knowledge (airet_msgs)
//   topic in  ~faults (std_msgs/String: a component name, as fault detection publishes it)
//   topics out ~decisions (airet_msgs/Decision), ~knowledge_changes (airet_msgs/KnowledgeChange)
// Every knowledge update is journalled, so a restarted node starts where the last one stopped.
// Callbacks run on the thread that spins the node handle's queue. C++17 (see core.hpp).
#include <memory>
#include <string>

#include <ros/node_handle.h>

#include "airet/ros/core.hpp"

namespace airet::ros {

struct NodeOptions {
  CoreOptions core;
  std::string fault_topic = "faults";
  std::string decision_topic = "decisions";
  std::string knowledge_topic = "knowledge_changes";
  int queue_size = 10;
};

// The options with every parameter found in the node's private namespace put over `defaults`;
// writes the values in force back, so that `rosparam get /airet` shows them. Throws airet::Error
// (kind "parameter") naming a parameter of the wrong type or out of range.
NodeOptions read_parameters(::ros::NodeHandle& private_nh, NodeOptions defaults);

class AiretNode {
 public:
  // Loads the knowledge and advertises everything on `private_nh` ("~"). Throws airet::Error
  // for knowledge that does not load (naming file and line).
  AiretNode(::ros::NodeHandle private_nh, const NodeOptions& options);
  ~AiretNode();
  AiretNode(const AiretNode&) = delete;
  AiretNode& operator=(const AiretNode&) = delete;

  Core& core();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace airet::ros
