#pragma once
// Registration of the built-in nodes of BehaviorTree.CPP 4.10 (controls, decorators, actions).
#include "airet/bt/factory.hpp"
#include "decorators/subtree_node.hpp"

namespace airet::bt {

void registerBuiltinNodes(BehaviorTreeFactory& factory);

// Number of children a built-in control requires (min, max); max 0 = unbounded.
bool builtinChildCount(const std::string& id, size_t& min_children, size_t& max_children);

}  // namespace airet::bt
