// The built-in nodes, with the semantics of BehaviorTree.CPP 4.10 (statuses, SKIPPED
// propagation, halting, wake-up signals of the asynchronous controls and loops).
#include "builtin_nodes.hpp"

#include <chrono>
#include <set>

namespace airet::bt {
namespace {

using Clock = std::chrono::steady_clock;

// ---------------- controls ----------------

// Sequence (stops at the first FAILURE) and Fallback (stops at the first SUCCESS), with their
// asynchronous variants, which yield with a wake-up signal after each child that finished at once.
class ShortCircuitNode : public ControlNode {
 public:
  ShortCircuitNode(const std::string& n, const NodeConfig& c, bool async, NodeStatus stop_on)
      : ControlNode(n, c),
        async_(async),
        stop_on_(stop_on),
        go_on_(stop_on == NodeStatus::FAILURE ? NodeStatus::SUCCESS : NodeStatus::FAILURE) {}

 protected:
  NodeStatus tick() override {
    const size_t count = children_.size();
    if (!isStatusActive(status())) skipped_ = 0;
    setStatus(NodeStatus::RUNNING);
    while (current_ < count) {
      TreeNode* child = children_[current_];
      const NodeStatus prev = child->status();
      const NodeStatus s = child->executeTick();
      switch (s) {
        case NodeStatus::RUNNING:
          return NodeStatus::RUNNING;
        case NodeStatus::SKIPPED:
          ++current_;
          ++skipped_;
          break;
        case NodeStatus::IDLE:
          throw LogicError("[" + name() + "]: A children should not return IDLE");
        default:
          if (s == stop_on_) {
            resetChildren();
            current_ = 0;
            return s;
          }
          ++current_;
          if (async_ && requiresWakeUp() && prev == NodeStatus::IDLE && current_ < count) {
            emitWakeUpSignal();
            return NodeStatus::RUNNING;
          }
          break;
      }
    }
    const bool all_skipped = skipped_ == count;
    if (current_ == count) {
      resetChildren();
      current_ = 0;
      skipped_ = 0;
    }
    return all_skipped ? NodeStatus::SKIPPED : go_on_;
  }
  void halt() override {
    current_ = 0;
    skipped_ = 0;
    ControlNode::halt();
  }

 private:
  bool async_;
  NodeStatus stop_on_;
  NodeStatus go_on_;
  size_t current_ = 0;
  size_t skipped_ = 0;
};

class SequenceWithMemoryNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override {
    const size_t count = children_.size();
    if (!isStatusActive(status())) skipped_ = 0;
    setStatus(NodeStatus::RUNNING);
    while (current_ < count) {
      TreeNode* child = children_[current_];
      const NodeStatus s = child->executeTick();
      switch (s) {
        case NodeStatus::RUNNING:
          return NodeStatus::RUNNING;
        case NodeStatus::FAILURE:
          // Keep current_: the next tick resumes from the failed child.
          haltChildren(current_);
          return s;
        case NodeStatus::SUCCESS:
          ++current_;
          break;
        case NodeStatus::SKIPPED:
          ++current_;
          ++skipped_;
          break;
        case NodeStatus::IDLE:
          throw LogicError("[" + name() + "]: A children should not return IDLE");
      }
    }
    const bool all_skipped = skipped_ == count;
    if (current_ == count) {
      resetChildren();
      current_ = 0;
      skipped_ = 0;
    }
    return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
  }
  void halt() override { ControlNode::halt(); }  // memory survives a halt, as in BT.CPP

 private:
  size_t current_ = 0;
  size_t skipped_ = 0;
};

// ReactiveSequence (sequence=true) and ReactiveFallback: every tick restarts from child 0.
class ReactiveNode : public ControlNode {
 public:
  ReactiveNode(const std::string& n, const NodeConfig& c, bool sequence)
      : ControlNode(n, c), sequence_(sequence) {}

 protected:
  NodeStatus tick() override {
    bool all_skipped = true;
    if (status() == NodeStatus::IDLE) running_child_ = -1;
    setStatus(NodeStatus::RUNNING);
    const NodeStatus stop = sequence_ ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
    for (size_t index = 0; index < children_.size(); ++index) {
      const NodeStatus s = children_[index]->executeTick();
      all_skipped = all_skipped && s == NodeStatus::SKIPPED;
      if (s == NodeStatus::RUNNING) {
        for (size_t i = 0; i < children_.size(); ++i)
          if (i != index) haltChild(i);
        // BT.CPP does not throw by default when another child becomes the running one.
        if (running_child_ == -1) running_child_ = static_cast<int>(index);
        return NodeStatus::RUNNING;
      }
      if (s == stop) {
        resetChildren();
        return s;
      }
      if (s == NodeStatus::SKIPPED) haltChild(index);
      if (s == NodeStatus::IDLE)
        throw LogicError("[" + name() + "]: A children should not return IDLE");
    }
    resetChildren();
    if (all_skipped) return NodeStatus::SKIPPED;
    return sequence_ ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
  void halt() override {
    running_child_ = -1;
    ControlNode::halt();
  }

 private:
  bool sequence_;
  int running_child_ = -1;
};

class ParallelNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() {
    return {InputPort<int>("success_count", -1,
                           "number of children that need to succeed to trigger a SUCCESS"),
            InputPort<int>("failure_count", 1,
                           "number of children that need to fail to trigger a FAILURE")};
  }

