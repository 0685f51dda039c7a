#include "airet/harness/scenario.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "airet/error.hpp"

namespace airet::harness {
namespace {

namespace fs = std::filesystem;

class ScenarioReader {
 public:
  explicit ScenarioReader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw airet::Error(fmt::format("{}:{}: {}", file_.string(), line, what), "scenario",
                       airet::SourceLocation{file_.string(), line, 0});
  }

  void only_keys(const YAML::Node& map, const std::set<std::string>& allowed,
                 const std::string& where) const {
    if (!map.IsMap()) fail(map, where + " must be a mapping");
    for (const auto& kv : map) {
      const auto key = kv.first.as<std::string>();
      if (!allowed.contains(key)) {
        std::string list;
        for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
        fail(kv.first,
             fmt::format("unknown key '{}' in {} (expected one of: {})", key, where, list));
      }
    }
  }

  std::string text(const YAML::Node& map, const std::string& key, bool required = true) const {
    const auto node = map[key];
    if (!node) {
      if (required) fail(map, "missing required key '" + key + "'");
      return {};
    }
    if (!node.IsScalar()) fail(node, "'" + key + "' must be a text value");
    return node.as<std::string>();
  }

  template <class T>
  std::optional<T> scalar(const YAML::Node& map, const std::string& key) const {
    const auto node = map[key];
    if (!node) return std::nullopt;
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, fmt::format("'{}' has the wrong type: '{}'", key, node.Scalar()));
    }
  }

  fs::path existing(const YAML::Node& node, const std::string& relative) const {
    const fs::path p = file_.parent_path() / relative;
    if (!fs::exists(p)) fail(node, "file not found: " + p.string());
    return p.lexically_normal();
  }

  ExpectedAction action(const YAML::Node& node) const {
    only_keys(node, {"task", "side", "gripper_type", "outcome"}, "an expected action");
    return {text(node, "task", false), text(node, "side", false), text(node, "gripper_type", false),
            text(node, "outcome", false)};
  }

 private:
  fs::path file_;
};

bool matches(const ExpectedAction& e, const ExecutedAction& a) {
  return (e.task.empty() || e.task == a.task) && (e.side.empty() || e.side == a.side) &&
         (e.gripper_type.empty() || e.gripper_type == a.gripper_type) &&
         (e.outcome.empty() || e.outcome == a.outcome);
}

std::string describe(const ExecutedAction& a) {
  return fmt::format("{} {} {} → {}", a.task, a.side.empty() ? "-" : a.side,
                     a.gripper_type.empty() ? "-" : a.gripper_type, a.outcome);
}

std::string describe(const ExpectedAction& e) {
  auto or_any = [](const std::string& s) { return s.empty() ? std::string("*") : s; };
  return fmt::format("{} {} {} → {}", or_any(e.task), or_any(e.side), or_any(e.gripper_type),
                     or_any(e.outcome));
}

// The actions the table lists: the task's own (picks, places and idle), not the base motions.
std::vector<const ExecutedAction*> task_actions(const MissionResult& r) {
  std::vector<const ExecutedAction*> out;
  for (const auto& a : r.actions)
    if (a.task != "move") out.push_back(&a);
  return out;
}

}  // namespace

Scenario load_scenario(const fs::path& file) {
  ScenarioReader reader(file);
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::ParserException& e) {
    throw airet::Error(fmt::format("{}:{}: {}", file.string(), e.mark.line + 1, e.msg), "scenario",
                       airet::SourceLocation{file.string(), e.mark.line + 1, e.mark.column + 1});
  } catch (const YAML::BadFile&) {
    throw airet::Error(file.string() + ": cannot read the scenario file", "io",
                       airet::SourceLocation{file.string(), 0, 0});
  }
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
                "framework must be 'airet' or 'baseline', not '" + framework + "'");
  s.mission.mode = *mode;
  s.mission.robot = reader.text(root, "robot");
  s.task = reader.text(root, "task");
  std::istringstream words(s.task);
  std::string verb, object, target;
  words >> verb >> object >> target;
  if ((verb != "pick" && verb != "place" && verb != "move") || object.empty())
    reader.fail(root["task"],
                "task must be 'pick OBJECT', 'place OBJECT TARGET' or 'move LOCATION'");
  s.mission.blackboard["object"] = object;
  if (!target.empty()) s.mission.blackboard["target"] = target;
  s.mission.tree = reader.existing(root["tree"], reader.text(root, "tree"));
  s.mission.world = reader.existing(root["world"], reader.text(root, "world"));
  if (const auto kb = root["knowledge"]) {
    if (!kb.IsSequence()) reader.fail(kb, "'knowledge' must be a list of files or folders");
    for (const auto& entry : kb)
      s.mission.knowledge.push_back(reader.existing(entry, entry.as<std::string>()));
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
      const auto v = side.as<std::string>();
      if (v != "left" && v != "right")
        reader.fail(side, "a side is 'left' or 'right', not '" + v + "'");
      s.mission.baseline_order.push_back(v);
    }
  }
  if (const auto bb = root["blackboard"]) {
    if (!bb.IsMap()) reader.fail(bb, "'blackboard' must be a mapping of keys to values");
    for (const auto& kv : bb)
      s.mission.blackboard[kv.first.as<std::string>()] = kv.second.as<std::string>();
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

ScenarioOutcome run_scenario(const Scenario& scenario, std::size_t trials) {
  ScenarioOutcome o;
  o.scenario = &scenario;
  const Mission mission(scenario.mission);
  o.trials = std::max<std::size_t>(trials, 1);
  for (std::size_t i = 0; i < o.trials; ++i) {
    auto r = mission.run(scenario.seed + i, {}, i == 0);
    if (r.success) ++o.successes;
    if (r.irrecoverable) ++o.irrecoverable;
    if (i == 0) o.first = std::move(r);
  }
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
      actions.push_back({{"task", a->task == "idle" ? "idle" : a->task},
                         {"side", a->side},
                         {"gripper_type", a->gripper_type},
                         {"outcome", a->outcome == "success" ? "success" : "fail"}});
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
      std::string one = a->task == "idle" ? "idle"
                                          : fmt::format("{} {}{}", a->task, a->side,
                                                        a->gripper_type == "VacuumGripper" ? "/vac"
                                                        : a->gripper_type.empty()          ? ""
                                                                                  : "/servo");
      one += a->outcome == "success" ? "✓" : a->outcome == "declined" ? "" : "✗";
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
