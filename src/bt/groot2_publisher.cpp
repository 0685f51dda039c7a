// Groot2 live monitor over ZeroMQ, protocol as described in btcpp-v4-format.md §8.
#include <array>
#include <atomic>
#include <chrono>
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
int64_t nowMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}
void putLE(std::string& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
}  // namespace

struct Groot2Publisher::Impl {
  Tree& tree;
  std::string tree_xml;
  std::array<uint8_t, 16> uuid{};
  std::mutex mutex;
  // Per node: current status and the last non-IDLE one (Groot2 shows IDLE as 10 + previous).
  std::unordered_map<uint16_t, std::pair<NodeStatus, NodeStatus>> status;
  bool recording = false;
  std::string transitions;
  int observer = 0;
  std::atomic<bool> running{true};
  zmq::context_t context{1};
  zmq::socket_t rep{context, zmq::socket_type::rep};
  zmq::socket_t pub{context, zmq::socket_type::pub};
  std::thread server;

  Impl(Tree& t, unsigned port) : tree(t) {
    tree_xml = writeTreeToXML(tree, true, true);
    std::random_device rd;
    for (auto& b : uuid) b = static_cast<uint8_t>(rd());
    for (auto* n : tree.nodes()) status[n->UID()] = {n->status(), NodeStatus::IDLE};
    rep.set(zmq::sockopt::rcvtimeo, 100);
    rep.set(zmq::sockopt::linger, 0);
    pub.set(zmq::sockopt::linger, 0);
    rep.bind("tcp://*:" + std::to_string(port));
    pub.bind("tcp://*:" + std::to_string(port + 1));
    observer = tree.addObserver([this](std::chrono::system_clock::time_point, const TreeNode& n,
                                       NodeStatus prev, NodeStatus now) {
      std::scoped_lock lock(mutex);
      auto& s = status[n.UID()];
      s.first = now;
      if (now == NodeStatus::IDLE) s.second = prev;
      if (recording) {
        putLE(transitions, static_cast<uint64_t>(nowMicros()), 6);
        putLE(transitions, n.UID(), 2);
        transitions.push_back(static_cast<char>(now));
      }
    });
    server = std::thread([this] { serve(); });
  }

  ~Impl() {
    tree.removeObserver(observer);
    running = false;
    if (server.joinable()) server.join();
  }

  std::string replyHeader(const std::string& request) {
    std::string h = request.substr(0, 6);
    h.append(reinterpret_cast<const char*>(uuid.data()), uuid.size());
    return h;
  }

  nlohmann::json blackboards(const std::string& names) {
    nlohmann::json out = nlohmann::json::object();
    auto names_list = splitString(names, ';');
    if (names.empty()) names_list.push_back(std::string_view());  // the main tree
    for (auto part : names_list) {
      for (const auto& sub : tree.subtrees()) {
        if (sub->instance_name != part) continue;
        nlohmann::json bb = nlohmann::json::object();
        for (const auto& key : sub->blackboard->getKeys()) {
          const Any v = sub->blackboard->getAny(key);
          if (v.empty()) continue;
          if (v.isType<bool>())
            bb[key] = v.cast<bool>();
          else if (v.isIntegral())
            bb[key] = v.cast<int64_t>();
          else if (v.isNumber())
            bb[key] = v.cast<double>();
          else
            bb[key] = v.toString();
        }
        out[std::string(part)] = bb;
      }
    }
    return out;
  }

  void serve() {
    while (running) {
      std::vector<zmq::message_t> request;
      zmq::recv_result_t got;
      try {
        got = zmq::recv_multipart(rep, std::back_inserter(request));
      } catch (const zmq::error_t&) {
        break;
      }
      if (!got || request.empty()) continue;
      const std::string head = request[0].to_string();
      std::vector<std::string> reply;
      if (head.size() != 6 || static_cast<uint8_t>(head[0]) != kProtocol) {
        reply = {"error", "invalid request header (protocol 2 expected)"};
      } else {
        const char type = head[1];
        const std::string arg = request.size() > 1 ? request[1].to_string() : std::string();
        reply.push_back(replyHeader(head));
        switch (type) {
          case 'T':
            reply.push_back(tree_xml);
            break;
          case 'S': {
            std::string buffer;
            std::scoped_lock lock(mutex);
            for (const auto& [uid, s] : status) {
              putLE(buffer, uid, 2);
              const uint8_t code = s.first == NodeStatus::IDLE && s.second != NodeStatus::IDLE
                                       ? static_cast<uint8_t>(10 + static_cast<int>(s.second))
                                       : static_cast<uint8_t>(s.first);
              buffer.push_back(static_cast<char>(code));
            }
            reply.push_back(buffer);
            break;
          }
          case 'B': {
            const auto packed = nlohmann::json::to_msgpack(blackboards(arg));
            reply.emplace_back(packed.begin(), packed.end());
            break;
          }
          case 'r': {
            std::scoped_lock lock(mutex);
            recording = arg == "start";
            if (recording) {
              transitions.clear();
              reply.push_back(std::to_string(nowMicros()));
            }
            break;
          }
          case 't': {
            std::scoped_lock lock(mutex);
            reply.push_back(transitions);
            transitions.clear();
            break;
          }
          case 'D':
            reply.push_back("[]");
            break;
          case 'A':
          case 'X':
            break;  // no hooks to remove or disable
          default:
            reply = {"error", std::string("request type '") + type + "' is not supported"};
        }
      }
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

Groot2Publisher::Groot2Publisher(Tree& tree, unsigned port)
    : impl_(std::make_unique<Impl>(tree, port)) {}
Groot2Publisher::~Groot2Publisher() = default;

}  // namespace airet::bt
