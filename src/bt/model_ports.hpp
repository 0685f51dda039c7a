#pragma once
// The ports of a built-in node in the container BehaviorTree.CPP keeps them in.
#include <string>
#include <unordered_map>

#include "airet/bt/blackboard.hpp"

namespace airet::bt {

// BT.CPP's PortsList is a std::unordered_map<std::string, PortInfo>, and its
// writeTreeNodesModelXML lists a model's ports in that map's iteration order (addNodeModelToXML
// in its src/xml_parsing.cpp), which Groot2 shows. On one standard library that order depends only
// on the names and on how the map was filled: from one braced list, or by insert() one at a time.
// The built-ins' providedPorts() return this type, filled exactly as BT.CPP 4.10's providedPorts()
// fill theirs (same names, same order, same way), and registration records its iteration order in
// TreeNodeManifest::port_order: the model then lists the ports as BT.CPP built with this libstdc++
// does.
using ModelPorts = std::unordered_map<std::string, PortInfo>;

}  // namespace airet::bt