 protected:
  NodeStatus tick() override {
    int success_threshold = -1, failure_threshold = 1;
    if (!getInput("success_count", success_threshold))
      throw RuntimeError("Missing parameter [success_count] in ParallelNode");
    if (!getInput("failure_count", failure_threshold))
      throw RuntimeError("Missing parameter [failure_count] in ParallelNode");
    const size_t count = children_.size();
    auto threshold = [&](int t) {
      return t < 0 ? static_cast<size_t>(std::max(static_cast<int>(count) + t + 1, 0))
                   : static_cast<size_t>(t);
    };
    const size_t required_success = threshold(success_threshold);
    const size_t required_failure = threshold(failure_threshold);
    if (count < required_success)
      throw LogicError("Number of children is less than threshold. Can never succeed.");
    if (count < required_failure)
      throw LogicError("Number of children is less than threshold. Can never fail.");
    setStatus(NodeStatus::RUNNING);
    size_t skipped = 0;
    for (size_t i = 0; i < count; ++i) {
      if (completed_.count(i) == 0) {
        const NodeStatus s = children_[i]->executeTick();
        switch (s) {
          case NodeStatus::SKIPPED:
            ++skipped;
            break;
          case NodeStatus::SUCCESS:
            completed_.insert(i);
            ++success_;
            break;
          case NodeStatus::FAILURE:
            completed_.insert(i);
            ++failure_;
            break;
          case NodeStatus::RUNNING:
            break;
          case NodeStatus::IDLE:
            throw LogicError("[" + name() + "]: A children should not return IDLE");
        }
      }
      if (success_ >= required_success ||
          (success_threshold < 0 && success_ + skipped >= required_success)) {
        clear();
        resetChildren();
        return NodeStatus::SUCCESS;
      }
      if (count - failure_ < required_success || failure_ == required_failure) {
        clear();
        resetChildren();
        return NodeStatus::FAILURE;
      }
    }
    return skipped == count ? NodeStatus::SKIPPED : NodeStatus::RUNNING;
  }
  void halt() override {
    clear();
    ControlNode::halt();
  }

 private:
  void clear() {
    completed_.clear();
    success_ = 0;
    failure_ = 0;
  }
  std::set<size_t> completed_;
  size_t success_ = 0;
  size_t failure_ = 0;
};

class ParallelAllNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() {
    return {InputPort<int>("max_failures", 1,
                           "If the number of children returning FAILURE exceeds this value, "
                           "ParallelAll returns FAILURE")};
  }

 protected:
  NodeStatus tick() override {
    int max_failures = 0;
    if (!getInput("max_failures", max_failures))
      throw RuntimeError("Missing parameter [max_failures] in ParallelNode");
    const size_t count = children_.size();
    const size_t failure_threshold =
        max_failures < 0
            ? static_cast<size_t>(std::max(static_cast<int>(count) + max_failures + 1, 0))
            : static_cast<size_t>(max_failures);
    if (count < failure_threshold)
      throw LogicError("Number of children is less than threshold. Can never fail.");
    setStatus(NodeStatus::RUNNING);
    size_t skipped = 0;
    for (size_t i = 0; i < count; ++i) {
      if (completed_.count(i) != 0) continue;
      const NodeStatus s = children_[i]->executeTick();
      switch (s) {
        case NodeStatus::SUCCESS:
          completed_.insert(i);
          break;
        case NodeStatus::FAILURE:
          completed_.insert(i);
          ++failure_;
          break;
        case NodeStatus::RUNNING:
          break;
        case NodeStatus::SKIPPED:
          ++skipped;
          break;
        case NodeStatus::IDLE:
          throw LogicError("[" + name() + "]: A children should not return IDLE");
      }
    }
    if (skipped == count) return NodeStatus::SKIPPED;
    if (skipped + completed_.size() >= count) {
      haltChildren();
      completed_.clear();
      const NodeStatus s =
          failure_ >= failure_threshold ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
      failure_ = 0;
      return s;
    }
    return NodeStatus::RUNNING;
  }
  void halt() override {
    completed_.clear();
    failure_ = 0;
    ControlNode::halt();
  }

 private:
  std::set<size_t> completed_;
  size_t failure_ = 0;
};

class IfThenElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override {
    const size_t count = children_.size();
    setStatus(NodeStatus::RUNNING);
    if (child_idx_ == 0) {
      const NodeStatus cond = children_[0]->executeTick();
      if (cond == NodeStatus::RUNNING) return cond;
      if (cond == NodeStatus::SUCCESS) {
        child_idx_ = 1;
      } else if (cond == NodeStatus::FAILURE) {
        if (count == 3)
          child_idx_ = 2;
        else
          return cond;
      } else {
        return cond;  // SKIPPED condition
      }
    }
    const NodeStatus s = children_[child_idx_]->executeTick();
    if (s == NodeStatus::RUNNING) return s;
    resetChildren();
    child_idx_ = 0;
    return s;
  }
  void halt() override {
    child_idx_ = 0;
    ControlNode::halt();
  }

 private:
  size_t child_idx_ = 0;
};

class WhileDoElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override {
    const size_t count = children_.size();
    setStatus(NodeStatus::RUNNING);
    const NodeStatus cond = children_[0]->executeTick();
    if (cond == NodeStatus::RUNNING) return cond;
    NodeStatus s = NodeStatus::IDLE;
    if (cond == NodeStatus::SUCCESS) {
      if (count == 3) haltChild(2);
      s = children_[1]->executeTick();
    } else if (cond == NodeStatus::FAILURE) {
      if (count == 3) {
        haltChild(1);
        s = children_[2]->executeTick();
      } else {
        s = NodeStatus::FAILURE;
      }
    } else {
      return cond;
    }
    if (s == NodeStatus::RUNNING) return s;
    resetChildren();
    return s;
  }
};

bool checkStringEquality(const std::string& a, const std::string& b, const ScriptingEnums* enums) {
  if (a == b) return true;
  auto toInt = [&](const std::string& s, int64_t& out) {
    if (enums) {
      if (auto it = enums->find(s); it != enums->end()) {
        out = it->second;
        return true;
      }
    }
    try {
      out = convertFromString<int64_t>(s);
      return true;
    } catch (const std::exception&) {
      return false;
    }
  };
  int64_t ia = 0, ib = 0;
  if (toInt(a, ia) && toInt(b, ib) && ia == ib) return true;
  auto toReal = [](const std::string& s, double& out) {
    try {
      out = convertFromString<double>(s);
      return true;
    } catch (const std::exception&) {
      return false;
    }
  };
  double da = 0, db = 0;
  return toReal(a, da) && toReal(b, db) &&
         std::abs(da - db) <= static_cast<double>(std::numeric_limits<float>::epsilon());
}

template <size_t N>
class SwitchNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() {
    PortsList ports;
    ports.insert(InputPort<std::string>("variable"));
    for (size_t i = 1; i <= N; ++i)
      ports.insert(InputPort<std::string>("case_" + std::to_string(i)));
    return ports;
  }

 protected:
  NodeStatus tick() override {
    int match = static_cast<int>(N);
    std::string variable, value;
    if (getInput("variable", variable)) {
      for (size_t i = 0; i < N; ++i) {
        if (getInput("case_" + std::to_string(i + 1), value) &&
            checkStringEquality(variable, value, config().enums.get())) {
          match = static_cast<int>(i);
          break;
        }
      }
    }
    if (running_child_ != -1 && running_child_ != match)
      haltChild(static_cast<size_t>(running_child_));
    const NodeStatus s = children_[static_cast<size_t>(match)]->executeTick();
    if (s == NodeStatus::SKIPPED) {
      running_child_ = -1;
      return s;
    }
    if (s == NodeStatus::RUNNING) {
      running_child_ = match;
    } else {
      resetChildren();
      running_child_ = -1;
    }
    return s;
  }
  void halt() override {
    running_child_ = -1;
    ControlNode::halt();
  }

 private:
  int running_child_ = -1;
};

// TryCatch (4.9): the first N-1 children run as a Sequence; if one fails, the last child (the
// catch) runs to completion and TryCatch returns FAILURE. With catch_on_halt the catch also runs
// (one tick) when TryCatch is halted while trying.
class TryCatchNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() {
    return {InputPort<bool>("catch_on_halt", false,
                            "If true, execute the catch child when the node is halted")};
  }

 protected:
  NodeStatus tick() override {
    const size_t try_count = children_.size() - 1;
    if (!isStatusActive(status())) skipped_ = 0;
    setStatus(NodeStatus::RUNNING);
    if (!catching_) {
      while (current_ < try_count) {
        const NodeStatus s = children_[current_]->executeTick();
        if (s == NodeStatus::RUNNING) return s;
        if (s == NodeStatus::FAILURE) {
          haltChildren(0);
          catching_ = true;
          break;
        }
        if (s == NodeStatus::SKIPPED) ++skipped_;
        ++current_;
      }
      if (!catching_) {
        const bool all_skipped = skipped_ == try_count;
        resetChildren();
        current_ = 0;
        return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
      }
    }
    const NodeStatus c = children_.back()->executeTick();
    if (c == NodeStatus::RUNNING) return c;
    resetChildren();
    current_ = 0;
    catching_ = false;
    return NodeStatus::FAILURE;
  }
  void halt() override {
    bool catch_on_halt = false;
    getInput("catch_on_halt", catch_on_halt);
    const bool was_trying = status() == NodeStatus::RUNNING && !catching_;
    ControlNode::halt();
    if (catch_on_halt && was_trying) {
      children_.back()->executeTick();
      if (children_.back()->status() == NodeStatus::RUNNING) children_.back()->haltNode();
      children_.back()->resetStatus();
    }
    current_ = 0;
    catching_ = false;
  }

 private:
  size_t current_ = 0;
  size_t skipped_ = 0;
  bool catching_ = false;
};

