#include "evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "airet/bayes/inference.hpp"
#include "airet/bayes/network.hpp"

namespace airet::reasoner::detail {

using knowledge::kNoTerm;
using knowledge::KnowledgeError;

namespace {

std::string local(const knowledge::KnowledgeBase& kb, TermId id) {
  return id == kNoTerm ? std::string() : std::string(kb.local_name(id));
}

std::vector<TermId> sorted_by_name(const knowledge::KnowledgeBase& kb,
                                   std::span<const TermId> ids) {
  if (ids.size() <= 1) return {ids.begin(), ids.end()};
  // Names looked up once each: local_name() scans the IRI.
  std::vector<std::pair<std::string_view, TermId>> keyed;
  keyed.reserve(ids.size());
  for (TermId id : ids) keyed.emplace_back(kb.local_name(id), id);
  std::sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    return kb.term(a.second).text < kb.term(b.second).text;
  });
  std::vector<TermId> out;
  out.reserve(keyed.size());
  for (const auto& [name, id] : keyed)
    if (out.empty() || out.back() != id) out.push_back(id);
  return out;
}

bool contains(std::span<const TermId> ids, TermId id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

std::string where(const knowledge::SourceLocation& loc) {
  if (loc.file.empty()) return {};
  return loc.line ? fmt::format("{}:{}: ", loc.file, loc.line) : loc.file + ": ";
}

// "FILE:LINE: " of a triple, for error messages (empty when it was not read from a file).
std::string where(const knowledge::KnowledgeBase& kb, TermId subject, TermId predicate,
                  TermId object) {
  if (const auto loc = kb.location({subject, predicate, object})) return where(*loc);
  return {};
}

// "FILE:LINE: " of the first asserted statement about `subject`.
std::string where(const knowledge::KnowledgeBase& kb, TermId subject) {
  std::optional<knowledge::SourceLocation> best;
  for (const auto& fact : kb.facts_about(subject)) {
    if (fact.origin != knowledge::Origin::Asserted) continue;
    const auto loc = kb.location(fact.triple);
    if (loc && !loc->file.empty() && (!best || loc->line < best->line)) best = loc;
  }
  return best ? where(*best) : std::string();
}

// The name a factor is shown under: the component it is the prior of, else the node's own name
// without the E_ prefix of vocab.md.
std::string factor_name(const Context& c, TermId node) {
  if (const TermId of = c.kb.object(node, c.terms.prior_of); of != kNoTerm) return local(c.kb, of);
  std::string name = local(c.kb, node);
  if (name.rfind("E_", 0) == 0 && name.size() > 2) name.erase(0, 2);
  return name;
}

bool is_failed(const Context& c, TermId thing) {
  return contains(c.kb.objects(thing, c.terms.has_health), c.terms.failed);
}

TermId task_class(const Terms& t, Task task) {
  switch (task) {
    case Task::Pick:
      return t.pick_action;
    case Task::Place:
      return t.place_action;
    case Task::Move:
      return t.move_action;
  }
  return t.pick_action;
}

std::string comparator_text(const Terms& t, TermId comparator) {
  if (comparator == t.at_most) return "at most";
  if (comparator == t.at_least) return "at least";
  if (comparator == t.less_than) return "less than";
  return "greater than";
}

bool compare(const Terms& t, TermId comparator, double value, double limit) {
  if (comparator == t.at_most) return value <= limit;
  if (comparator == t.at_least) return value >= limit;
  if (comparator == t.less_than) return value < limit;
  return value > limit;
}

std::string number_text(double x) {
  return fmt::format("{:g}", x);
}

}  // namespace

