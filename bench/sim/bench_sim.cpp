// Simulated skill executions per second on one core, each followed by the perception query that
// checks its effect (the agent's loop: act, then observe). World: AIR-lab with noisy perception.
#include <benchmark/benchmark.h>

#include "airet/sim/simulator.hpp"

using namespace airet;

namespace {
const sim::World& world() {
  static const sim::World w = sim::load_world(AIRET_SOURCE_DIR "/worlds/airlab/world-noisy.yaml");
  return w;
}

void BM_PickPlaceObservePrepared(benchmark::State& state) {
  sim::Simulator s(world(), "Tiago1", 1);
  s.execute(skills::SkillRequest("move_to_reach").with("object", "TomatoBox1"));
  const auto pick = s.prepare(
      skills::SkillRequest("pick").with("arm", "RightArmTiago1").with("object", "TomatoBox1"));
  const auto place = s.prepare(
      skills::SkillRequest("place").with("arm", "RightArmTiago1").with("target", "ShelfB1"));
  const auto holding = s.resolve({skills::Predicate::is_holding, "TomatoBox1", "RightArmTiago1"});
  const auto placed = s.resolve({skills::Predicate::is_placed_at, "TomatoBox1", "ShelfB1"});
  std::uint64_t seed = 1;
  for (auto _ : state) {
    s.run(s.start(pick));
    benchmark::DoNotOptimize(s.observe(holding));
    s.run(s.start(place));
    benchmark::DoNotOptimize(s.observe(placed));
    if (!s.truth(placed) && !s.truth(holding)) {  // dropped: start again
      s.reset(++seed);
      s.execute(skills::SkillRequest("move_to_reach").with("object", "TomatoBox1"));
    }
  }
  state.SetItemsProcessed(2 * state.iterations());  // skill executions (each with perception)
}
BENCHMARK(BM_PickPlaceObservePrepared);

void BM_PickPlaceObserveByName(benchmark::State& state) {
  sim::Simulator s(world(), "Tiago1", 2);
  s.execute(skills::SkillRequest("move_to_reach").with("object", "TomatoBox1"));
  const auto pick =
      skills::SkillRequest("pick").with("arm", "RightArmTiago1").with("object", "TomatoBox1");
  const auto place =
      skills::SkillRequest("place").with("arm", "RightArmTiago1").with("target", "ShelfB1");
  std::uint64_t seed = 1;
  for (auto _ : state) {
    s.execute(pick);
    benchmark::DoNotOptimize(
        s.observe({skills::Predicate::is_holding, "TomatoBox1", "RightArmTiago1"}));
    s.execute(place);
    benchmark::DoNotOptimize(s.observe({skills::Predicate::is_placed_at, "TomatoBox1", "ShelfB1"}));
    if (s.slot_of("TomatoBox1").empty() ? false : s.pose_of("TomatoBox1") != sim::Pose::upright) {
      s.reset(++seed);
      s.execute(skills::SkillRequest("move_to_reach").with("object", "TomatoBox1"));
    }
  }
  state.SetItemsProcessed(2 * state.iterations());
}
BENCHMARK(BM_PickPlaceObserveByName);

void BM_MoveBaseObserve(benchmark::State& state) {
  sim::Simulator s(world(), "Tiago1", 3);
  const auto to_a = s.prepare(skills::SkillRequest("move_base").with("location", "ShelfA"));
  const auto to_b = s.prepare(skills::SkillRequest("move_base").with("location", "ShelfB"));
  const auto at_a = s.resolve({skills::Predicate::is_at, "ShelfA", ""});
  const auto at_b = s.resolve({skills::Predicate::is_at, "ShelfB", ""});
  for (auto _ : state) {
    s.run(s.start(to_a));
    benchmark::DoNotOptimize(s.observe(at_a));
    s.run(s.start(to_b));
    benchmark::DoNotOptimize(s.observe(at_b));
  }
  state.SetItemsProcessed(2 * state.iterations());
}
BENCHMARK(BM_MoveBaseObserve);

void BM_Observe(benchmark::State& state) {
  sim::Simulator s(world(), "Tiago1", 4);
  const auto q = s.resolve({skills::Predicate::is_reachable, "TomatoBox1", ""});
  for (auto _ : state) benchmark::DoNotOptimize(s.observe(q));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Observe);

void BM_Reset(benchmark::State& state) {
  sim::Simulator s(world(), "Tiago1", 5);
  std::uint64_t seed = 0;
  for (auto _ : state) s.reset(++seed);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Reset);

void BM_Construct(benchmark::State& state) {
  for (auto _ : state) {
    sim::Simulator s(world(), "Tiago1", 6);
    benchmark::DoNotOptimize(s.now());
  }
}
BENCHMARK(BM_Construct);
}  // namespace

BENCHMARK_MAIN();
