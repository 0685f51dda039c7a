#include "airet/agent/nodes.hpp"

#include <fmt/format.h>

#include <memory>
#include <optional>
#include <stdexcept>

#include "desire_domain.hpp"

namespace airet::agent {
namespace {

using bt::InputPort;
using bt::NodeStatus;
using bt::OutputPort;
using bt::PortsList;

std::string input_or(const bt::TreeNode& node, const std::string& port, std::string fallback = {}) {
  auto value = node.getInput<std::string>(port);
  return value ? value.value() : fallback;
}

// A required port: its absence is a mistake in the tree, reported with the node's path.
std::string required_input(const bt::TreeNode& node, const std::string& port) {
  auto value = node.getInput<std::string>(port);
  if (!value || value.value().empty())
    throw bt::RuntimeError("node [" + node.fullPath() + "] needs the port '" + port + "'");
  return value.value();
}

// ---------------------------------------------------------------------------------------------
// Reason: the reasoning action node of thesis Figure 4-5.
class ReasonNode : public bt::SyncActionNode {
 public:
  ReasonNode(const std::string& name, const bt::NodeConfig& config, AgentContext& context)
      : SyncActionNode(name, config), context_(context) {}

  static PortsList providedPorts() {
    return {InputPort<std::string>("robot_type", "TIAGo++", "robot class (informative)"),
            InputPort<std::string>("robot", "robot individual, e.g. Tiago1"),
            InputPort<std::string>("task", "pick | place | move"),
            InputPort<std::string>("object", "the product (pick, place) or destination (move)"),
            InputPort<std::string>("target", "where the product goes (place)"),
            OutputPort<ActionPriorsPtr>("priors", "E per candidate action, with the explanation")};
  }

 protected:
  NodeStatus tick() override {
    const std::string robot = input_or(*this, "robot", context_.robot);
    const std::string task = required_input(*this, "task");
    const std::string object = input_or(*this, "object");
    const std::string target = input_or(*this, "target");
    if (context_.strategy == nullptr) throw bt::RuntimeError("Reason: the agent has no strategy");
    auto priors = context_.strategy->priors({robot, task, object, target});
    if (!last_ || changed(*last_, *priors)) report(*priors);
    last_ = priors;
    setOutput("priors", ActionPriorsPtr(priors));
    return NodeStatus::SUCCESS;
  }

 private:
  static bool changed(const ActionPriors& a, const ActionPriors& b) {
    if (a.candidates.size() != b.candidates.size() || a.idle_prior != b.idle_prior) return true;
    for (std::size_t i = 0; i < a.candidates.size(); ++i)
      if (a.candidates[i].prior != b.candidates[i].prior ||
          a.candidates[i].id != b.candidates[i].id)
        return true;
    return false;
  }

  void report(const ActionPriors& priors) {
    Event e;
    e.time = context_.now();
    e.kind = "reason";
    std::string summary;
    nlohmann::ordered_json actions = nlohmann::ordered_json::array();
    for (const auto& c : priors.candidates) {
      summary += fmt::format("{}{} E={:.4g}{}", summary.empty() ? "" : ", ", c.id, c.prior,
                             c.feasible ? "" : " (infeasible: " + c.why + ")");
      actions.push_back(
          {{"id", c.id}, {"prior", c.prior}, {"feasible", c.feasible}, {"why", c.why}});
    }
    e.message = fmt::format("{} {}{}: {}; idle E={:.3g}", priors.task, priors.object,
                            priors.target.empty() ? "" : " → " + priors.target,
                            summary.empty() ? "no candidate action" : summary, priors.idle_prior);
    e.data = {{"task", priors.task},
              {"object", priors.object},
              {"target", priors.target},
              {"actions", actions},
              {"idle_prior", priors.idle_prior}};
    if (priors.answer) e.data["answer"] = reasoner::to_json(*priors.answer, false);
    context_.log.add(std::move(e));
  }

  AgentContext& context_;
  std::shared_ptr<ActionPriors> last_;
};

// ---------------------------------------------------------------------------------------------
// DesiredState: an encoded desire reached by adaptive action selection (thesis §4-2-2).
class DesiredStateNode : public bt::StatefulActionNode {
 public:
  DesiredStateNode(const std::string& name, const bt::NodeConfig& config, AgentContext& context)
      : StatefulActionNode(name, config), context_(context) {}

