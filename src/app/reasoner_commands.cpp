// `airet reason` and `airet bench reason`: thin wrappers around the reasoner room.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "airet/knowledge/knowledge.hpp"
#include "airet/reasoner/model_check.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "airet/testkit/latency.hpp"
#include "airet/testkit/synthetic.hpp"
#include "airet/testkit/timer.hpp"
#include "command.hpp"
#include "kb_loading.hpp"
#include "remote.hpp"

namespace airet::app {

namespace {

using testkit::Latency;
using testkit::measure;
using testkit::print_latencies;
using testkit::summarize;

struct ReasonArgs {
  std::vector<std::string> kb;
  std::string robot;
  std::string task;
  std::string object;
  std::string target;
  std::vector<std::string> failed;
  std::vector<std::string> out_of_service;
  bool json = false;
  bool no_timing = false;
  std::string server;
};

void run_reason(const ReasonArgs& args) {
  const auto task = reasoner::parse_task(args.task);
  if (!task) throw CLI::ValidationError("--task", "must be pick, place or move");
  if (!args.server.empty()) {  // airetd answers with the same JSON document
    if (!args.failed.empty() || !args.out_of_service.empty())
      throw CLI::ValidationError("--server", "report faults to airetd with POST /v1/faults");
    nlohmann::json body{{"robot", args.robot}, {"task", args.task}, {"object", args.object}};
    if (!args.target.empty()) body["target"] = args.target;
    throw ExitStatus{remote({args.server, "POST", "/v1/reason", body.dump(), args.json})};
  }
  if (args.kb.empty()) throw CLI::RequiredError("--kb");
  // The same knowledge as `kb show` sees: the files plus the journals `kb set` wrote beside them.
  std::vector<std::filesystem::path> paths(args.kb.begin(), args.kb.end());
  auto kb = load_with_journals(paths, {}, {}, false, std::nullopt, true);
  const auto constraint_class =
      kb.find_iri(std::string(knowledge::vocab::airet) + "HardConstraint");
  if (constraint_class == knowledge::kNoTerm || kb.instances_of(constraint_class).empty())
    std::cerr << "airet: warning: no hard constraints loaded (add ontology/airet-constraints.ttl "
                 "to --kb); every action passes unchecked\n";
  // Airet's rules about the store, which `kb check` refuses: the answer may be wrong without them.
  for (auto d : reasoner::check_model(kb)) {
    d.severity = knowledge::Severity::Warning;
    std::cerr << d.to_string() << " (`airet kb check` refuses this store)\n";
  }
  reasoner::Reasoner reasoner(kb);
  reasoner::Query query;
  query.robot = args.robot;
  query.task = *task;
  query.object = args.object;
  if (!args.target.empty()) query.target = args.target;
  try {
    for (const auto& component : args.failed) reasoner.report_fault(component);
    for (const auto& component : args.out_of_service) reasoner.report_out_of_service(component);
    const auto answer = reasoner.reason(query);
    if (args.json)
      std::cout << reasoner::to_json(answer, !args.no_timing).dump(2) << '\n';
    else
      std::cout << reasoner::to_table(answer);
  } catch (const reasoner::QueryError&) {
    throw;  // main() prints it, and its JSON error document with --json
  }
}

struct ReasonerBenchArgs {
  std::vector<std::string> kb;
  std::size_t samples = 2000;
  std::size_t products = 10000;
  std::size_t robots = 50;
  bool json = false;
};

// ontology/ and worlds/airlab/ of the working directory, or of the source tree the binary was
// built in (build*/bin/airet).
std::vector<std::filesystem::path> default_airlab() {
  std::vector<std::filesystem::path> roots{std::filesystem::current_path()};
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    roots.push_back(exe.parent_path().parent_path().parent_path());
    roots.push_back(exe.parent_path().parent_path());
  }
  for (const auto& root : roots)
    if (std::filesystem::exists(root / "ontology" / "airet.ttl") &&
        std::filesystem::exists(root / "worlds" / "airlab"))
      return {root / "ontology", root / "worlds" / "airlab"};
  throw std::runtime_error(
      "cannot find ontology/ and worlds/airlab/ (run from the source tree or pass --kb)");
}

reasoner::Query pick_query(const std::string& robot, const std::string& object) {
  reasoner::Query q;
  q.robot = robot;
  q.task = reasoner::Task::pick;
  q.object = object;
  return q;
}

void run_reasoner_bench(const ReasonerBenchArgs& args) {
  std::vector<std::filesystem::path> paths(args.kb.begin(), args.kb.end());
  if (paths.empty()) paths = default_airlab();
  std::vector<Latency> results;
  const std::size_t n = args.samples;

  struct Case {
    const char* name;
    const char* robot;
    const char* object;
    bool fault;
  };
  const Case cases[] = {
      {"case 1 Tiago1 pick CerealBox1", "Tiago1", "CerealBox1", false},
      {"case 2 Tiago2 pick CerealBox1", "Tiago2", "CerealBox1", false},
      {"case 3 Tiago1 pick YoghurtBottle1", "Tiago1", "YoghurtBottle1", false},
      {"case 4 Tiago1 pick TomatoBox1, left servo failed", "Tiago1", "TomatoBox1", true}};
  {
    const testkit::Timer timer;
    auto probe = knowledge::KnowledgeBase::load(paths);
    const double load_us = timer.wall_us();
    Latency l;
    l.name = "load AIR-lab store (once)";
    l.samples = 1;
    l.p50_us = l.p99_us = l.mean_us = l.min_us = load_us;
    results.push_back(l);
  }
  for (const Case& c : cases) {
    auto kb = knowledge::KnowledgeBase::load(paths);
    reasoner::Reasoner r(kb);
    if (c.fault) r.report_fault("ServomotorLeftTiago1");
    const auto q = pick_query(c.robot, c.object);
    results.push_back(measure(
        std::string(c.name) + " (full)",
        [&] {
          r.invalidate();
          (void)r.reason(q);
        },
        n));
    results.push_back(measure(
        std::string(c.name) + " (cached)", [&] { (void)r.reason(q); }, n));
    // A change to the robot (through the knowledge room) makes every candidate action be
    // evaluated again; only the query is timed. Constraints and action types stay read.
    const auto robot = kb.require(c.robot);
    const auto comment = kb.iri(std::string(knowledge::vocab::rdfs) + "comment");
    std::vector<double> us;
    for (std::size_t i = 0; i < n + 100; ++i) {
      kb.set(robot, comment, knowledge::Value::text(i % 2 ? "a" : "b"));
      const testkit::Timer timer;
      (void)r.reason(q);
      const double e_us = timer.wall_us();
      if (i >= 100) us.push_back(e_us);
    }
    results.push_back(summarize(std::string(c.name) + " (every candidate re-evaluated)", us));
  }
  {
    // A fault report (through the knowledge room) then the query: only the left pick is redone.
    auto kb = knowledge::KnowledgeBase::load(paths);
    reasoner::Reasoner r(kb);
    const auto q = pick_query("Tiago1", "TomatoBox1");
    (void)r.reason(q);
    bool failed = false;
    auto toggle = [&] {
      if (failed)
        r.report_repair("ServomotorLeftTiago1");
      else
        r.report_fault("ServomotorLeftTiago1");
      failed = !failed;
    };
    std::vector<double> us;
    for (std::size_t i = 0; i < n + 100; ++i) {
      toggle();
      const testkit::Timer timer;
      (void)r.reason(q);
      const double e_us = timer.wall_us();
      if (i >= 100) us.push_back(e_us);
    }
    results.push_back(summarize("query right after a fault update", us));
    results.push_back(measure(
        "fault update + query",
        [&] {
          toggle();
          (void)r.reason(q);
        },
        n));
  }
  // Cost in the size of one action's network: N extra nodes under the left arm of Tiago1, each
  // with two sub-factors (a DAG: every node but the first two is shared by two parents).
  for (std::size_t nodes : {std::size_t{10}, std::size_t{100}, std::size_t{1000}}) {
    auto kb = knowledge::KnowledgeBase::load(paths);
    kb.load_text(testkit::synthetic_prior_network_turtle(nodes), knowledge::Syntax::Turtle,
                 "network.ttl");
    reasoner::Reasoner r(kb);
    const auto q = pick_query("Tiago1", "TomatoBox1");
    results.push_back(measure(
        fmt::format("Tiago1 pick TomatoBox1, {} more nodes in the left network (full)", nodes),
        [&] {
          r.invalidate();
          (void)r.reason(q);
        },
        std::max<std::size_t>(n / 10, 50)));
  }
  {
    auto kb = knowledge::KnowledgeBase::load({paths.front()});
    const auto text = testkit::synthetic_reasoner_store_turtle(args.products, args.robots);
    const testkit::Timer timer;
    kb.load_text(text, knowledge::Syntax::Turtle, "generated.ttl");
    const double load_us = timer.wall_us();
    Latency l;
    l.name =
        fmt::format("load generated store ({} products, {} robots)", args.products, args.robots);
    l.samples = 1;
    l.p50_us = l.p99_us = l.mean_us = l.min_us = load_us;
    results.push_back(l);
    reasoner::Reasoner r(kb);
    std::mt19937 rng(42);
    std::uniform_int_distribution<std::size_t> robot(0, args.robots - 1),
        product(0, args.products - 1);
    std::vector<reasoner::Query> queries;
    for (std::size_t i = 0; i < n; ++i)
      queries.push_back(pick_query(fmt::format("gen:Robot{}", robot(rng)),
                                   fmt::format("gen:Product{}", product(rng))));
    std::size_t next = 0;
    results.push_back(measure(
        fmt::format("generated store: random query (full)"),
        [&] {
          r.invalidate();
          (void)r.reason(queries[next++ % queries.size()]);
        },
        n));
    for (const auto& q : queries) (void)r.reason(q);  // every query cached once
    next = 0;
    results.push_back(measure(
        "generated store: random query (cached)",
        [&] { (void)r.reason(queries[next++ % queries.size()]); }, n));
  }
  print_latencies(results, args.json);
}

}  // namespace

