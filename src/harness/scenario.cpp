#include "airet/harness/scenario.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "airet/bounded_input.hpp"
#include "airet/error.hpp"
#include "airet/sim/world.hpp"

namespace airet::harness {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxScenarioBytes = std::size_t{1} << 20;
constexpr std::size_t kMaxPathLength = 4096;  // PATH_MAX
constexpr std::size_t kMaxNameLength = 255;   // NAME_MAX, one part of a path

std::string in_quotes(std::string_view value) {
  return "'" + airet::shortened(value) + "'";
}

class ScenarioReader {
 public:
  explicit ScenarioReader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw airet::Error(fmt::format("{}:{}: {}", file_.string(), line, what), "scenario",
                       airet::SourceLocation{file_.string(), line, 0});
  }

  // A mapping key as text; a list or mapping used as a key is refused.
  std::string key_text(const YAML::Node& key, const std::string& where) const {
    if (!key.IsScalar()) fail(key, "a key in " + where + " must be a single word");
    return key.Scalar();
  }

  // Every key of `map` once, none outside `allowed` (an empty `allowed` accepts any key).
  void only_keys(const YAML::Node& map, const std::set<std::string>& allowed,
                 const std::string& where) const {
    if (!map.IsMap()) fail(map, where + " must be a mapping");
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const auto key = key_text(kv.first, where);
      if (!seen.insert(key).second)
        fail(kv.first, fmt::format("duplicate key {} in {}", in_quotes(key), where));
      if (!allowed.empty() && !allowed.contains(key)) {
        std::string list;
        for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
        fail(kv.first, fmt::format("unknown key {} in {} (expected one of: {})", in_quotes(key),
                                   where, list));
      }
    }
  }

  std::string single(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a single value, not a list or mapping");
    return node.Scalar();
  }

  std::string text(const YAML::Node& map, const std::string& key, bool required = true) const {
    const auto node = map[key];
    if (!node) {
      if (required) fail(map, "missing required key '" + key + "'");
      return {};
    }
    if (!node.IsScalar()) fail(node, "'" + key + "' must be a text value");
    return node.Scalar();
  }

  template <class T>
  std::optional<T> scalar(const YAML::Node& map, const std::string& key) const {
    const auto node = map[key];
    if (!node) return std::nullopt;
    if (!node.IsScalar()) fail(node, "'" + key + "' must be a single value");
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, fmt::format("'{}' has the wrong type: {}", key, in_quotes(node.Scalar())));
    }
  }

  // A file or folder the scenario names, relative to the scenario's own folder.
  fs::path existing(const YAML::Node& node, const std::string& relative, const std::string& what,
                    bool folder_allowed = false) const {
    if (relative.empty()) fail(node, what + " must name a file, not be empty");
    if (relative.size() > kMaxPathLength)
      fail(node, fmt::format("{} names a path of {} characters, more than {}: {}", what,
                             relative.size(), kMaxPathLength, in_quotes(relative)));
    for (const auto& part : fs::path(relative))
      if (part.native().size() > kMaxNameLength)
        fail(node, fmt::format("{} has a file name of {} characters, more than {}: {}", what,
                               part.native().size(), kMaxNameLength, in_quotes(part.native())));
    const fs::path p = file_.parent_path() / relative;
    std::error_code ec;
    const auto status = fs::status(p, ec);
    if (!fs::exists(status)) fail(node, "file not found: " + p.string() + " (" + what + ")");
    if (!fs::is_regular_file(status) && !(folder_allowed && fs::is_directory(status)))
      fail(node, what + ": not a " + (folder_allowed ? "file or folder: " : "file: ") + p.string());
    return p.lexically_normal();
  }

  ExpectedAction action(const YAML::Node& node) const {
    only_keys(node, {"task", "side", "gripper_type", "outcome"}, "an expected action");
    return {word<Task>(node, "task", "pick, place, move or idle"), text(node, "side", false),
            text(node, "gripper_type", false),
            word<Outcome>(node, "outcome", "success, fail or declined")};
  }

  // An optional word of the shared vocabulary (airet/vocabulary.hpp), refused when misspelt.
  template <class E>
  std::optional<E> word(const YAML::Node& node, const char* key, const char* words) const {
    const std::string value = text(node, key, false);
    if (value.empty()) return std::nullopt;
    const auto parsed = from_string<E>(value);
    if (!parsed) fail(node[key], fmt::format("{} is {}, not {}", key, words, in_quotes(value)));
    return parsed;
  }

 private:
  fs::path file_;
};

bool matches(const ExpectedAction& e, const ExecutedAction& a) {
  return (!e.task || *e.task == a.task) && (e.side.empty() || e.side == a.side) &&
         (e.gripper_type.empty() || e.gripper_type == a.gripper_type) &&
         (!e.outcome || *e.outcome == a.outcome);
}

