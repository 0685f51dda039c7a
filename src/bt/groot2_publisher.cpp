// Groot2 live monitor over ZeroMQ, protocol as described in btcpp-v4-format.md §8 and in
// BehaviorTree.CPP's groot2_protocol.h (request/reply headers, hook JSON).
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <thread>
#include <unordered_map>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include <nlohmann/json.hpp>

#include "airet/bt/groot2.hpp"

namespace airet::bt {

namespace {
constexpr uint8_t kProtocol = 2;
constexpr size_t kMaxTransitions = 1000;  // BT.CPP keeps the last 1,000 between two 't'
using SteadyClock = std::chrono::steady_clock;

int64_t micros(std::chrono::system_clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::microseconds>(t.time_since_epoch()).count();
}
void putLE(std::string& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

// One breakpoint or replacement on a node (Groot2's "hook"), as BT.CPP's Monitor::Hook.
struct Hook {
  enum class Mode { BREAKPOINT = 0, REPLACE = 1 };
  bool enabled = true;
  int position = 0;  // 0 = before the tick (the only one BT.CPP acts on), 1 = after
  uint16_t uid = 0;
  Mode mode = Mode::BREAKPOINT;
  bool ready = false;  // set by 'U' to release a waiting breakpoint
  bool remove_when_done = false;
  NodeStatus desired_status = NodeStatus::SKIPPED;
};

nlohmann::json hookToJson(const Hook& h) {
  return {{"enabled", h.enabled},
          {"uid", h.uid},
          {"mode", static_cast<int>(h.mode)},
          {"once", h.remove_when_done},
          {"desired_status", toStr(h.desired_status)},
          {"position", h.position}};
}
void hookFromJson(const nlohmann::json& j, Hook& h) {
  h.enabled = j.at("enabled").get<bool>();
  h.uid = j.at("uid").get<uint16_t>();
  h.remove_when_done = j.at("once").get<bool>();
  h.mode = static_cast<Hook::Mode>(j.at("mode").get<int>());
  h.position = j.at("position").get<int>();
  h.desired_status = convertFromString<NodeStatus>(j.at("desired_status").get<std::string>());
}

// A blackboard as BT.CPP's ExportBlackboardToJSON writes it: numbers, booleans and strings as
// themselves, entries never written as null.
nlohmann::json blackboardToJson(Blackboard& bb) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& key : bb.getKeys()) {
    const Any v = bb.getAny(key);
    if (v.empty())
      out[key] = nullptr;
    else if (v.isType<bool>())
      out[key] = v.cast<bool>();
    else if (v.isIntegral())
      out[key] = v.cast<int64_t>();
    else if (v.isNumber())
      out[key] = v.cast<double>();
    else
      out[key] = v.toString();
  }
  return out;
}
}  // namespace

struct Groot2Publisher::Impl {
  Tree& tree;
  std::string tree_xml;
  std::array<uint8_t, 16> uuid{};
  std::map<std::string, std::shared_ptr<Tree::Subtree>> subtrees;  // main tree under its ID
  std::unordered_map<uint16_t, TreeNode*> nodes;

  std::mutex mutex;  // statuses and transitions
  // Per node: current status and the last non-IDLE one (Groot2 shows IDLE as 10 + previous).
  std::unordered_map<uint16_t, std::pair<NodeStatus, NodeStatus>> status;
  bool recording = false;
  int64_t recording_start_us = 0;
  std::deque<std::string> transitions;  // 9 bytes each
  int observer = 0;

  std::mutex hooks_mutex;  // hooks and their waits
  std::condition_variable hooks_changed;
  std::unordered_map<uint16_t, std::shared_ptr<Hook>> hooks;
  std::atomic<size_t> hook_count{0};
  std::atomic<int64_t> last_request_ms{0};
  std::atomic<int64_t> max_heartbeat_ms{5000};
  bool has_heartbeat = true;

  std::atomic<bool> running{true};
  zmq::context_t context{1};
  zmq::socket_t rep{context, zmq::socket_type::rep};
  zmq::socket_t pub{context, zmq::socket_type::pub};  // used by the ticking thread only
  std::thread server;

