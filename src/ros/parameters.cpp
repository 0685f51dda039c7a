// The node's parameters (private namespace), their defaults and checks. docs/ros.md lists them.
// Read with one call to the parameter server and written back with one (each call is an XML-RPC
// round trip to the master: a parameter at a time cost tens of milliseconds of start-up).
#include <string>
#include <vector>

#include <ros/ros.h>

#include "airet/ros/node.hpp"
#include "parameters.hpp"

namespace airet::ros {

namespace {

using XmlRpc::XmlRpcValue;

[[noreturn]] void wrong_type(const std::string& where) {
  throw airet::Error(where + ": wrong type", "parameter");
}

}  // namespace

XmlRpcValue parameter_tree(::ros::NodeHandle& nh) {
  XmlRpcValue all;
  if (!nh.getParam(nh.getNamespace(), all) || all.getType() != XmlRpcValue::TypeStruct)
    return XmlRpcValue();  // becomes a struct when written to
  return all;
}

bool take(XmlRpcValue& tree, const std::string& name, const std::string& where,
          std::string& value) {
  if (tree.getType() != XmlRpcValue::TypeStruct || !tree.hasMember(name)) return false;
  auto& v = tree[name];
  if (v.getType() != XmlRpcValue::TypeString) wrong_type(where);
  value = static_cast<std::string>(v);
  return true;
}

bool take(XmlRpcValue& tree, const std::string& name, const std::string& where, double& value) {
  if (tree.getType() != XmlRpcValue::TypeStruct || !tree.hasMember(name)) return false;
  auto& v = tree[name];
  if (v.getType() == XmlRpcValue::TypeInt)
    value = static_cast<int>(v);
  else if (v.getType() == XmlRpcValue::TypeDouble)
    value = static_cast<double>(v);
  else
    wrong_type(where);
  return true;
}

bool take(XmlRpcValue& tree, const std::string& name, const std::string& where, int& value) {
  if (tree.getType() != XmlRpcValue::TypeStruct || !tree.hasMember(name)) return false;
  auto& v = tree[name];
  if (v.getType() != XmlRpcValue::TypeInt) wrong_type(where);
  value = static_cast<int>(v);
  return true;
}

bool take(XmlRpcValue& tree, const std::string& name, const std::string& where, bool& value) {
  if (tree.getType() != XmlRpcValue::TypeStruct || !tree.hasMember(name)) return false;
  auto& v = tree[name];
  if (v.getType() != XmlRpcValue::TypeBoolean) wrong_type(where);
  value = static_cast<bool>(v);
  return true;
}

bool take(XmlRpcValue& tree, const std::string& name, const std::string& where,
          std::vector<std::string>& value) {
  if (tree.getType() != XmlRpcValue::TypeStruct || !tree.hasMember(name)) return false;
  auto& v = tree[name];
  if (v.getType() != XmlRpcValue::TypeArray) wrong_type(where);
  std::vector<std::string> out;
  for (int i = 0; i < v.size(); ++i) {
    if (v[i].getType() != XmlRpcValue::TypeString) wrong_type(where);
    out.push_back(static_cast<std::string>(v[i]));
  }
  value = std::move(out);
  return true;
}

namespace {

XmlRpcValue to_xmlrpc(const std::vector<std::string>& v) {
  XmlRpcValue out;
  out.setSize(static_cast<int>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out[static_cast<int>(i)] = v[i];
  return out;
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
  auto tree = parameter_tree(nh);
  const auto get = [&](const char* name, auto& value) {
    (void)take(tree, name, nh.resolveName(name), value);
  };
  if (o.core.kb.empty()) get("kb", o.core.kb);
  get("journal", o.core.journal);
  get("infeasible_prior", o.core.infeasible_prior);
  get("idle_prior", o.core.idle_prior);
  get("default_failed_prior", o.core.default_failed_prior);
  get("learning", o.core.learning);
  get("learning_strength", o.core.learning_strength);
  get("fault_topic", o.fault_topic);
  get("repair_topic", o.repair_topic);
  get("decision_topic", o.decision_topic);
  get("knowledge_topic", o.knowledge_topic);
  get("queue_size", o.queue_size);
  get("tick_period_s", o.tick_period_s);
  get("reason_queue", o.reason_queue);
  get("trace", o.trace);
  get("time_slice_us", o.time_slice_us);
  if (tree.getType() == XmlRpcValue::TypeStruct && tree.hasMember("robot"))
    o.robot = backend_options_from(tree["robot"], nh.resolveName("robot"), o.robot);
  require_in_unit_interval(nh, "infeasible_prior", o.core.infeasible_prior, false);
  require_in_unit_interval(nh, "idle_prior", o.core.idle_prior, false);
  require_in_unit_interval(nh, "default_failed_prior", o.core.default_failed_prior, true);
  if (!(o.core.learning_strength > 0))
    throw airet::Error(nh.resolveName("learning_strength") + ": must be > 0", "parameter");
  if (o.queue_size < 1)
    throw airet::Error(nh.resolveName("queue_size") + ": must be >= 1", "parameter");
  if (!(o.tick_period_s > 0))
    throw airet::Error(nh.resolveName("tick_period_s") + ": must be > 0", "parameter");
  if (!(o.time_slice_us >= 0))
    throw airet::Error(nh.resolveName("time_slice_us") + ": must be >= 0", "parameter");
  if (o.reason_queue != "inline" && o.reason_queue != "thread" && o.reason_queue != "global")
    throw airet::Error(nh.resolveName("reason_queue") + ": '" + o.reason_queue +
                           "' is not inline, thread or global",
                       "parameter");

  // The values in force, written back in one call (the ~robot/... tree as it was given).
  const auto journal = update_journal(o.core);
  tree["kb"] = to_xmlrpc(o.core.kb);
  tree["journal"] = journal.empty() ? std::string("none") : journal;
  tree["infeasible_prior"] = o.core.infeasible_prior;
  tree["idle_prior"] = o.core.idle_prior;
  tree["default_failed_prior"] = o.core.default_failed_prior;
  tree["learning"] = o.core.learning;
  tree["learning_strength"] = o.core.learning_strength;
  tree["fault_topic"] = o.fault_topic;
  tree["repair_topic"] = o.repair_topic;
  tree["decision_topic"] = o.decision_topic;
  tree["knowledge_topic"] = o.knowledge_topic;
  tree["queue_size"] = o.queue_size;
  tree["tick_period_s"] = o.tick_period_s;
  tree["reason_queue"] = o.reason_queue;
  tree["time_slice_us"] = o.time_slice_us;
  nh.setParam(nh.getNamespace(), tree);
  return o;
}

}  // namespace airet::ros