  static PortsList providedPorts() {
    return {InputPort<std::string>("predicate", "isHolding | isPlacedAt | isAt | isReachable"),
            InputPort<std::string>("object", "the product the predicate is about"),
            InputPort<std::string>("target", "the place (isPlacedAt) or location (isAt)"),
            InputPort<bool>("value", true, "the desired value of the predicate"),
            InputPort<std::string>("side", "", "use only the arm on this side (left | right)"),
            InputPort<ActionPriorsPtr>("priors", "E per candidate action (from a Reason node)")};
  }

  NodeStatus onStart() override {
    spec_ = {};
    spec_.predicate = required_input(*this, "predicate");
    spec_.object = input_or(*this, "object");
    spec_.target = input_or(*this, "target");
    auto value = getInput<bool>("value");
    spec_.value = value ? value.value() : true;
    spec_.side = input_or(*this, "side");
    attempts_ = 0;
    selector_.reset();
    return step();
  }

  NodeStatus onRunning() override { return step(); }

  void onHalted() override {
    stop_waiting();
    if (running_) {
      backend().cancel(running_->id);
      finish_skill(backend().status(running_->id));
    }
  }

 private:
  struct RunningSkill {
    skills::SkillId id = 0;
    detail::ActionBinding binding;
    double started_at = 0;
  };

  skills::RobotBackend& backend() const {
    if (context_.backend == nullptr)
      throw bt::RuntimeError("node [" + fullPath() + "] runs without a robot backend");
    return *context_.backend;
  }

  NodeStatus step() {
    if (running_) {
      const auto status = backend().status(running_->id);
      if (status.state == skills::SkillState::running) return NodeStatus::RUNNING;
      finish_skill(status);
    }
    // An idle decision lasts until the next decision: it is re-taken on every tick.
    stop_waiting();
    if (context_.strategy == nullptr)
      throw bt::RuntimeError("node [" + fullPath() + "] runs without a strategy");

    ActionPriorsPtr priors;
    if (auto p = getInput<ActionPriorsPtr>("priors")) priors = p.value();
    auto domain = detail::build_desire_domain(spec_, priors.get(), context_);
    if (!selector_ || domain.domain.actions.size() != selector_->domain().actions.size() ||
        !same_actions(domain.domain, selector_->domain()))
      selector_ = context_.strategy->make_selector(domain.domain);

    inference::Observations observations;
    nlohmann::ordered_json observed = nlohmann::ordered_json::object();
    for (const auto& o : domain.observed) {
      const auto seen = backend().observe({o.query, o.subject, o.argument});
      observations[o.predicate] = seen.value;
      observed[o.predicate] = seen.value;
    }
    const auto E = detail::habits_of(domain, priors.get());
    const auto decision = selector_->decide(domain.goal, observations, E);
    report(domain, decision, observed, E);

    switch (decision.status) {
      case inference::Status::Success:
        return NodeStatus::SUCCESS;
      case inference::Status::Failure:
        decline(decision.reason);
        return NodeStatus::FAILURE;
      case inference::Status::Running:
        break;
    }
    if (!decision.action) {
      decline("no action was selected");
      return NodeStatus::FAILURE;
    }
    const auto& binding = domain.bindings[*decision.action];
    if (binding.task == "idle") {
      wait_idle();
      return NodeStatus::RUNNING;
    }
    if (++attempts_ > context_.max_skill_attempts) {
      decline(fmt::format("gave up after {} skill attempts", context_.max_skill_attempts));
      return NodeStatus::FAILURE;
    }
    RunningSkill skill;
    skill.binding = binding;
    skill.started_at = context_.now();
    skill.id = backend().start(binding.request);
    running_ = std::move(skill);
    const auto status = backend().status(running_->id);
    if (status.state != skills::SkillState::running) {
      finish_skill(status);
      wait_idle();  // a skill refused at once: wait a little before deciding again
    }
    return NodeStatus::RUNNING;
  }

  // Waiting is the backend's job: idling is a skill the robot executes, so the backend knows
  // when the agent wants to decide again (RobotBackend::next_skill_end).
  void wait_idle() {
    stop_waiting();
    waiting_ = backend().start(
        skills::SkillRequest("idle").with("duration", fmt::format("{}", context_.idle_wait_s)));
  }

