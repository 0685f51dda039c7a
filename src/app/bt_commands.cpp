// `airet bt check|run|nodes` and `airet bench bt`: thin wrappers over the bt room.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "airet/bt/factory.hpp"
#include "airet/bt/loggers.hpp"
#ifdef AIRET_BT_HAS_GROOT2
#include "airet/bt/groot2.hpp"
#endif
#include <thread>
#ifdef AIRET_HAS_AGENT
#include "airet/agent/port_check.hpp"
#include "airet/knowledge/knowledge_base.hpp"
#endif
#include "airet/testkit/latency.hpp"
#include "command.hpp"
#include "node_palette.hpp"

namespace airet::app {
namespace {

using testkit::Latency;
using testkit::measure;
using testkit::print_latencies;

using namespace airet::bt;

struct RunOptions {
  std::string file;
  int max_ticks = 1000;
  bool json = false;
  bool exactly_once = false;
  std::string log_json;
  std::string btlog;
  unsigned groot2_port = 0;
  std::string groot2_bind = "127.0.0.1";
  int period_ms = 0;
};

// The Airet nodes' port values (task, predicate, side, names against --kb when given), each
// problem at its file and line; exit 1 when there is any (with --json, the first one as the
// error document).
void checkPorts(const std::string& file, const std::vector<std::string>& kb_paths, bool json) {
#ifdef AIRET_HAS_AGENT
  std::optional<knowledge::KnowledgeBase> kb;
  if (!kb_paths.empty())
    kb = knowledge::KnowledgeBase::load(
        std::vector<std::filesystem::path>(kb_paths.begin(), kb_paths.end()));
  const auto problems = agent::check_ports(file, kb ? &*kb : nullptr);
  for (const auto& p : problems) std::cerr << p.to_string() << '\n';
  if (problems.empty()) return;
  if (json)
    std::cout << error_document("tree", problems.front().message,
                                SourceLocation{problems.front().file, problems.front().line, 0})
                     .dump(2)
              << '\n';
  throw ExitStatus{1};
#else
  if (!kb_paths.empty()) throw RuntimeError("this airet was built without the agent room: no --kb");
  (void)file;
  (void)json;
#endif
}

void checkFile(const std::string& file, const std::vector<std::string>& kb_paths, bool json) {
  checkPorts(file, kb_paths, json);
  BehaviorTreeFactory factory;
  register_palette(factory);
  factory.registerBehaviorTreeFromFile(file);
  const auto ids = factory.registeredBehaviorTrees();
  size_t nodes = 0;
  // Every tree must instantiate on its own (this also validates the trees it uses).
  for (const auto& id : ids) nodes += factory.createTree(id).nodes().size();
  std::string main = factory.mainTreeID();
  if (main.empty() && ids.size() == 1) main = ids.front();
  if (main.empty())
    throw RuntimeError(file + ":1: [main_tree_to_execute] was not specified correctly");
  factory.createTree(main);
  if (json) {
    std::cout << nlohmann::ordered_json{{"file", file},
                                        {"ok", true},
                                        {"trees", ids.size()},
                                        {"main_tree", main},
                                        {"nodes", nodes}}
                     .dump(2)
              << '\n';
    return;
  }
  std::cout << fmt::format("{}: ok ({} BehaviorTree{}, main tree \"{}\", {} nodes)\n", file,
                           ids.size(), ids.size() == 1 ? "" : "s", main, nodes);
}

void runFile(const RunOptions& opt) {
  BehaviorTreeFactory factory;
  Tree tree;
  try {
    try {
      tree = factory.createTreeFromFile(opt.file);
    } catch (const std::exception& e) {
      // An Airet node (Reason, DesiredState, ...) needs a robot and knowledge: `airet run`.
      BehaviorTreeFactory palette;
      register_palette(palette);
      for (const auto& [id, manifest] : palette.manifests())
        if (!factory.manifests().count(id) &&
            std::string_view(e.what()).find("unknown node ID \"" + id + "\"") !=
                std::string_view::npos)
          throw RuntimeError(std::string(e.what()) + "\n" + id +
                             " is an Airet node: `airet bt run` runs built-in nodes only; run "
                             "this tree with `airet run --tree " +
                             opt.file + " --world WORLD --kb KB ...`");
      throw;
    }
  } catch (const std::exception& e) {
    if (opt.json) {
      std::cerr << "airet: " << e.what() << '\n';
      std::cout << error_document(e).dump(2) << '\n';
      throw ExitStatus{1};
    }
    throw;
  }
  std::unique_ptr<std::ofstream> json_log_file;
  std::unique_ptr<JsonLinesLogger> json_logger;
  std::unique_ptr<FileLogger2> file_logger;
  if (!opt.log_json.empty()) {
    json_log_file = std::make_unique<std::ofstream>(opt.log_json);
    if (!*json_log_file) throw RuntimeError(opt.log_json + ":0: cannot write the log");
    json_logger = std::make_unique<JsonLinesLogger>(tree, *json_log_file);
  }
  if (!opt.btlog.empty()) file_logger = std::make_unique<FileLogger2>(tree, opt.btlog);
#ifdef AIRET_BT_HAS_GROOT2
  std::unique_ptr<Groot2Publisher> groot2;
  if (opt.groot2_port)
    groot2 = std::make_unique<Groot2Publisher>(tree, opt.groot2_port, opt.groot2_bind);
#else
  if (opt.groot2_port) throw RuntimeError("this airet was built without cppzmq: no Groot2 monitor");
#endif

  NodeStatus status = NodeStatus::IDLE;
  int ticks = 0;       // tickOnce() (or tickExactlyOnce()) calls, as a BT.CPP loop counts them
  int root_ticks = 0;  // every tick of the root, the re-ticks after a wake-up included
  try {
    do {
      // tickOnce() spelled out, so that --max-ticks also bounds its re-ticks.
      status = tree.tickExactlyOnce();
      ++root_ticks;
      while (!opt.exactly_once && status == NodeStatus::RUNNING && tree.wakeUpRequested() &&
             root_ticks < opt.max_ticks) {
        status = tree.tickExactlyOnce();
        ++root_ticks;
      }
      ++ticks;
      if (opt.period_ms > 0 && status == NodeStatus::RUNNING)
        std::this_thread::sleep_for(std::chrono::milliseconds(opt.period_ms));
    } while (status == NodeStatus::RUNNING && root_ticks < opt.max_ticks);
  } catch (const std::exception& e) {
    const std::string message =
        opt.file + ": error at tick " + std::to_string(ticks + 1) + ": " + e.what();
    if (opt.json) {
      std::cerr << "airet: " << message << '\n';
      auto doc = error_document(e);
      doc["error"]["ticks"] = ticks;
      std::cout << doc.dump(2) << '\n';
      throw ExitStatus{1};
    }
    throw RuntimeError(message);
  }
  file_logger.reset();
  json_logger.reset();

  auto bb = tree.rootBlackboard();
  nlohmann::json values = nlohmann::json::object();
  for (const auto& key : bb->getKeys()) {
    const Any value = bb->getAny(key);
    // Declared by a port but never written: null, as in BT.CPP's blackboard dumps.
    values[key] = value.empty() ? nlohmann::json(nullptr) : nlohmann::json(value.toString());
  }
  if (opt.json) {
    std::cout << nlohmann::json{{"status", toStr(status)}, {"ticks", ticks}, {"blackboard", values}}
                     .dump()
              << '\n';
    return;
  }
  std::cout << "status: " << toStr(status) << "\nticks: " << ticks << "\nblackboard:\n";
  for (const auto& [k, v] : values.items())
    std::cout << "  " << k << " = " << (v.is_null() ? "null" : v.get<std::string>()) << '\n';
}

// 1,000 nodes: a root Sequence of 111 Sequences of 8 AlwaysSuccess.
std::string plainTree() {
  std::string xml = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Bench\"><Sequence>";
  for (int g = 0; g < 111; ++g) {
    xml += "<Sequence>";
    for (int i = 0; i < 8; ++i) xml += "<AlwaysSuccess/>";
    xml += "</Sequence>";
  }
  return xml + "</Sequence></BehaviorTree></root>";
}

// 1,000 nodes with scripts, ports and pre-conditions: 332 Fallback(AlwaysFailure, Script).
std::string scriptedTree() {
  std::string xml =
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Bench\"><Sequence>"
      "<Script code=\"n := 0\"/><AlwaysSuccess/><AlwaysSuccess _skipIf=\"n &lt; 0\"/>";
  for (int g = 0; g < 332; ++g)
    xml += "<Fallback><AlwaysFailure/><Script code=\"n += 1\"/></Fallback>";
  return xml + "</Sequence></BehaviorTree></root>";
}

void benchBt(bool json, size_t samples) {
  std::vector<Latency> results;
  for (const auto& [label, xml] :
       {std::pair{"plain", plainTree()}, std::pair{"scripted", scriptedTree()}}) {
    BehaviorTreeFactory factory;
    auto tree = factory.createTreeFromText(xml);
    const double nodes = static_cast<double>(tree.nodes().size());
    auto tick = measure(
        fmt::format("bt tick 1000-node tree ({})", label), [&] { tree.tickOnce(); }, samples, 50);
    Latency per_node = tick;
    per_node.name = fmt::format("bt tick per node ({}, {} nodes)", label, nodes);
    per_node.p50_us /= nodes;
    per_node.p99_us /= nodes;
    per_node.mean_us /= nodes;
    per_node.min_us /= nodes;
    results.push_back(tick);
    results.push_back(per_node);
    results.push_back(measure(
        fmt::format("bt load 1000-node tree ({})", label),
        [&xml = xml] {  // an init-capture: clang 14 cannot capture a structured binding
          BehaviorTreeFactory f;
          auto t = f.createTreeFromText(xml);
        },
        std::max<size_t>(20, samples / 20), 5));
  }
  print_latencies(results, json);
}

}  // namespace

void add_bt_commands(Commands& commands) {
  auto* bt = commands.add("bt", "Behaviour trees in BehaviorTree.CPP v4 XML");
  if (bt != nullptr) bt->require_subcommand(1);

  if (auto* check = commands.add(
          bt, "check",
          "Validate a tree file and its Airet nodes' port values (errors name file and line)")) {
    auto file = std::make_shared<std::string>();
    auto kb_paths = std::make_shared<std::vector<std::string>>();
    auto json = std::make_shared<bool>(false);
    check->add_option("FILE", *file, "BehaviorTree.CPP v4 XML file")
        ->required()
        ->check(CLI::ExistingFile);
    check
        ->add_option("--kb", *kb_paths,
                     "ontology and store files or folders: robot, object and place names in the "
                     "Airet nodes must name something there (repeat for several)")
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    check->add_flag("--json", *json,
                    "print {file, ok, trees, main_tree, nodes} as one JSON document (on an error: "
                    "the error document)");
    check->callback([file, kb_paths, json] { checkFile(*file, *kb_paths, *json); });
  }

  if (auto* run =
          commands.add(bt, "run", "Run a tree made of built-in nodes, ticking without sleeping")) {
    auto opt = std::make_shared<RunOptions>();
    run->add_option("FILE", opt->file, "BehaviorTree.CPP v4 XML file")->required();
    run->add_option("--max-ticks", opt->max_ticks,
                    "stop after N ticks of the root, re-ticks after a wake-up included (default "
                    "1000)")
        ->check(CLI::PositiveNumber);
    run->add_flag("--json", opt->json, "print {status, ticks, blackboard} as one JSON document");
    run->add_flag("--exactly-once", opt->exactly_once,
                  "tick the root exactly once per iteration (BT.CPP tickExactlyOnce) instead of "
                  "tickOnce, which re-ticks at once when a node asked to be woken up");
    run->add_option("--log-json", opt->log_json, "write every status transition as JSON lines");
    run->add_option("--btlog", opt->btlog, "write a Groot2 FileLogger2 .btlog file");
    run->add_option("--groot2", opt->groot2_port,
                    "serve the Groot2 live monitor on this port (REP) and the next (PUB)");
    run->add_option("--groot2-bind", opt->groot2_bind,
                    "address the Groot2 monitor listens on (default 127.0.0.1; '*' = every "
                    "interface: Groot2's breakpoints can then change the tree from the network)");
    run->add_option("--period-ms", opt->period_ms,
                    "sleep between ticks (to watch a run in Groot2; default 0)");
    run->callback([opt] { runFile(*opt); });
  }

  if (auto* nodes =
          commands.add(bt, "nodes", "Print the TreeNodesModel XML of every registered node")) {
    nodes->callback([] {
      BehaviorTreeFactory factory;
      register_palette(factory);
      std::cout << writeTreeNodesModelXML(factory, true);
    });
  }

  if (auto* b = commands.add(commands.bench(), "bt",
                             "Tick cost per node and load time of a 1,000-node tree")) {
    auto json = std::make_shared<bool>(false);
    auto samples = std::make_shared<size_t>(2000);
    b->add_flag("--json", *json, "JSON output");
    b->add_option("--samples", *samples, "samples per measurement");
    b->callback([json, samples] { benchBt(*json, *samples); });
  }
}

}  // namespace airet::app
