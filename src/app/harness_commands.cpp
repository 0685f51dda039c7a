// `airet run`, `airet cases`, `airet missions`, `airet sweep`, `airet demo` and `airet bench
// decide`: thin wrappers around the harness room (missions in the simulator).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "airet/agent/nodes.hpp"
#include "airet/harness/demo.hpp"
#include "airet/harness/generated_missions.hpp"
#include "airet/harness/mission.hpp"
#include "airet/harness/scenario.hpp"
#include "airet/harness/sweep.hpp"
#include "airet/testkit/latency.hpp"
#include "airet/testkit/timer.hpp"
#include "command.hpp"
#include "data_dir.hpp"
#include "kb_loading.hpp"
#include "node_palette.hpp"

namespace airet::app {
namespace {

using testkit::Latency;
using testkit::measure;
using testkit::print_latencies;
using testkit::summarize;

namespace fs = std::filesystem;

// Writes JSON lines of every event, flushed per line so that a crash keeps what happened.
class TraceFile {
 public:
  explicit TraceFile(const std::string& path) : out_(path) {
    if (!out_) throw std::runtime_error(path + ": cannot open the trace file for writing");
  }
  void write(const agent::Event& e, std::uint64_t trial) {
    nlohmann::ordered_json line = {{"trial", trial}};
    line.update(agent::to_json(e));  // time, kind, message, data after the trial
    out_ << line.dump() << '\n';
    out_.flush();
  }

