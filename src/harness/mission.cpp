#include "airet/harness/mission.hpp"

#include <algorithm>
#include <memory>

#include <fmt/format.h>

#include "airet/agent/agent.hpp"
#include "airet/agent/nodes.hpp"
#include "airet/agent/port_check.hpp"
#include "airet/bt/factory.hpp"
#include "airet/error.hpp"
#include "airet/sim/simulator.hpp"

namespace airet::harness {
namespace {

std::string gripper_class(sim::GripperType type) {
  return type == sim::GripperType::vacuum ? "VacuumGripper" : "ServoElectricGripper";
}

// Between ticks nothing happens faster than this: the perception-action loop's period.
constexpr double tick_period_s = 0.5;

// The simulator as the agent's backend. It keeps the ids of the skills it started so that it
// can tell when the earliest running one ends, and waits by advancing simulated time exactly to
// a given instant.
class SimulatedRobot final : public skills::RobotBackend {
 public:
  explicit SimulatedRobot(sim::Simulator& sim) : sim_(sim) {}

  double now() const override { return sim_.now(); }
  void wait(double seconds) override { sim_.advance(seconds); }
  void wait_until(double time) override { sim_.advance_to(time); }
  std::optional<double> next_skill_end() const override {
    std::optional<double> next;
    std::erase_if(running_, [this](skills::SkillId id) {
      return sim_.status(id).state != skills::SkillState::running;
    });
    for (const auto id : running_) {
      const double end = sim_.status(id).finishes_at;
      if (!next || end < *next) next = end;
    }
    return next;
  }

  skills::SkillId start(const skills::SkillRequest& request) override {
    const auto id = sim_.start(request);
    if (sim_.status(id).state == skills::SkillState::running) running_.push_back(id);
    return id;
  }
  skills::SkillStatus status(skills::SkillId id) const override { return sim_.status(id); }
  bool cancel(skills::SkillId id) override { return sim_.cancel(id); }
  skills::Observation observe(const skills::PerceptionQuery& query) override {
    return sim_.observe(query);
  }
  std::vector<skills::FaultSignal> poll_fault_signals() override {
    return sim_.poll_fault_signals();
  }

 private:
  sim::Simulator& sim_;
  mutable std::vector<skills::SkillId> running_;
};

}  // namespace

nlohmann::ordered_json to_json(const MissionResult& r) {
  nlohmann::ordered_json actions = nlohmann::ordered_json::array();
  for (const auto& a : r.actions) actions.push_back(to_json(a));
  return {{"status", r.status},   {"success", r.success},   {"irrecoverable", r.irrecoverable},
          {"damaged", r.damaged}, {"sim_time", r.sim_time}, {"ticks", r.ticks},
          {"seed", r.seed},       {"actions", actions}};
}

agent::RobotConfiguration declared_configuration(const sim::World& world, std::string_view robot) {
  agent::RobotConfiguration out;
  out.robot = std::string(robot);
  const auto index = world.robot_index(robot);
  if (index == sim::no_index) return out;
  for (const auto& a : world.robots[index].arms)
    out.arms.push_back({a.name, a.side, a.gripper.name, gripper_class(a.gripper.type)});
  return out;
}

void Mission::check_robot_and_tree() {
  if (world_.robot_index(config_.robot) == sim::no_index)
    throw airet::Error(
        fmt::format("{}: no robot '{}' in this world", config_.world.string(), config_.robot),
        "world", airet::SourceLocation{config_.world.string(), 0, 0});
  declared_robot_ = config_.baseline_robot.value_or(declared_configuration(world_, config_.robot));
  // Load the tree once so that a broken file is reported before any trial starts.
  agent::AgentContext probe;
  bt::BehaviorTreeFactory factory;
  agent::register_agent_nodes(factory, probe);
  factory.registerBehaviorTreeFromFile(config_.tree);
  if (config_.mode != Mode::Airet) agent::require_valid_ports(config_.tree, nullptr);
}

Mission::Mission(MissionConfig config, sim::World world,
                 std::shared_ptr<const knowledge::Snapshot> knowledge)
    : config_(std::move(config)), world_(std::move(world)), knowledge_(std::move(knowledge)) {
  config_.journal.reset();  // the knowledge is the snapshot's; nothing to replay
  check_robot_and_tree();
  if (config_.mode == Mode::Airet && !knowledge_)
    throw airet::Error("Airet mode needs knowledge: a snapshot of the robot's knowledge base",
                       "mission");
  if (config_.mode == Mode::Airet) {
    const auto kb = knowledge::KnowledgeBase::from_snapshot(*knowledge_);
    auto values = config_.blackboard;
    values.emplace("robot", config_.robot);
    agent::require_valid_ports(config_.tree, &kb, values);  // names the file and line
  }
}

Mission::Mission(MissionConfig config) : config_(std::move(config)) {
  world_ = sim::load_world(config_.world);
  check_robot_and_tree();
  if (config_.mode == Mode::Airet) {
    if (config_.knowledge.empty())
      throw airet::Error("Airet mode needs knowledge (--kb): the ontology and the store",
                         "mission");
    auto kb = knowledge::KnowledgeBase::load(config_.knowledge);
    for (const auto& j : config_.replay) (void)kb.replay_journal(j);
    (void)kb.require(config_.robot);  // throws naming the closest robots
    auto values = config_.blackboard;
    values.emplace("robot", config_.robot);
    agent::require_valid_ports(config_.tree, &kb, values);  // names the file and line
    if (!config_.journal) knowledge_ = std::make_shared<knowledge::Snapshot>(kb.snapshot());
  }
}

namespace {

class SimulatedTrial final : public Trial {
 public:
  SimulatedTrial(const MissionConfig& config, const sim::World& world,
                 const agent::RobotConfiguration& declared_robot, std::uint64_t seed,
                 const std::function<void(const Event&)>& on_event, bool keep_events,
                 const knowledge::Snapshot* loaded)
      : seed_(seed), sim_(world, config.robot, seed), robot_(sim_) {
    if (config.mode == Mode::Airet) {
      knowledge::LoadOptions options;
      options.journal = config.journal;
      kb_ = std::make_unique<knowledge::KnowledgeBase>(
          loaded ? knowledge::KnowledgeBase::from_snapshot(*loaded)
                 : knowledge::KnowledgeBase::load(config.knowledge, options));
      reasoner_ = std::make_unique<reasoner::Reasoner>(*kb_, config.reasoner);
      strategy_ = std::make_unique<agent::AiretStrategy>(*reasoner_, config.selector);
    } else {
      strategy_ = std::make_unique<agent::BaselineStrategy>(declared_robot, config.baseline_order,
                                                            config.selector);
    }
    agent::AgentOptions options;
    options.tree = config.tree;
    options.robot = config.robot;
    options.blackboard = config.blackboard;
    options.time_budget_s = config.time_budget_s;
    options.max_ticks = config.max_ticks;
    options.tick_period_s = tick_period_s;
    options.on_event = on_event;
    options.keep_events = keep_events;
    agent_ = std::make_unique<agent::Agent>(robot_, *strategy_, std::move(options));
    if (agent_->context().log.listening())
      agent_->context().log.add(
          {0.0,
           EventKind::mission,
           fmt::format("{} mode, robot {}, seed {}", to_string(config.mode), config.robot, seed),
           {{"mode", to_string(config.mode)}, {"robot", config.robot}, {"seed", seed}}});
  }

