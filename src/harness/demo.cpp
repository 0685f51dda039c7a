#include "airet/harness/demo.hpp"

#include <algorithm>
#include <chrono>

#include <fmt/format.h>

namespace airet::harness {
namespace {

constexpr std::uint64_t kDemoSeed = 7;

void narrate(std::ostream& out, const Event& e) {
  if (e.kind == EventKind::mission) {
    out << fmt::format("[{:6.1f} s] ■ {}\n", e.time, e.message);
  } else if (e.kind == EventKind::reason) {
    out << fmt::format("[{:6.1f} s] reasoner: {}\n", e.time, e.message);
  } else if (e.kind == EventKind::decision) {
    out << fmt::format("[{:6.1f} s]   decide: {}\n", e.time, e.message);
  } else if (e.kind == EventKind::skill) {
    out << fmt::format("[{:6.1f} s]   {} {}\n", e.time,
                       e.data.value("outcome", "") == "success" ? "✔" : "✘", e.message);
  } else if (e.kind == EventKind::fault || e.kind == EventKind::knowledge) {
    out << fmt::format("[{:6.1f} s] ⚠ {}\n", e.time, e.message);
  }
}

}  // namespace

MissionConfig demo_mission(const std::filesystem::path& root) {
  MissionConfig c;
  c.tree = root / "trees/stock-shelves.xml";
  c.world = root / "worlds/airlab/world-demo.yaml";
  c.knowledge = {root / "ontology/airet.ttl", root / "ontology/airet-constraints.ttl",
                 root / "worlds/airlab"};
  c.robot = "Tiago1";
  c.mode = Mode::Airet;
  c.time_budget_s = 900;
  return c;
}

DemoResult run_demo(const std::filesystem::path& root, std::ostream* progress) {
  const auto started = std::chrono::steady_clock::now();
  const Mission mission(demo_mission(root));
  if (progress != nullptr) {
    *progress
        << "Airet demo: Tiago1 stocks the AIR-lab shelves from the table.\n"
           "Knowledge: ontology/*.ttl + worlds/airlab/*.ttl; world: worlds/airlab/world-demo.yaml;"
           " tree: trees/stock-shelves.xml\n\n";
  }
  auto on_event = [progress](const Event& e) {
    if (progress != nullptr) narrate(*progress, e);
  };
  DemoResult result;
  result.mission = mission.run(kDemoSeed, on_event, true);
  result.completed = result.mission.status != "TIMEOUT";
  for (const auto& a : result.mission.actions) {
    if (a.task == Task::place && a.outcome == Outcome::success) result.stocked.push_back(a.object);
    if (a.task == Task::idle && a.outcome == Outcome::declined &&
        std::find(result.declined.begin(), result.declined.end(), a.object) ==
            result.declined.end())
      result.declined.push_back(a.object);
  }
  // Fault reports that changed the plan; the hand and slot bookkeeping after each pick and place
  // (events with "changes") is counted apart.
  std::size_t bookkeeping = 0;
  for (const auto& e : result.mission.events) {
    if (e.kind != EventKind::knowledge) continue;
    if (e.data.contains("changes"))
      ++bookkeeping;
    else
      result.adapted.push_back(e.message);
  }
  result.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();

  if (progress != nullptr) {
    auto list = [](const std::vector<std::string>& v) {
      std::string s;
      for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
      return s.empty() ? std::string("none") : s;
    };
    std::size_t picks = 0, failed = 0;
    for (const auto& a : result.mission.actions) {
      if (a.task == Task::pick) ++picks;
      if (a.outcome == Outcome::fail) ++failed;
    }
    *progress << fmt::format(
        "\nSummary: stocked {} of 5 products ({}); declined safely: {}; knowledge updates: {} "
        "(and {} of hands and slots); {} picks, {} failed skills; {} damaged; {:.0f} s simulated "
        "in {:.0f} ms.\n",
        result.stocked.size(), list(result.stocked), list(result.declined),
        result.adapted.empty() ? std::string("none") : list(result.adapted), bookkeeping, picks,
        failed,
        result.mission.irrecoverable ? list(result.mission.damaged) : std::string("nothing"),
        result.mission.sim_time, result.wall_ms);
  }
  return result;
}

nlohmann::ordered_json demo_json(const DemoResult& r) {
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const auto& e : r.mission.events) events.push_back(agent::to_json(e));
  return {{"completed", r.completed}, {"stocked", r.stocked},          {"declined", r.declined},
          {"adapted", r.adapted},     {"mission", to_json(r.mission)}, {"events", events}};
}

}  // namespace airet::harness