// ---------------- decorators ----------------

class InverterNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    const NodeStatus s = child_->executeTick();
    switch (s) {
      case NodeStatus::SUCCESS:
        resetChild();
        return NodeStatus::FAILURE;
      case NodeStatus::FAILURE:
        resetChild();
        return NodeStatus::SUCCESS;
      case NodeStatus::IDLE:
        throw LogicError("[" + name() + "]: A children should not return IDLE");
      default:
        return s;
    }
  }
};

class ForceNode : public DecoratorNode {
 public:
  ForceNode(const std::string& n, const NodeConfig& c, NodeStatus forced)
      : DecoratorNode(n, c), forced_(forced) {}

 protected:
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    const NodeStatus s = child_->executeTick();
    if (isStatusCompleted(s)) {
      resetChild();
      return forced_;
    }
    return s;
  }

 private:
  NodeStatus forced_;
};

class RetryNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<int>("num_attempts",
                           "Execute again a failing child up to N times. Use -1 to create an "
                           "infinite loop.")};
  }

 protected:
  NodeStatus tick() override {
    if (!getInput("num_attempts", max_attempts_))
      throw RuntimeError("Missing parameter [num_attempts] in RetryNode");
    bool do_loop = try_count_ < max_attempts_ || max_attempts_ == -1;
    setStatus(NodeStatus::RUNNING);
    while (do_loop) {
      const NodeStatus prev = child_->status();
      const NodeStatus s = child_->executeTick();
      switch (s) {
        case NodeStatus::SUCCESS:
          try_count_ = 0;
          resetChild();
          return s;
        case NodeStatus::FAILURE:
          ++try_count_;
          getInput("num_attempts", max_attempts_);
          do_loop = try_count_ < max_attempts_ || max_attempts_ == -1;
          resetChild();
          if (requiresWakeUp() && prev == NodeStatus::IDLE && do_loop) {
            emitWakeUpSignal();
            return NodeStatus::RUNNING;
          }
          break;
        case NodeStatus::RUNNING:
          return s;
        case NodeStatus::SKIPPED:
          resetChild();
          return s;
        case NodeStatus::IDLE:
          throw LogicError("[" + name() + "]: A children should not return IDLE");
      }
    }
    try_count_ = 0;
    return NodeStatus::FAILURE;
  }
  void halt() override {
    try_count_ = 0;
    DecoratorNode::halt();
  }

 private:
  int max_attempts_ = 1;
  int try_count_ = 0;
};

class RepeatNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<int>("num_cycles",
                           "Repeat a successful child up to N times. Use -1 to create an infinite "
                           "loop.")};
  }

 protected:
  NodeStatus tick() override {
    if (!getInput("num_cycles", num_cycles_))
      throw RuntimeError("Missing parameter [num_cycles] in RepeatNode");
    bool do_loop = repeat_count_ < num_cycles_ || num_cycles_ == -1;
    setStatus(NodeStatus::RUNNING);
    while (do_loop) {
      const NodeStatus prev = child_->status();
      const NodeStatus s = child_->executeTick();
      switch (s) {
        case NodeStatus::SUCCESS:
          ++repeat_count_;
          do_loop = repeat_count_ < num_cycles_ || num_cycles_ == -1;
          resetChild();
          if (requiresWakeUp() && prev == NodeStatus::IDLE && do_loop) {
            emitWakeUpSignal();
            return NodeStatus::RUNNING;
          }
          break;
        case NodeStatus::FAILURE:
          repeat_count_ = 0;
          resetChild();
          return s;
        case NodeStatus::RUNNING:
          return s;
        case NodeStatus::SKIPPED:
          resetChild();  // the counter is kept, as in BT.CPP
          return s;
        case NodeStatus::IDLE:
          throw LogicError("[" + name() + "]: A children should not return IDLE");
      }
    }
    repeat_count_ = 0;
    return NodeStatus::SUCCESS;
  }
  void halt() override {
    repeat_count_ = 0;
    DecoratorNode::halt();
  }

 private:
  int num_cycles_ = 0;
  int repeat_count_ = 0;
};

class KeepRunningUntilFailureNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    const NodeStatus s = child_->executeTick();
    switch (s) {
      case NodeStatus::FAILURE:
        resetChild();
        return NodeStatus::FAILURE;
      case NodeStatus::SUCCESS:
        resetChild();
        return NodeStatus::RUNNING;
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      default:
        return status();
    }
  }
};

class TimeoutNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<unsigned>("msec",
                                "After a certain amount of time, halt() the child if it is still "
                                "running.")};
  }

 protected:
  NodeStatus tick() override {
    if (!started_) {
      unsigned msec = 0;
      if (!getInput("msec", msec)) throw RuntimeError("Missing parameter [msec] in TimeoutNode");
      started_ = true;
      deadline_ = Clock::now() + std::chrono::milliseconds(msec);
      setStatus(NodeStatus::RUNNING);
    } else if (Clock::now() >= deadline_) {
      started_ = false;
      resetChild();
      return NodeStatus::FAILURE;
    }
    const NodeStatus s = child_->executeTick();
    if (isStatusCompleted(s)) {
      started_ = false;
      resetChild();
    }
    return s;
  }
  void halt() override {
    started_ = false;
    DecoratorNode::halt();
  }

 private:
  bool started_ = false;
  Clock::time_point deadline_;
};

class DelayNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<unsigned>("delay_msec", "Tick the child after a few milliseconds")};
  }

 protected:
  NodeStatus tick() override {
    if (!started_) {
      unsigned msec = 0;
      if (!getInput("delay_msec", msec))
        throw RuntimeError("Missing parameter [delay_msec] in DelayNode");
      started_ = true;
      deadline_ = Clock::now() + std::chrono::milliseconds(msec);
      setStatus(NodeStatus::RUNNING);
      return NodeStatus::RUNNING;
    }
    if (Clock::now() < deadline_) return NodeStatus::RUNNING;
    const NodeStatus s = child_->executeTick();
    if (isStatusCompleted(s)) {
      started_ = false;
      resetChild();
    }
    return s;
  }
  void halt() override {
    started_ = false;
    DecoratorNode::halt();
  }

 private:
  bool started_ = false;
  Clock::time_point deadline_;
};

class RunOnceNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<bool>("then_skip", true,
                            "If true, skip after the first execution, otherwise return the same "
                            "NodeStatus returned once by the child.")};
  }

 protected:
  NodeStatus tick() override {
    bool skip = true;
    if (auto r = getInput<bool>("then_skip")) skip = r.value();
    if (already_ticked_) return skip ? NodeStatus::SKIPPED : returned_;
    setStatus(NodeStatus::RUNNING);
    const NodeStatus s = child_->executeTick();
    if (isStatusCompleted(s)) {
      already_ticked_ = true;
      returned_ = s;
      resetChild();
    }
    return s;
  }

 private:
  bool already_ticked_ = false;
  NodeStatus returned_ = NodeStatus::IDLE;
};

class PreconditionNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {
        InputPort<std::string>("if"),
        InputPort<NodeStatus>("else", NodeStatus::FAILURE, "Return status if condition is false")};
  }

 protected:
  NodeStatus tick() override {
    loadExecutor();
    NodeStatus else_status = NodeStatus::FAILURE;
    if (!getInput("else", else_status))
      throw RuntimeError("Missing parameter [else] in Precondition");
    ScriptEnvironment env = scriptEnvironment();
    const bool tick_child = children_running_ || scriptResultIsTrue(executor_(env));
    if (!tick_child) return else_status;
    const NodeStatus s = child_->executeTick();
    children_running_ = s == NodeStatus::RUNNING;
    if (!children_running_) resetChild();
    return s;
  }
  void halt() override {
    children_running_ = false;
    DecoratorNode::halt();
  }

 private:
  void loadExecutor() {
    std::string script;
    if (!getInput("if", script)) throw RuntimeError("Missing parameter [if] in Precondition");
    if (script == script_ && executor_) return;
    auto fn = parseScript(script);
    if (!fn) throw RuntimeError(fn.error());
    executor_ = fn.value();
    script_ = script;
  }
  std::string script_;
  ScriptFunction executor_;
  bool children_running_ = false;
};

// SkipUnlessUpdated (if_not_updated = SKIPPED) and WaitValueUpdate (RUNNING).
class EntryUpdatedDecorator : public DecoratorNode {
 public:
  EntryUpdatedDecorator(const std::string& n, const NodeConfig& c, NodeStatus if_not_updated)
      : DecoratorNode(n, c), if_not_updated_(if_not_updated) {
    auto it = config().input_ports.find("entry");
    if (it == config().input_ports.end() || it->second.empty())
      throw RuntimeError("Missing port 'entry' in " + n);
    std::string_view stripped;
    entry_key_ = isBlackboardPointer(it->second, &stripped) ? std::string(stripped) : it->second;
  }
  static PortsList providedPorts() { return {InputPort<Any>("entry", "Entry to check")}; }

