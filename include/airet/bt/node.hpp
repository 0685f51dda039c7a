#pragma once
// Tree nodes: the base class with ports, pre/post conditions and halting, and the bases for
// custom nodes (SyncActionNode, ConditionNode, StatefulActionNode, ControlNode, DecoratorNode).
#include <array>
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "airet/bt/blackboard.hpp"
#include "airet/bt/script.hpp"

namespace airet::bt {

enum class PreCond { FAILURE_IF = 0, SUCCESS_IF, SKIP_IF, WHILE_TRUE, COUNT_ };
enum class PostCond { ON_HALTED = 0, ON_FAILURE, ON_SUCCESS, ALWAYS, COUNT_ };
const char* toStr(PreCond cond);   // "_failureIf", ...
const char* toStr(PostCond cond);  // "_onHalted", ...

struct TreeNodeManifest {
  NodeType type = NodeType::UNDEFINED;
  std::string registration_ID;
  PortsList ports;
  std::string description;
  std::vector<std::pair<std::string, std::string>> metadata;
  // The order <TreeNodesModel> lists the ports in (names in `ports`; ports not named here follow
  // in alphabetical order). The built-ins give BT.CPP's order: the iteration order of the
  // std::unordered_map its providedPorts() fills (see src/bt/model_ports.hpp).
  std::vector<std::string> port_order;
};

class TreeNode;
// Shared by every node of one tree: the wake-up flag and the status-change observers.
// Observers are called with observers_mutex held, so that Tree::removeObserver returns only when
// no call is in flight: a logger or a Groot2 monitor may be destroyed while another thread ticks.
// An observer must therefore not add or remove observers.
struct TreeContext {
  using StatusCallback = std::function<void(std::chrono::system_clock::time_point, const TreeNode&,
                                            NodeStatus, NodeStatus)>;
  std::atomic<bool> wake_up{false};  // set by any thread (emitWakeUpSignal)
  std::mutex observers_mutex;
  std::vector<std::pair<int, StatusCallback>> observers;
  std::atomic<bool> has_observers{false};  // lets a tree without observers skip the mutex
  int next_observer_id = 1;

  void notify(std::chrono::system_clock::time_point t, const TreeNode& node, NodeStatus prev,
              NodeStatus now) {
    if (!has_observers.load(std::memory_order_acquire)) return;
    std::scoped_lock lock(observers_mutex);
    for (const auto& [id, cb] : observers) cb(t, node, prev, now);
  }
};

struct NodeConfig {
  Blackboard::Ptr blackboard;
  std::shared_ptr<const ScriptingEnums> enums;
  std::unordered_map<std::string, std::string> input_ports;
  std::unordered_map<std::string, std::string> output_ports;
  const TreeNodeManifest* manifest = nullptr;
  uint16_t uid = 0;
  std::string path;
  std::map<PreCond, std::string> pre_conditions;
  std::map<PostCond, std::string> post_conditions;
};

// "{key}" -> key; "{=}" handled by the callers.
bool isBlackboardPointer(std::string_view text, std::string_view* stripped = nullptr);

class TreeNode {
 public:
  TreeNode(std::string name, NodeConfig config);
  virtual ~TreeNode() = default;
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  // Checks the pre-conditions, ticks, runs the post-conditions and records the status.
  virtual NodeStatus executeTick();
  // Halts the node if it is running (calling halt() and the _onHalted script).
  void haltNode();
  virtual NodeType type() const = 0;

  NodeStatus status() const { return status_.load(std::memory_order_relaxed); }
  void resetStatus();
  void setStatus(NodeStatus new_status);
  const std::string& name() const { return name_; }
  const std::string& registrationID() const { return registration_ID_; }
  void setRegistrationID(std::string id) { registration_ID_ = std::move(id); }
  uint16_t UID() const { return config_.uid; }
  const std::string& fullPath() const { return config_.path; }
  const NodeConfig& config() const { return config_; }
  NodeConfig& config() { return config_; }

