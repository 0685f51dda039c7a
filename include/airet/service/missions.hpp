#pragma once
// Missions served by airetd: a behaviour tree run on a backend (the retail simulator, through
// the harness room), started from the service's current knowledge version, stepped on a thread
// of its own (never an io thread), at most `max_running` at a time; each can be read and stopped,
// and its progress goes to the event stream ("mission" events). The knowledge updates a mission
// makes (holds, occupiedBy) stay in that mission: the service's knowledge and journal are not
// touched.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "airet/knowledge/knowledge.hpp"

namespace airet::service {

struct MissionsOptions {
  std::filesystem::path trees;   // tree names are resolved here (no "..", no absolute path)
  std::filesystem::path worlds;  // and world names here
  std::size_t max_running = 2;   // a start beyond it is a 429
  std::size_t max_kept = 64;     // finished missions remembered for GET
};

class Missions {
 public:
  // The knowledge a mission starts from (and its version); how progress is published.
  using KnowledgeNow = std::function<std::shared_ptr<const knowledge::Snapshot>(std::uint64_t&)>;
  using Publish = std::function<void(std::string, const nlohmann::json&)>;
  Missions(MissionsOptions options, KnowledgeNow knowledge, Publish publish);
  ~Missions();  // stops every mission and waits for its thread
  Missions(const Missions&) = delete;
  Missions& operator=(const Missions&) = delete;

  // POST /v1/missions {"tree", "world"?, "robot"?, "seed"?, "mode"?, "object"?, "target"?,
  // "location"?, "time_budget_s"?, "tick_ms"?}: the mission's status document. The tree and the
  // world are loaded and checked here (a bad one throws with FILE:LINE); the trial then runs on
  // its own thread. Throws RequestError 429 when max_running missions run already.
  nlohmann::ordered_json start(std::string_view body);
  nlohmann::ordered_json status(std::string_view id) const;  // RequestError 404 when unknown
  nlohmann::ordered_json stop(std::string_view id);          // waits until it has stopped
  nlohmann::ordered_json list() const;

 private:
  struct Run;
  std::shared_ptr<Run> find(std::string_view id) const;
  std::filesystem::path resolve(const std::filesystem::path& folder, const std::string& name,
                                const char* field) const;
  MissionsOptions options_;
  KnowledgeNow knowledge_;
  Publish publish_;
  mutable std::mutex mutex_;
  std::map<std::uint64_t, std::shared_ptr<Run>> runs_;
  std::uint64_t next_id_ = 1;
};

}  // namespace airet::service
