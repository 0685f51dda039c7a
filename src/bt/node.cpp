#include "airet/bt/node.hpp"

namespace airet::bt {

const char* toStr(PreCond cond) {
  switch (cond) {
    case PreCond::FAILURE_IF:
      return "_failureIf";
    case PreCond::SUCCESS_IF:
      return "_successIf";
    case PreCond::SKIP_IF:
      return "_skipIf";
    case PreCond::WHILE_TRUE:
      return "_while";
    case PreCond::COUNT_:
      break;
  }
  return "";
}

const char* toStr(PostCond cond) {
  switch (cond) {
    case PostCond::ON_HALTED:
      return "_onHalted";
    case PostCond::ON_FAILURE:
      return "_onFailure";
    case PostCond::ON_SUCCESS:
      return "_onSuccess";
    case PostCond::ALWAYS:
      return "_post";
    case PostCond::COUNT_:
      break;
  }
  return "";
}

bool isBlackboardPointer(std::string_view text, std::string_view* stripped) {
  if (text.size() < 3 || text.front() != '{' || text.back() != '}') return false;
  if (stripped) *stripped = text.substr(1, text.size() - 2);
  return true;
}

TreeNode::TreeNode(std::string name, NodeConfig config)
    : name_(std::move(name)), config_(std::move(config)) {
  if (config_.manifest) registration_ID_ = config_.manifest->registration_ID;
}

void TreeNode::compileConditions() {
  for (const auto& [cond, text] : config_.pre_conditions) {
    auto fn = parseScript(text);
    if (!fn) throw RuntimeError(std::string(toStr(cond)) + ": " + fn.error());
    pre_[static_cast<size_t>(cond)] = fn.value();
  }
  for (const auto& [cond, text] : config_.post_conditions) {
    auto fn = parseScript(text);
    if (!fn) throw RuntimeError(std::string(toStr(cond)) + ": " + fn.error());
    post_[static_cast<size_t>(cond)] = fn.value();
  }
}

std::optional<NodeStatus> TreeNode::checkPreConditions() {
  // Most nodes have no pre-condition: build the script environment only when one exists.
  std::optional<ScriptEnvironment> env_storage;
  for (size_t index = 0; index < pre_.size(); ++index) {
    const auto& fn = pre_[index];
    if (!fn) continue;
    if (!env_storage) env_storage = scriptEnvironment();
    ScriptEnvironment& env = *env_storage;
    const auto id = static_cast<PreCond>(index);
    if (status() == NodeStatus::IDLE || status() == NodeStatus::SKIPPED) {
      if (scriptResultIsTrue(fn(env))) {
        if (id == PreCond::FAILURE_IF) return NodeStatus::FAILURE;
        if (id == PreCond::SUCCESS_IF) return NodeStatus::SUCCESS;
        if (id == PreCond::SKIP_IF) return NodeStatus::SKIPPED;
      } else if (id == PreCond::WHILE_TRUE) {
        return NodeStatus::SKIPPED;
      }
    } else if (status() == NodeStatus::RUNNING && id == PreCond::WHILE_TRUE) {
      if (!scriptResultIsTrue(fn(env))) {
        haltNode();
        return NodeStatus::SKIPPED;
      }
    }
  }
  return std::nullopt;
}

void TreeNode::checkPostConditions(NodeStatus status) {
  std::optional<ScriptEnvironment> env;
  auto run = [&](PostCond c) {
    if (const auto& fn = post_[static_cast<size_t>(c)]) {
      if (!env) env = scriptEnvironment();
      fn(*env);
    }
  };
  if (status == NodeStatus::SUCCESS)
    run(PostCond::ON_SUCCESS);
  else if (status == NodeStatus::FAILURE)
    run(PostCond::ON_FAILURE);
  run(PostCond::ALWAYS);
}

void TreeNode::setPreTickFunction(PreTickCallback callback) {
  std::scoped_lock lock(pre_tick_mutex_);
  pre_tick_ = std::move(callback);
  has_pre_tick_.store(static_cast<bool>(pre_tick_), std::memory_order_release);
}

NodeStatus TreeNode::executeTick() {
  NodeStatus new_status;
  if (auto pre = checkPreConditions()) {
    new_status = *pre;
  } else if (has_pre_tick_.load(std::memory_order_acquire) && !isStatusCompleted(status())) {
    // An injected callback (a Groot2 breakpoint) may replace the tick by SUCCESS or FAILURE.
    NodeStatus replaced = NodeStatus::IDLE;
    {
      std::scoped_lock lock(pre_tick_mutex_);
      if (pre_tick_) replaced = pre_tick_(*this);
    }
    new_status = isStatusCompleted(replaced) ? replaced : tick();
  } else {
    new_status = tick();
  }
  if (isStatusCompleted(new_status)) checkPostConditions(new_status);
  // A skipped node stays IDLE, but its parent is told SKIPPED.
  if (new_status != NodeStatus::SKIPPED) setStatus(new_status);
  return new_status;
}

void TreeNode::haltNode() {
  halt();
  if (const auto& fn = post_[static_cast<size_t>(PostCond::ON_HALTED)]) {
    ScriptEnvironment env = scriptEnvironment();
    fn(env);
  }
}

void TreeNode::setStatus(NodeStatus new_status) {
  if (new_status == NodeStatus::IDLE)
    throw RuntimeError("Node [" + name_ +
                       "]: you are not allowed to set manually the status to IDLE. "
                       "If you know what you are doing (?) use resetStatus() instead.");
  const NodeStatus prev = status();
  status_.store(new_status, std::memory_order_relaxed);
  if (prev != new_status && context_) {
    const auto now = std::chrono::system_clock::now();
    context_->notify(now, *this, prev, new_status);
  }
}

void TreeNode::resetStatus() {
  const NodeStatus prev = status();
  status_.store(NodeStatus::IDLE, std::memory_order_relaxed);
  if (prev != NodeStatus::IDLE && context_) {
    const auto now = std::chrono::system_clock::now();
    context_->notify(now, *this, prev, NodeStatus::IDLE);
  }
}

std::string TreeNode::getRawPortValue(const std::string& key) const {
  if (auto it = config_.input_ports.find(key); it != config_.input_ports.end()) return it->second;
  if (auto it = config_.output_ports.find(key); it != config_.output_ports.end()) return it->second;
  return {};
}

void TreeNode::emitWakeUpSignal() {
  if (context_) context_->wake_up = true;
}

NodeStatus SyncActionNode::executeTick() {
  const NodeStatus s = TreeNode::executeTick();
  if (s == NodeStatus::RUNNING)
    throw LogicError("SyncActionNode [" + name() + "] MUST never return RUNNING");
  return s;
}

NodeStatus StatefulActionNode::tick() {
  const NodeStatus prev = status();
  if (prev == NodeStatus::IDLE) {
    halt_requested_ = false;
    const NodeStatus s = onStart();
    if (s == NodeStatus::IDLE)
      throw LogicError("StatefulActionNode [" + name() + "]: onStart() must not return IDLE");
    return s;
  }
  if (prev == NodeStatus::RUNNING) {
    const NodeStatus s = onRunning();
    if (s == NodeStatus::IDLE)
      throw LogicError("StatefulActionNode [" + name() + "]: onRunning() must not return IDLE");
    return s;
  }
  return prev;
}

void StatefulActionNode::halt() {
  halt_requested_ = true;
  if (status() == NodeStatus::RUNNING) onHalted();
  resetStatus();
}

void ControlNode::halt() {
  resetChildren();
  resetStatus();
}

void ControlNode::resetChildren() {
  for (TreeNode* child : children_) {
    if (child->status() == NodeStatus::RUNNING) child->haltNode();
    child->resetStatus();
  }
}

void ControlNode::haltChild(size_t index) {
  TreeNode* child = children_.at(index);
  if (child->status() == NodeStatus::RUNNING) child->haltNode();
  child->resetStatus();
}

void ControlNode::haltChildren(size_t first) {
  for (size_t i = first; i < children_.size(); ++i) haltChild(i);
}

void DecoratorNode::halt() {
  resetChild();
  resetStatus();
}

void DecoratorNode::resetChild() {
  if (!child_) return;
  if (child_->status() == NodeStatus::RUNNING) child_->haltNode();
  child_->resetStatus();
}

NodeStatus DecoratorNode::executeTick() {
  const NodeStatus s = TreeNode::executeTick();
  if (child_ && isStatusCompleted(child_->status())) child_->resetStatus();
  return s;
}

}  // namespace airet::bt
