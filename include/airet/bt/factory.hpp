#pragma once
// BehaviorTreeFactory: registers node types (built-ins included), reads BehaviorTree.CPP v4 XML
// and instantiates trees. Tree: the instantiated nodes, their blackboards and the tick loop.
//
//   airet::bt::BehaviorTreeFactory factory;
//   factory.registerNodeType<MoveBase>("MoveBase");          // class with providedPorts()
//   factory.registerSimpleCondition("BatteryOK", [](TreeNode&) { return NodeStatus::SUCCESS; });
//   auto tree = factory.createTreeFromFile("mission.xml");
//   while (tree.tickOnce() == NodeStatus::RUNNING) tree.sleep(std::chrono::milliseconds(10));
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "airet/bt/node.hpp"

namespace airet::bt {

using NodeBuilder =
    std::function<std::unique_ptr<TreeNode>(const std::string& name, const NodeConfig& config)>;

class Tree {
 public:
  struct Subtree {
    std::vector<TreeNode*> nodes;  // creation (depth-first) order, nodes[0] is its root
    Blackboard::Ptr blackboard;
    std::string instance_name;  // "" for the main tree, else the SubTree's path
    std::string tree_ID;
  };

  Tree() = default;
  Tree(Tree&&) = default;
  Tree& operator=(Tree&&) = default;
  ~Tree();

  // Ticks the root once, and again at once while a node asked to be woken up (BT.CPP tickOnce).
  NodeStatus tickOnce();
  // Ticks the root exactly once.
  NodeStatus tickExactlyOnce();
  // Ticks until the root is not RUNNING, sleeping `period` (or until woken up) between ticks.
  NodeStatus tickWhileRunning(std::chrono::milliseconds period = std::chrono::milliseconds(10));
  // Whether a node emitted a wake-up signal during the last tick (tickOnce() then ticks again).
  bool wakeUpRequested() const { return context_->wake_up; }
  // Waits up to `timeout`, returning early if a node emitted a wake-up signal.
  void sleep(std::chrono::steady_clock::duration timeout);
  void haltTree();

  TreeNode* rootNode() const;
  Blackboard::Ptr rootBlackboard() const;
  const std::vector<std::shared_ptr<Subtree>>& subtrees() const { return subtrees_; }
  // Every node, in creation order (uid order).
  std::vector<TreeNode*> nodes() const;
  TreeNode* nodeByUID(uint16_t uid) const;
  // The manifest of every node type the factory knew when it made the tree.
  const std::map<std::string, TreeNodeManifest>& manifests() const;

  // Status-change observers (used by the loggers); returns an id for removeObserver().
  int addObserver(TreeContext::StatusCallback callback);
  void removeObserver(int id);

 private:
  friend class BehaviorTreeFactory;
  friend class XMLParser;
  std::vector<std::unique_ptr<TreeNode>> owned_;
  std::vector<std::shared_ptr<Subtree>> subtrees_;
  // The built-ins' manifests, shared by every tree, and the others' (what manifests() merges,
  // when first asked, into all_manifests_).
  std::shared_ptr<const std::map<std::string, TreeNodeManifest>> builtin_manifests_;
  std::map<std::string, TreeNodeManifest> manifests_;
  mutable std::shared_ptr<const std::map<std::string, TreeNodeManifest>> all_manifests_;
  std::unique_ptr<std::mutex> all_manifests_mutex_ = std::make_unique<std::mutex>();
  std::shared_ptr<TreeContext> context_ = std::make_shared<TreeContext>();
  uint16_t next_uid_ = 1;
};

// Where a <BehaviorTree> came from (for messages and the tree export).
struct TreeSource {
  std::string file;  // path or "<text>"
  std::string xml;   // the <BehaviorTree> element re-serialised
};

class BehaviorTreeFactory {
 public:
  BehaviorTreeFactory();
  ~BehaviorTreeFactory();
  BehaviorTreeFactory(const BehaviorTreeFactory&) = delete;
  BehaviorTreeFactory& operator=(const BehaviorTreeFactory&) = delete;

