#pragma once
// The part of the ROS bridge that talks to Airet's rooms: one knowledge base (with its journal)
// and one reasoner, behind a header written in C++17 without ROS. It exists because ROS 1's
// generated message headers (and roscpp's serialization) use std::allocator<T>::rebind, which
// C++20 removed: the translation units that include ROS headers are compiled as C++17 and reach
// the C++20 core only through this header (docs/ros.md, "Build").
//
// Thread safety: none; one thread (the node's spinner) calls it.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/error.hpp"

namespace airet::ros {

struct CoreOptions {
  std::vector<std::string> kb;  // files or folders
  // The journal every update is appended to. "": the journal beside the last kb path (where
  // `airet kb set` writes and `airet reason` reads); "none": no journal.
  std::string journal;
  // The reasoner's options (reasoner::Options, same defaults).
  double infeasible_prior = 1e-16;
  double idle_prior = 1.0;
  double default_failed_prior = 0.03;
  bool learning = false;
  double learning_strength = 20.0;
};

// The journal the options name: "" for none.
std::string update_journal(const CoreOptions& options);

struct ReasonQuery {
  std::string robot;
  std::string task;  // pick | place | move
  std::string object;
  std::string target;  // place: where to; else empty
  std::vector<std::string> working;
  std::vector<std::string> failed;
};

struct FactText {
  std::string subject, property, value;  // prefixed names, Turtle literals
  bool inferred = false;
};

struct KnowledgeUpdate {
  std::uint64_t version = 0;
  std::string subject;               // local name
  std::vector<std::string> added;    // "property value"
  std::vector<std::string> removed;  // "property value"
};

class Core {
 public:
  // Loads the knowledge, replays the journals beside the kb paths and opens the update journal.
  // Throws airet::Error naming file and line for knowledge that does not load.
  explicit Core(const CoreOptions& options);
  ~Core();
  Core(const Core&) = delete;
  Core& operator=(const Core&) = delete;

  // The `airet reason --json` document (ARCHITECTURE.md), each action with its "reliability"
  // too. Throws airet::Error (kind "query") for an unknown name or task.
  nlohmann::ordered_json reason(const ReasonQuery& query);
  // Journalled updates; each returns the knowledge version after it. Throw airet::Error.
  std::uint64_t report_fault(const std::string& component, bool out_of_service = false);
  std::uint64_t report_repair(const std::string& component);
  // As `airet kb set` (add: keep the other values; remove: remove this value). Returns whether
  // anything changed.
  bool set(const std::string& subject, const std::string& property, const std::string& value,
           bool add, bool remove);
  std::vector<FactText> facts(const std::string& subject, const std::string& property) const;
  std::uint64_t version() const;
  std::string journal() const;  // "" when none

  // Called after every update with the asserted facts it added and removed.
  void on_update(std::function<void(const KnowledgeUpdate&)> callback);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace airet::ros
