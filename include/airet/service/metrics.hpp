#pragma once
// Request counts and latencies by route for GET /metrics (Prometheus text format 0.0.4).
// Lock-free counters: every request adds to them from whichever io thread served it.
#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>

namespace airet::service {

enum class Route : std::uint8_t {
  Health,
  Reason,
  Faults,
  Repairs,
  KnowledgeGet,
  KnowledgePut,
  Events,
  Metrics,
  AifStep,
  Missions,
  Other,
};
inline constexpr std::size_t kRoutes = 11;
[[nodiscard]] std::string_view route_name(Route route);

class Metrics {
 public:
  void observe(Route route, int status, double seconds);
  void count_cache(bool hit) { (hit ? cache_hits_ : cache_misses_).fetch_add(1); }
  // The exposition text; the gauges are passed in by the service.
  [[nodiscard]] std::string prometheus(std::uint64_t knowledge_version, std::size_t streams,
                                       std::size_t connections) const;

 private:
  static constexpr std::array<double, 12> kBuckets{0.00005, 0.0001, 0.00025, 0.0005, 0.001, 0.0025,
                                                   0.005,   0.01,   0.025,   0.1,    1.0,   10.0};
  struct PerRoute {
    std::array<std::atomic<std::uint64_t>, 6> by_class{};  // 1xx..5xx, index = status / 100
    std::array<std::atomic<std::uint64_t>, kBuckets.size() + 1> buckets{};
    std::atomic<std::uint64_t> count{0};
    std::atomic<std::uint64_t> sum_ns{0};
  };
  std::array<PerRoute, kRoutes> routes_{};
  std::atomic<std::uint64_t> cache_hits_{0}, cache_misses_{0};
};

}  // namespace airet::service