 private:
  std::ofstream out_;
};

struct RunArgs {
  std::string tree, world;
  std::vector<std::string> kb;
  std::string robot = "Tiago1", object, target, location, mode = "airet", trace, journal;
  std::vector<std::string> baseline_order;
  std::uint64_t seed = 1;
  std::size_t trials = 1;
  double time_budget = 300;
  bool json = false, quiet = false;
};

void print_event(const agent::Event& e) {
  std::cout << fmt::format("[{:7.1f} s] {:<9} {}\n", e.time, to_string(e.kind), e.message);
}

void run_mission_command(const RunArgs& args) {
  harness::MissionConfig config;
  config.tree = args.tree;
  config.world = args.world;
  for (const auto& k : args.kb) config.knowledge.emplace_back(k);
  if (!args.journal.empty()) config.journal = args.journal;
  config.robot = args.robot;
  const auto mode = harness::parse_mode(args.mode);
  if (!mode) throw CLI::ValidationError("--mode", "must be airet or baseline");
  config.mode = *mode;
  // Without --journal: the knowledge `kb show` and `reason` see (kb_loading.hpp).
  if (config.mode == harness::Mode::Airet && args.journal.empty())
    config.replay = journals_to_replay(config.knowledge, {}, true);
  config.time_budget_s = args.time_budget;
  if (!args.baseline_order.empty()) config.baseline_order = args.baseline_order;
  if (!args.object.empty()) config.blackboard["object"] = args.object;
  if (!args.target.empty()) config.blackboard["target"] = args.target;
  if (!args.location.empty()) config.blackboard["location"] = args.location;
  const harness::Mission mission(config);

  std::unique_ptr<TraceFile> trace;
  if (!args.trace.empty()) trace = std::make_unique<TraceFile>(args.trace);
  std::size_t successes = 0, irrecoverable = 0;
  nlohmann::ordered_json trials = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < std::max<std::size_t>(args.trials, 1); ++i) {
    const std::uint64_t seed = args.seed + i;
    const bool narrate = i == 0 && !args.json && !args.quiet;
    auto on_event = [&](const agent::Event& e) {
      if (narrate) print_event(e);
      if (trace) trace->write(e, i);
    };
    const auto result = mission.run(seed, on_event, false);
    successes += result.success ? 1 : 0;
    irrecoverable += result.irrecoverable ? 1 : 0;
    if (args.json && i < 100) trials.push_back(harness::to_json(result));
  }
  const std::size_t n = std::max<std::size_t>(args.trials, 1);
  const double rate = static_cast<double>(successes) / static_cast<double>(n);
  if (args.json) {
    nlohmann::ordered_json doc = {
        {"mode", args.mode},
        {"robot", args.robot},
        {"trials", n},
        {"success_rate", rate},
        {"irrecoverable_rate", static_cast<double>(irrecoverable) / static_cast<double>(n)},
        {"runs", trials}};
    std::cout << doc.dump(2) << '\n';
  } else if (n > 1) {
    std::cout << fmt::format("{} trials: success {:.1f}%, irrecoverable {:.1f}%\n", n, 100 * rate,
                             100.0 * static_cast<double>(irrecoverable) / static_cast<double>(n));
  }
}

struct CasesArgs {
  std::string folder;  // default: the bundled scenarios (data_directory()/scenarios)
  std::size_t trials = 1;
  std::size_t jobs = 0;  // threads for the trials after the first; 0: one per hardware thread
  bool json = false;
  std::vector<std::string> only;
};

void run_cases(const CasesArgs& args) {
  auto scenarios = harness::load_scenarios(args.folder.empty() ? data_directory() / "scenarios"
                                                               : fs::path(args.folder));
  if (!args.only.empty()) {
    std::erase_if(scenarios, [&](const harness::Scenario& s) {
      return std::find(args.only.begin(), args.only.end(), s.id) == args.only.end();
    });
  }
  for (auto& s : scenarios)  // the knowledge `kb show` and `reason` see (kb_loading.hpp)
    if (s.mission.mode == harness::Mode::Airet)
      s.mission.replay = journals_to_replay(s.mission.knowledge, {}, true);
  std::vector<harness::ScenarioOutcome> outcomes;
  for (const auto& s : scenarios)
    outcomes.push_back(harness::run_scenario(s, args.trials, args.jobs));
  if (args.json)
    std::cout << harness::cases_json(outcomes).dump(2) << '\n';
  else {  // the thesis's scenarios are judged against Table 6-1, a user's against their `expect`
    std::error_code ec;
    const bool thesis =
        args.folder.empty() || fs::equivalent(args.folder, data_directory() / "scenarios", ec);
    std::cout << harness::cases_table(outcomes, thesis);
  }
  // A row that differs from Table 6-1 (or from the scenario's `expect`) fails the command.
  for (const auto& o : outcomes)
    if (!o.mismatches.empty()) throw ExitStatus{1};
}

struct SweepArgs {
  std::string figure = "4-7", svg, csv;
  bool json = false;
};

void run_sweep(const SweepArgs& args) {
  const auto figure = harness::parse_figure(args.figure);
  if (!figure) throw CLI::ValidationError("--figure", "must be 4-6 or 4-7");
  const auto sweep = harness::compute_sweep(*figure);
  if (!args.svg.empty()) harness::write_file_atomically(args.svg, harness::sweep_svg(sweep));
  if (!args.csv.empty()) harness::write_file_atomically(args.csv, harness::sweep_csv(sweep));
  if (args.json)
    std::cout << harness::sweep_json(sweep).dump(2) << '\n';
  else
    std::cout << harness::sweep_summary(sweep);
}

// One full decision is a tick in which the Reason node answers, the desired-state node runs
// adaptive action selection and the tree propagates the result; each sample is the first tick of
// a freshly started trial (its setup is not timed), so the reasoner's cache is cold, as it is the
// first time a mission meets a task.
std::vector<Latency> benchmark_decisions(const fs::path& root) {
  std::vector<Latency> results;
  for (const char* id : {"1-B", "2-A", "3-A"}) {
    const auto scenario = harness::load_scenario(root / "scenarios" / (std::string(id) + ".yaml"));
    const harness::Mission mission(scenario.mission);
    std::vector<double> first_tick, warm_tick;
    for (int i = 0; i < 300; ++i) {
      auto trial = mission.start(scenario.seed, {}, false);
      testkit::Timer timer;
      trial->tick();
      first_tick.push_back(timer.wall_us());
      // The next tick decides again with the reasoner's answer cached (a skill may be running).
      trial->advance();
      timer.restart();
      trial->tick();
      warm_tick.push_back(timer.wall_us());
    }
    results.push_back(
        summarize(fmt::format("decision {} first tick (cold reasoner)", id), first_tick));
    results.push_back(summarize(fmt::format("decision {} next tick (warm)", id), warm_tick));
  }
  for (const char* id : {"1-A", "1-B", "2-A", "3-A", "4-A", "4-B"}) {
    const auto scenario = harness::load_scenario(root / "scenarios" / (std::string(id) + ".yaml"));
    const harness::Mission mission(scenario.mission);
    std::uint64_t seed = scenario.seed;
    results.push_back(measure(
        fmt::format("whole case-study run {} (incl. knowledge load)", id),
        [&] { (void)mission.run(seed++, {}, false); }, 100, 5));
  }
  return results;
}

void add_run(Commands& commands) {
  auto* run = commands.add("run", "Run a behaviour tree with the Airet nodes in the simulator");
  if (run == nullptr) return;
  auto run_args = std::make_shared<RunArgs>();
  run->add_option("--tree", run_args->tree, "BehaviorTree.CPP v4 XML")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--world", run_args->world, "world file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--kb", run_args->kb, "ontology and store files or folders (airet mode)");
  run->add_option("--robot", run_args->robot, "robot individual")->capture_default_str();
  run->add_option("--object", run_args->object, "sets {object} on the blackboard");
  run->add_option("--target", run_args->target, "sets {target} on the blackboard");
  run->add_option("--location", run_args->location, "sets {location} on the blackboard");
  run->add_option("--mode", run_args->mode, "airet | baseline")->capture_default_str();
  run->add_option("--baseline-order", run_args->baseline_order,
                  "the baseline's arm order, e.g. right left")
      ->check(CLI::IsMember({"left", "right"}));
  run->add_option("--seed", run_args->seed, "seed of the first trial")->capture_default_str();
  run->add_option("--trials", run_args->trials, "seeded Monte-Carlo repetitions")
      ->capture_default_str();
  run->add_option("--time-budget", run_args->time_budget, "simulated seconds")
      ->capture_default_str();
  run->add_option("--trace", run_args->trace, "write every event as JSON lines");
  run->add_option("--journal", run_args->journal, "persist knowledge updates in this journal");
  run->add_flag("--json", run_args->json, "print one JSON document");
  run->add_flag("--quiet", run_args->quiet, "do not narrate the first trial");
  run->callback([run_args] { run_mission_command(*run_args); });
}

void add_cases(Commands& commands) {
  auto* cases = commands.add("cases", "Reproduce the thesis case studies (Table 6-1)");
  if (cases == nullptr) return;
  auto cases_args = std::make_shared<CasesArgs>();
  cases->add_option("--scenarios", cases_args->folder,
                    "folder of scenario files (default: the bundled ones)");
  cases->add_option("--trials", cases_args->trials, "seeded trials per scenario")
      ->capture_default_str();
  cases->add_option("--only", cases_args->only, "scenario ids to run, e.g. 1-A 4-B");
  cases
      ->add_option("--jobs", cases_args->jobs,
                   "threads for the trials (0: one per hardware thread; the result is the same)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{0}, std::size_t{256}));
  cases->add_flag("--json", cases_args->json, "print one JSON document");
  cases->callback([cases_args] { run_cases(*cases_args); });
}

void add_missions(Commands& commands) {
  auto* missions = commands.add(
      "missions", "Pick-and-place missions over generated stores: Airet vs the baseline");
  if (missions == nullptr) return;
  auto missions_args = std::make_shared<harness::GeneratedMissionsConfig>();
  auto missions_json = std::make_shared<bool>(false);
  missions->add_option("--generated", missions_args->count, "how many missions to generate")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}));
  missions->add_option("--seed", missions_args->seed, "seed of the first mission (then +1, …)")
      ->capture_default_str();
  missions
      ->add_option("--time-budget", missions_args->time_budget_s, "simulated seconds per mission")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  missions->add_flag("--json", *missions_json, "print one JSON document");
  missions->callback([missions_args, missions_json] {
    missions_args->data_dir = data_directory();
    const auto report = harness::run_generated_missions(*missions_args);
    if (*missions_json)
      std::cout << harness::to_json(report).dump(2) << '\n';
    else
      std::cout << harness::to_table(report);
  });
}

