#pragma once
// Registration of the built-in nodes of BehaviorTree.CPP 4.10 (controls, decorators, actions).
#include "airet/bt/factory.hpp"

namespace airet::bt {

void registerBuiltinNodes(BehaviorTreeFactory& factory);

// The SubTree node: a decorator-like placeholder whose child is the subtree's root.
class SubTreeNode : public DecoratorNode {
 public:
  SubTreeNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {}
  NodeType type() const override { return NodeType::SUBTREE; }
  const std::string& subtreeID() const { return subtree_ID_; }
  void setSubtreeID(std::string id) { subtree_ID_ = std::move(id); }

 protected:
  NodeStatus tick() override;

 private:
  std::string subtree_ID_;
};

// Number of children a built-in control requires (min, max); max 0 = unbounded.
bool builtinChildCount(const std::string& id, size_t& min_children, size_t& max_children);

}  // namespace airet::bt
