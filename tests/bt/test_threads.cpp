// A tree ticked in one thread while another reads its blackboards or tears its monitor down.
// Two kinds of test: lock discipline, deterministic (while a test holds the lock a reader or writer
// must take, that reader or writer has to wait), and stress runs that ASan (or a
// -fsanitize=thread build) turns into failures if a string value is copied while being replaced
// or a callback runs after its owner is gone.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <string>
#include <thread>

#include "airet/bt/factory.hpp"

#ifdef AIRET_BT_HAS_GROOT2
#include <nlohmann/json.hpp>

#include "groot2_client.hpp"
#endif

using namespace airet::bt;
using namespace airet::bt::testing;
using namespace std::chrono_literals;

namespace {
// Longer than the small-string buffer, so that copying a string while it is replaced reads freed
// memory.
std::string longValue(int i) {
  return "value-" + std::to_string(i) + std::string(64, 'x');
}

// True if `op` is still waiting after a while (it should be: the test holds the lock it needs),
// then true again if it finishes once `release` ran.
template <class Op, class Release>
void expectBlockedUntil(Op op, Release release) {
  auto done = std::async(std::launch::async, op);
  EXPECT_EQ(done.wait_for(100ms), std::future_status::timeout) << "did not wait for the lock";
  release();
  ASSERT_EQ(done.wait_for(10s), std::future_status::ready);
  done.get();
}
}  // namespace

TEST(BlackboardThreads, RemappedWriteAndParentReadTakeTheEntryLock) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("inner", "outer");
  child->set("inner", longValue(0));
  auto entry = parent->getEntry("outer");
  ASSERT_TRUE(entry);
  ASSERT_EQ(child->getEntry("inner"), entry);  // one entry, reached through two blackboards

  // A write through the child's remapping waits for the entry's lock...
  entry->mutex.lock();
  expectBlockedUntil([&] { child->set("inner", longValue(1)); }, [&] { entry->mutex.unlock(); });
  EXPECT_EQ(parent->getAny("outer").cast<std::string>(), longValue(1));
  // ...and so does a read of the parent (what Groot2's 'B' and the loggers do).
  entry->mutex.lock();
  expectBlockedUntil([&] { EXPECT_EQ(parent->get<std::string>("outer").value(), longValue(1)); },
                     [&] { entry->mutex.unlock(); });
}

TEST(BlackboardThreads, ScriptWritingThroughARemappedPortTakesTheEntryLock) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"M\">"
      "<BehaviorTree ID=\"Inner\"><Script code=\"v := 'in'\"/></BehaviorTree>"
      "<BehaviorTree ID=\"M\"><SubTree ID=\"Inner\" v=\"{outer}\"/></BehaviorTree></root>");
  tree.rootBlackboard()->set("outer", std::string("before"));
  auto entry = tree.rootBlackboard()->getEntry("outer");
  entry->mutex.lock();
  expectBlockedUntil([&] { EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS); },
                     [&] { entry->mutex.unlock(); });
  EXPECT_EQ(tree.rootBlackboard()->getAny("outer").cast<std::string>(), "in");
}

TEST(BlackboardThreads, RemappedWritesWhileTheParentIsRead) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("inner", "outer");
  child->set("inner", longValue(0));
  constexpr int kWrites = 20000;
  std::atomic<bool> writing{true};
  std::thread writer([&] {
    for (int i = 1; i <= kWrites; ++i) child->set("inner", longValue(i));
    writing = false;
  });
  int reads = 0;
  while (writing) {
    const std::string v = parent->getAny("outer").cast<std::string>();
    ASSERT_EQ(v.rfind("value-", 0), 0u) << v;
    ASSERT_EQ(v.size(), longValue(std::stoi(v.substr(6))).size());
    ++reads;
  }
  writer.join();
  EXPECT_EQ(parent->getAny("outer").cast<std::string>(), longValue(kWrites));
  EXPECT_GT(reads, 0);
}

TEST(TreeThreads, RemovingAnObserverWaitsForItsCallInFlight) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree></root>");
  std::promise<void> entered, leave;
  auto leave_signal = leave.get_future().share();
  std::atomic<int> calls{0};
  const int id = tree.addObserver([&](auto, const TreeNode&, NodeStatus, NodeStatus) {
    if (calls++ == 0) {
      entered.set_value();
      leave_signal.wait();
    }
  });
  auto ticking = std::async(std::launch::async, [&] { return tree.tickOnce(); });
  entered.get_future().wait();  // the ticking thread is inside the observer
  expectBlockedUntil([&] { tree.removeObserver(id); }, [&] { leave.set_value(); });
  EXPECT_EQ(ticking.get(), NodeStatus::SUCCESS);
  const int seen = calls;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(calls, seen);  // removed: no more calls
}

