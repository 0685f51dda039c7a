#include "airet/service/metrics.hpp"

#include <fmt/format.h>

namespace airet::service {

std::string_view route_name(Route route) {
  static constexpr std::array<std::string_view, kRoutes> names{
      "/v1/health",        "/v1/reason",        "/v1/faults", "/v1/repairs",
      "GET /v1/knowledge", "PUT /v1/knowledge", "/v1/events", "/metrics",
      "/v1/aif/step",      "/v1/missions",      "other"};
  return names[static_cast<std::size_t>(route)];
}

void Metrics::observe(Route route, int status, double seconds) {
  auto& r = routes_[static_cast<std::size_t>(route)];
  const int cls = status / 100;
  r.by_class[cls >= 1 && cls <= 5 ? cls : 0].fetch_add(1, std::memory_order_relaxed);
  std::size_t b = 0;
  while (b < kBuckets.size() && seconds > kBuckets[b]) ++b;
  r.buckets[b].fetch_add(1, std::memory_order_relaxed);
  r.count.fetch_add(1, std::memory_order_relaxed);
  r.sum_ns.fetch_add(static_cast<std::uint64_t>(seconds * 1e9), std::memory_order_relaxed);
}

std::string Metrics::prometheus(std::uint64_t knowledge_version, std::size_t streams,
                                std::size_t connections) const {
  std::string out;
  out +=
      "# HELP airetd_requests_total Requests answered, by route and status class.\n"
      "# TYPE airetd_requests_total counter\n";
  for (std::size_t i = 0; i < kRoutes; ++i)
    for (int cls = 1; cls <= 5; ++cls)
      if (const auto n = routes_[i].by_class[cls].load())
        out += fmt::format("airetd_requests_total{{route=\"{}\",code=\"{}xx\"}} {}\n",
                           route_name(static_cast<Route>(i)), cls, n);
  out +=
      "# HELP airetd_request_seconds Time from a complete request to its answer, by route.\n"
      "# TYPE airetd_request_seconds histogram\n";
  for (std::size_t i = 0; i < kRoutes; ++i) {
    const auto& r = routes_[i];
    const auto count = r.count.load();
    if (count == 0) continue;
    const auto name = route_name(static_cast<Route>(i));
    std::uint64_t cumulative = 0;
    for (std::size_t b = 0; b < kBuckets.size(); ++b) {
      cumulative += r.buckets[b].load();
      out += fmt::format("airetd_request_seconds_bucket{{route=\"{}\",le=\"{}\"}} {}\n", name,
                         kBuckets[b], cumulative);
    }
    cumulative += r.buckets[kBuckets.size()].load();
    out += fmt::format("airetd_request_seconds_bucket{{route=\"{}\",le=\"+Inf\"}} {}\n", name,
                       cumulative);
    out += fmt::format("airetd_request_seconds_sum{{route=\"{}\"}} {:.9f}\n", name,
                       static_cast<double>(r.sum_ns.load()) / 1e9);
    out += fmt::format("airetd_request_seconds_count{{route=\"{}\"}} {}\n", name, count);
  }
  out += fmt::format(
      "# HELP airetd_knowledge_version Version of the knowledge base (updates applied).\n"
      "# TYPE airetd_knowledge_version gauge\nairetd_knowledge_version {}\n"
      "# HELP airetd_reason_cache_total Reasoner answers served from its cache or computed.\n"
      "# TYPE airetd_reason_cache_total counter\n"
      "airetd_reason_cache_total{{result=\"hit\"}} {}\n"
      "airetd_reason_cache_total{{result=\"miss\"}} {}\n"
      "# HELP airetd_event_streams Open GET /v1/events streams.\n"
      "# TYPE airetd_event_streams gauge\nairetd_event_streams {}\n"
      "# HELP airetd_connections Open client connections.\n"
      "# TYPE airetd_connections gauge\nairetd_connections {}\n",
      knowledge_version, cache_hits_.load(), cache_misses_.load(), streams, connections);
  return out;
}

}  // namespace airet::service
