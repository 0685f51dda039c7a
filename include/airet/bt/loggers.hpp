#pragma once
// Observability of a running tree: a JSON-lines transition log and a FileLogger2 `.btlog`
// that Groot2 can replay. Both record every status change (IDLE included) while they live.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "airet/bt/factory.hpp"

namespace airet::bt {

// One JSON object per line: {"ts_us":…,"uid":…,"path":"…","name":"…","from":"IDLE","to":"RUNNING"}.
class JsonLinesLogger {
 public:
  JsonLinesLogger(Tree& tree, std::ostream& out);
  ~JsonLinesLogger();
  JsonLinesLogger(const JsonLinesLogger&) = delete;
  JsonLinesLogger& operator=(const JsonLinesLogger&) = delete;

 private:
  Tree& tree_;
  int observer_id_;
};

// BehaviorTree.CPP FileLogger2 format: "BTCPP4-FileLogger2", protocol byte 1, int32 XML length,
// the tree XML with _uid, int64 first timestamp (µs since epoch), then 9-byte transitions.
// The file is written to a temporary name and renamed into place by flush() / the destructor.
class FileLogger2 {
 public:
  FileLogger2(Tree& tree, std::filesystem::path path);  // path must end in .btlog
  ~FileLogger2();
  FileLogger2(const FileLogger2&) = delete;
  FileLogger2& operator=(const FileLogger2&) = delete;
  void flush();

 private:
  Tree& tree_;
  std::filesystem::path path_;
  int observer_id_;
  std::vector<uint8_t> header_;
  std::vector<uint8_t> transitions_;
  int64_t first_us_ = 0;
};

}  // namespace airet::bt
