// The node's parameters (private namespace), their defaults and checks. docs/ros.md lists them.
#include <string>
#include <vector>

#include "airet/ros/node.hpp"

namespace airet::ros {

namespace {

// Takes the parameter when it is set, else publishes the default.
template <typename T>
void read(::ros::NodeHandle& nh, const std::string& name, T& value) {
  if (!nh.hasParam(name)) {
    nh.setParam(name, value);
    return;
  }
  if (!nh.getParam(name, value))
    throw airet::Error(nh.resolveName(name) + ": wrong type", "parameter");
}

void require_in_unit_interval(::ros::NodeHandle& nh, const std::string& name, double value,
                              bool zero_allowed) {
  if (!(value <= 1.0) || (zero_allowed ? !(value >= 0.0) : !(value > 0.0)))
    throw airet::Error(nh.resolveName(name) + ": " + std::to_string(value) + " is not in " +
                           (zero_allowed ? "[0, 1]" : "(0, 1]"),
                       "parameter");
}

}  // namespace

NodeOptions read_parameters(::ros::NodeHandle& nh, NodeOptions o) {
  if (o.core.kb.empty()) (void)nh.getParam("kb", o.core.kb);
  nh.setParam("kb", o.core.kb);
  if (nh.hasParam("journal")) read(nh, "journal", o.core.journal);
  const auto journal = update_journal(o.core);
  nh.setParam("journal", journal.empty() ? std::string("none") : journal);

  read(nh, "infeasible_prior", o.core.infeasible_prior);
  read(nh, "idle_prior", o.core.idle_prior);
  read(nh, "default_failed_prior", o.core.default_failed_prior);
  read(nh, "learning", o.core.learning);
  read(nh, "learning_strength", o.core.learning_strength);
  read(nh, "fault_topic", o.fault_topic);
  read(nh, "decision_topic", o.decision_topic);
  read(nh, "knowledge_topic", o.knowledge_topic);
  read(nh, "queue_size", o.queue_size);
  read(nh, "tick_period_s", o.tick_period_s);
  ::ros::NodeHandle robot_nh(nh, "robot");
  o.robot = read_backend_parameters(robot_nh, o.robot);
  require_in_unit_interval(nh, "infeasible_prior", o.core.infeasible_prior, false);
  require_in_unit_interval(nh, "idle_prior", o.core.idle_prior, false);
  require_in_unit_interval(nh, "default_failed_prior", o.core.default_failed_prior, true);
  if (!(o.core.learning_strength > 0))
    throw airet::Error(nh.resolveName("learning_strength") + ": must be > 0", "parameter");
  if (!(o.tick_period_s > 0))
    throw airet::Error(nh.resolveName("tick_period_s") + ": must be > 0", "parameter");
  if (o.queue_size < 1)
    throw airet::Error(nh.resolveName("queue_size") + ": must be >= 1", "parameter");
  return o;
}

}  // namespace airet::ros
