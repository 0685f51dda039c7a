// Google Benchmark over the same cases as `airet bench aif` (one step or one decision each).
#include <benchmark/benchmark.h>

#include "airet/inference/benchmarks.hpp"

int main(int argc, char** argv) {
  static const auto cases = airet::inference::benchmark_cases();
  for (const auto& c : cases)
    benchmark::RegisterBenchmark(c.name.c_str(), [&c](benchmark::State& state) {
      for (auto _ : state) c.run();
    })->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