  // Registers a node class. T derives from one of the node bases and has a constructor
  // (const std::string& name, const NodeConfig& config); a static `PortsList providedPorts()`
  // declares its ports (no ports if absent).
  template <class T>
  void registerNodeType(const std::string& id) {
    static_assert(std::is_base_of_v<TreeNode, T>, "T must derive from airet::bt::TreeNode");
    TreeNodeManifest manifest;
    manifest.registration_ID = id;
    manifest.type = nodeTypeOf<T>();
    if constexpr (requires { T::providedPorts(); }) manifest.ports = T::providedPorts();
    registerBuilder(
        std::move(manifest),
        [](const std::string& name, const NodeConfig& config) -> std::unique_ptr<TreeNode> {
          if constexpr (std::is_constructible_v<T, const std::string&, const NodeConfig&>)
            return std::make_unique<T>(name, config);
          else
            return std::make_unique<T>(name);
        });
  }
  // A synchronous action given as a function (it must not return RUNNING).
  void registerSimpleAction(const std::string& id, TickFunctor tick, PortsList ports = {});
  // A condition given as a function.
  void registerSimpleCondition(const std::string& id, TickFunctor tick, PortsList ports = {});
  // Low-level registration; throws if `id` is already registered.
  void registerBuilder(TreeNodeManifest manifest, NodeBuilder builder);
  bool unregisterBuilder(const std::string& id);
  // Names usable in scripts (e.g. colours of an enum).
  void registerScriptingEnum(const std::string& name, int value);

  // Bounds that keep loading any document finite and its recursion shallow. A tree that would
  // have more nodes (SubTrees expanded; at most 65,535, the range of Groot2's 16-bit uids) or
  // whose nodes nest deeper (through SubTrees; the root is at depth 1) is refused at load time
  // with the FILE:LINE of the node that crosses the bound.
  static constexpr size_t kDefaultMaxTreeNodes = 65535;
  static constexpr size_t kDefaultMaxTreeDepth = 512;
  void setMaxTreeNodes(size_t max_nodes);  // clamped to 1..65,535
  size_t maxTreeNodes() const;
  void setMaxTreeDepth(size_t max_depth);  // at least 1
  size_t maxTreeDepth() const;

  // Reads a document (its <include>s too); its trees become available to createTree().
  void registerBehaviorTreeFromFile(const std::filesystem::path& path);
  void registerBehaviorTreeFromText(const std::string& xml);
  std::vector<std::string> registeredBehaviorTrees() const;
  void clearRegisteredBehaviorTrees();
  // The main tree named by the last document read (main_tree_to_execute), or "".
  const std::string& mainTreeID() const;

  // Instantiates tree `id` (default: the main one); all load errors throw RuntimeError with
  // "FILE:LINE: what".
  Tree createTree(const std::string& id = "", Blackboard::Ptr blackboard = nullptr);
  Tree createTreeFromText(const std::string& xml, Blackboard::Ptr blackboard = nullptr);
  Tree createTreeFromFile(const std::filesystem::path& path, Blackboard::Ptr blackboard = nullptr);

  const std::map<std::string, TreeNodeManifest>& manifests() const;
  const std::set<std::string>& builtinNodes() const;
  // Models of SubTrees declared in <TreeNodesModel>.
  const std::map<std::string, TreeNodeManifest>& subtreeModels() const;

  struct Impl;

 private:
  template <class T>
  static constexpr NodeType nodeTypeOf() {
    if constexpr (std::is_base_of_v<ActionNodeBase, T>) return NodeType::ACTION;
    if constexpr (std::is_base_of_v<ConditionNode, T>) return NodeType::CONDITION;
    if constexpr (std::is_base_of_v<ControlNode, T>) return NodeType::CONTROL;
    if constexpr (std::is_base_of_v<DecoratorNode, T>) return NodeType::DECORATOR;
    return NodeType::UNDEFINED;
  }
  std::unique_ptr<Impl> impl_;
};

// The <TreeNodesModel> XML of the given manifests (Groot2 palette), as a full document.
std::string writeTreeNodesModelXML(const BehaviorTreeFactory& factory, bool include_builtin);
// The instantiated tree as XML; with metadata every node carries _uid and SubTrees _fullpath
// (what Groot2 and the .btlog header expect).
std::string writeTreeToXML(const Tree& tree, bool add_metadata, bool add_builtin_models);

}  // namespace airet::bt
