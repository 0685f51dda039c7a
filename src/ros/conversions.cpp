#include "conversions.hpp"

#include <limits>
#include <string>

namespace airet::ros {

namespace {

std::string text(const nlohmann::ordered_json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? std::string() : it->get<std::string>();
}

// A number that may be null: (present, value).
std::pair<bool, double> maybe(const nlohmann::ordered_json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return {false, 0.0};
  return {true, it->get<double>()};
}

}  // namespace

std::vector<airet_msgs::CandidateAction> actions_from_json(const nlohmann::ordered_json& doc) {
  std::vector<airet_msgs::CandidateAction> out;
  for (const auto& a : doc.at("actions")) {
    airet_msgs::CandidateAction m;
    m.id = text(a, "id");
    m.action_type = text(a, "action_type");
    m.arm = text(a, "arm");
    m.side = text(a, "side");
    m.gripper = text(a, "gripper");
    m.gripper_type = text(a, "gripper_type");
    m.feasible = a.at("feasible").get<bool>();
    m.decidable = a.at("decidable").get<bool>();
    m.prior = a.at("prior").get<double>();
    // `reason --json` (what a mission's events hold) does not carry it: NaN, "not known", not 0.
    m.reliability = a.value("reliability", std::numeric_limits<double>::quiet_NaN());
    for (const auto& v : a.at("violations")) {
      airet_msgs::Violation mv;
      mv.constraint = text(v, "constraint");
      mv.kind = text(v, "kind");
      mv.subject = text(v, "subject");
      std::tie(mv.has_value, mv.value) = maybe(v, "value");
      std::tie(mv.has_limit, mv.limit) = maybe(v, "limit");
      mv.message = text(v, "message");
      mv.missing = text(v, "missing");
      m.violations.push_back(std::move(mv));
    }
    for (const auto& f : a.at("factors")) {
      airet_msgs::Factor mf;
      mf.node = text(f, "node");
      mf.value = f.at("value").get<double>();
      mf.parent = text(f, "parent");
      m.factors.push_back(std::move(mf));
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<airet_msgs::CandidateAction> actions_from_answer(ReasonAnswer&& answer) {
  std::vector<airet_msgs::CandidateAction> out(answer.actions.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    auto& a = answer.actions[i];
    auto& m = out[i];
    m.id = std::move(a.id);
    m.action_type = std::move(a.action_type);
    m.arm = std::move(a.arm);
    m.side = std::move(a.side);
    m.gripper = std::move(a.gripper);
    m.gripper_type = std::move(a.gripper_type);
    m.feasible = a.feasible;
    m.decidable = a.decidable;
    m.prior = a.prior;
    m.reliability = a.reliability;
    m.violations.resize(a.violations.size());
    for (std::size_t j = 0; j < a.violations.size(); ++j) {
      auto& v = a.violations[j];
      auto& mv = m.violations[j];
      mv.constraint = std::move(v.constraint);
      mv.kind = std::move(v.kind);
      mv.subject = std::move(v.subject);
      mv.has_value = v.has_value;
      mv.value = v.value;
      mv.has_limit = v.has_limit;
      mv.limit = v.limit;
      mv.message = std::move(v.message);
      mv.missing = std::move(v.missing);
    }
    m.factors.resize(a.factors.size());
    for (std::size_t j = 0; j < a.factors.size(); ++j) {
      auto& f = a.factors[j];
      m.factors[j].node = std::move(f.node);
      m.factors[j].value = f.value;
      m.factors[j].parent = std::move(f.parent);
    }
  }
  return out;
}

const airet_msgs::CandidateAction* best_action(
    const std::vector<airet_msgs::CandidateAction>& actions) {
  const airet_msgs::CandidateAction* best = nullptr;
  for (const auto& a : actions)
    if (a.feasible && (best == nullptr || a.prior > best->prior)) best = &a;
  return best;
}

}  // namespace airet::ros