 protected:
  NodeStatus tick() override {
    if (still_executing_) {
      const NodeStatus s = child_->executeTick();
      still_executing_ = s == NodeStatus::RUNNING;
      return s;
    }
    auto entry = config().blackboard->getEntry(entry_key_);
    if (!entry) return if_not_updated_;
    const auto seq = static_cast<int64_t>(entry->sequence_id);
    if (seq == sequence_id_) return if_not_updated_;
    sequence_id_ = seq;
    const NodeStatus s = child_->executeTick();
    still_executing_ = s == NodeStatus::RUNNING;
    return s;
  }
  void halt() override {
    still_executing_ = false;
    DecoratorNode::halt();
  }

 private:
  NodeStatus if_not_updated_;
  std::string entry_key_;
  int64_t sequence_id_ = -1;
  bool still_executing_ = false;
};

template <class T>
class LoopNode : public DecoratorNode {
 public:
  LoopNode(const std::string& n, const NodeConfig& c) : DecoratorNode(n, c) {
    const std::string raw = getRawPortValue("queue");
    if (!isBlackboardPointer(raw)) static_queue_ = convertFromString<SharedQueue<T>>(raw);
  }
  static PortsList providedPorts() {
    return {BidirectionalPort<SharedQueue<T>>("queue"),
            InputPort<NodeStatus>("if_empty", NodeStatus::SUCCESS,
                                  "Status to return if queue is empty: SUCCESS, FAILURE, SKIPPED"),
            OutputPort<T>("value")};
  }

 protected:
  NodeStatus tick() override {
    bool popped = false;
    if (status() == NodeStatus::IDLE) {
      child_running_ = false;
      // A literal queue is copied afresh every time the loop starts.
      if (static_queue_) current_ = std::make_shared<std::deque<T>>(*static_queue_);
    }
    if (!child_running_) {
      if (!static_queue_) {
        const std::string raw = getRawPortValue("queue");  // keep alive: key views into it
        std::string_view key;
        isBlackboardPointer(raw, &key);
        if (key == "=") key = "queue";
        auto entry = config().blackboard->getEntry(std::string(key));
        if (entry && !entry->value.empty()) {
          if (auto* q = entry->value.template castPtr<SharedQueue<T>>()) {
            current_ = *q;
          } else if (auto* v = entry->value.template castPtr<std::vector<T>>()) {
            if (status() == NodeStatus::IDLE || !current_)
              current_ = std::make_shared<std::deque<T>>(v->begin(), v->end());
          } else if (entry->value.isString()) {
            if (status() == NodeStatus::IDLE || !current_)
              current_ =
                  convertFromString<SharedQueue<T>>(entry->value.template cast<std::string>());
          } else {
            throw RuntimeError("[" + name() +
                               "]: the blackboard entry of port [queue] is not a queue");
          }
        }
      }
      if (current_ && !current_->empty()) {
        T value = std::move(current_->front());
        current_->pop_front();
        popped = true;
        setOutput("value", value);
      }
    }
    if (!popped && !child_running_) {
      auto r = getInput<NodeStatus>("if_empty");
      return r ? r.value() : NodeStatus::SUCCESS;
    }
    if (status() == NodeStatus::IDLE) setStatus(NodeStatus::RUNNING);
    const NodeStatus s = child_->executeTick();
    child_running_ = s == NodeStatus::RUNNING;
    if (isStatusCompleted(s)) resetChild();
    if (s == NodeStatus::FAILURE) return NodeStatus::FAILURE;
    return NodeStatus::RUNNING;
  }
  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }

 private:
  bool child_running_ = false;
  SharedQueue<T> static_queue_;
  SharedQueue<T> current_;
};

// ---------------- actions ----------------

class AlwaysNode : public SyncActionNode {
 public:
  AlwaysNode(const std::string& n, const NodeConfig& c, NodeStatus s)
      : SyncActionNode(n, c), s_(s) {}

 protected:
  NodeStatus tick() override { return s_; }

 private:
  NodeStatus s_;
};

class ScriptNode : public SyncActionNode {
 public:
  ScriptNode(const std::string& n, const NodeConfig& c, bool condition)
      : SyncActionNode(n, c), condition_(condition) {
    const std::string raw = getRawPortValue("code");
    if (!isBlackboardPointer(raw)) load();
  }
  static PortsList providedPorts() {
    return {InputPort<std::string>("code", "Piece of code that can be parsed")};
  }
  NodeType type() const override { return condition_ ? NodeType::CONDITION : NodeType::ACTION; }

