// `airet reason` and `airet bench reason`: thin wrappers around the reasoner room.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "airet/knowledge/knowledge.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "bench_timing.hpp"
#include "command.hpp"

namespace airet::app {

namespace {

struct ReasonArgs {
  std::vector<std::string> kb;
  std::string robot;
  std::string task;
  std::string object;
  std::string target;
  std::vector<std::string> failed;
  bool json = false;
  bool no_timing = false;
};

void run_reason(const ReasonArgs& args) {
  const auto task = reasoner::parse_task(args.task);
  if (!task) throw CLI::ValidationError("--task", "must be pick, place or move");
  std::vector<std::filesystem::path> paths(args.kb.begin(), args.kb.end());
  auto kb = knowledge::KnowledgeBase::load(paths);
  const auto constraint_class =
      kb.find_iri(std::string(knowledge::vocab::airet) + "HardConstraint");
  if (constraint_class == knowledge::kNoTerm || kb.instances_of(constraint_class).empty())
    std::cerr << "airet: warning: no hard constraints loaded (add ontology/airet-constraints.ttl "
                 "to --kb); every action passes unchecked\n";
  reasoner::Reasoner reasoner(kb);
  reasoner::Query query;
  query.robot = args.robot;
  query.task = *task;
  query.object = args.object;
  if (!args.target.empty()) query.target = args.target;
  try {
    for (const auto& component : args.failed) reasoner.report_fault(component);
    const auto answer = reasoner.reason(query);
    if (args.json)
      std::cout << reasoner::to_json(answer, !args.no_timing).dump(2) << '\n';
    else
      std::cout << reasoner::to_table(answer);
  } catch (const reasoner::QueryError& e) {
    std::cerr << "airet: " << e.what() << '\n';
    throw ExitStatus{1};
  }
}

}  // namespace

void add_reasoner_commands(CLI::App& app, CLI::App& bench) {
  auto args = std::make_shared<ReasonArgs>();
  CLI::App* reason = app.add_subcommand(
      "reason", "The reasoner's answer for one query: candidate actions, constraints, priors E");
  reason->add_option("--kb", args->kb, "Knowledge files or folders (several allowed)")
      ->required()
      ->check(CLI::ExistingPath);
  reason->add_option("--robot", args->robot, "Robot individual, e.g. Tiago1")->required();
  reason->add_option("--task", args->task, "pick | place | move")
      ->required()
      ->check(CLI::IsMember({"pick", "place", "move"}));
  reason->add_option("--object", args->object, "The product (pick, place) or destination (move)")
      ->required();
  reason->add_option("--target", args->target, "Where the product goes (place)");
  reason->add_option("--failed", args->failed,
                     "Report COMPONENT failed before reasoning (several allowed)");
  reason->add_flag("--json", args->json, "Print one JSON document");
  reason->add_flag("--no-timing", args->no_timing,
                   "Write elapsed_us as 0 so that outputs compare byte for byte");
  reason->callback([args] { run_reason(*args); });

  (void)bench;
}

}  // namespace airet::app