  // Reads an input port: a literal (converted to T) or the blackboard entry it points to;
  // a port missing from the XML uses its declared default.
  template <class T>
  Expected<T> getInput(const std::string& key) const;
  template <class T>
  bool getInput(const std::string& key, T& destination) const {
    auto r = getInput<T>(key);
    if (r) destination = r.value();
    return static_cast<bool>(r);
  }
  // Writes an output port (it must point to a blackboard entry: "{key}" or "{=}").
  template <class T>
  Expected<bool> setOutput(const std::string& key, const T& value);
  // The raw attribute text of a port ("" if absent).
  std::string getRawPortValue(const std::string& key) const;

  // Asks the tree to tick again at once (Tree::tickOnce) instead of waiting.
  void emitWakeUpSignal();
  bool requiresWakeUp() const { return context_ != nullptr; }
  void setContext(std::shared_ptr<TreeContext> context) { context_ = std::move(context); }

  // Parses the pre/post scripts of the config (throws RuntimeError on a syntax error).
  void compileConditions();

  // Called before tick() (Groot2 breakpoints use it): a SUCCESS or FAILURE it returns replaces
  // the tick, any other status lets the node tick. May be set while another thread ticks: it
  // waits for a call in flight, so after it returns the old callback is not running (a callback
  // must not set its own node's callback).
  using PreTickCallback = std::function<NodeStatus(TreeNode&)>;
  void setPreTickFunction(PreTickCallback callback);

 protected:
  virtual NodeStatus tick() = 0;
  virtual void halt() = 0;
  ScriptEnvironment scriptEnvironment() const { return {config_.blackboard, config_.enums}; }
  friend class ControlNode;
  friend class DecoratorNode;

 private:
  std::optional<NodeStatus> checkPreConditions();
  void checkPostConditions(NodeStatus status);

  std::string name_;
  std::string registration_ID_;
  NodeConfig config_;
  // Atomic so that a monitor started or read from another thread sees a whole value; the
  // ticking thread is its only writer.
  std::atomic<NodeStatus> status_{NodeStatus::IDLE};
  std::shared_ptr<TreeContext> context_;
  std::mutex pre_tick_mutex_;
  std::atomic<bool> has_pre_tick_{false};  // lets an unmonitored tick skip the mutex
  PreTickCallback pre_tick_;
  std::array<ScriptFunction, static_cast<size_t>(PreCond::COUNT_)> pre_;
  std::array<ScriptFunction, static_cast<size_t>(PostCond::COUNT_)> post_;
};

template <class T>
Expected<T> TreeNode::getInput(const std::string& key) const {
  auto it = config_.input_ports.find(key);
  if (it == config_.input_ports.end())
    return Expected<T>::failure("getInput() of node [" + config_.path +
                                "] failed: no input port [" + key + "]");
  const std::string& text = it->second;
  std::string_view bb_key;
  bool is_pointer = isBlackboardPointer(text, &bb_key);
  if (text == "=") {
    is_pointer = true;
    bb_key = key;
  }
  if (is_pointer && bb_key == "=") bb_key = key;
  try {
    if (!is_pointer) {
      if constexpr (std::is_same_v<T, Any>) {
        return Any(text);
      } else if constexpr (std::is_same_v<T, std::string>) {
        return text;
      } else {
        if (config_.manifest) {
          auto p = config_.manifest->ports.find(key);
          if (p != config_.manifest->ports.end() && p->second.converter() &&
              p->second.type() == std::type_index(typeid(T)))
            return p->second.converter()(text).template cast<T>();
        }
        return convertFromString<T>(text);
      }
    }
    if (!config_.blackboard) return Expected<T>::failure("getInput(): no blackboard");
    auto entry = config_.blackboard->getEntry(std::string(bb_key));
    std::unique_lock<std::mutex> entry_lock;
    if (entry) entry_lock = std::unique_lock(entry->mutex);
    if (entry && !entry->value.empty()) {
      if constexpr (std::is_same_v<T, Any>) {
        return entry->value;
      } else {
        if constexpr (!std::is_same_v<T, std::string>) {
          if (entry->value.isString())
            return convertFromString<T>(entry->value.cast<std::string>());
        }
        return entry->value.template tryCast<T>();
      }
    }
    return Expected<T>::failure("getInput() failed because it was unable to find the key [" + key +
                                "] remapped to [" + std::string(bb_key) + "]");
  } catch (const std::exception& e) {
    return Expected<T>::failure(std::string("getInput(): ") + e.what());
  }
}

template <class T>
Expected<bool> TreeNode::setOutput(const std::string& key, const T& value) {
  auto it = config_.output_ports.find(key);
  if (it == config_.output_ports.end())
    return Expected<bool>::failure("setOutput() of node [" + config_.path +
                                   "] failed: no output port [" + key + "]");
  std::string_view bb_key;
  std::string target;
  if (it->second == "{=}" || it->second == "=")
    target = key;
  else if (isBlackboardPointer(it->second, &bb_key))
    target = std::string(bb_key);
  else
    return Expected<bool>::failure("setOutput() of node [" + config_.path + "]: port [" + key +
                                   "] must point to a blackboard entry, use {}");
  config_.blackboard->set(target, value);
  return true;
}

// ----- bases for user nodes -----

class ActionNodeBase : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::ACTION; }
};