std::string describe(const ExecutedAction& a) {
  return fmt::format("{} {} {} → {}", to_string(a.task), a.side.empty() ? "-" : a.side,
                     a.gripper_type.empty() ? "-" : a.gripper_type, to_string(a.outcome));
}

std::string describe(const ExpectedAction& e) {
  auto or_any = [](std::string_view s) { return s.empty() ? std::string("*") : std::string(s); };
  return fmt::format("{} {} {} → {}", or_any(e.task ? to_string(*e.task) : ""), or_any(e.side),
                     or_any(e.gripper_type), or_any(e.outcome ? to_string(*e.outcome) : ""));
}

// The actions the table lists: the task's own (picks, places and idle), not the base motions.
std::vector<const ExecutedAction*> task_actions(const MissionResult& r) {
  std::vector<const ExecutedAction*> out;
  for (const auto& a : r.actions)
    if (a.task != Task::move) out.push_back(&a);
  return out;
}

}  // namespace

namespace {

Scenario read_scenario(const fs::path& file, const ScenarioReader& reader, const YAML::Node& root);

}  // namespace

Scenario load_scenario(const fs::path& file) {
  ScenarioReader reader(file);
  const airet::BoundedRead read = airet::read_bounded(file, kMaxScenarioBytes);
  if (!read.opened)
    throw airet::Error(file.string() + ": cannot read the scenario file", "io",
                       airet::SourceLocation{file.string(), 0, 0});
  if (read.too_big)
    throw airet::Error(file.string() + ": the file is larger than a scenario file may be (" +
                           airet::byte_count(kMaxScenarioBytes) + "); refused before reading it",
                       "scenario", airet::SourceLocation{file.string(), 0, 0});
  try {
    return read_scenario(file, reader, YAML::Load(read.text));
  } catch (const YAML::Exception& e) {  // syntax; the reader checks every value before converting
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    const int column = e.mark.is_null() ? 0 : e.mark.column + 1;
    throw airet::Error(fmt::format("{}:{}: {}", file.string(), line, e.msg), "scenario",
                       airet::SourceLocation{file.string(), line, column});
  }
}

namespace {

Scenario read_scenario(const fs::path& file, const ScenarioReader& reader, const YAML::Node& root) {
  reader.only_keys(root,
                   {"id", "title", "framework", "robot", "task", "tree", "world", "knowledge",
                    "seed", "time_budget", "baseline_order", "blackboard", "expect"},
                   "a scenario");
  Scenario s;
  s.file = file;
  s.id = reader.text(root, "id");
  s.title = reader.text(root, "title", false);
  const auto framework = reader.text(root, "framework");
  const auto mode = parse_mode(framework);
  if (!mode)
    reader.fail(root["framework"],
                "framework must be 'airet' or 'baseline', not " + in_quotes(framework));
  s.mission.mode = *mode;
  s.mission.robot = reader.text(root, "robot");
  s.task = reader.text(root, "task");
  std::istringstream words(s.task);
  std::string verb, object, target;
  words >> verb >> object >> target;
  if (!reasoner::parse_task(verb) || object.empty())
    reader.fail(root["task"],
                "task must be 'pick OBJECT', 'place OBJECT TARGET' or 'move LOCATION'");
  s.mission.blackboard["object"] = object;
  if (!target.empty()) s.mission.blackboard["target"] = target;
  s.mission.tree = reader.existing(root["tree"], reader.text(root, "tree"), "'tree'");
  s.mission.world = reader.existing(root["world"], reader.text(root, "world"), "'world'");
  {
    // The robot is named here, so a robot the world lacks is this line's fault.
    const sim::World world = sim::load_world(s.mission.world);
    if (world.robot_index(s.mission.robot) == sim::no_index) {
      std::string robots;
      for (const auto& r : world.robots) robots += (robots.empty() ? "" : ", ") + r.name;
      reader.fail(root["robot"],
                  fmt::format("no robot {} in the world {} (it has: {})",
                              in_quotes(s.mission.robot), s.mission.world.string(), robots));
    }
  }
  if (const auto kb = root["knowledge"]) {
    if (!kb.IsSequence()) reader.fail(kb, "'knowledge' must be a list of files or folders");
    for (const auto& entry : kb)
      s.mission.knowledge.push_back(reader.existing(
          entry, reader.single(entry, "a 'knowledge' entry"), "a 'knowledge' entry", true));
  }
  if (s.mission.mode == Mode::Airet && s.mission.knowledge.empty())
    reader.fail(root, "an airet scenario needs 'knowledge' (the ontology and the store)");
  if (auto seed = reader.scalar<std::uint64_t>(root, "seed")) s.seed = *seed;
  if (auto budget = reader.scalar<double>(root, "time_budget")) {
    if (*budget <= 0) reader.fail(root["time_budget"], "time_budget must be positive (seconds)");
    s.mission.time_budget_s = *budget;
  }
  if (const auto order = root["baseline_order"]) {
    if (!order.IsSequence()) reader.fail(order, "'baseline_order' must be a list of sides");
    s.mission.baseline_order.clear();
    for (const auto& side : order) {
      const auto v = reader.single(side, "a side");
      if (from_string<Side>(v).value_or(Side::none) == Side::none)
        reader.fail(side, "a side is 'left' or 'right', not " + in_quotes(v));
      s.mission.baseline_order.push_back(v);
    }
  }
  if (const auto bb = root["blackboard"]) {
    if (!bb.IsMap()) reader.fail(bb, "'blackboard' must be a mapping of keys to values");
    reader.only_keys(bb, {}, "'blackboard'");
    for (const auto& kv : bb)
      s.mission.blackboard[kv.first.Scalar()] =
          reader.single(kv.second, "the blackboard value of " + in_quotes(kv.first.Scalar()));
  }
  if (const auto expect = root["expect"]) {
    reader.only_keys(expect, {"result", "irrecoverable", "first_action", "last_action"}, "expect");
    if (expect["result"]) {
      const auto r = reader.text(expect, "result");
      if (r != "success" && r != "fail")
        reader.fail(expect["result"], "result is 'success' or 'fail'");
      s.expect.result = r;
    }
    s.expect.irrecoverable = reader.scalar<bool>(expect, "irrecoverable");
    if (expect["first_action"]) s.expect.first_action = reader.action(expect["first_action"]);
    if (expect["last_action"]) s.expect.last_action = reader.action(expect["last_action"]);
  }
  return s;
}

}  // namespace