TEST(TreeThreads, ReplacingAPreTickFunctionWaitsForItsCallInFlight) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree></root>");
  TreeNode* node = tree.rootNode();
  std::promise<void> entered, leave;
  auto leave_signal = leave.get_future().share();
  node->setPreTickFunction([&](TreeNode&) {
    entered.set_value();
    leave_signal.wait();
    return NodeStatus::FAILURE;  // replaces the tick
  });
  auto ticking = std::async(std::launch::async, [&] { return tree.tickOnce(); });
  entered.get_future().wait();
  expectBlockedUntil([&] { node->setPreTickFunction({}); }, [&] { leave.set_value(); });
  EXPECT_EQ(ticking.get(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // no callback any more
}

#ifdef AIRET_BT_HAS_GROOT2
namespace {
const char* kRemappingTree =
    "<root BTCPP_format=\"4\" main_tree_to_execute=\"MainTree\">"
    "<BehaviorTree ID=\"Inner\"><Sequence><Script code=\"v := 'abcdefghijklmnopqrstuvwxyz-"
    "abcdefghijklmnopqrstuvwxyz'\"/><Script code=\"v := 'ABCDEFGHIJKLMNOPQRSTUVWXYZ-"
    "ABCDEFGHIJKLMNOPQRSTUVWXYZ'\"/></Sequence></BehaviorTree>"
    "<BehaviorTree ID=\"MainTree\"><SubTree ID=\"Inner\" v=\"{outer}\"/></BehaviorTree></root>";
}  // namespace

TEST(Groot2Threads, BlackboardRequestsWhileASubtreeWritesThroughARemappedPort) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(kRemappingTree);
  tree.rootBlackboard()->set("outer", std::string("start-") + std::string(60, '-'));
  unsigned port = 0;
  auto publisher = startPublisher(tree, port);
  ASSERT_TRUE(publisher);
  std::atomic<bool> ticking{true};
  std::atomic<int> answers{0};
  std::thread ticker([&] {
    // At least 3000 ticks, and on until the client has had its answers while the tree writes: a
    // fast tree may otherwise finish before the client's first request (10 s at most).
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    for (int i = 0; i < 3000 || (answers < 20 && std::chrono::steady_clock::now() < give_up); ++i)
      tree.tickOnce();
    ticking = false;
  });
  Groot2Client client(port);
  while (ticking) {
    const auto reply = client.request('B', std::string("MainTree"));
    ASSERT_EQ(reply.size(), 2u);
    const std::string v = nlohmann::json::from_msgpack(reply[1])["MainTree"]["outer"];
    ASSERT_TRUE(v.size() == 53 || v.size() == 66) << v;
    ++answers;
  }
  ticker.join();
  EXPECT_GT(answers, 0);
}

TEST(Groot2Threads, TeardownWhileAnotherThreadTicks) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(kRemappingTree);
  std::atomic<bool> stop{false};
  std::atomic<int> ticks{0};
  std::thread ticker([&] {
    while (!stop) {
      EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
      ++ticks;
    }
  });
  for (int round = 0; round < 10; ++round) {
    unsigned port = 0;
    auto publisher = startPublisher(tree, port);
    ASSERT_TRUE(publisher);
    const int before = ticks;
    while (ticks < before + 20) std::this_thread::yield();  // ticked while monitored
    publisher.reset();  // the observer and the pre-tick callbacks go while the tree ticks
  }
  stop = true;
  ticker.join();
  EXPECT_GT(ticks, 200);
}

TEST(Groot2Threads, TeardownReleasesATickWaitingAtABreakpoint) {
  BehaviorTreeFactory f;
  auto tree = f.createTreeFromText(kRemappingTree);
  unsigned port = 0;
  auto publisher = startPublisher(tree, port);
  ASSERT_TRUE(publisher);
  Groot2Client client(port);
  // uid 3 = the first Script of Inner (SubTree 1, Sequence 2).
  const std::string hook =
      nlohmann::json{{"enabled", true}, {"uid", 3},      {"mode", 0},
                     {"once", false},   {"position", 0}, {"desired_status", "SKIPPED"}}
          .dump();
  ASSERT_NE(client.request('I', hook).at(0), "error");
  auto ticking = std::async(std::launch::async, [&] { return tree.tickOnce(); });
  EXPECT_EQ(ticking.wait_for(200ms), std::future_status::timeout);  // waiting at the breakpoint
  publisher.reset();
  ASSERT_EQ(ticking.wait_for(10s), std::future_status::ready);
  EXPECT_EQ(ticking.get(), NodeStatus::SUCCESS);  // the node ticked normally once released
  EXPECT_EQ(tree.rootBlackboard()->getAny("outer").cast<std::string>().front(), 'A');
}
#endif
