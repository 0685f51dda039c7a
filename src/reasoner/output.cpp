#include <cmath>

#include <fmt/format.h>

#include "airet/reasoner/reasoner.hpp"

namespace airet::reasoner {

namespace {

nlohmann::ordered_json name_or_null(const std::string& s) {
  return s.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s);
}

nlohmann::ordered_json number_or_null(const std::optional<double>& x) {
  return x ? nlohmann::ordered_json(*x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json to_json(const Answer& answer, bool with_timing) {
  using J = nlohmann::ordered_json;
  J doc;
  doc["query"] = {{"robot", answer.query.robot},
                  {"task", std::string(to_string(answer.query.task))},
                  {"object", answer.query.object},
                  {"target", answer.query.target ? J(*answer.query.target) : J(nullptr)}};
  if (!answer.query.evidence.empty()) {
    J observed = J::array();
    for (const auto& o : answer.query.evidence)
      observed.push_back({{"component", o.component}, {"works", o.works}});
    doc["query"]["evidence"] = observed;
  }
  J actions = J::array();
  for (const Action& a : answer.actions) {
    J violations = J::array();
    for (const Violation& v : a.violations) {
      J entry = {{"constraint", v.constraint},
                 {"kind", v.kind},
                 {"subject", v.subject},
                 {"value", number_or_null(v.value)},
                 {"limit", number_or_null(v.limit)},
                 {"message", v.message}};
      if (!v.missing.empty()) entry["missing"] = v.missing;
      violations.push_back(std::move(entry));
    }
    J factors = J::array();
    for (const Factor& f : a.factors)
      factors.push_back({{"node", f.node}, {"value", f.value}, {"parent", f.parent}});
    actions.push_back({{"id", name_or_null(a.id)},
                       {"action_type", name_or_null(a.action_type)},
                       {"arm", name_or_null(a.arm)},
                       {"side", name_or_null(a.side)},
                       {"gripper", name_or_null(a.gripper)},
                       {"gripper_type", name_or_null(a.gripper_type)},
                       {"feasible", a.feasible},
                       {"decidable", a.decidable},
                       {"prior", a.prior},
                       {"violations", std::move(violations)},
                       {"factors", std::move(factors)}});
  }
  doc["actions"] = std::move(actions);
  doc["idle"] = {{"prior", answer.idle_prior}};
  // One decimal: a timing, not a measurement to compare digits of.
  doc["elapsed_us"] = with_timing ? std::round(answer.elapsed_us * 10.0) / 10.0 : 0.0;
  return doc;
}

std::string to_table(const Answer& answer) {
  std::string out =
      fmt::format("{} {} {}{}\n", answer.query.robot, to_string(answer.query.task),
                  answer.query.object, answer.query.target ? " -> " + *answer.query.target : "");
  out += fmt::format("{:<28} {:<18} {:<6} {:<9} {:>10}  {}\n", "action", "type", "side", "feasible",
                     "prior", "why");
  for (const Action& a : answer.actions) {
    std::string why;
    for (const Violation& v : a.violations) why += (why.empty() ? "" : "; ") + v.message;
    if (why.empty()) why = fmt::format("{} factors, E = {:.4f}", a.factors.size(), a.reliability);
    out += fmt::format("{:<28} {:<18} {:<6} {:<9} {:>10.4g}  {}\n", a.id.empty() ? "-" : a.id,
                       a.action_type.empty() ? "-" : a.action_type, a.side.empty() ? "-" : a.side,
                       a.feasible ? "yes" : (a.decidable ? "no" : "undecided"), a.prior, why);
  }
  out += fmt::format("{:<28} {:<18} {:<6} {:<9} {:>10.4g}  {}\n", "idle", "-", "-", "yes",
                     answer.idle_prior, "staying idle is always possible");
  return out;
}

}  // namespace airet::reasoner