  Impl(Tree& owner, unsigned port, const std::string& address) : tree(owner) {
    tree_xml = writeTreeToXML(tree, true, true);
    std::random_device rd;
    for (auto& b : uuid) b = static_cast<uint8_t>(rd());
    for (const auto& sub : tree.subtrees())
      subtrees[sub->instance_name.empty() ? sub->tree_ID : sub->instance_name] = sub;
    for (auto* n : tree.nodes()) {
      status[n->UID()] = {n->status(), NodeStatus::IDLE};
      nodes[n->UID()] = n;
    }
    rep.set(zmq::sockopt::rcvtimeo, 100);
    rep.set(zmq::sockopt::linger, 0);
    pub.set(zmq::sockopt::linger, 0);
    const std::string host = address.empty() ? "127.0.0.1" : address;
    try {
      rep.bind("tcp://" + host + ":" + std::to_string(port));
      pub.bind("tcp://" + host + ":" + std::to_string(port + 1));
    } catch (const zmq::error_t& e) {
      throw RuntimeError("Groot2 monitor: cannot listen on " + host + ":" + std::to_string(port) +
                         "/" + std::to_string(port + 1) + ": " + e.what());
    }
    observer = tree.addObserver([this](std::chrono::system_clock::time_point t, const TreeNode& n,
                                       NodeStatus prev, NodeStatus now) {
      std::scoped_lock lock(mutex);
      auto& s = status[n.UID()];
      s.first = now;
      if (now == NodeStatus::IDLE) s.second = prev;
      if (recording) {
        std::string tr;
        putLE(tr, static_cast<uint64_t>(std::max<int64_t>(0, micros(t) - recording_start_us)), 6);
        putLE(tr, n.UID(), 2);
        tr.push_back(static_cast<char>(now));
        transitions.push_back(std::move(tr));
        if (transitions.size() > kMaxTransitions) transitions.pop_front();
      }
    });
    // The callbacks only look the hooks up; the node and the tree call them under their own
    // mutexes, so the destructor can take them back while another thread ticks.
    for (auto& [uid, node] : nodes) {
      const uint16_t id = uid;
      node->setPreTickFunction([this, id](TreeNode&) { return onPreTick(id); });
    }
    touch();
    server = std::thread([this] { serve(); });
  }

  // May run while another thread ticks the tree: release a tick blocked at a breakpoint first
  // (the callback holds its node's pre-tick mutex while it waits), then take the callbacks back;
  // each removal waits for a call in flight, so none runs once the members are destroyed.
  ~Impl() {
    running = false;
    enableAll(false);
    if (server.joinable()) server.join();
    for (auto& [uid, node] : nodes) node->setPreTickFunction({});
    tree.removeObserver(observer);
  }

