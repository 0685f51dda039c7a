#include "conversions.hpp"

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
    m.reliability = a.value("reliability", 0.0);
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

const airet_msgs::CandidateAction* best_action(
    const std::vector<airet_msgs::CandidateAction>& actions) {
  const airet_msgs::CandidateAction* best = nullptr;
  for (const auto& a : actions)
    if (a.feasible && (best == nullptr || a.prior > best->prior)) best = &a;
  return best;
}

}  // namespace airet::ros
