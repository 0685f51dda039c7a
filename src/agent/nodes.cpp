#include "airet/agent/nodes.hpp"

#include <fmt/format.h>

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "airet/agent/retry.hpp"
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
    const std::string task_name = required_input(*this, "task");
    const auto task = reasoner::parse_task(task_name);
    if (!task)
      throw bt::RuntimeError("Reason: unknown task '" + task_name + "' (pick, place, move)");
    const std::string object = input_or(*this, "object");
    const std::string target = input_or(*this, "target");
    if (context_.strategy == nullptr) throw bt::RuntimeError("Reason: the agent has no strategy");
    auto priors = context_.strategy->priors({robot, *task, object, target});
    if ((!last_ || changed(*last_, *priors)) && context_.log.listening()) report(*priors);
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
    e.kind = EventKind::reason;
    std::string summary;
    nlohmann::ordered_json actions = nlohmann::ordered_json::array();
    for (const auto& c : priors.candidates) {
      summary += fmt::format("{}{} E={:.4g}{}", summary.empty() ? "" : ", ", c.id, c.prior,
                             c.feasible ? "" : " (infeasible: " + c.why + ")");
      actions.push_back(
          {{"id", c.id}, {"prior", c.prior}, {"feasible", c.feasible}, {"why", c.why}});
    }
    e.message = fmt::format("{} {}{}: {}; idle E={:.3g}", to_string(priors.task), priors.object,
                            priors.target.empty() ? "" : " → " + priors.target,
                            summary.empty() ? "no candidate action" : summary, priors.idle_prior);
    e.data = {{"task", to_string(priors.task)},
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
      : StatefulActionNode(name, config), context_(context) {
    context_.settle_ended_skills.emplace_back(this, [this] { settle(); });
  }
  ~DesiredStateNode() override {
    std::erase_if(context_.settle_ended_skills, [this](const auto& s) { return s.first == this; });
  }
  DesiredStateNode(const DesiredStateNode&) = delete;
  DesiredStateNode& operator=(const DesiredStateNode&) = delete;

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
    failed_attempts_.clear();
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
    std::string action;  // the domain action's name
    detail::ActionBinding binding;
    double started_at = 0;
  };

  skills::RobotBackend& backend() const {
    if (context_.backend == nullptr)
      throw bt::RuntimeError("node [" + fullPath() + "] runs without a robot backend");
    return *context_.backend;
  }

  // A skill of this node that ended since the last tick is reported now (see AgentContext).
  void settle() {
    if (!running_ || context_.backend == nullptr) return;
    const auto status = backend().status(running_->id);
    if (status.state != skills::SkillState::running) finish_skill(status);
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
    const bool listening = context_.log.listening();
    nlohmann::ordered_json observed = nlohmann::ordered_json::object();
    for (const auto& o : domain.observed) {
      const auto seen = backend().observe({o.query, o.subject, o.argument});
      observations[o.predicate] = seen.value;
      if (listening) observed[o.predicate] = seen.value;
    }
    auto E = detail::habits_of(domain, priors.get());
    for (std::size_t i = 0; i < E.size(); ++i)
      if (barred(domain.bindings[i], domain.domain.actions[i].name)) E[i] = barred_prior;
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
    if (binding.task == Task::idle) {
      wait_idle();
      return NodeStatus::RUNNING;
    }
    if (++attempts_ > context_.max_skill_attempts) {
      decline(fmt::format("gave up after {} skill attempts", context_.max_skill_attempts));
      return NodeStatus::FAILURE;
    }
    RunningSkill skill;
    skill.action = domain.domain.actions[*decision.action].name;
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

  // The prior of an action the retry rules stop: as unlikely as an infeasible one, so active
  // inference prefers idle (the desire declines) or another arm.
  static constexpr double barred_prior = 1e-16;

  bool barred(const detail::ActionBinding& b, const std::string& action) const {
    if (b.task != Task::pick && b.task != Task::place) return false;
    const auto rules = context_.strategy->retry_rules();
    const auto failed = failed_attempts_.find(action);
    if (failed != failed_attempts_.end() && failed->second >= rules.transient_attempts) return true;
    for (const auto& bar : context_.barred) {
      if (bar.object_damaged && bar.object == spec_.object) return true;
      if (bar.task == b.task && bar.arm == b.candidate.arm &&
          (bar.object.empty() || bar.object == spec_.object) && bar.target == spec_.target)
        return true;
    }
    return false;
  }

  // The retry rules (retry.hpp) applied to a pick or place that failed.
  void judge_failure(const ExecutedAction& a, const std::string& action) {
    const auto rules = context_.strategy->retry_rules();
    const auto kind = classify_failure(a.cause);
    std::string verdict;
    if (kind == FailureKind::Permanent && rules.bar_permanent) {
      const bool any_object = a.task == Task::pick && a.cause == skills::cause::hand_not_free;
      const bool damaged =
          a.cause == skills::cause::object_tipped || a.cause == skills::cause::object_broken;
      context_.barred.push_back(
          {a.task, a.arm, any_object ? std::string() : a.object, a.target, a.cause, damaged});
      verdict = damaged ? fmt::format(
                              "{} is damaged ({}): no arm tries it again, the robot cannot put "
                              "that right",
                              a.object, a.cause)
                        : fmt::format("{} is not retried: {} cannot change by repeating it", action,
                                      a.cause);
    } else if (kind == FailureKind::Transient) {
      const std::size_t n = ++failed_attempts_[action];
      if (n < rules.transient_attempts) return;
      verdict = fmt::format("{} is not retried: {} failed attempts ({}, transient) reach the bound",
                            action, n, a.cause);
    } else {
      return;
    }
    if (!context_.log.listening()) return;
    Event e;
    e.time = context_.now();
    e.kind = EventKind::decision;
    e.message = verdict;
    e.data = {
        {"desire", spec_.predicate}, {"action", action}, {"cause", a.cause}, {"retried", false}};
    context_.log.add(std::move(e));
  }

  // A hand known emptied lifts the "hand not free" bar on that arm's picks.
  void lift_hand_bars(const std::string& arm) {
    std::erase_if(context_.barred, [&](const BarredAction& bar) {
      return bar.task == Task::pick && bar.arm == arm && bar.cause == skills::cause::hand_not_free;
    });
  }

  static bool same_actions(const inference::Domain& a, const inference::Domain& b) {
    for (std::size_t i = 0; i < a.actions.size(); ++i)
      if (a.actions[i].name != b.actions[i].name) return false;
    return true;
  }

  void finish_skill(const skills::SkillStatus& status) {
    const auto& b = running_->binding;
    ExecutedAction a;
    static_cast<reasoner::ActionDescription&>(a) = b.candidate;
    if (a.id.empty()) a.id = b.request.skill;
    a.task = b.task;
    a.object = spec_.object;
    a.target = spec_.target;
    const bool success = status.state == skills::SkillState::succeeded;
    // A skill the tree halted (cause "cancelled") is logged as not succeeded, as the scenarios
    // judge it, but says nothing about the action's reliability: it is not learned as a failure.
    const bool cancelled = status.state == skills::SkillState::cancelled;
    a.outcome = success ? Outcome::success : Outcome::fail;
    a.cause = std::string(status.cause);
    a.started_at = running_->started_at;
    a.ended_at = context_.now();
    if (success && b.task == Task::pick) context_.held_by[spec_.object] = b.candidate.arm;
    if (success && b.task == Task::place) context_.held_by.erase(spec_.object);
    const bool manipulation = b.task == Task::pick || b.task == Task::place;
    if (context_.strategy != nullptr && !cancelled && manipulation)
      context_.strategy->on_outcome(b.candidate, success);

    const bool listening = context_.log.listening();
    if (listening) {
      Event e;
      e.time = context_.now();
      e.kind = EventKind::skill;
      e.message = fmt::format("{} {}{}{}", a.id, success ? "succeeded" : "failed",
                              a.side.empty() ? "" : " (" + a.side + " arm)",
                              success ? "" : " because " + a.cause);
      e.data = to_json(a);
      context_.log.add(std::move(e));
    }
    if (context_.strategy != nullptr && !cancelled && manipulation) {
      const auto changes = context_.strategy->on_skill_ended(
          {b.task, b.candidate, a.object, a.target, success, a.cause});
      if (!changes.empty() && listening) {
        Event k;
        k.time = context_.now();
        k.kind = EventKind::knowledge;
        std::string text;
        for (const auto& c : changes) text += (text.empty() ? "" : "; ") + c;
        k.message = "knowledge updated: " + text;
        k.data = {{"changes", changes}};
        context_.log.add(std::move(k));
      }
      const bool hand_emptied =
          b.task == Task::place && (success || a.cause == skills::cause::object_dropped ||
                                    a.cause == skills::cause::object_broken);
      if (hand_emptied) lift_hand_bars(a.arm);
      if (!success) judge_failure(a, running_->action);
    }
    context_.log.add_action(std::move(a));
    running_.reset();
    // The next decision is told again, even when it repeats this one: each attempt is a line.
    last_choice_.clear();
  }

  // The desire cannot be reached: the robot stays idle rather than try (thesis case 1-B).
  void decline(const std::string& why) {
    ExecutedAction a;
    a.task = Task::idle;
    a.id = "idle";
    a.object = spec_.object;
    a.target = spec_.target;
    a.outcome = Outcome::declined;
    a.cause = why;
    a.started_at = a.ended_at = context_.now();
    if (context_.log.listening()) {
      Event e;
      e.time = context_.now();
      e.kind = EventKind::decision;
      e.message = fmt::format("{} {}: stays idle, the desired state cannot be reached ({})",
                              spec_.predicate, spec_.object, why);
      e.data = to_json(a);
      context_.log.add(std::move(e));
    }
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
    if (!context_.log.listening()) return;
    Event e;
    e.time = context_.now();
    e.kind = EventKind::decision;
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
  std::map<std::string, std::size_t> failed_attempts_;  // per domain action, this activation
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
    for (const auto& [node, settle] : context_.settle_ended_skills) settle();
    for (const auto& signal : context_.backend->poll_fault_signals()) apply(signal);
    return NodeStatus::SUCCESS;
  }

 private:
  void apply(const skills::FaultSignal& signal) {
    if (!context_.log.listening()) {
      if (context_.strategy != nullptr) (void)context_.strategy->on_fault(signal);
      return;
    }
    Event e;
    e.time = context_.now();
    e.kind = EventKind::fault;
    e.data = {{"component", signal.component},
              {"kind", to_string(signal.kind)},
              {"confidence", signal.confidence},
              {"reported_at", signal.time}};
    if (context_.strategy == nullptr) {
      e.message = fmt::format("fault report: {} {} (no strategy: not taken into account)",
                              signal.component, to_string(signal.kind));
    } else {
      auto response = context_.strategy->on_fault(signal);
      e.message = std::move(response.message);
      if (response.knowledge_changed) e.kind = EventKind::knowledge;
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
