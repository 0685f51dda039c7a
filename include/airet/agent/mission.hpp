#pragma once
// The mission runner: a behaviour tree with the Airet nodes drives one robot in the retail
// simulator until the tree finishes or the simulated time budget runs out. Airet mode reasons
// with the knowledge base; baseline mode is Pezzato et al.'s framework (no reasoner, habits
// instead of E, fixed action order) for honest comparisons.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/agent/context.hpp"
#include "airet/bt/types.hpp"
#include "airet/sim/world.hpp"

namespace airet::agent {

struct MissionConfig {
  std::filesystem::path tree;                    // BehaviorTree.CPP v4 XML
  std::filesystem::path world;                   // simulator truth (YAML)
  std::vector<std::filesystem::path> knowledge;  // ontology + store (Airet mode)
  std::optional<std::filesystem::path> journal;  // persist knowledge updates here (Airet mode)
  std::string robot = "Tiago1";
  Mode mode = Mode::Airet;
  double time_budget_s = 300;  // simulated seconds
  std::size_t max_ticks = 100000;
  std::map<std::string, std::string> blackboard;  // initial root blackboard (robot is added)
  std::vector<std::string> baseline_order = {"right", "left"};
  inference::SelectorOptions selector;
  reasoner::Options reasoner;
};

struct MissionResult {
  std::string status;  // "SUCCESS" | "FAILURE" | "TIMEOUT"
  bool success = false;
  bool irrecoverable = false;        // a product ended tipped over or broken
  std::vector<std::string> damaged;  // those products, "CerealBox1 (tipped)"
  double sim_time = 0;
  std::size_t ticks = 0;
  std::uint64_t seed = 0;
  std::vector<ExecutedAction> actions;
  std::vector<Event> events;  // empty when events were not kept
};
nlohmann::ordered_json to_json(const MissionResult& result);

// One trial in progress: a fresh knowledge base, reasoner, simulator and tree. run() drives it
// to the end; benchmarks and tests may step it themselves.
class Trial {
 public:
  virtual ~Trial() = default;
  virtual bt::NodeStatus tick() = 0;  // one tick of the root
  // Advances simulated time to the next thing that can happen (a skill ending, the next
  // perception period); false once the time budget is spent.
  virtual bool advance() = 0;
  virtual AgentContext& context() = 0;
  // Halts the tree if it still runs and reports the outcome.
  virtual MissionResult finish(bt::NodeStatus last_status) = 0;
};

// Loads and checks everything once (world, tree, knowledge); each trial then starts from the
// same state.
class Mission {
 public:
  explicit Mission(MissionConfig config);  // throws with "FILE:LINE: what" on bad input

  // One trial to the end. `on_event` sees every event as it happens (progress, trace);
  // `keep_events` keeps them in the result as well.
  MissionResult run(std::uint64_t seed, const std::function<void(const Event&)>& on_event = {},
                    bool keep_events = true) const;
  std::unique_ptr<Trial> start(std::uint64_t seed,
                               const std::function<void(const Event&)>& on_event = {},
                               bool keep_events = true) const;

  const MissionConfig& config() const { return config_; }

 private:
  MissionConfig config_;
  sim::World world_;
  // Airet mode without a journal: the knowledge as loaded once; each trial starts from it.
  std::shared_ptr<const knowledge::Snapshot> knowledge_;
};

}  // namespace airet::agent
