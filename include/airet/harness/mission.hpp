#pragma once
// Missions in the retail simulator: the agent (airet/agent/agent.hpp) drives one simulated robot
// until the tree finishes or the simulated time budget runs out, and the outcome is judged
// against the simulator's truth (a product tipped or broken is irrecoverable). Airet mode reasons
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
#include "airet/agent/robot.hpp"
#include "airet/agent/strategy.hpp"
#include "airet/bt/types.hpp"
#include "airet/sim/world.hpp"

namespace airet::harness {

using agent::Event;
using agent::ExecutedAction;
using agent::Mode;
using agent::parse_mode;
using agent::to_string;

struct MissionConfig {
  std::filesystem::path tree;                    // BehaviorTree.CPP v4 XML
  std::filesystem::path world;                   // simulator truth (YAML)
  std::vector<std::filesystem::path> knowledge;  // ontology + store (Airet mode)
  std::optional<std::filesystem::path> journal;  // persist knowledge updates here (Airet mode)
  std::vector<std::filesystem::path> replay;     // journals replayed (read only) after loading
  std::string robot = "Tiago1";
  Mode mode = Mode::Airet;
  double time_budget_s = 300;  // simulated seconds
  std::size_t max_ticks = 100000;
  std::map<std::string, std::string> blackboard;  // initial root blackboard (robot is added)
  std::vector<std::string> baseline_order = {"right", "left"};
  // The robot as the baseline knows it (it has no knowledge base); empty: the arms the world
  // file declares for the robot.
  std::optional<agent::RobotConfiguration> baseline_robot;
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
  virtual agent::AgentContext& context() = 0;
  // Halts the tree if it still runs and reports the outcome.
  virtual MissionResult finish(bt::NodeStatus last_status) = 0;
};

// Loads and checks everything once (world, tree, knowledge); each trial then starts from the
// same state.
class Mission {
 public:
  explicit Mission(MissionConfig config);  // throws with "FILE:LINE: what" on bad input
  // A world and knowledge made in memory (generated missions): `config.world` and
  // `config.knowledge` are then only names for the story; each trial starts from `knowledge`
  // (Airet mode) and from `world`.
  Mission(MissionConfig config, sim::World world,
          std::shared_ptr<const knowledge::Snapshot> knowledge);

  // One trial to the end. `on_event` sees every event as it happens (progress, trace);
  // `keep_events` keeps them in the result as well.
  MissionResult run(std::uint64_t seed, const std::function<void(const Event&)>& on_event = {},
                    bool keep_events = true) const;
  std::unique_ptr<Trial> start(std::uint64_t seed,
                               const std::function<void(const Event&)>& on_event = {},
                               bool keep_events = true) const;

  const MissionConfig& config() const { return config_; }

 private:
  void check_robot_and_tree();

  MissionConfig config_;
  sim::World world_;
  agent::RobotConfiguration declared_robot_;  // from the world file, for the baseline
  // Airet mode without a journal: the knowledge as loaded once; each trial starts from it.
  std::shared_ptr<const knowledge::Snapshot> knowledge_;
};

// The robot's arms as a world file declares them (the configuration, not the simulated state).
agent::RobotConfiguration declared_configuration(const sim::World& world, std::string_view robot);

}  // namespace airet::harness