// An action that completes within one tick (it must not return RUNNING).
class SyncActionNode : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;
  NodeStatus executeTick() override;

 protected:
  void halt() override { resetStatus(); }
};

// A condition: SUCCESS or FAILURE, never RUNNING.
class ConditionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::CONDITION; }

 protected:
  void halt() override { resetStatus(); }
};

// An asynchronous action ticked repeatedly: onStart() on the first tick, onRunning() while it
// returns RUNNING, onHalted() if its parent interrupts it.
class StatefulActionNode : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;
  virtual NodeStatus onStart() = 0;
  virtual NodeStatus onRunning() = 0;
  virtual void onHalted() = 0;
  bool isHaltRequested() const { return halt_requested_; }

 protected:
  NodeStatus tick() final;
  void halt() final;

 private:
  bool halt_requested_ = false;
};

using TickFunctor = std::function<NodeStatus(TreeNode&)>;

// Built by BehaviorTreeFactory::registerSimpleAction / registerSimpleCondition.
class SimpleActionNode : public SyncActionNode {
 public:
  SimpleActionNode(std::string name, NodeConfig config, TickFunctor functor)
      : SyncActionNode(std::move(name), std::move(config)), functor_(std::move(functor)) {}

 protected:
  NodeStatus tick() override { return functor_(*this); }

 private:
  TickFunctor functor_;
};

class SimpleConditionNode : public ConditionNode {
 public:
  SimpleConditionNode(std::string name, NodeConfig config, TickFunctor functor)
      : ConditionNode(std::move(name), std::move(config)), functor_(std::move(functor)) {}

 protected:
  NodeStatus tick() override { return functor_(*this); }

 private:
  TickFunctor functor_;
};

class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::CONTROL; }
  void addChild(TreeNode* child) { children_.push_back(child); }
  size_t childrenCount() const { return children_.size(); }
  const std::vector<TreeNode*>& children() const { return children_; }

 protected:
  void halt() override;
  void resetChildren();
  void haltChild(size_t index);
  void haltChildren(size_t first = 0);
  std::vector<TreeNode*> children_;
};

class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::DECORATOR; }
  void setChild(TreeNode* child) { child_ = child; }
  TreeNode* child() const { return child_; }
  NodeStatus executeTick() override;

 protected:
  void halt() override;
  void resetChild();
  TreeNode* child_ = nullptr;
};

}  // namespace airet::bt
