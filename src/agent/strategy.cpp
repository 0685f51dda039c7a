#include "airet/agent/strategy.hpp"

#include <fmt/format.h>

#include "airet/bt/node.hpp"
#include "airet/error.hpp"
#include "airet/skills/skill.hpp"

namespace airet::agent {

const char* to_string(Mode mode) {
  return mode == Mode::Airet ? "airet" : "baseline";
}

std::optional<Mode> parse_mode(std::string_view text) {
  if (text == "airet") return Mode::Airet;
  if (text == "baseline") return Mode::Baseline;
  return std::nullopt;
}

// ---- Airet ------------------------------------------------------------------------------------

AiretStrategy::AiretStrategy(reasoner::Reasoner& reasoner, inference::SelectorOptions options)
    : reasoner_(reasoner), options_(options), hands_(reasoner.knowledge()) {}

std::shared_ptr<ActionPriors> AiretStrategy::priors(const TaskRequest& request) {
  reasoner::Query query;
  query.robot = request.robot;
  query.task = request.task;
  query.object = request.object;
  if (!request.target.empty()) query.target = request.target;
  auto answer = std::make_shared<const reasoner::Answer>(reasoner_.reason(query));
  auto priors = std::make_shared<ActionPriors>(priors_from_answer(*answer));
  priors->answer = std::move(answer);
  if (query.task == reasoner::Task::pick && query.target) check_the_place_after(*priors, query);
  return priors;
}

// The whole chain before a pick meant for a place: a pick whose arm then cannot place the product
// on the target (the place is known impossible) is infeasible too, so the robot declines before
// it touches anything. What the hand holds is left out: at pick time it holds nothing yet.
void AiretStrategy::check_the_place_after(ActionPriors& priors, const reasoner::Query& pick) {
  reasoner::Query place = pick;
  place.task = reasoner::Task::place;
  const reasoner::Answer answer = reasoner_.reason(place);
  for (auto& c : priors.candidates) {
    if (!c.feasible) continue;
    std::string why = "no place action of this arm";
    bool possible = false;
    for (const auto& a : answer.actions) {
      if (a.arm != c.arm) continue;
      possible = a.decidable;
      why = a.decidable ? "" : "the place cannot be decided";
      for (const auto& v : a.violations) {
        if (v.kind == "HandConstraint") continue;
        possible = false;
        why = v.message;
        break;
      }
      break;
    }
    if (possible) continue;
    c.feasible = false;
    c.prior = reasoner_.options().infeasible_prior;
    c.why = fmt::format("the place that follows is impossible: {}", why);
  }
}

std::unique_ptr<Selector> AiretStrategy::make_selector(inference::Domain domain) const {
  return std::make_unique<AiretSelector>(std::move(domain), options_);
}

FaultResponse AiretStrategy::on_fault(const skills::FaultSignal& signal) {
  if (signal.kind == FaultKind::failed) {
    reasoner_.report_fault(signal.component);
    return {true, fmt::format("fault report: {} failed → knowledge updated", signal.component)};
  }
  if (signal.kind == FaultKind::recovered) {
    reasoner_.report_repair(signal.component);
    return {true, fmt::format("fault report: {} recovered → knowledge updated", signal.component)};
  }
  return {false, fmt::format("fault report: {} {} (transient, knowledge unchanged)",
                             signal.component, to_string(signal.kind))};
}

void AiretStrategy::on_outcome(const CandidateAction& candidate, bool success) {
  if (!candidate.id.empty()) reasoner_.record_outcome(candidate.id, success);
}

std::vector<std::string> AiretStrategy::on_skill_ended(const SkillEnded& e) {
  namespace cause = skills::cause;
  const std::string& arm = e.candidate.arm;
  if (arm.empty()) return {};
  try {
    if (e.task == Task::pick) {
      if (e.success) return hands_.picked(arm, e.object);
      if (e.cause == cause::hand_not_free) return hands_.hand_not_free(arm);
      // Any other failed pick leaves the product where it stood (tipped or not) and the hand as
      // it was.
      return {};
    }
    if (e.task == Task::place) {
      if (e.success) return hands_.placed(arm, e.object, e.target);
      if (e.cause == cause::object_dropped || e.cause == cause::object_broken)
        return hands_.dropped_while_placing(arm, e.object, e.target);
      if (e.cause == cause::not_holding) return hands_.hand_empty(arm);
    }
  } catch (const airet::Error& error) {
    // A name the knowledge does not describe: nothing is written, and the story says why.
    return {fmt::format("knowledge not updated: {}", error.what())};
  }
  return {};
}

// ---- Baseline ---------------------------------------------------------------------------------

BaselineStrategy::BaselineStrategy(RobotConfiguration robot, std::vector<std::string> side_order,
                                   inference::SelectorOptions options)
    : robot_(std::move(robot)), side_order_(std::move(side_order)), options_(options) {}

std::shared_ptr<ActionPriors> BaselineStrategy::priors(const TaskRequest& request) {
  auto priors = std::make_shared<ActionPriors>();
  priors->robot = request.robot;
  priors->task = request.task;
  priors->object = request.object;
  priors->target = request.target;
  for (const auto& side : side_order_) {
    for (const auto& arm : robot_.arms) {
      if (arm.side != side) continue;
      CandidateAction c;
      static_cast<reasoner::ArmDescription&>(c) = arm;
      c.id = std::string(to_string(request.task)) + (side == "left" ? "Left" : "Right");
      priors->candidates.push_back(c);
    }
  }
  return priors;
}

std::unique_ptr<Selector> BaselineStrategy::make_selector(inference::Domain domain) const {
  return std::make_unique<BaselineSelector>(std::move(domain), options_);
}

FaultResponse BaselineStrategy::on_fault(const skills::FaultSignal& signal) {
  return {false, fmt::format("fault report: {} {} (no reasoner: not taken into account)",
                             signal.component, to_string(signal.kind))};
}

}  // namespace airet::agent