void add_sweep(Commands& commands) {
  auto* sweep = commands.add("sweep", "Recompute thesis Figures 4-6 and 4-7 with the engine");
  if (sweep == nullptr) return;
  auto sweep_args = std::make_shared<SweepArgs>();
  sweep->add_option("--figure", sweep_args->figure, "4-6 | 4-7")->capture_default_str();
  sweep->add_option("--svg", sweep_args->svg, "write the plot as SVG");
  sweep->add_option("--csv", sweep_args->csv, "write the curves as CSV");
  sweep->add_flag("--json", sweep_args->json, "print one JSON document");
  sweep->callback([sweep_args] { run_sweep(*sweep_args); });
}

void add_demo(Commands& commands) {
  auto* demo =
      commands.add("demo", "A stocking mission in the AIR-lab store (what `make demo` runs)");
  if (demo == nullptr) return;
  auto demo_json = std::make_shared<bool>(false);
  demo->add_flag("--json", *demo_json, "print the mission's events as one JSON document");
  demo->callback([demo_json] {
    const auto result = harness::run_demo(data_directory(), *demo_json ? nullptr : &std::cout);
    if (*demo_json) std::cout << harness::demo_json(result).dump(2) << '\n';
    if (!result.completed) throw ExitStatus{1};
  });
}

void add_bench_decide(Commands& commands) {
  auto* decide =
      commands.add(commands.bench(), "decide", "Cost of one full decision and of a case-study run");
  if (decide == nullptr) return;
  auto bench_json = std::make_shared<bool>(false);
  decide->add_flag("--json", *bench_json, "print one JSON document");
  decide->callback(
      [bench_json] { print_latencies(benchmark_decisions(data_directory()), *bench_json); });
}

}  // namespace

void add_harness_commands(Commands& commands) {
  // `bt check` and `bt nodes` list the agent's nodes too (once, whatever the passes).
  static const bool palette = [] {
    node_palette().push_back([](bt::BehaviorTreeFactory& factory) {
      static agent::AgentContext listing_only;  // the nodes are only listed or checked
      agent::register_agent_nodes(factory, listing_only);
    });
    return true;
  }();
  (void)palette;
  add_run(commands);
  add_cases(commands);
  add_missions(commands);
  add_sweep(commands);
  add_demo(commands);
  add_bench_decide(commands);
}

}  // namespace airet::app
