#pragma once
// SubTree: a decorator-like placeholder whose child is the root of the instantiated subtree.
#include <string>

#include "airet/bt/node.hpp"

namespace airet::bt {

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

}  // namespace airet::bt