 protected:
  NodeStatus tick() override {
    load();
    ScriptEnvironment env = scriptEnvironment();
    const Any result = executor_(env);
    if (!condition_) return NodeStatus::SUCCESS;
    return scriptResultIsTrue(result) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

 private:
  void load() {
    std::string code;
    if (!getInput("code", code))
      throw RuntimeError(std::string("Missing port [code] in ") +
                         (condition_ ? "ScriptCondition" : "Script"));
    if (code == code_ && executor_) return;
    auto fn = parseScript(code);
    if (!fn) throw RuntimeError(fn.error());
    executor_ = fn.value();
    code_ = code;
  }
  bool condition_;
  std::string code_;
  ScriptFunction executor_;
};

class SetBlackboardNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() {
    return {InputPort("value", "Value to be written into the output_key"),
            BidirectionalPort("output_key",
                              "Name of the blackboard entry where the value should be written")};
  }

 protected:
  NodeStatus tick() override {
    std::string key = getRawPortValue("output_key");
    std::string_view stripped;
    if (isBlackboardPointer(key, &stripped)) key = std::string(stripped);
    if (key.empty()) throw RuntimeError("missing port [output_key]");
    const std::string value_text = getRawPortValue("value");
    auto& bb = *config().blackboard;
    auto dst = bb.getEntry(key);
    Any out;
    if (isBlackboardPointer(value_text, &stripped)) {
      auto src = bb.getEntry(std::string(stripped));
      if (!src) throw RuntimeError("Can't find the port referred by [value]");
      if (!dst) dst = bb.createEntry(key, src->info);
      out = src->value;
    } else {
      out = Any(value_text);
    }
    if (out.empty()) return NodeStatus::FAILURE;
    if (dst && dst->info.type() != typeid(std::string) && dst->info.isStronglyTyped() &&
        out.isString()) {
      try {
        out = dst->info.parseString(out.cast<std::string>());
      } catch (const std::exception& e) {
        throw LogicError("Can't convert string [" + out.cast<std::string>() + "] to type [" +
                         dst->info.typeName() + "]: " + e.what());
      }
    }
    bb.set(key, out);
    return NodeStatus::SUCCESS;
  }
};

class UnsetBlackboardNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() {
    return {InputPort<std::string>("key", "Key of the entry to remove")};
  }

 protected:
  NodeStatus tick() override {
    std::string key;
    if (!getInput("key", key)) throw RuntimeError("missing input port [key]");
    config().blackboard->unset(key);
    return NodeStatus::SUCCESS;
  }
};

class WasEntryUpdatedNode : public SyncActionNode {
 public:
  WasEntryUpdatedNode(const std::string& n, const NodeConfig& c) : SyncActionNode(n, c) {
    const std::string raw = getRawPortValue("entry");
    std::string_view stripped;
    entry_key_ = isBlackboardPointer(raw, &stripped) ? std::string(stripped) : raw;
  }
  static PortsList providedPorts() { return {InputPort<Any>("entry", "Entry to check")}; }

 protected:
  NodeStatus tick() override {
    auto entry = config().blackboard->getEntry(entry_key_);
    if (!entry) return NodeStatus::FAILURE;
    const auto seq = static_cast<int64_t>(entry->sequence_id);
    if (seq == sequence_id_) return NodeStatus::FAILURE;
    sequence_id_ = seq;
    return NodeStatus::SUCCESS;
  }

 private:
  std::string entry_key_;
  int64_t sequence_id_ = -1;
};

class SleepNode : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static PortsList providedPorts() { return {InputPort<unsigned>("msec")}; }
  NodeStatus onStart() override {
    unsigned msec = 0;
    if (!getInput("msec", msec)) throw RuntimeError("Missing parameter [msec] in SleepNode");
    if (msec == 0) return NodeStatus::SUCCESS;
    deadline_ = Clock::now() + std::chrono::milliseconds(msec);
    return NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override {
    return Clock::now() >= deadline_ ? NodeStatus::SUCCESS : NodeStatus::RUNNING;
  }
  void onHalted() override {}

 private:
  Clock::time_point deadline_;
};

template <class T, class... Extra>
void add(BehaviorTreeFactory& f, const std::string& id, NodeType type, PortsList ports,
         Extra... extra) {
  TreeNodeManifest m;
  m.registration_ID = id;
  m.type = type;
  m.ports = std::move(ports);
  f.registerBuilder(std::move(m), [=](const std::string& name, const NodeConfig& config) {
    return std::unique_ptr<TreeNode>(std::make_unique<T>(name, config, extra...));
  });
}

}  // namespace

NodeStatus SubTreeNode::tick() {
  if (status() == NodeStatus::IDLE) setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  if (isStatusCompleted(s)) resetChild();
  return s;
}

bool builtinChildCount(const std::string& id, size_t& min_children, size_t& max_children) {
  if (id == "IfThenElse" || id == "WhileDoElse") {
    min_children = 2;
    max_children = 3;
    return true;
  }
  if (id == "TryCatch") {
    min_children = 2;
    max_children = 0;
    return true;
  }
  if (id.size() == 7 && id.rfind("Switch", 0) == 0 && id[6] >= '2' && id[6] <= '6') {
    min_children = max_children = static_cast<size_t>(id[6] - '0') + 1;
    return true;
  }
  return false;
}

