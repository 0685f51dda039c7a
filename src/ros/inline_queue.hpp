#pragma once
// A roscpp callback queue that runs a callback at once, on the thread that adds it, instead of
// waking another thread to run it. For a service, that thread is roscpp's poll thread, the one
// that has just read the request: the answer goes out without a hand-over to a spinner thread,
// which is one thread wake-up less per call (docs/ros.md, "Measurements").
//
// `gate(run)` decides: it calls `run` and returns true, or returns false without calling it when
// the callback must not run now (the node's: while a mission tick has the core, so that the poll
// thread never waits for the core; the mission may be waiting for the poll thread). A callback
// the gate refuses goes to `fallback`, which a thread of its own serves. C++17 (ROS headers).
#include <cstdint>
#include <functional>
#include <mutex>

#include <ros/callback_queue_interface.h>

namespace airet::ros {

class InlineQueue : public ::ros::CallbackQueueInterface {
 public:
  using Gate = std::function<bool(const std::function<void()>& run)>;

  InlineQueue(::ros::CallbackQueueInterface* fallback, Gate gate)
      : fallback_(fallback), gate_(std::move(gate)) {}

  void addCallback(const ::ros::CallbackInterfacePtr& callback, std::uint64_t owner_id) override {
    {
      std::lock_guard lock(running_);
      if (gate_([&] { (void)callback->call(); })) return;
    }
    fallback_->addCallback(callback, owner_id);
  }

  // Returns once no callback of `owner_id` runs here or waits in the fallback (roscpp calls it
  // when a service is unadvertised). Not to be called from one of the callbacks.
  void removeByID(std::uint64_t owner_id) override {
    std::lock_guard lock(running_);
    fallback_->removeByID(owner_id);
  }

 private:
  ::ros::CallbackQueueInterface* fallback_;
  Gate gate_;
  std::mutex running_;  // held while a callback runs here
};

}  // namespace airet::ros
