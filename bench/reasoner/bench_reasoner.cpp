// Reasoner speed goals (issue 15): full recompute of a thesis case <= 10 us, cost linear in the
// nodes of one action's network (1,000 nodes <= 1 ms). Google Benchmark medians: run with
// --benchmark_repetitions=N --benchmark_report_aggregates_only=true on a loaded machine, or under
// callgrind (--benchmark_filter=X --benchmark_min_time=...) for instruction counts.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "airet/knowledge/knowledge.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "airet/testkit/synthetic.hpp"

namespace kn = airet::knowledge;
namespace rs = airet::reasoner;

namespace {

std::vector<std::filesystem::path> airlab_store() {
  const std::filesystem::path root = AIRET_SOURCE_DIR;
  return {root / "ontology", root / "worlds" / "airlab"};
}

rs::Query pick(const std::string& robot, const std::string& object) {
  rs::Query q;
  q.robot = robot;
  q.task = rs::Task::pick;
  q.object = object;
  return q;
}

struct ThesisCase {
  const char* robot;
  const char* object;
  bool fault;
};
// Cases 1, 2, 3 and 4 of the thesis (Table 6-1's reasoner queries).
constexpr ThesisCase kCases[] = {{"Tiago1", "CerealBox1", false},
                                 {"Tiago2", "CerealBox1", false},
                                 {"Tiago1", "YoghurtBottle1", false},
                                 {"Tiago1", "TomatoBox1", true}};

// Everything from scratch: the cache forgotten, constraints, requirements and action types read
// again, every candidate evaluated.
void BM_FullRecompute(benchmark::State& state) {
  const ThesisCase& c = kCases[state.range(0)];
  auto kb = kn::KnowledgeBase::load(airlab_store());
  rs::Reasoner r(kb);
  if (c.fault) r.report_fault("ServomotorLeftTiago1");
  const auto q = pick(c.robot, c.object);
  for (auto _ : state) {
    r.invalidate();
    benchmark::DoNotOptimize(r.reason(q));
  }
  state.SetLabel(
      fmt::format("{} pick {}{}", c.robot, c.object, c.fault ? ", left servo failed" : ""));
}
BENCHMARK(BM_FullRecompute)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// As cold as a Reasoner gets without interning its terms again: set_options() forgets the cache
// and every phase (constraints, requirements, action types, network shapes, component phases).
void BM_FromScratch(benchmark::State& state) {
  const ThesisCase& c = kCases[state.range(0)];
  auto kb = kn::KnowledgeBase::load(airlab_store());
  rs::Reasoner r(kb);
  if (c.fault) r.report_fault("ServomotorLeftTiago1");
  const auto q = pick(c.robot, c.object);
  const rs::Options options = r.options();
  for (auto _ : state) {
    r.set_options(options);
    benchmark::DoNotOptimize(r.reason(q));
  }
  state.SetLabel(
      fmt::format("{} pick {}{}", c.robot, c.object, c.fault ? ", left servo failed" : ""));
}
BENCHMARK(BM_FromScratch)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// A change to the robot through the knowledge room: every candidate evaluated again (the robot is
// a participant of each), the structure phase kept.
void BM_EveryCandidateReevaluated(benchmark::State& state) {
  const ThesisCase& c = kCases[state.range(0)];
  auto kb = kn::KnowledgeBase::load(airlab_store());
  rs::Reasoner r(kb);
  if (c.fault) r.report_fault("ServomotorLeftTiago1");
  const auto q = pick(c.robot, c.object);
  const auto robot = kb.require(c.robot);
  const auto comment = kb.iri(std::string(kn::vocab::rdfs) + "comment");
  bool flip = false;
  for (auto _ : state) {
    state.PauseTiming();
    kb.set(robot, comment, kn::Value::text(flip ? "a" : "b"));
    flip = !flip;
    state.ResumeTiming();
    benchmark::DoNotOptimize(r.reason(q));
  }
  state.SetLabel(fmt::format("{} pick {}", c.robot, c.object));
}
BENCHMARK(BM_EveryCandidateReevaluated)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

void BM_Cached(benchmark::State& state) {
  const ThesisCase& c = kCases[state.range(0)];
  auto kb = kn::KnowledgeBase::load(airlab_store());
  rs::Reasoner r(kb);
  if (c.fault) r.report_fault("ServomotorLeftTiago1");
  const auto q = pick(c.robot, c.object);
  for (auto _ : state) benchmark::DoNotOptimize(r.reason(q));
}
BENCHMARK(BM_Cached)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// A fault report or a repair, then the query: only the left pick is evaluated again.
void BM_FaultUpdateThenQuery(benchmark::State& state) {
  auto kb = kn::KnowledgeBase::load(airlab_store());
  rs::Reasoner r(kb);
  const auto q = pick("Tiago1", "TomatoBox1");
  bool failed = false;
  for (auto _ : state) {
    if (failed)
      r.report_repair("ServomotorLeftTiago1");
    else
      r.report_fault("ServomotorLeftTiago1");
    failed = !failed;
    benchmark::DoNotOptimize(r.reason(q));
  }
}
BENCHMARK(BM_FaultUpdateThenQuery)->Unit(benchmark::kMicrosecond);

// The prior in the size of one action's network: without evidence (the linear noisy-AND) and
// with evidence on a servomotor (exact variable elimination).
void network_bench(benchmark::State& state, bool with_evidence, bool from_scratch = false) {
  const auto nodes = static_cast<std::size_t>(state.range(0));
  auto kb = kn::KnowledgeBase::load(airlab_store());
  kb.load_text(airet::testkit::synthetic_prior_network_turtle(nodes), kn::Syntax::Turtle,
               "network.ttl");
  rs::Reasoner r(kb);
  auto q = pick("Tiago1", "TomatoBox1");
  if (with_evidence) q.evidence.push_back({"ServomotorLeftTiago1", true});
  const rs::Options options = r.options();
  for (auto _ : state) {
    if (from_scratch)
      r.set_options(options);  // the network's shape read again too
    else
      r.invalidate();
    benchmark::DoNotOptimize(r.reason(q));
  }
  state.counters["nodes"] = static_cast<double>(nodes);
  state.SetComplexityN(state.range(0));
}
void BM_NetworkNoEvidence(benchmark::State& state) {
  network_bench(state, false);
}
BENCHMARK(BM_NetworkNoEvidence)
    ->RangeMultiplier(10)
    ->Range(10, 1000)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);