void registerBuiltinNodes(BehaviorTreeFactory& f) {
  const auto C = NodeType::CONTROL, D = NodeType::DECORATOR, A = NodeType::ACTION,
             K = NodeType::CONDITION;
  add<ShortCircuitNode>(f, "Sequence", C, {}, false, NodeStatus::FAILURE);
  add<ShortCircuitNode>(f, "AsyncSequence", C, {}, true, NodeStatus::FAILURE);
  add<SequenceWithMemoryNode>(f, "SequenceWithMemory", C, {});
  add<ReactiveNode>(f, "ReactiveSequence", C, {}, true);
  add<ShortCircuitNode>(f, "Fallback", C, {}, false, NodeStatus::SUCCESS);
  add<ShortCircuitNode>(f, "AsyncFallback", C, {}, true, NodeStatus::SUCCESS);
  add<ReactiveNode>(f, "ReactiveFallback", C, {}, false);
  add<ParallelNode>(f, "Parallel", C, ParallelNode::providedPorts());
  add<ParallelAllNode>(f, "ParallelAll", C, ParallelAllNode::providedPorts());
  add<IfThenElseNode>(f, "IfThenElse", C, {});
  add<WhileDoElseNode>(f, "WhileDoElse", C, {});
  add<SwitchNode<2>>(f, "Switch2", C, SwitchNode<2>::providedPorts());
  add<SwitchNode<3>>(f, "Switch3", C, SwitchNode<3>::providedPorts());
  add<SwitchNode<4>>(f, "Switch4", C, SwitchNode<4>::providedPorts());
  add<SwitchNode<5>>(f, "Switch5", C, SwitchNode<5>::providedPorts());
  add<SwitchNode<6>>(f, "Switch6", C, SwitchNode<6>::providedPorts());
  add<TryCatchNode>(f, "TryCatch", C, TryCatchNode::providedPorts());

  add<InverterNode>(f, "Inverter", D, {});
  add<ForceNode>(f, "ForceSuccess", D, {}, NodeStatus::SUCCESS);
  add<ForceNode>(f, "ForceFailure", D, {}, NodeStatus::FAILURE);
  add<RetryNode>(f, "RetryUntilSuccessful", D, RetryNode::providedPorts());
  add<RepeatNode>(f, "Repeat", D, RepeatNode::providedPorts());
  add<KeepRunningUntilFailureNode>(f, "KeepRunningUntilFailure", D, {});
  add<TimeoutNode>(f, "Timeout", D, TimeoutNode::providedPorts());
  add<DelayNode>(f, "Delay", D, DelayNode::providedPorts());
  add<RunOnceNode>(f, "RunOnce", D, RunOnceNode::providedPorts());
  add<PreconditionNode>(f, "Precondition", D, PreconditionNode::providedPorts());
  add<EntryUpdatedDecorator>(f, "SkipUnlessUpdated", D, EntryUpdatedDecorator::providedPorts(),
                             NodeStatus::SKIPPED);
  add<EntryUpdatedDecorator>(f, "WaitValueUpdate", D, EntryUpdatedDecorator::providedPorts(),
                             NodeStatus::RUNNING);
  add<LoopNode<int>>(f, "LoopInt", D, LoopNode<int>::providedPorts());
  add<LoopNode<bool>>(f, "LoopBool", D, LoopNode<bool>::providedPorts());
  add<LoopNode<double>>(f, "LoopDouble", D, LoopNode<double>::providedPorts());
  add<LoopNode<std::string>>(f, "LoopString", D, LoopNode<std::string>::providedPorts());
  {
    TreeNodeManifest m;
    m.registration_ID = "SubTree";
    m.type = NodeType::SUBTREE;
    f.registerBuilder(std::move(m), [](const std::string& name, const NodeConfig& config) {
      return std::unique_ptr<TreeNode>(std::make_unique<SubTreeNode>(name, config));
    });
  }

  add<AlwaysNode>(f, "AlwaysSuccess", A, {}, NodeStatus::SUCCESS);
  add<AlwaysNode>(f, "AlwaysFailure", A, {}, NodeStatus::FAILURE);
  add<ScriptNode>(f, "Script", A, ScriptNode::providedPorts(), false);
  add<ScriptNode>(f, "ScriptCondition", K, ScriptNode::providedPorts(), true);
  add<SetBlackboardNode>(f, "SetBlackboard", A, SetBlackboardNode::providedPorts());
  add<UnsetBlackboardNode>(f, "UnsetBlackboard", A, UnsetBlackboardNode::providedPorts());
  add<SleepNode>(f, "Sleep", A, SleepNode::providedPorts());
  add<WasEntryUpdatedNode>(f, "WasEntryUpdated", K, WasEntryUpdatedNode::providedPorts());
}

}  // namespace airet::bt