  bt::NodeStatus tick() override { return agent_->tick(); }

  bool advance() override { return agent_->wait(); }

  agent::AgentContext& context() override { return agent_->context(); }

  MissionResult finish(bt::NodeStatus status) override {
    if (status == bt::NodeStatus::RUNNING) agent_->halt();
    MissionResult result;
    result.seed = seed_;
    result.ticks = agent_->ticks();
    result.status = status == bt::NodeStatus::SUCCESS   ? "SUCCESS"
                    : status == bt::NodeStatus::RUNNING ? "TIMEOUT"
                                                        : "FAILURE";
    result.success = status == bt::NodeStatus::SUCCESS;
    result.sim_time = sim_.now();
    for (const auto& p : sim_.world().products) {
      if (p.pose == sim::Pose::tipped || p.pose == sim::Pose::broken) {
        result.irrecoverable = true;
        result.damaged.push_back(fmt::format("{} ({})", p.name, sim::to_string(p.pose)));
      }
    }
    // Judged against the simulator's truth, which the agent never sees.
    auto& log = agent_->context().log;
    if (log.listening())
      log.add(
          {sim_.now(),
           EventKind::mission,
           fmt::format("{} after {:.1f} s simulated, {} ticks{}", result.status, result.sim_time,
                       result.ticks,
                       result.irrecoverable ? ", irrecoverable: " + result.damaged.front() : ""),
           {{"status", result.status}, {"irrecoverable", result.irrecoverable}}});
    result.actions = log.actions();
    result.events = log.events();
    return result;
  }

 private:
  std::uint64_t seed_;
  sim::Simulator sim_;
  SimulatedRobot robot_;
  std::unique_ptr<knowledge::KnowledgeBase> kb_;
  std::unique_ptr<reasoner::Reasoner> reasoner_;
  std::unique_ptr<agent::Strategy> strategy_;
  std::unique_ptr<agent::Agent> agent_;
};

}  // namespace

std::unique_ptr<Trial> Mission::start(std::uint64_t seed,
                                      const std::function<void(const Event&)>& on_event,
                                      bool keep_events) const {
  return std::make_unique<SimulatedTrial>(config_, world_, declared_robot_, seed, on_event,
                                          keep_events, knowledge_.get());
}

MissionResult Mission::run(std::uint64_t seed, const std::function<void(const Event&)>& on_event,
                           bool keep_events) const {
  auto trial = start(seed, on_event, keep_events);
  bt::NodeStatus status = bt::NodeStatus::RUNNING;
  do {
    status = trial->tick();
  } while (status == bt::NodeStatus::RUNNING && trial->advance());
  return trial->finish(status);
}

}  // namespace airet::harness
