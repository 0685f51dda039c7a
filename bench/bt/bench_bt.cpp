// Google Benchmark: tick and load cost of a 1,000-node tree (see also `airet bench bt`).
#include <benchmark/benchmark.h>

#include <string>

#include "airet/bt/factory.hpp"

namespace {

// A root Sequence of 111 Sequences of 8 AlwaysSuccess: 1,000 nodes, all ticked every tick.
std::string thousandNodeTree() {
  std::string xml = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Bench\"><Sequence>";
  for (int g = 0; g < 111; ++g) {
    xml += "<Sequence>";
    for (int i = 0; i < 8; ++i) xml += "<AlwaysSuccess/>";
    xml += "</Sequence>";
  }
  return xml + "</Sequence></BehaviorTree></root>";
}

void BM_TickThousandNodes(benchmark::State& state) {
  airet::bt::BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(thousandNodeTree());
  for (auto _ : state) benchmark::DoNotOptimize(tree.tickOnce());
  state.counters["ns_per_node"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1000.0,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TickThousandNodes);

void BM_LoadThousandNodes(benchmark::State& state) {
  const std::string xml = thousandNodeTree();
  for (auto _ : state) {
    airet::bt::BehaviorTreeFactory factory;
    auto tree = factory.createTreeFromText(xml);
    benchmark::DoNotOptimize(tree.rootNode());
  }
}
BENCHMARK(BM_LoadThousandNodes)->Unit(benchmark::kMillisecond);

void BM_ParseScript(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(airet::bt::parseScript("a := b + 2 * c; d := a > 3 ? 'x' : 'y'"));
}
BENCHMARK(BM_ParseScript);

}  // namespace

BENCHMARK_MAIN();
