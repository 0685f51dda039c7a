#include "airet/testkit/latency.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "airet/testkit/timer.hpp"

namespace airet::testkit {

Latency measure(const std::string& name, const std::function<void()>& fn, std::size_t samples,
                std::size_t warmup, std::size_t batch) {
  for (std::size_t i = 0; i < warmup; ++i) fn();
  std::vector<double> us;
  us.reserve(samples);
  for (std::size_t i = 0; i < samples; ++i) {
    const Timer timer;
    for (std::size_t b = 0; b < batch; ++b) fn();
    us.push_back(timer.wall_us() / static_cast<double>(batch));
  }
  return summarize(name, std::move(us));
}

Latency summarize(const std::string& name, std::vector<double> us) {
  std::sort(us.begin(), us.end());
  Latency result;
  result.name = name;
  result.samples = us.size();
  if (us.empty()) return result;
  auto at = [&](double q) {
    return us[std::min(us.size() - 1,
                       static_cast<std::size_t>(q * static_cast<double>(us.size())))];
  };
  result.p50_us = at(0.50);
  result.p99_us = at(0.99);
  result.min_us = us.front();
  double sum = 0;
  for (double v : us) sum += v;
  result.mean_us = sum / static_cast<double>(us.size());
  return result;
}

std::string machine_description() {
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);) {
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
#ifdef NDEBUG
  const char* build = "optimised";
#else
  const char* build = "debug";
#endif
  return fmt::format("{}, {} cores, g++ {}.{}, {} build", cpu, std::thread::hardware_concurrency(),
                     __GNUC__, __GNUC_MINOR__, build);
}

nlohmann::json to_json(const Latency& latency) {
  return {{"name", latency.name},     {"samples", latency.samples}, {"p50_us", latency.p50_us},
          {"p99_us", latency.p99_us}, {"mean_us", latency.mean_us}, {"min_us", latency.min_us}};
}

void print_latencies(const std::vector<Latency>& results, bool json) {
  if (json) {
    nlohmann::json doc{{"machine", machine_description()}, {"results", nlohmann::json::array()}};
    for (const auto& r : results) doc["results"].push_back(to_json(r));
    std::cout << doc.dump(2) << '\n';
    return;
  }
  std::cout << "machine: " << machine_description() << '\n';
  std::cout << fmt::format("{:<48} {:>10} {:>12} {:>12} {:>12}\n", "benchmark", "samples", "p50 µs",
                           "p99 µs", "mean µs");
  for (const auto& r : results) {
    std::cout << fmt::format("{:<48} {:>10} {:>12.3f} {:>12.3f} {:>12.3f}\n", r.name, r.samples,
                             r.p50_us, r.p99_us, r.mean_us);
  }
}

}  // namespace airet::testkit