std::vector<Constraint> read_constraints(const knowledge::KnowledgeBase& kb, const Terms& t) {
  std::vector<Constraint> out;
  for (TermId id : sorted_by_name(kb, kb.instances_of(t.hard_constraint))) {
    Constraint c;
    c.id = id;
    c.name = local(kb, id);
    for (TermId type : kb.most_specific_types(id)) {
      if (kb.is_subclass_of(type, t.hard_constraint)) {
        c.kind = local(kb, type);
        break;
      }
    }
    auto one = [&](TermId property, const char* what) {
      TermId value = kb.object(id, property);
      if (value == kNoTerm) {
        const auto values = kb.annotation_values(id, property);
        if (!values.empty()) value = values.front();
      }
      if (value == kNoTerm)
        throw KnowledgeError(fmt::format("{}hard constraint {} states no {} ({})", where(kb, id),
                                         kb.display(id), kb.display(property), what));
      return value;
    };
    c.applies_to = sorted_by_name(kb, kb.annotation_values(id, t.applies_to_action_type));
    for (TermId v : kb.objects(id, t.applies_to_action_type))
      if (!contains(c.applies_to, v)) c.applies_to.push_back(v);
    if (c.applies_to.empty())
      throw KnowledgeError(
          fmt::format("{}hard constraint {} states no {} (the action types it "
                      "checks)",
                      where(kb, id), kb.display(id), kb.display(t.applies_to_action_type)));
    c.quantity_role = one(t.quantity_role, "whose quantity is compared");
    c.quantity_property = one(t.quantity_property, "the quantity compared");
    c.limit_role = one(t.limit_role, "whose limit it is compared with");
    c.limit_property = one(t.limit_property, "the limit");
    c.comparator = one(t.comparator, "airet:AtMost, AtLeast, LessThan or GreaterThan");
    for (TermId role : {c.quantity_role, c.limit_role})
      if (role != t.object_role && role != t.gripper_role && role != t.arm_role &&
          role != t.target_role && role != t.robot_role && role != t.base_role)
        throw KnowledgeError(fmt::format(
            "{}hard constraint {}: unknown participant role {} (airet:ObjectRole, GripperRole, "
            "ArmRole, TargetRole, RobotRole or BaseRole)",
            where(kb, id), kb.display(id), kb.display(role)));
    if (c.comparator != t.at_most && c.comparator != t.at_least && c.comparator != t.less_than &&
        c.comparator != t.greater_than)
      throw KnowledgeError(fmt::format(
          "{}hard constraint {}: unknown comparator {} (airet:AtMost, AtLeast, LessThan or "
          "GreaterThan)",
          where(kb, id), kb.display(id), kb.display(c.comparator)));
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Candidate> candidates(const Context& c, Task task, TermId robot, TermId object,
                                  TermId target) {
  std::vector<Candidate> out;
  if (task == Task::Move) {
    for (TermId base : sorted_by_name(c.kb, c.kb.objects(robot, c.terms.has_mobile_base)))
      out.push_back({task, robot, kNoTerm, kNoTerm, base, object, target});
    return out;
  }
  for (TermId arm : sorted_by_name(c.kb, c.kb.objects(robot, c.terms.has_arm)))
    for (TermId gripper : sorted_by_name(c.kb, c.kb.objects(arm, c.terms.has_gripper)))
      out.push_back({task, robot, arm, gripper, kNoTerm, object, target});
  return out;
}

double node_value(const Context& c, TermId node) {
  const auto& t = c.terms;
  const TermId of = c.kb.object(node, t.prior_of);
  if (is_failed(c, node) || (of != kNoTerm && is_failed(c, of)))
    return c.kb.probability(node, t.failed_prior_plan).value_or(c.options.default_failed_prior);
  const double value = c.kb.probability(node, t.value_prior_plan).value_or(1.0);
  if (!c.options.learning) return value;
  const double worked = c.kb.number(node, t.learned_successes).value_or(0.0);
  const double failed = c.kb.number(node, t.learned_failures).value_or(0.0);
  const double s = c.options.learning_strength;
  return (value * s + worked) / (s + worked + failed);
}

namespace {

// Chooses the action type: the most specific subclass of the task's class whose
// airet:forGripperType / airet:forProductShape annotations the gripper and the object satisfy.
// `annotated` tells whether the task's classes use such annotations at all.
struct TypeChoice {
  TermId type = kNoTerm;
  bool annotated = false;
};

TypeChoice choose_type(const Context& c, const Candidate& cand) {
  const auto& kb = c.kb;
  const TermId root = task_class(c.terms, cand.task);
  std::vector<TermId> classes(kb.subclasses(root).begin(), kb.subclasses(root).end());
  if (!contains(classes, root)) classes.push_back(root);
  TypeChoice choice;
  std::vector<TermId> matches;
  for (TermId cls : sorted_by_name(kb, classes)) {
    const auto grippers = kb.annotation_values(cls, c.terms.for_gripper_type);
    const auto shapes = kb.annotation_values(cls, c.terms.for_product_shape);
    if (grippers.empty() && shapes.empty()) continue;
    choice.annotated = true;
    const bool gripper_ok =
        grippers.empty() || std::any_of(grippers.begin(), grippers.end(), [&](TermId g) {
          return cand.gripper != kNoTerm && kb.is_instance_of(cand.gripper, g);
        });
    const bool shape_ok =
        shapes.empty() || std::any_of(shapes.begin(), shapes.end(), [&](TermId s) {
          return cand.object != kNoTerm && kb.is_instance_of(cand.object, s);
        });
    if (gripper_ok && shape_ok) matches.push_back(cls);
  }
  for (TermId m : matches) {
    const bool has_more_specific = std::any_of(matches.begin(), matches.end(), [&](TermId o) {
      return o != m && kb.is_subclass_of(o, m);
    });
    if (!has_more_specific) {
      choice.type = m;
      break;
    }
  }
  return choice;
}

// The action individual for (robot, arm, gripper) of `type`, first by name when several.
TermId find_individual(const Context& c, const Candidate& cand, TermId type) {
  for (TermId a : sorted_by_name(c.kb, c.kb.subjects(c.terms.action_of, cand.robot))) {
    if (!c.kb.is_instance_of(a, type)) continue;
    if (cand.arm != kNoTerm && !contains(c.kb.objects(a, c.terms.uses_arm), cand.arm)) continue;
    if (cand.gripper != kNoTerm && !contains(c.kb.objects(a, c.terms.uses_gripper), cand.gripper))
      continue;
    return a;
  }
  return kNoTerm;
}

std::string type_name(const Context& c, TermId individual, TermId root) {
  for (TermId type : c.kb.most_specific_types(individual))
    if (c.kb.is_subclass_of(type, root)) return local(c.kb, type);
  return local(c.kb, root);
}

// Prior nodes reachable along airet:hasPriorOverPlans, each once, depth first with children by
// name; parents[i] is the index of the first node that reached node i (-1: a root).
struct Graph {
  std::vector<TermId> nodes;
  std::vector<int> first_parent;
  std::vector<std::vector<int>> children;  // sub-factors, as node indices
};

void reach(const Context& c, TermId node, int parent, Graph& g,
           std::unordered_map<TermId, int>& index, std::vector<TermId>& path) {
  if (const auto it = index.find(node); it != index.end()) {
    if (contains(path, node)) {
      std::string cycle;
      for (auto p = std::find(path.begin(), path.end(), node); p != path.end(); ++p)
        cycle += c.kb.display(*p) + " -> ";
      cycle += c.kb.display(node);
      throw KnowledgeError(fmt::format("{}cycle in airet:hasPriorOverPlans: {}",
                                       where(c.kb, path.back(), c.terms.has_prior_over_plans, node),
                                       cycle));
    }
    if (parent >= 0) g.children[static_cast<std::size_t>(parent)].push_back(it->second);
    return;
  }
  const int id = static_cast<int>(g.nodes.size());
  index.emplace(node, id);
  g.nodes.push_back(node);
  g.first_parent.push_back(parent);
  g.children.emplace_back();
  if (parent >= 0) g.children[static_cast<std::size_t>(parent)].push_back(id);
  path.push_back(node);
  for (TermId child : sorted_by_name(c.kb, c.kb.objects(node, c.terms.has_prior_over_plans)))
    reach(c, child, id, g, index, path);
  path.pop_back();
}

// P(action works | evidence) in the network where a node works with its value when all its
// sub-factors work and never otherwise. Exact: a node shared by several branches is one variable.
double network_probability(const Context& c, const Graph& g, std::size_t action_nodes,
                           const std::vector<int>& roots, double action_value,
                           const std::vector<double>& values,
                           const std::vector<std::pair<int, bool>>& observed) {
  bayes::Network net;
  std::vector<bayes::VariableId> var(g.nodes.size());
  for (std::size_t i = 0; i < g.nodes.size(); ++i)
    var[i] = net.add_boolean("n" + std::to_string(i));
  // An AND of many inputs would need a 2^k-row table: chain it through groups of at most 6.
  auto and_of = [&](std::vector<bayes::VariableId> inputs, double value, auto&& self,
                    std::optional<bayes::VariableId> into) -> bayes::VariableId {
    constexpr std::size_t kMaxParents = 6;
    while (inputs.size() > kMaxParents) {
      std::vector<bayes::VariableId> grouped;
      for (std::size_t i = 0; i < inputs.size(); i += kMaxParents) {
        std::vector<bayes::VariableId> part(
            inputs.begin() + static_cast<std::ptrdiff_t>(i),
            inputs.begin() + static_cast<std::ptrdiff_t>(std::min(inputs.size(), i + kMaxParents)));
        grouped.push_back(self(std::move(part), 1.0, self, std::nullopt));
      }
      inputs = std::move(grouped);
    }
    const bayes::VariableId v = into ? *into : net.add_boolean("and" + std::to_string(net.size()));
    const std::size_t rows = std::size_t{1} << inputs.size();
    std::vector<double> table(rows * 2, 0.0);
    for (std::size_t r = 0; r + 1 < rows; ++r) table[r * 2] = 1.0;
    table[(rows - 1) * 2] = 1.0 - value;
    table[(rows - 1) * 2 + 1] = value;
    net.set_cpt(v, std::move(inputs), std::move(table));
    return v;
  };
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    std::vector<bayes::VariableId> inputs;
    for (int child : g.children[i]) inputs.push_back(var[static_cast<std::size_t>(child)]);
    and_of(std::move(inputs), values[i], and_of, var[i]);
  }
  std::vector<bayes::VariableId> root_vars;
  for (int r : roots) root_vars.push_back(var[static_cast<std::size_t>(r)]);
  const bayes::VariableId action = and_of(std::move(root_vars), action_value, and_of, std::nullopt);
  std::vector<bayes::Observation> evidence;
  for (const auto& [node, works] : observed)
    evidence.push_back({var[static_cast<std::size_t>(node)], works ? 1u : 0u});
  // "The action works" is the same event as "every node reachable from it works" (each node
  // needs all its sub-factors); stating it as that conjunction lets elimination fix those
  // variables instead of summing them out. Only nodes outside it (evidence) are eliminated.
  std::vector<bayes::Observation> query{{action, 1}};
  for (std::size_t i = 0; i < action_nodes; ++i) query.push_back({var[i], 1});
  try {
    return bayes::probability(net, query, evidence);
  } catch (const bayes::ImpossibleEvidence&) {
    throw std::runtime_error(
        "the observed components cannot be in the states given: their priors rule it out");
  }
  (void)c;
}

}  // namespace

Evaluation evaluate(const Context& c, const Candidate& cand,
                    const std::vector<NodeEvidence>& evidence) {
  const auto& kb = c.kb;
  const auto& t = c.terms;
  Evaluation ev;
  Action& a = ev.action;
  const TermId root_class = task_class(t, cand.task);
  a.arm = local(kb, cand.arm);
  a.gripper = local(kb, cand.gripper);
  if (cand.arm != kNoTerm) a.side = kb.text(cand.arm, t.side).value_or("");
  if (cand.gripper != kNoTerm) {
    for (TermId type : kb.most_specific_types(cand.gripper)) {
      if (kb.is_subclass_of(type, t.gripper_class)) {
        a.gripper_type = local(kb, type);
        break;
      }
    }
    if (a.gripper_type.empty() && !kb.most_specific_types(cand.gripper).empty())
      a.gripper_type = local(kb, kb.most_specific_types(cand.gripper).front());
  }
  for (TermId d : {cand.robot, cand.arm, cand.gripper, cand.base, cand.object, cand.target})
    if (d != kNoTerm) ev.depends_on.push_back(d);

  // Action type and action individual.
  const TypeChoice choice = choose_type(c, cand);
  TermId type = choice.type;
  if (type != kNoTerm) {
    ev.individual = find_individual(c, cand, type);
    a.action_type = local(kb, type);
  } else if (!choice.annotated) {
    ev.individual = find_individual(c, cand, root_class);
    type = root_class;
    a.action_type =
        ev.individual != kNoTerm ? type_name(c, ev.individual, root_class) : local(kb, root_class);
    if (ev.individual != kNoTerm) type = kb.resolve(a.action_type);
    if (type == kNoTerm) type = root_class;
  }
  const std::string side_part =
      a.side.empty()
          ? std::string()
          : std::string(1, static_cast<char>(std::toupper(a.side[0]))) + a.side.substr(1);
  if (ev.individual != kNoTerm) {
    a.id = local(kb, ev.individual);
    ev.depends_on.push_back(ev.individual);
  } else {
    // No individual: a stable made-up id of the same shape as vocab.md's.
    const std::string base =
        a.action_type.empty() ? std::string(to_string(cand.task)) : a.action_type;
    a.id = base + local(kb, cand.robot) + side_part +
           (cand.task == Task::Move ? local(kb, cand.base) : std::string());
  }

  std::vector<Violation>& violations = a.violations;
  if (type == kNoTerm) {
    std::string shapes;
    for (TermId s : kb.most_specific_types(cand.object))
      shapes += (shapes.empty() ? "" : ", ") + local(kb, s);
    violations.push_back(
        Violation{"ActionTypeForGripperAndShape", "ActionTypeConstraint", a.gripper, std::nullopt,
                  std::nullopt,
                  fmt::format("no {} action type is for a {} gripper and a {} object ({})",
                              to_string(cand.task), a.gripper_type, shapes.empty() ? "?" : shapes,
                              local(kb, cand.object)),
                  ""});
  }
  const TermId effective_type = type == kNoTerm ? root_class : type;

  // Components the action type depends on must be present; the used parts must not be failed
  // unless a prior node of theirs says how likely they still work.
  std::vector<TermId> used;
  for (TermId p : {cand.arm, cand.gripper, cand.base})
    if (p != kNoTerm) {
      used.push_back(p);
      for (TermId sub : kb.objects(p, t.has_part)) used.push_back(sub);
    }
  {
    std::vector<TermId> required;
    std::vector<TermId> classes(kb.superclasses(effective_type).begin(),
                                kb.superclasses(effective_type).end());
    if (!contains(classes, effective_type)) classes.push_back(effective_type);
    for (TermId cls : classes)
      for (TermId r : kb.annotation_values(cls, t.depends_on))
        if (!contains(required, r)) required.push_back(r);
    const auto robot_parts = kb.objects(cand.robot, t.has_part);
    // The action individual's own dependencies name specific parts (usesArm, usesMobileBase, ...
    // are sub-properties of airet:dependsOn); its prior nodes are dealt with by the network.
    if (ev.individual != kNoTerm) {
      for (TermId r : sorted_by_name(kb, kb.objects(ev.individual, t.depends_on))) {
        if (kb.is_instance_of(r, t.prior_over_plans) || kb.is_instance_of(r, t.owl_class) ||
            r == cand.robot)
          continue;
        if (contains(used, r)) continue;
        if (!contains(robot_parts, r))
          violations.push_back(
              Violation{"ComponentPresent", "ComponentConstraint", local(kb, cand.robot),
                        std::nullopt, std::nullopt,
                        fmt::format("{} depends on {}, which is not a part of {}",
                                    local(kb, ev.individual), local(kb, r), local(kb, cand.robot)),
                        ""});
        used.push_back(r);
        for (TermId sub : kb.objects(r, t.has_part)) used.push_back(sub);
      }
    }
    for (TermId r : sorted_by_name(kb, required)) {
      const bool among_used =
          std::any_of(used.begin(), used.end(), [&](TermId p) { return kb.is_instance_of(p, r); });
      if (among_used) continue;
      std::vector<TermId> found;
      for (TermId p : robot_parts)
        if (kb.is_instance_of(p, r)) found.push_back(p);
      if (found.empty()) {
        violations.push_back(Violation{
            "ComponentPresent", "ComponentConstraint", local(kb, cand.robot), std::nullopt,
            std::nullopt,
            fmt::format("{} has no {}, which a {} needs", local(kb, cand.robot), local(kb, r),
                        a.action_type.empty() ? local(kb, root_class) : a.action_type),
            ""});
      } else {
        for (TermId p : found) used.push_back(p);
      }
    }
  }

  // Hard constraints declared in the ontology.
  auto participant = [&](TermId role) {
    if (role == t.object_role) return cand.task == Task::Move ? kNoTerm : cand.object;
    if (role == t.gripper_role) return cand.gripper;
    if (role == t.arm_role) return cand.arm;
    if (role == t.target_role) return cand.task == Task::Move ? cand.object : cand.target;
    if (role == t.robot_role) return cand.robot;
    if (role == t.base_role)
      return cand.base != kNoTerm ? cand.base : kb.object(cand.robot, t.has_mobile_base);
    return kNoTerm;
  };
  for (const Constraint& k : c.constraints) {
    const bool applies = std::any_of(k.applies_to.begin(), k.applies_to.end(), [&](TermId d) {
      return kb.is_subclass_of(effective_type, d);
    });
    if (!applies) continue;
    ev.depends_on.push_back(k.id);
    const TermId who = participant(k.quantity_role);
    const TermId whose_limit = participant(k.limit_role);
    if (who == kNoTerm || whose_limit == kNoTerm) continue;  // the role has no participant here
    const auto value = kb.number(who, k.quantity_property);
    const auto limit = kb.number(whose_limit, k.limit_property);
    if (!value || !limit) {
      const TermId lacking = !value ? who : whose_limit;
      const TermId property = !value ? k.quantity_property : k.limit_property;
      a.decidable = false;
      violations.push_back(Violation{
          k.name, k.kind, local(kb, who), value, limit,
          fmt::format("not decidable: {} needs the {} of {}, which the knowledge base does not "
                      "state",
                      k.name, kb.display(property), local(kb, lacking)),
          kb.display(property)});
      continue;
    }
    if (!compare(t, k.comparator, *value, *limit)) {
      violations.push_back(
          Violation{k.name, k.kind, local(kb, who), value, limit,
                    fmt::format("{} {} {} must be {} {} {} {} ({})", local(kb, who),
                                local(kb, k.quantity_property), number_text(*value),
                                comparator_text(t, k.comparator), local(kb, whose_limit),
                                local(kb, k.limit_property), number_text(*limit), k.name),
                    ""});
    }
  }

  // The network of prior nodes (Algorithm 2).
  std::vector<TermId> roots;
  if (ev.individual != kNoTerm) {
    roots = sorted_by_name(kb, kb.objects(ev.individual, t.has_prior_over_plans));
  } else {
    // No action individual: the prior nodes of the parts the action uses.
    for (TermId p : {cand.arm, cand.gripper, cand.base})
      if (p != kNoTerm)
        for (TermId n : sorted_by_name(kb, kb.subjects(t.prior_of, p))) roots.push_back(n);
  }
  Graph g;
  std::unordered_map<TermId, int> index;
  std::vector<TermId> path;
  std::vector<int> root_index;
  for (TermId r : roots) {
    reach(c, r, -1, g, index, path);
    root_index.push_back(index.at(r));
  }
  const std::size_t action_nodes = g.nodes.size();
  // Observed nodes outside the action's own network still matter when they share sub-factors.
  std::vector<std::pair<int, bool>> observed;
  for (const NodeEvidence& e : evidence) {
    if (!index.contains(e.node)) reach(c, e.node, -1, g, index, path);
    observed.emplace_back(index.at(e.node), e.works);
  }
  std::vector<double> values(g.nodes.size());
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    values[i] = node_value(c, g.nodes[i]);
    ev.depends_on.push_back(g.nodes[i]);
    if (const TermId of = kb.object(g.nodes[i], t.prior_of); of != kNoTerm)
      ev.depends_on.push_back(of);
  }
  for (std::size_t i = 0; i < action_nodes; ++i) {
    const int parent = g.first_parent[i];
    a.factors.push_back(
        Factor{factor_name(c, g.nodes[i]), values[i],
               parent < 0 ? a.id : factor_name(c, g.nodes[static_cast<std::size_t>(parent)])});
    ev.nodes.push_back(g.nodes[i]);
    ev.values.push_back(values[i]);
  }
  for (TermId p : used) {
    ev.depends_on.push_back(p);
    if (!is_failed(c, p)) continue;
    const bool has_prior =
        std::any_of(g.nodes.begin(), g.nodes.begin() + static_cast<std::ptrdiff_t>(action_nodes),
                    [&](TermId n) { return kb.object(n, t.prior_of) == p; });
    if (!has_prior)
      violations.push_back(Violation{
          "ComponentHealthy", "ComponentConstraint", local(kb, p), std::nullopt, std::nullopt,
          fmt::format("{} is failed and {} needs it", local(kb, p), a.id), ""});
  }
  if (roots.empty()) {
    a.decidable = false;
    violations.push_back(Violation{
        "PriorOverPlansDeclared", "PriorConstraint", a.id, std::nullopt, std::nullopt,
        fmt::format("not decidable: no prior nodes (airet:hasPriorOverPlans) describe how likely "
                    "{} is to succeed",
                    a.id),
        "airet:hasPriorOverPlans"});
  }
  const double action_value = ev.individual != kNoTerm
                                  ? kb.probability(ev.individual, t.value_prior_plan).value_or(1.0)
                                  : 1.0;
  a.reliability = roots.empty() ? 0.0
                                : network_probability(c, g, action_nodes, root_index, action_value,
                                                      values, observed);
  a.feasible = violations.empty();
  // Never below the infeasible value: the engine takes ln E, and a feasible action must not rank
  // below an impossible one.
  a.prior =
      a.feasible ? std::max(a.reliability, c.options.infeasible_prior) : c.options.infeasible_prior;
  std::sort(ev.depends_on.begin(), ev.depends_on.end());
  ev.depends_on.erase(std::unique(ev.depends_on.begin(), ev.depends_on.end()), ev.depends_on.end());
  return ev;
}

}  // namespace airet::reasoner::detail
