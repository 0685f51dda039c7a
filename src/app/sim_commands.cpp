// `airet sim …` and `airet bench sim`: thin wrappers around the simulator room.
#include <fmt/format.h>

#include <time.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "airet/sim/simulator.hpp"
#ifdef AIRET_HAS_HARNESS
#include "airet/harness/world_check.hpp"
#include "airet/knowledge/knowledge_base.hpp"
#endif
#include "airet/testkit/latency.hpp"
#include "airet/testkit/timer.hpp"
#include "command.hpp"

namespace airet::app {

namespace {

nlohmann::json world_summary(const sim::World& w) {
  nlohmann::json robots = nlohmann::json::array();
  for (const auto& r : w.robots) {
    nlohmann::json arms = nlohmann::json::array();
    for (const auto& a : r.arms)
      arms.push_back({{"arm", a.name},
                      {"side", a.side},
                      {"gripper", a.gripper.name},
                      {"gripper_type", sim::to_string(a.gripper.type)}});
    robots.push_back({{"name", r.name}, {"start", w.locations[r.start].name}, {"arms", arms}});
  }
  nlohmann::json failed = nlohmann::json::array();
  for (const auto& c : w.components)
    if (c.health == sim::Health::failed) failed.push_back(c.name);
  nlohmann::json faults = nlohmann::json::array();
  for (const auto& f : w.faults) faults.push_back(w.components[f.component].name);
  return {{"file", w.source},
          {"valid", true},
          {"name", w.name},
          {"seed", w.seed},
          {"locations", w.locations.size()},
          {"places", w.places.size()},
          {"slots", w.slots.size()},
          {"products", w.products.size()},
          {"components", w.components.size()},
          {"failed_components", failed},
          {"faults", faults},
          {"robots", robots}};
}

// One "execution" = one skill run to completion plus the perception query that checks it.
struct BenchResult {
  std::string name;
  double executions_per_second = 0;
  double ns_per_execution = 0;
  double cpu_executions_per_second = 0;  // by this thread's CPU time: robust to a busy machine
  std::size_t executions = 0;
};

template <class Body>
BenchResult time_loop(const std::string& name, std::size_t executions_per_call, Body body,
                      double seconds) {
  for (int i = 0; i < 1000; ++i) body();  // warm-up
  std::size_t calls = 0;
  const testkit::Timer timer;
  double elapsed = 0;
  while (elapsed < seconds) {
    for (int i = 0; i < 1000; ++i) body();
    calls += 1000;
    elapsed = timer.wall_s();
  }
  const double cpu = timer.thread_cpu_s();
  BenchResult r;
  r.name = name;
  r.executions = calls * executions_per_call;
  r.executions_per_second = static_cast<double>(r.executions) / elapsed;
  r.ns_per_execution = 1e9 * elapsed / static_cast<double>(r.executions);
  r.cpu_executions_per_second = static_cast<double>(r.executions) / cpu;
  return r;
}

// The AIR-lab world with noisy perception: found from the working directory (the repository) or
// from the binary's place in a build tree (BUILD/bin/airet).
std::string default_bench_world() {
  const std::filesystem::path relative = "worlds/airlab/world-noisy.yaml";
  if (std::filesystem::exists(relative)) return relative.string();
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  for (auto dir = exe.parent_path(); !ec && !dir.empty() && dir != dir.root_path();
       dir = dir.parent_path())
    if (std::filesystem::exists(dir / relative)) return (dir / relative).string();
  return relative.string();
}

void add_sim_check(Commands& commands, CLI::App* simcmd) {
  auto* check = commands.add(
      simcmd, "check",
      "Validate a world YAML file (docs/world.md); with --kb, cross-check the robot's knowledge");
  if (check == nullptr) return;
  static std::string check_file;
  static bool check_json = false;
  static std::vector<std::string> check_kb;
  check->add_option("world", check_file, "World file")->required();
  check
      ->add_option("--kb", check_kb,
                   "ontology and store files or folders: list where the robot's knowledge and "
                   "the world disagree (dimensions, masses, grippers, slots, names)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  check->add_flag("--json", check_json, "Print one JSON document");
  check->callback([] {
    try {
      const sim::World w = sim::load_world(check_file);
      auto summary = world_summary(w);
      bool disagree = false;
      if (!check_kb.empty()) {
#ifdef AIRET_HAS_HARNESS
        const auto kb = knowledge::KnowledgeBase::load(
            std::vector<std::filesystem::path>(check_kb.begin(), check_kb.end()));
        const auto found = harness::compare_with_knowledge(w, kb);
        disagree = !found.empty();
        summary["knowledge_agrees"] = !disagree;
        summary["disagreements"] = nlohmann::json::array();
        for (const auto& d : found) {
          summary["disagreements"].push_back({{"subject", d.subject},
                                              {"property", d.property},
                                              {"world", d.world},
                                              {"knowledge", d.knowledge},
                                              {"file", d.file},
                                              {"line", d.line}});
          if (!check_json) std::cerr << d.to_string() << '\n';
        }
#else
        throw CLI::ValidationError("--kb", "this airet was built without the harness room");
#endif
      }
      if (check_json) {
        std::cout << summary.dump(2) << '\n';
      } else {
        std::cout << fmt::format(
            "{}: valid world '{}': {} places, {} slots, {} products, {} robots, {} faults\n",
            w.source, w.name, w.places.size(), w.slots.size(), w.products.size(), w.robots.size(),
            w.faults.size());
        if (!check_kb.empty())
          std::cout << (disagree ? fmt::format("the knowledge disagrees with the world in {} "
                                               "place(s) (listed above)\n",
                                               summary["disagreements"].size())
                                 : std::string("the knowledge agrees with the world\n"));
      }
      if (disagree) throw ExitStatus{1};
    } catch (const sim::WorldError& e) {
      if (check_json) std::cout << error_document(e).dump(2) << '\n';
      std::cerr << "airet: " << e.what() << '\n';
      throw ExitStatus{1};
    }
  });
}

// `airet sim run WORLD --robot R --skill pick arm=… object=…`: one skill, then the truth.
void add_sim_run(Commands& commands, CLI::App* simcmd) {
  auto* run = commands.add(simcmd, "run", "Run skills in a world and print their outcomes");
  if (run == nullptr) return;
  static std::string run_file, run_robot = "Tiago1";
  static std::vector<std::string> run_skills;
  static std::uint64_t run_seed = 0;
  static bool run_seed_set = false, run_json = false;
  run->add_option("world", run_file, "World file")->required();
  run->add_option("--robot", run_robot, "Robot to drive (Tiago1, Tiago2, …)");
  run->add_option("--seed", run_seed, "Random seed (default: the world's)")
      ->each([](const std::string&) { run_seed_set = true; });
  run->add_option("--skill", run_skills,
                  "A skill as NAME[:key=value,…], e.g. pick:arm=RightArmTiago1,object=CerealBox1 "
                  "(repeatable; run in order)")
      ->required();
  run->add_flag("--json", run_json, "Print one JSON document");
  run->callback([] {
    sim::Simulator s = sim::Simulator::from_file(
        run_file, run_robot, run_seed_set ? std::optional<std::uint64_t>(run_seed) : std::nullopt);
    nlohmann::json steps = nlohmann::json::array();
    bool all_ok = true;
    for (const std::string& spec : run_skills) {
      skills::SkillRequest request;
      try {
        request = skills::parse_skill_request(spec);
      } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError("--skill", e.what());
      }
      const auto id = s.start(request);
      const auto status = s.run(id);
      all_ok &= status.state == skills::SkillState::succeeded;
      steps.push_back({{"skill", request.skill},
                       {"state", skills::to_string(status.state)},
                       {"cause", status.cause},
                       {"started_at", status.started_at},
                       {"finished_at", status.finishes_at},
                       {"description", s.describe(id)}});
      if (!run_json)
        std::cout << fmt::format("t={:8.2f}  {}\n", status.finishes_at, s.describe(id));
    }
    nlohmann::json products = nlohmann::json::object();
    for (const auto& p : s.world().products)
      products[p.name] = {{"pose", sim::to_string(p.pose)},
                          {"slot", p.slot == sim::no_index ? "" : s.world().slots[p.slot].name}};
    const auto fault_signals = s.poll_fault_signals();
    nlohmann::json signals = nlohmann::json::array();
    for (const auto& f : fault_signals) signals.push_back(f);
    if (run_json) {
      std::cout << nlohmann::json{{"robot", run_robot},   {"steps", steps},
                                  {"time", s.now()},      {"robot_location", s.robot_location()},
                                  {"products", products}, {"fault_signals", signals}}
                       .dump(2)
                << '\n';
    } else {
      for (const auto& f : fault_signals)
        std::cout << fmt::format("fault signal: {} {} (confidence {}) at t={}\n", f.component,
                                 to_string(f.kind), f.confidence, f.time);
    }
    if (!all_ok) throw ExitStatus{1};
  });
}

void add_sim_bench(Commands& commands) {
  auto* b = commands.add(commands.bench(), "sim",
                         "Simulated skill executions per second (with perception)");
  if (b == nullptr) return;
  static std::string bench_file;
  static bool bench_json = false;
  static double bench_seconds = 1.0;
  b->add_option("--world", bench_file, "World file (default: worlds/airlab/world-noisy.yaml)");
  b->add_option("--seconds", bench_seconds, "Measuring time per case");
  b->add_flag("--json", bench_json, "Print one JSON document");
  b->callback([] {
    const std::string file = bench_file.empty() ? default_bench_world() : bench_file;
    const sim::World world = sim::load_world(file);
    std::vector<BenchResult> results;
    std::uint64_t seed = 1;
    {
      // Fast path: names resolved once; a pick and a place alternate, each followed by one
      // noisy observation of its effect.
      sim::Simulator s(world, "Tiago1", 1);
      s.execute(skills::SkillRequest("move_to_reach").with("object", "TomatoBox1"));
      const auto pick = s.prepare(
          skills::SkillRequest("pick").with("arm", "RightArmTiago1").with("object", "TomatoBox1"));
      const auto place = s.prepare(
          skills::SkillRequest("place").with("arm", "RightArmTiago1").with("target", "ShelfB1"));
      const auto holding =
          s.resolve({skills::Predicate::is_holding, "TomatoBox1", "RightArmTiago1"});
      const auto placed = s.resolve({skills::Predicate::is_placed_at, "TomatoBox1", "ShelfB1"});
      volatile bool sink = false;
      results.push_back(time_loop(
          "pick+observe / place+observe (prepared)", 2,
          [&] {
            s.run(s.start(pick));
            sink = s.observe(holding).value;
            s.run(s.start(place));
            sink = s.observe(placed).value;
            // A dropped box is put back upright so the loop keeps measuring picks.
            if (s.world().products[placed.subject].pose != sim::Pose::upright ||
                s.world().products[placed.subject].slot == sim::no_index) {
              s.reset(++seed);
              s.execute(skills::SkillRequest("move_to_reach").with("object", "TomatoBox1"));
            }
          },
          bench_seconds));
    }
    {
      // By name: the request strings are parsed and looked up on every start, as a BT node does.
      sim::Simulator s(world, "Tiago1", 2);
      s.execute(skills::SkillRequest("move_to_reach").with("object", "TomatoBox1"));
      const auto pick =
          skills::SkillRequest("pick").with("arm", "RightArmTiago1").with("object", "TomatoBox1");
      const auto place =
          skills::SkillRequest("place").with("arm", "RightArmTiago1").with("target", "ShelfB1");
      volatile bool sink = false;
      results.push_back(time_loop(
          "pick+observe / place+observe (by name)", 2,
          [&] {
            s.execute(pick);
            sink = s.observe({skills::Predicate::is_holding, "TomatoBox1", "RightArmTiago1"}).value;
            s.execute(place);
            sink = s.observe({skills::Predicate::is_placed_at, "TomatoBox1", "ShelfB1"}).value;
            if (s.pose_of("TomatoBox1") != sim::Pose::upright || s.slot_of("TomatoBox1").empty()) {
              s.reset(++seed);
              s.execute(skills::SkillRequest("move_to_reach").with("object", "TomatoBox1"));
            }
          },
          bench_seconds));
    }
    {
      sim::Simulator s(world, "Tiago1", 3);
      const auto to_a = s.prepare(skills::SkillRequest("move_base").with("location", "ShelfA"));
      const auto to_b = s.prepare(skills::SkillRequest("move_base").with("location", "ShelfB"));
      const auto at_b = s.resolve({skills::Predicate::is_at, "ShelfB", ""});
      volatile bool sink = false;
      results.push_back(time_loop(
          "move_base+observe (prepared)", 2,
          [&] {
            s.run(s.start(to_a));
            s.run(s.start(to_b));
            sink = s.observe(at_b).value;
          },
          bench_seconds));
    }
    {
      results.push_back(time_loop(
          "world copy + simulator construction", 1,
          [&] { sim::Simulator fresh(world, "Tiago1", 5); }, bench_seconds / 2));
      sim::Simulator s(world, "Tiago1", 6);
      results.push_back(time_loop(
          "reset to the initial truth (a Monte-Carlo run)", 1, [&] { s.reset(++seed); },
          bench_seconds / 2));
    }
    if (bench_json) {
      nlohmann::json out = {{"machine", testkit::machine_description()}, {"world", file}};
      for (const auto& r : results)
        out["results"].push_back({{"name", r.name},
                                  {"executions_per_second", r.executions_per_second},
                                  {"ns_per_execution", r.ns_per_execution},
                                  {"cpu_executions_per_second", r.cpu_executions_per_second},
                                  {"executions", r.executions}});
      std::cout << out.dump(2) << '\n';
    } else {
      std::cout << "machine: " << testkit::machine_description() << "\nworld: " << file
                << "\none execution = one skill run to completion + one noisy perception query\n";
      for (const auto& r : results)
        std::cout << fmt::format("{:<52} {:>11.0f} /s wall {:>8.1f} ns each {:>11.0f} /s cpu\n",
                                 r.name, r.executions_per_second, r.ns_per_execution,
                                 r.cpu_executions_per_second);
    }
  });
}

}  // namespace

void add_sim_commands(Commands& commands) {
  CLI::App* simcmd = commands.add("sim", "Retail-store simulator: check worlds, run skills");
  if (simcmd != nullptr) simcmd->require_subcommand(1);
  add_sim_check(commands, simcmd);
  add_sim_run(commands, simcmd);
  add_sim_bench(commands);
}

}  // namespace airet::app
