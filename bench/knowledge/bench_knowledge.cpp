// Knowledge-room speed goals (issue 2): load the AIR-lab store (< 1 ms), load a generated
// 100,000-triple store (< 0.3 s), typed point lookup (< 100 ns).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "airet/knowledge/knowledge.hpp"
#include "airet/testkit/synthetic.hpp"

namespace kn = airet::knowledge;

namespace {

std::vector<std::filesystem::path> airlab_store() {
  const std::filesystem::path root = AIRET_SOURCE_DIR;
  return {root / "ontology" / "airet.ttl", root / "worlds" / "airlab"};
}

void BM_LoadAirlabStore(benchmark::State& state) {
  const auto paths = airlab_store();
  if (!std::filesystem::exists(paths[1])) {
    state.SkipWithError("worlds/airlab not found");
    return;
  }
  std::size_t triples = 0;
  for (auto _ : state) {
    auto kb = kn::KnowledgeBase::load(paths);
    triples = kb.stats().asserted_triples;
    benchmark::DoNotOptimize(kb);
  }
  state.counters["asserted_triples"] = static_cast<double>(triples);
}
BENCHMARK(BM_LoadAirlabStore)->Unit(benchmark::kMillisecond);

void BM_LoadGeneratedStore(benchmark::State& state) {
  const std::string text =
      airet::testkit::synthetic_triples_turtle(static_cast<std::size_t>(state.range(0)));
  std::size_t inferred = 0;
  for (auto _ : state) {
    kn::KnowledgeBase kb;
    kb.load_text(text, kn::Syntax::Turtle, "generated.ttl");
    inferred = kb.stats().inferred_triples;
    benchmark::DoNotOptimize(kb);
  }
  state.counters["inferred_triples"] = static_cast<double>(inferred);
}
BENCHMARK(BM_LoadGeneratedStore)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);

struct Lookup {
  kn::KnowledgeBase kb;
  std::vector<kn::TermId> subjects;
  kn::TermId width = kn::kNoTerm, part = kn::kNoTerm;
  Lookup() {
    kb.load_text(airet::testkit::synthetic_triples_turtle(100000), kn::Syntax::Turtle,
                 "generated.ttl");
    width = kb.require("airet:width");
    part = kb.require("airet:hasPart");
    for (int i = 0; i < 4096; ++i) subjects.push_back(kb.require("lab:I" + std::to_string(i * 3)));
  }
};
Lookup& lookup() {
  static Lookup l;
  return l;
}

void BM_TypedPointLookup(benchmark::State& state) {
  auto& l = lookup();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(l.kb.number(l.subjects[i++ & 4095], l.width));
}
BENCHMARK(BM_TypedPointLookup);

void BM_ObjectsWithEntailment(benchmark::State& state) {
  auto& l = lookup();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(l.kb.objects(l.subjects[i++ & 4095], l.part));
}
BENCHMARK(BM_ObjectsWithEntailment);

void BM_ResolveName(benchmark::State& state) {
  auto& l = lookup();
  for (auto _ : state) benchmark::DoNotOptimize(l.kb.resolve("lab:I4242"));
}
BENCHMARK(BM_ResolveName);

void BM_SetNumber(benchmark::State& state) {
  auto& l = lookup();
  double w = 0.1;
  for (auto _ : state) {
    w = w > 0.9 ? 0.1 : w + 0.01;
    l.kb.set(l.subjects[7], l.width, kn::Value::number(w));
  }
}
BENCHMARK(BM_SetNumber);

}  // namespace

BENCHMARK_MAIN();
