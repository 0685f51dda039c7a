#include "airet/agent/strategy.hpp"

#include <fmt/format.h>

#include "airet/bt/node.hpp"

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
    : reasoner_(reasoner), options_(options) {}

std::shared_ptr<ActionPriors> AiretStrategy::priors(const TaskRequest& request) {
  reasoner::Query query;
  query.robot = request.robot;
  const auto parsed = reasoner::parse_task(request.task);
  if (!parsed)
    throw bt::RuntimeError("Reason: unknown task '" + request.task + "' (pick, place, move)");
  query.task = *parsed;
  query.object = request.object;
  if (!request.target.empty()) query.target = request.target;
  auto answer = std::make_shared<const reasoner::Answer>(reasoner_.reason(query));
  auto priors = std::make_shared<ActionPriors>(priors_from_answer(*answer));
  priors->answer = std::move(answer);
  return priors;
}

std::unique_ptr<Selector> AiretStrategy::make_selector(inference::Domain domain) const {
  return std::make_unique<AiretSelector>(std::move(domain), options_);
}

FaultResponse AiretStrategy::on_fault(const skills::FaultSignal& signal) {
  if (signal.kind == "failed") {
    reasoner_.report_fault(signal.component);
    return {true, fmt::format("fault report: {} failed → knowledge updated", signal.component)};
  }
  if (signal.kind == "recovered") {
    reasoner_.report_repair(signal.component);
    return {true, fmt::format("fault report: {} recovered → knowledge updated", signal.component)};
  }
  return {false, fmt::format("fault report: {} {} (transient, knowledge unchanged)",
                             signal.component, signal.kind)};
}

void AiretStrategy::on_outcome(const CandidateAction& candidate, bool success) {
  if (!candidate.id.empty()) reasoner_.record_outcome(candidate.id, success);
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
      c.id = request.task + (side == "left" ? "Left" : "Right");
      c.arm = arm.name;
      c.side = arm.side;
      c.gripper = arm.gripper;
      c.gripper_type = arm.gripper_type;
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
                             signal.component, signal.kind)};
}

}  // namespace airet::agent