void BM_NetworkFromScratch(benchmark::State& state) {
  network_bench(state, false, true);
}
BENCHMARK(BM_NetworkFromScratch)
    ->RangeMultiplier(10)
    ->Range(10, 1000)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);

void BM_NetworkWithEvidence(benchmark::State& state) {
  network_bench(state, true);
}
BENCHMARK(BM_NetworkWithEvidence)
    ->RangeMultiplier(10)
    ->Range(10, 1000)
    ->Unit(benchmark::kMicrosecond);

// The generated store (400 products, 50 robots): a random query from scratch.
void BM_GeneratedStoreFull(benchmark::State& state) {
  const std::filesystem::path root = AIRET_SOURCE_DIR;
  auto kb = kn::KnowledgeBase::load({root / "ontology"});
  kb.load_text(airet::testkit::synthetic_reasoner_store_turtle(400, 50), kn::Syntax::Turtle,
               "generated.ttl");
  rs::Reasoner r(kb);
  std::vector<rs::Query> queries;
  for (std::size_t i = 0; i < 64; ++i)
    queries.push_back(pick(fmt::format("gen:Robot{}", (i * 7) % 50),
                           fmt::format("gen:Product{}", (i * 37) % 400)));
  std::size_t next = 0;
  for (auto _ : state) {
    r.invalidate();
    benchmark::DoNotOptimize(r.reason(queries[next++ % queries.size()]));
  }
}
BENCHMARK(BM_GeneratedStoreFull)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
