#pragma once
// LoopInt, LoopBool, LoopDouble, LoopString: tick the child once per element of a queue.
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

template <class T>
class LoopNode : public DecoratorNode {
 public:
  LoopNode(const std::string& n, const NodeConfig& c) : DecoratorNode(n, c) {
    const std::string raw = getRawPortValue("queue");
    if (!isBlackboardPointer(raw)) static_queue_ = convertFromString<SharedQueue<T>>(raw);
  }
  static ModelPorts providedPorts() {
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
        std::unique_lock<std::mutex> entry_lock;
        if (entry) entry_lock = std::unique_lock(entry->mutex);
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

}  // namespace airet::bt
