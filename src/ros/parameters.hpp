#pragma once
// Reading parameters from one tree fetched in a single call (parameters.cpp).
#include <string>
#include <vector>

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "airet/ros/backend.hpp"

namespace airet::ros {

// Every parameter under the node handle's namespace, in one call; an empty value when none.
XmlRpc::XmlRpcValue parameter_tree(::ros::NodeHandle& nh);

// Sets `value` from tree[name] when present (true); throws airet::Error (kind "parameter")
// naming `where` when it has the wrong type.
bool take(XmlRpc::XmlRpcValue& tree, const std::string& name, const std::string& where,
          std::string& value);
bool take(XmlRpc::XmlRpcValue& tree, const std::string& name, const std::string& where,
          double& value);
bool take(XmlRpc::XmlRpcValue& tree, const std::string& name, const std::string& where, int& value);
bool take(XmlRpc::XmlRpcValue& tree, const std::string& name, const std::string& where,
          bool& value);
bool take(XmlRpc::XmlRpcValue& tree, const std::string& name, const std::string& where,
          std::vector<std::string>& value);

// The backend options in `tree` (the ~robot/... parameters, `where` their resolved name) over
// `defaults`.
BackendOptions backend_options_from(XmlRpc::XmlRpcValue& tree, const std::string& where,
                                    BackendOptions defaults);

}  // namespace airet::ros