void add_reasoner_commands(Commands& commands) {
  if (CLI::App* reason = commands.add(
          "reason",
          "The reasoner's answer for one query: candidate actions, constraints, priors E")) {
    auto args = std::make_shared<ReasonArgs>();
    reason->add_option("--kb", args->kb, "Knowledge files or folders (several allowed)")
        ->check(CLI::ExistingPath);
    reason->add_option("--server", args->server, "Ask a running airetd (http://HOST:PORT) instead");
    reason->add_option("--robot", args->robot, "Robot individual, e.g. Tiago1")->required();
    reason->add_option("--task", args->task, "pick | place | move")
        ->required()
        ->check(CLI::IsMember({"pick", "place", "move"}));
    reason->add_option("--object", args->object, "The product (pick, place) or destination (move)")
        ->required();
    reason->add_option("--target", args->target,
                       "Where the product goes (place; a pick with a target checks it too)");
    reason->add_option("--failed", args->failed,
                       "A fault report on COMPONENT before reasoning: its prior node takes its "
                       "failedPriorPlan (several allowed)");
    reason->add_option("--out-of-service", args->out_of_service,
                       "COMPONENT is known out of service: every action needing it is infeasible "
                       "(several allowed)");
    reason->add_flag("--json", args->json, "Print one JSON document");
    reason->add_flag("--no-timing", args->no_timing,
                     "Write elapsed_us as 0 so that outputs compare byte for byte");
    reason->callback([args] { run_reason(*args); });
  }

  if (CLI::App* b = commands.add(
          commands.bench(), "reason",
          "Reasoner latency: the four thesis cases, a generated store, after a fault")) {
    auto bench_args = std::make_shared<ReasonerBenchArgs>();
    b->add_option(
         "--kb", bench_args->kb,
         "The AIR-lab knowledge (default: ontology/ and worlds/airlab/ of the source tree)")
        ->check(CLI::ExistingPath);
    b->add_option("--samples", bench_args->samples, "Timed queries per benchmark");
    b->add_option("--products", bench_args->products, "Products in the generated store");
    b->add_option("--robots", bench_args->robots, "Robots in the generated store");
    b->add_flag("--json", bench_args->json, "Print one JSON document");
    b->callback([bench_args] { run_reasoner_bench(*bench_args); });
  }
}

}  // namespace airet::app
