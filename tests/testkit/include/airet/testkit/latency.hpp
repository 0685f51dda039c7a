#pragma once
// Latency measurement for benchmarks (the `airet bench ...` subcommands): run a callable many
// times, each call timed by testkit::Timer, report percentiles, and name the machine so that
// figures can be compared.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace airet::testkit {

struct Latency {
  std::string name;
  std::size_t samples = 0;
  double p50_us = 0;
  double p99_us = 0;
  double mean_us = 0;
  double min_us = 0;
};

// Calls `fn` `warmup` times untimed, then `samples` times, each call timed on its own clock read
// (use `batch` > 1 to time a batch of calls per sample when one call is shorter than ~1 µs).
Latency measure(const std::string& name, const std::function<void()>& fn,
                std::size_t samples = 2000, std::size_t warmup = 100, std::size_t batch = 1);

// Percentiles of samples measured elsewhere (microseconds each).
Latency summarize(const std::string& name, std::vector<double> samples_us);

// "CPU model, N cores, compiler, build type" — printed with every benchmark report.
std::string machine_description();

// Prints a table (or, with `json`, one JSON document {"machine":…, "results":[…]}) on stdout.
void print_latencies(const std::vector<Latency>& results, bool json);

nlohmann::json to_json(const Latency& latency);

}  // namespace airet::testkit