  static int64_t nowMs() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               SteadyClock::now().time_since_epoch())
        .count();
  }
  void touch() { last_request_ms = nowMs(); }

  // Runs in the ticking thread before every tick of a node.
  NodeStatus onPreTick(uint16_t uid) {
    if (hook_count.load(std::memory_order_relaxed) == 0) return NodeStatus::IDLE;
    std::unique_lock lock(hooks_mutex);
    auto it = hooks.find(uid);
    if (it == hooks.end() || it->second->position != 0) return NodeStatus::IDLE;
    auto hook = it->second;
    if (!hook->enabled) return NodeStatus::IDLE;
    // Tell Groot2 that the node was reached (part 1: the uid as text, as BT.CPP sends it).
    std::string header;
    header.push_back(static_cast<char>(kProtocol));
    header.push_back('N');
    putLE(header, 0, 4);
    const std::string uid_text = std::to_string(uid);
    std::array<zmq::const_buffer, 2> parts{zmq::buffer(header), zmq::buffer(uid_text)};
    try {
      zmq::send_multipart(pub, parts, zmq::send_flags::dontwait);
    } catch (const zmq::error_t&) {
    }
    if (hook->mode == Hook::Mode::BREAKPOINT) {
      hooks_changed.wait(lock, [&] { return hook->ready || !hook->enabled || !running; });
      hook->ready = false;
      if (!hook->enabled || !running) return NodeStatus::IDLE;
    }
    const NodeStatus result = hook->desired_status;
    if (hook->remove_when_done) eraseHook(uid);
    return result;  // SUCCESS / FAILURE replace the tick, anything else lets the node tick
  }

  void eraseHook(uint16_t uid) {  // hooks_mutex held
    if (hooks.erase(uid)) hook_count = hooks.size();
  }

  void insertHook(const nlohmann::json& j) {
    Hook incoming;
    hookFromJson(j, incoming);
    if (!nodes.count(incoming.uid)) throw RuntimeError("Node ID not found");
    std::scoped_lock lock(hooks_mutex);
    auto& slot = hooks[incoming.uid];
    if (slot) {
      // Updating a breakpoint into a replacement releases a tick waiting at it.
      const bool was_breakpoint = slot->mode == Hook::Mode::BREAKPOINT;
      const bool ready = slot->ready;
      *slot = incoming;
      slot->ready = ready || (was_breakpoint && incoming.mode == Hook::Mode::REPLACE);
    } else {
      slot = std::make_shared<Hook>(incoming);
    }
    hook_count = hooks.size();
    hooks_changed.notify_all();
  }

  bool unlock(const nlohmann::json& j) {
    const auto uid = j.at("uid").get<uint16_t>();
    const auto text = j.at("desired_status").get<std::string>();
    const bool remove = j.at("remove_when_done").get<bool>();
    const NodeStatus desired = text == "SUCCESS"   ? NodeStatus::SUCCESS
                               : text == "FAILURE" ? NodeStatus::FAILURE
                                                   : NodeStatus::SKIPPED;
    std::scoped_lock lock(hooks_mutex);
    auto it = hooks.find(uid);
    if (it == hooks.end()) return false;
    it->second->desired_status = desired;
    it->second->remove_when_done = it->second->remove_when_done || remove;
    if (it->second->mode == Hook::Mode::BREAKPOINT) it->second->ready = true;
    hooks_changed.notify_all();
    return true;
  }

  bool remove(const nlohmann::json& j) {
    const auto uid = j.at("uid").get<uint16_t>();
    std::scoped_lock lock(hooks_mutex);
    auto it = hooks.find(uid);
    if (it == hooks.end()) return false;
    it->second->enabled = false;  // a tick waiting at it goes on
    eraseHook(uid);
    hooks_changed.notify_all();
    return true;
  }

  void removeAll() {
    std::scoped_lock lock(hooks_mutex);
    for (auto& [uid, hook] : hooks) hook->enabled = false;
    hooks.clear();
    hook_count = 0;
    hooks_changed.notify_all();
  }

  void enableAll(bool enable) {
    std::scoped_lock lock(hooks_mutex);
    for (auto& [uid, hook] : hooks) hook->enabled = enable;
    hooks_changed.notify_all();
  }

  std::string dumpHooks() {
    std::scoped_lock lock(hooks_mutex);
    nlohmann::json out = nlohmann::json::array();
    for (const auto& [uid, hook] : hooks) out.push_back(hookToJson(*hook));
    return out.dump();
  }

  std::string replyHeader(const std::string& request) {
    std::string h = request.substr(0, 6);
    h[0] = static_cast<char>(kProtocol);
    h.append(reinterpret_cast<const char*>(uuid.data()), uuid.size());
    return h;
  }

  // Only the names that exist are answered, as in BT.CPP (an empty list gives {}).
  nlohmann::json blackboards(const std::string& names) {
    nlohmann::json out = nlohmann::json::object();
    for (auto part : splitString(names, ';')) {
      auto it = subtrees.find(std::string(part));
      if (it != subtrees.end()) out[it->first] = blackboardToJson(*it->second->blackboard);
    }
    return out;
  }

  void checkHeartbeat() {
    const bool alive = nowMs() - last_request_ms.load() < max_heartbeat_ms.load();
    if (alive != has_heartbeat) {
      has_heartbeat = alive;
      enableAll(alive);
    }
  }

  // Answers one request; returns false if the reply is an error (already filled in).
  bool answer(const std::vector<zmq::message_t>& request, std::vector<std::string>& reply) {
    const std::string head = request[0].to_string();
    auto error = [&](const std::string& what) {
      reply = {"error", what};
      return false;
    };
    if (head.size() != 6 || static_cast<uint8_t>(head[0]) != kProtocol)
      return error("wrong request header (protocol 2 expected)");
    const char type = head[1];
    const bool has_arg = request.size() > 1;
    const std::string arg = has_arg ? request[1].to_string() : std::string();
    reply.push_back(replyHeader(head));
    try {
      switch (type) {
        case 'T':
          reply.push_back(tree_xml);
          return true;
        case 'S': {
          std::string buffer;
          std::scoped_lock lock(mutex);
          for (const auto* n : tree.nodes()) {
            const auto& s = status[n->UID()];
            putLE(buffer, n->UID(), 2);
            const uint8_t code = s.first == NodeStatus::IDLE && s.second != NodeStatus::IDLE
                                     ? static_cast<uint8_t>(10 + static_cast<int>(s.second))
                                     : static_cast<uint8_t>(s.first);
            buffer.push_back(static_cast<char>(code));
          }
          reply.push_back(buffer);
          return true;
        }
        case 'B': {
          if (!has_arg) return error("must be 2 parts message");
          const auto packed = nlohmann::json::to_msgpack(blackboards(arg));
          reply.emplace_back(packed.begin(), packed.end());
          return true;
        }
        case 'I': {
          if (!has_arg) return error("must be 2 parts message");
          const auto j = nlohmann::json::parse(arg);
          if (j.is_array()) {
            for (const auto& h : j) insertHook(h);
          } else {
            insertHook(j);
          }
          return true;
        }
        case 'U':
          if (!has_arg) return error("must be 2 parts message");
          return unlock(nlohmann::json::parse(arg)) ? true : error("Node ID not found");
        case 'R':
          if (!has_arg) return error("must be 2 parts message");
          return remove(nlohmann::json::parse(arg)) ? true : error("Node ID not found");
        case 'A':
          removeAll();
          return true;
        case 'X':
          enableAll(false);
          return true;
        case 'D':
          reply.push_back(dumpHooks());
          return true;
        case 'r': {
          if (!has_arg) return error("must be 2 parts message");
          std::scoped_lock lock(mutex);
          if (arg == "start") {
            recording = true;
            recording_start_us = micros(std::chrono::system_clock::now());
            transitions.clear();
            reply.push_back(std::to_string(recording_start_us));
          } else if (arg == "stop") {
            recording = false;
          }
          return true;
        }
        case 't': {
          std::string buffer;
          std::scoped_lock lock(mutex);
          for (const auto& tr : transitions) buffer += tr;
          transitions.clear();
          reply.push_back(buffer);
          return true;
        }
        default:
          return error(std::string("Request not recognized: '") + type + "'");
      }
    } catch (const std::exception& e) {
      return error(e.what());
    }
  }

  void serve() {
    while (running) {
      checkHeartbeat();
      std::vector<zmq::message_t> request;
      zmq::recv_result_t got;
      try {
        got = zmq::recv_multipart(rep, std::back_inserter(request));
      } catch (const zmq::error_t&) {
        break;
      }
      if (!got || request.empty()) continue;
      touch();  // any request is a heartbeat
      checkHeartbeat();
      std::vector<std::string> reply;
      answer(request, reply);
      std::vector<zmq::const_buffer> parts;
      for (const auto& r : reply) parts.emplace_back(zmq::buffer(r));
      try {
        zmq::send_multipart(rep, parts);
      } catch (const zmq::error_t&) {
        break;
      }
    }
  }
};

Groot2Publisher::Groot2Publisher(Tree& tree, unsigned port, const std::string& bind_address)
    : impl_(std::make_unique<Impl>(tree, port, bind_address)) {}
Groot2Publisher::~Groot2Publisher() = default;

void Groot2Publisher::setMaxHeartbeatDelay(std::chrono::milliseconds delay) {
  impl_->max_heartbeat_ms = delay.count();
}

}  // namespace airet::bt
