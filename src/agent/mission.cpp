#include "airet/agent/mission.hpp"

#include <algorithm>
#include <memory>

#include <fmt/format.h>

#include "airet/agent/nodes.hpp"
#include "airet/bt/factory.hpp"
#include "airet/sim/simulator.hpp"

namespace airet::agent {
namespace {

std::string gripper_class(sim::GripperType type) {
  return type == sim::GripperType::vacuum ? "VacuumGripper" : "ServoElectricGripper";
}

std::vector<ArmDescription> arms_of(const sim::Robot& robot) {
  std::vector<ArmDescription> arms;
  for (const auto& a : robot.arms)
    arms.push_back({a.name, a.side, a.gripper.name, gripper_class(a.gripper.type)});
  return arms;
}

// Between ticks nothing happens faster than this: the perception-action loop's period.
constexpr double tick_period_s = 0.5;

}  // namespace

nlohmann::ordered_json to_json(const MissionResult& r) {
  nlohmann::ordered_json actions = nlohmann::ordered_json::array();
  for (const auto& a : r.actions) actions.push_back(to_json(a));
  return {{"status", r.status},   {"success", r.success},   {"irrecoverable", r.irrecoverable},
          {"damaged", r.damaged}, {"sim_time", r.sim_time}, {"ticks", r.ticks},
          {"seed", r.seed},       {"actions", actions}};
}

Mission::Mission(MissionConfig config) : config_(std::move(config)) {
  world_ = sim::load_world(config_.world);
  if (world_.robot_index(config_.robot) == sim::no_index)
    throw std::invalid_argument(
        fmt::format("{}: no robot '{}' in this world", config_.world.string(), config_.robot));
  // Load the tree once so that a broken file is reported before any trial starts.
  AgentContext probe;
  bt::BehaviorTreeFactory factory;
  register_agent_nodes(factory, probe);
  factory.registerBehaviorTreeFromFile(config_.tree);
  if (config_.mode == Mode::Airet) {
    if (config_.knowledge.empty())
      throw std::invalid_argument("Airet mode needs knowledge (--kb): the ontology and the store");
    auto kb = knowledge::KnowledgeBase::load(config_.knowledge);
    (void)kb.require(config_.robot);  // throws naming the closest robots
    if (!config_.journal) knowledge_ = std::make_shared<knowledge::Snapshot>(kb.snapshot());
  }
}

namespace {

class SimulatedTrial final : public Trial {
 public:
  SimulatedTrial(const MissionConfig& config, const sim::World& world, std::uint64_t seed,
                 const std::function<void(const Event&)>& on_event, bool keep_events,
                 const knowledge::Snapshot* loaded)
      : config_(config), seed_(seed), sim_(world, config.robot, seed) {
    context_.mode = config.mode;
    context_.robot = config.robot;
    context_.baseline_order = config.baseline_order;
    context_.selector = config.selector;
    context_.log.on_event = on_event;
    context_.log.set_keep_events(keep_events);
    if (config.mode == Mode::Airet) {
      knowledge::LoadOptions options;
      options.journal = config.journal;
      kb_ = std::make_unique<knowledge::KnowledgeBase>(
          loaded ? knowledge::KnowledgeBase::from_snapshot(*loaded)
                 : knowledge::KnowledgeBase::load(config.knowledge, options));
      reasoner_ = std::make_unique<reasoner::Reasoner>(*kb_, config.reasoner);
      context_.knowledge = kb_.get();
      context_.reasoner = reasoner_.get();
    }
    context_.skills = &sim_;
    context_.perception = &sim_;
    context_.faults = &sim_;
    context_.clock = [this] { return sim_.now(); };
    context_.arms = arms_of(sim_.robot());

    register_agent_nodes(factory_, context_);
    factory_.registerBehaviorTreeFromFile(config.tree);
    auto blackboard = bt::Blackboard::create();
    blackboard->set("robot", config.robot);
    for (const auto& [key, value] : config.blackboard) blackboard->set(key, value);
    tree_ = factory_.createTree("", blackboard);
    context_.log.add(
        {0.0,
         "mission",
         fmt::format("{} mode, robot {}, seed {}", to_string(config.mode), config.robot, seed),
         {{"mode", to_string(config.mode)}, {"robot", config.robot}, {"seed", seed}}});
  }

  bt::NodeStatus tick() override {
    context_.next_event_time.reset();
    ++ticks_;
    return tree_.tickExactlyOnce();
  }

  bool advance() override {
    if (sim_.now() >= config_.time_budget_s || ticks_ >= config_.max_ticks) return false;
    double next = context_.next_event_time.value_or(sim_.now() + tick_period_s);
    next = std::clamp(next, sim_.now() + 1e-3, config_.time_budget_s);
    sim_.advance_to(next);
    return true;
  }

  AgentContext& context() override { return context_; }

  MissionResult finish(bt::NodeStatus status) override {
    if (status == bt::NodeStatus::RUNNING) tree_.haltTree();
    MissionResult result;
    result.seed = seed_;
    result.ticks = ticks_;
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
    context_.log.add(
        {sim_.now(),
         "mission",
         fmt::format("{} after {:.1f} s simulated, {} ticks{}", result.status, result.sim_time,
                     result.ticks,
                     result.irrecoverable ? ", irrecoverable: " + result.damaged.front() : ""),
         {{"status", result.status}, {"irrecoverable", result.irrecoverable}}});
    result.actions = context_.log.actions();
    result.events = context_.log.events();
    return result;
  }

 private:
  const MissionConfig& config_;
  std::uint64_t seed_;
  AgentContext context_;
  std::unique_ptr<knowledge::KnowledgeBase> kb_;
  std::unique_ptr<reasoner::Reasoner> reasoner_;
  sim::Simulator sim_;
  bt::BehaviorTreeFactory factory_;
  bt::Tree tree_;
  std::size_t ticks_ = 0;
};

}  // namespace

std::unique_ptr<Trial> Mission::start(std::uint64_t seed,
                                      const std::function<void(const Event&)>& on_event,
                                      bool keep_events) const {
  return std::make_unique<SimulatedTrial>(config_, world_, seed, on_event, keep_events,
                                          knowledge_.get());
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

}  // namespace airet::agent