  void stop_waiting() {
    if (waiting_) backend().cancel(*waiting_);
    waiting_.reset();
  }

  static bool same_actions(const inference::Domain& a, const inference::Domain& b) {
    for (std::size_t i = 0; i < a.actions.size(); ++i)
      if (a.actions[i].name != b.actions[i].name) return false;
    return true;
  }

  void finish_skill(const skills::SkillStatus& status) {
    const auto& b = running_->binding;
    ExecutedAction a;
    a.task = b.task;
    a.action_id = b.candidate.id.empty() ? b.request.skill : b.candidate.id;
    a.arm = b.candidate.arm;
    a.side = b.candidate.side;
    a.gripper = b.candidate.gripper;
    a.gripper_type = b.candidate.gripper_type;
    a.object = spec_.object;
    a.target = spec_.target;
    const bool success = status.state == skills::SkillState::succeeded;
    // A skill the tree halted (cause "cancelled") is logged as not succeeded, as the scenarios
    // judge it, but says nothing about the action's reliability: it is not learned as a failure.
    const bool cancelled = status.state == skills::SkillState::cancelled;
    a.outcome = success ? "success" : "fail";
    a.cause = std::string(status.cause);
    a.started_at = running_->started_at;
    a.ended_at = context_.now();
    if (success && b.task == "pick") context_.held_by[spec_.object] = b.candidate.arm;
    if (success && b.task == "place") context_.held_by.erase(spec_.object);
    if (context_.strategy != nullptr && !cancelled && (b.task == "pick" || b.task == "place"))
      context_.strategy->on_outcome(b.candidate, success);

    Event e;
    e.time = context_.now();
    e.kind = "skill";
    e.message = fmt::format("{} {}{}{}", a.action_id, success ? "succeeded" : "failed",
                            a.side.empty() ? "" : " (" + a.side + " arm)",
                            success ? "" : " because " + a.cause);
    e.data = to_json(a);
    context_.log.add(std::move(e));
    context_.log.add_action(std::move(a));
    running_.reset();
  }

  // The desire cannot be reached: the robot stays idle rather than try (thesis case 1-B).
  void decline(const std::string& why) {
    ExecutedAction a;
    a.task = "idle";
    a.action_id = "idle";
    a.object = spec_.object;
    a.target = spec_.target;
    a.outcome = "declined";
    a.cause = why;
    a.started_at = a.ended_at = context_.now();
    Event e;
    e.time = context_.now();
    e.kind = "decision";
    e.message = fmt::format("{} {}: stays idle, the desired state cannot be reached ({})",
                            spec_.predicate, spec_.object, why);
    e.data = to_json(a);
    context_.log.add(std::move(e));
    context_.log.add_action(std::move(a));
  }

  void report(const detail::DesireDomain& domain, const inference::Decision& decision,
              const nlohmann::ordered_json& observed, const std::vector<double>& E) {
    const std::string chosen = decision.action ? domain.domain.actions[*decision.action].name : "";
    // Only decisions that start something or change the outcome are worth a line of the story;
    // a FAILURE is told by decline().
    if (decision.status == inference::Status::Failure) return;
    if (decision.status == inference::Status::Running && chosen == last_choice_) return;
    last_choice_ = chosen;
    Event e;
    e.time = context_.now();
    e.kind = "decision";
    e.message = fmt::format("{}({}{}) → {} [{}] {}", spec_.predicate, spec_.object,
                            spec_.target.empty() ? "" : ", " + spec_.target,
                            chosen.empty() ? "nothing" : chosen,
                            inference::to_string(decision.status), decision.reason);
    nlohmann::ordered_json actions = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < domain.domain.actions.size(); ++i) {
      nlohmann::ordered_json a = {{"action", domain.domain.actions[i].name}, {"E", E[i]}};
      if (i < decision.q_pi.size()) a["q_pi"] = decision.q_pi[i];
      actions.push_back(a);
    }
    e.data = {{"desire", spec_.predicate},
              {"object", spec_.object},
              {"target", spec_.target},
              {"observation", observed},
              {"status", inference::to_string(decision.status)},
              {"chosen", chosen},
              {"reason", decision.reason},
              {"actions", actions}};
    context_.log.add(std::move(e));
  }

