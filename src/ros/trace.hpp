#pragma once
// Timestamps of service callbacks for the round-trip measurements (docs/ros.md,
// "Measurements"): the steady clock at a callback's entry and exit, kept in memory (preallocated:
// nothing allocates or writes a file while a call is timed) and written at exit, one call a line
// "entry_ns exit_ns". Capacity 0: records nothing.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace airet::ros {

class CallTrace {
 public:
  explicit CallTrace(std::size_t capacity) : calls_(capacity) {}

  static std::int64_t now() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }

  void record(std::int64_t entry, std::int64_t exit) {
    const auto i = next_.fetch_add(1, std::memory_order_relaxed);
    if (i < calls_.size()) calls_[i] = {entry, exit};
  }

  // Written to `file` + ".tmp", then renamed (a reader never sees half a trace).
  bool write(const std::string& file) const {
    const std::string tmp = file + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) return false;
    const auto n = std::min<std::size_t>(next_.load(), calls_.size());
    for (std::size_t i = 0; i < n; ++i)
      std::fprintf(f, "%lld %lld\n", static_cast<long long>(calls_[i].first),
                   static_cast<long long>(calls_[i].second));
    const bool ok = std::fclose(f) == 0;
    return ok && std::rename(tmp.c_str(), file.c_str()) == 0;
  }

 private:
  std::vector<std::pair<std::int64_t, std::int64_t>> calls_;
  std::atomic<std::size_t> next_{0};
};

}  // namespace airet::ros
