// Knowledge-room speed goals (issues 2 and 10): load the AIR-lab store (< 1 ms: from its image),
// load a generated 100,000-triple store (< 0.3 s), typed point lookup (< 100 ns).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "airet/knowledge/knowledge.hpp"
#include "airet/testkit/synthetic.hpp"

namespace kn = airet::knowledge;

namespace {

std::vector<std::filesystem::path> airlab_store() {
  const std::filesystem::path root = AIRET_SOURCE_DIR;
  return {root / "ontology" / "airet.ttl", root / "ontology" / "airet-constraints.ttl",
          root / "worlds" / "airlab"};
}

void BM_LoadAirlabStore(benchmark::State& state) {
  const auto paths = airlab_store();
  if (!std::filesystem::exists(paths[2])) {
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

// The same load taking the image an earlier load left in an image cache of its own (the ≤ 1 ms
// of issue 10: checking every file read, mapping and decoding the image).
void BM_LoadAirlabStoreFromImage(benchmark::State& state) {
  const auto paths = airlab_store();
  std::string cache =
      (std::filesystem::temp_directory_path() / "airet-bench-image-cache-XXXXXX").string();
  if (::mkdtemp(cache.data()) == nullptr) {
    state.SkipWithError("cannot make a temporary folder");
    return;
  }
  kn::LoadOptions options;
  options.image_cache = cache;
  (void)kn::KnowledgeBase::load(paths, options);
  if (kn::KnowledgeBase::load(paths, options).stats().image_cache.rfind("loaded", 0) != 0) {
    state.SkipWithError("the image cache was not used");
  } else {
    for (auto _ : state) {
      auto kb = kn::KnowledgeBase::load(paths, options);
      benchmark::DoNotOptimize(kb);
    }
  }
  std::error_code ec;
  std::filesystem::remove_all(options.image_cache, ec);
}
BENCHMARK(BM_LoadAirlabStoreFromImage)->Unit(benchmark::kMicrosecond);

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

// What `airet bench kb` measures, in one place for callgrind: a store-shaped Turtle file
// (ontology/airet.ttl followed by generated robots, parts, priors and products) loaded end to end
// from the file (read, parse, index, entailment).
void BM_LoadStoreShapedFile(benchmark::State& state) {
  const std::filesystem::path root = AIRET_SOURCE_DIR;
  std::string tbox;
  {
    std::ifstream in(root / "ontology" / "airet.ttl", std::ios::binary);
    tbox.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("airet-bench-store-" + std::to_string(::getpid()) + "-" + std::to_string(n) + ".ttl");
  std::ofstream(file, std::ios::binary) << airet::testkit::synthetic_airlab_store_turtle(n, tbox);
  std::size_t asserted = 0;
  for (auto _ : state) {
    auto kb = kn::KnowledgeBase::load({file});
    asserted = kb.stats().asserted_triples;
    benchmark::DoNotOptimize(kb);
  }
  std::filesystem::remove(file);
  state.counters["asserted_triples"] = static_cast<double>(asserted);
  state.counters["triples_per_s"] =
      benchmark::Counter(static_cast<double>(asserted) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LoadStoreShapedFile)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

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