  AgentContext& context_;
  detail::DesireSpec spec_;
  std::unique_ptr<Selector> selector_;
  std::optional<RunningSkill> running_;
  std::optional<skills::SkillId> waiting_;  // the idle skill of the last idle decision
  std::size_t attempts_ = 0;
  std::string last_choice_;
};

// ---------------------------------------------------------------------------------------------
// UpdateKnowledge: fault detection reports → knowledge updates → the next Reason tick.
class UpdateKnowledgeNode : public bt::SyncActionNode {
 public:
  UpdateKnowledgeNode(const std::string& name, const bt::NodeConfig& config, AgentContext& context)
      : SyncActionNode(name, config), context_(context) {}

  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override {
    if (context_.backend == nullptr) return NodeStatus::SUCCESS;
    for (const auto& signal : context_.backend->poll_fault_signals()) apply(signal);
    return NodeStatus::SUCCESS;
  }

 private:
  void apply(const skills::FaultSignal& signal) {
    Event e;
    e.time = context_.now();
    e.kind = "fault";
    e.data = {{"component", signal.component},
              {"kind", signal.kind},
              {"confidence", signal.confidence},
              {"reported_at", signal.time}};
    if (context_.strategy == nullptr) {
      e.message = fmt::format("fault report: {} {} (no strategy: not taken into account)",
                              signal.component, signal.kind);
    } else {
      auto response = context_.strategy->on_fault(signal);
      e.message = std::move(response.message);
      if (response.knowledge_changed) e.kind = "knowledge";
    }
    context_.log.add(std::move(e));
  }

  AgentContext& context_;
};

// ---------------------------------------------------------------------------------------------
// Conditions on the observed predicates.
void register_condition(bt::BehaviorTreeFactory& factory, AgentContext& context,
                        const std::string& id, skills::Predicate predicate, const char* subject,
                        const char* argument) {
  PortsList ports;
  ports.insert(InputPort<std::string>(subject, "what the predicate is about"));
  if (argument != nullptr) ports.insert(InputPort<std::string>(argument, ""));
  factory.registerSimpleCondition(
      id,
      [&context, predicate, subject, argument](bt::TreeNode& node) {
        const std::string s = required_input(node, subject);
        const std::string a = argument != nullptr ? input_or(node, argument) : std::string();
        if (context.backend == nullptr)
          throw bt::RuntimeError("node [" + node.fullPath() + "] runs without a robot backend");
        return context.backend->observe({predicate, s, a}).value ? NodeStatus::SUCCESS
                                                                 : NodeStatus::FAILURE;
      },
      std::move(ports));
}

template <class Node>
void register_with_context(bt::BehaviorTreeFactory& factory, AgentContext& context,
                           const std::string& id, const std::string& description) {
  bt::TreeNodeManifest manifest;
  manifest.registration_ID = id;
  manifest.type = bt::NodeType::ACTION;
  manifest.ports = Node::providedPorts();
  manifest.description = description;
  factory.registerBuilder(std::move(manifest),
                          [&context](const std::string& name, const bt::NodeConfig& config) {
                            return std::make_unique<Node>(name, config, context);
                          });
}

}  // namespace

void register_agent_nodes(bt::BehaviorTreeFactory& factory, AgentContext& context) {
  register_with_context<ReasonNode>(factory, context, "Reason",
                                    "Airet reasoner: priors over plans E for a task");
  register_with_context<DesiredStateNode>(
      factory, context, "DesiredState",
      "Encoded desire reached by active inference with the reasoner's priors");
  register_with_context<UpdateKnowledgeNode>(
      factory, context, "UpdateKnowledge",
      "Fault reports from fault detection → knowledge updates");
  register_condition(factory, context, "IsHolding", skills::Predicate::is_holding, "object", "arm");
  register_condition(factory, context, "IsReachable", skills::Predicate::is_reachable, "object",
                     "arm");
  register_condition(factory, context, "IsAt", skills::Predicate::is_at, "location", nullptr);
  register_condition(factory, context, "IsPlacedAt", skills::Predicate::is_placed_at, "object",
                     "target");
}

}  // namespace airet::agent