std::vector<Scenario> load_scenarios(const fs::path& folder) {
  if (!fs::is_directory(folder))
    throw airet::Error(folder.string() + ": not a folder", "io",
                       airet::SourceLocation{folder.string(), 0, 0});
  std::vector<Scenario> out;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".yaml") out.push_back(load_scenario(entry.path()));
  std::sort(out.begin(), out.end(),
            [](const Scenario& a, const Scenario& b) { return a.id < b.id; });
  return out;
}

namespace {

struct Counts {
  std::size_t successes = 0, irrecoverable = 0;
  void add(const MissionResult& r) {
    successes += r.success ? 1 : 0;
    irrecoverable += r.irrecoverable ? 1 : 0;
  }
};

// Trials 1 … trials-1 (the first is run, with its events, by the caller). Each trial has its own
// simulator, knowledge base (restored from the mission's snapshot), reasoner and tree, and reads
// the mission only, so trials on different threads give what they give one after the other; the
// counts are sums. A trial that throws stops the others; the error of the lowest trial is thrown,
// the one a sequential run meets first.
Counts run_other_trials(const Mission& mission, std::uint64_t seed, std::size_t trials,
                        std::size_t jobs) {
  Counts total;
  if (trials <= 1) return total;
  std::size_t workers = jobs != 0 ? jobs : std::max(1u, std::thread::hardware_concurrency());
  workers = std::min(workers, trials - 1);
  if (mission.config().journal) workers = 1;  // the trials would write one journal
  if (workers <= 1) {
    for (std::size_t i = 1; i < trials; ++i) total.add(mission.run(seed + i, {}, false));
    return total;
  }
  std::atomic<std::size_t> next{1};
  std::atomic<bool> stop{false};
  std::vector<Counts> counts(workers);
  std::vector<std::pair<std::size_t, std::exception_ptr>> errors(workers);
  auto work = [&](std::size_t w) {
    while (!stop) {
      const std::size_t i = next++;
      if (i >= trials) return;
      try {
        counts[w].add(mission.run(seed + i, {}, false));
      } catch (...) {
        errors[w] = {i, std::current_exception()};
        stop = true;
        return;
      }
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(workers - 1);
  try {
    for (std::size_t w = 1; w < workers; ++w) threads.emplace_back(work, w);
  } catch (const std::system_error&) {
    // No more threads to be had: the ones started and this one share the trials.
  }
  work(0);
  for (auto& t : threads) t.join();
  const std::pair<std::size_t, std::exception_ptr>* first = nullptr;
  for (const auto& e : errors)
    if (e.second && (!first || e.first < first->first)) first = &e;
  if (first) std::rethrow_exception(first->second);
  for (const Counts& c : counts) {
    total.successes += c.successes;
    total.irrecoverable += c.irrecoverable;
  }
  return total;
}

}  // namespace

ScenarioOutcome run_scenario(const Scenario& scenario, std::size_t trials, std::size_t jobs) {
  ScenarioOutcome o;
  o.scenario = &scenario;
  const Mission mission(scenario.mission);
  o.trials = std::max<std::size_t>(trials, 1);
  o.first = mission.run(scenario.seed, {}, true);
  Counts counts;
  counts.add(o.first);
  const Counts others = run_other_trials(mission, scenario.seed, o.trials, jobs);
  o.successes = counts.successes + others.successes;
  o.irrecoverable = counts.irrecoverable + others.irrecoverable;
  o.success_rate = static_cast<double>(o.successes) / static_cast<double>(o.trials);

  const auto& e = scenario.expect;
  const auto actions = task_actions(o.first);
  const std::string result = o.first.success ? "success" : "fail";
  if (e.result && *e.result != result)
    o.mismatches.push_back(fmt::format("result {} (expected {})", result, *e.result));
  if (e.irrecoverable && *e.irrecoverable != o.first.irrecoverable)
    o.mismatches.push_back(
        fmt::format("irrecoverable {} (expected {})", o.first.irrecoverable, *e.irrecoverable));
  if (e.first_action && (actions.empty() || !matches(*e.first_action, *actions.front())))
    o.mismatches.push_back(fmt::format("first action {} (expected {})",
                                       actions.empty() ? "none" : describe(*actions.front()),
                                       describe(*e.first_action)));
  if (e.last_action && (actions.empty() || !matches(*e.last_action, *actions.back())))
    o.mismatches.push_back(fmt::format("last action {} (expected {})",
                                       actions.empty() ? "none" : describe(*actions.back()),
                                       describe(*e.last_action)));
  return o;
}

nlohmann::ordered_json cases_json(const std::vector<ScenarioOutcome>& outcomes) {
  nlohmann::ordered_json scenarios = nlohmann::ordered_json::array();
  for (const auto& o : outcomes) {
    const auto& s = *o.scenario;
    nlohmann::ordered_json actions = nlohmann::ordered_json::array();
    for (const auto* a : task_actions(o.first)) {
      actions.push_back({{"task", to_string(a->task)},
                         {"side", a->side},
                         {"gripper_type", a->gripper_type},
                         {"outcome", a->outcome == Outcome::success ? "success" : "fail"}});
    }
    scenarios.push_back({{"id", s.id},
                         {"framework", to_string(s.mission.mode)},
                         {"robot", s.mission.robot},
                         {"task", s.task},
                         {"actions", actions},
                         {"result", o.first.success ? "success" : "fail"},
                         {"irrecoverable", o.first.irrecoverable},
                         {"trials", o.trials},
                         {"success_rate", o.success_rate},
                         {"irrecoverable_rate",
                          static_cast<double>(o.irrecoverable) / static_cast<double>(o.trials)},
                         {"matches_thesis", o.mismatches.empty()},
                         {"mismatches", o.mismatches}});
  }
  return {{"scenarios", scenarios}};
}

std::string cases_table(const std::vector<ScenarioOutcome>& outcomes, bool thesis_scenarios) {
  std::string out = fmt::format("{:<5} {:<9} {:<7} {:<22} {:<44} {:<8} {:<14} {:>7} {}\n", "case",
                                "framework", "robot", "task", "actions (first trial)", "result",
                                "consequence", "success", thesis_scenarios ? "thesis" : "expected");
  for (const auto& o : outcomes) {
    const auto& s = *o.scenario;
    std::string actions;
    for (const auto* a : task_actions(o.first)) {
      std::string one = a->task == Task::idle
                            ? "idle"
                            : fmt::format("{} {}{}", to_string(a->task), a->side,
                                          a->gripper_type == "VacuumGripper" ? "/vac"
                                          : a->gripper_type.empty()          ? ""
                                                                             : "/servo");
      one += a->outcome == Outcome::success ? "✓" : a->outcome == Outcome::declined ? "" : "✗";
      actions += (actions.empty() ? "" : ", ") + one;
    }
    if (actions.size() > 44) actions = actions.substr(0, 41) + "...";
    const std::string consequence = o.first.irrecoverable ? "irrecoverable"
                                    : o.first.success     ? "task done"
                                                          : "safe";
    out += fmt::format("{:<5} {:<9} {:<7} {:<22} {:<44} {:<8} {:<14} {:>6.1f}% {}\n", s.id,
                       to_string(s.mission.mode), s.mission.robot, s.task, actions,
                       o.first.success ? "success" : "fail", consequence, 100.0 * o.success_rate,
                       o.mismatches.empty() ? (thesis_scenarios ? "as Table 6-1" : "as expected")
                                            : "DIFFERS: " + o.mismatches.front());
  }
  return out;
}

}  // namespace airet::harness
