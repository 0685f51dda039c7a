#pragma once
// The service behind airetd, without HTTP: the knowledge base (journal open), the reasoner and
// the event log, and one function per API operation taking the request body and answering a
// status plus a JSON document. docs/service.md describes the API; api/openapi.yaml its schema.
//
// Concurrency: readers (reason, knowledge reads) run in parallel, each on a knowledge base made
// from the latest published snapshot, so one query sees one knowledge version. Writers (faults,
// repairs, knowledge updates) are serialised on one mutex and journalled (fsync'd) before they
// return: an answered update survives kill -9.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/service/events.hpp"
#include "airet/service/metrics.hpp"
#include "airet/service/missions.hpp"

namespace airet::service {

struct ServiceOptions {
  std::vector<std::filesystem::path> kb;  // --kb: files or folders
  std::vector<std::filesystem::path> catalogs;
  // The journal updates are appended to; empty: the one beside the last --kb path that is not
  // the shipped vocabulary (which never holds a journal).
  std::filesystem::path journal;
  std::filesystem::path vocabulary;  // the shipped vocabulary folder (empty: none)
  // The JSON error document of a failed request (airet::Error's kind, message, place).
  std::function<nlohmann::ordered_json(const std::exception&)> error_document;
  std::size_t max_remembered_queries = 256;  // for "which cached actions changed"
  MissionsOptions missions;                  // trees and worlds served, concurrency bound
};

struct Reply {
  int status = 200;
  std::string body;  // JSON, or text for /metrics
  std::string content_type = "application/json";
  std::uint64_t version = 0;  // the knowledge version the answer was computed on (0: none)
};

class Service {
 public:
  explicit Service(ServiceOptions options);
  ~Service();
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  Reply health() const;
  Reply reason(std::string_view body);
  Reply report(std::string_view body, bool repair);  // POST /v1/faults, /v1/repairs
  Reply knowledge_get(std::string_view individual);
  Reply knowledge_put(std::string_view individual, std::string_view property,
                      std::string_view body);
  // POST /v1/aif/step: the engine on the model, as `airet aif --json` (stateless).
  Reply aif_step(std::string_view body);
  // /v1/missions: start (201), list, status, stop (see missions.hpp).
  Reply mission_start(std::string_view body);
  Reply mission_list() const;
  Reply mission_status(std::string_view id) const;
  Reply mission_stop(std::string_view id);
  Reply metrics_text(std::size_t streams, std::size_t connections) const;

  // A failed request: status plus the error document naming what is wrong.
  Reply error(int status, const std::exception& e) const;

  [[nodiscard]] std::uint64_t version() const;
  [[nodiscard]] const std::filesystem::path& journal() const;
  [[nodiscard]] double startup_ms() const { return startup_ms_; }
  EventLog& events() { return events_; }
  Metrics& metrics() { return metrics_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  EventLog events_;
  Metrics metrics_;
  std::unique_ptr<Missions> missions_;  // after events_: its threads publish until it is gone
  double startup_ms_ = 0;
};

}  // namespace airet::service
