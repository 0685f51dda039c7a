#include "evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "airet/bayes/inference.hpp"
#include "airet/bayes/network.hpp"
#include "util.hpp"

namespace airet::reasoner::detail {

using knowledge::kNoTerm;
using knowledge::KnowledgeError;

namespace {

// The name a factor is shown under: the component it is the prior of, else the node's own name
// without the E_ prefix of vocab.md.
std::string factor_name(const Context& c, TermId node, TermId of) {
  if (of != kNoTerm) return local(c.kb, of);
  std::string name = local(c.kb, node);
  if (name.rfind("E_", 0) == 0 && name.size() > 2) name.erase(0, 2);
  return name;
}

bool is_failed(const Context& c, TermId thing) {
  return contains(c.kb.objects(thing, c.terms.has_health), c.terms.failed);
}

// Failed or out of service: either way the node's component does not work now.
bool not_working(const Context& c, TermId thing) {
  const auto health = c.kb.objects(thing, c.terms.has_health);
  return contains(health, c.terms.failed) || contains(health, c.terms.out_of_service);
}

TermId task_class(const Terms& t, Task task) {
  switch (task) {
    case Task::pick:
      return t.pick_action;
    case Task::place:
      return t.place_action;
    case Task::move:
      return t.move_action;
    case Task::idle:
      break;
  }
  return t.pick_action;
}

}  // namespace

std::vector<TypeRule> read_type_rules(const knowledge::KnowledgeBase& kb, const Terms& t) {
  std::vector<TypeRule> out;
  for (TermId root : {t.pick_action, t.place_action, t.move_action}) {
    std::vector<TermId> classes(kb.subclasses(root).begin(), kb.subclasses(root).end());
    if (!contains(classes, root)) classes.push_back(root);
    for (TermId cls : sorted_by_name(kb, classes)) {
      TypeRule rule{cls, root, kb.annotation_values(cls, t.for_gripper_type),
                    kb.annotation_values(cls, t.for_product_shape)};
      if (!rule.grippers.empty() || !rule.shapes.empty()) out.push_back(std::move(rule));
    }
  }
  return out;
}

namespace {
struct TypeChoice {
  TermId type = kNoTerm;
  bool annotated = false;
};
TypeChoice choose_type(const Context& c, const Candidate& cand);
TermId gripper_type_of(const Context& c, TermId gripper);
}  // namespace

std::vector<Candidate> candidates(const Context& c, Task task, TermId robot, TermId object,
                                  TermId target) {
  std::vector<Candidate> out;
  if (task == Task::move) {
    for (TermId base : sorted_by_name(c.kb, c.kb.objects(robot, c.terms.has_mobile_base)))
      out.push_back({task, robot, kNoTerm, kNoTerm, base, object, target});
  } else {
    for (TermId arm : sorted_by_name(c.kb, c.kb.objects(robot, c.terms.has_arm)))
      for (TermId gripper : sorted_by_name(c.kb, c.kb.objects(arm, c.terms.has_gripper)))
        out.push_back({task, robot, arm, gripper, kNoTerm, object, target});
  }
  for (Candidate& cand : out) {
    cand.gripper_type = gripper_type_of(c, cand.gripper);
    const TypeChoice choice = choose_type(c, cand);
    cand.chosen_type = choice.type;
    cand.type_annotated = choice.annotated;
  }
  return out;
}

namespace {

// The value a node takes now, from its component `of` (kNoTerm: none); `stated` tells whether the
// node states an airet:valuePriorPlan. One lookup per fact: this runs for every node.
double value_of(const Context& c, TermId node, TermId of, bool& stated) {
  const auto& t = c.terms;
  const auto stated_value = c.kb.probability(node, t.value_prior_plan);
  stated = stated_value.has_value();
  if (not_working(c, node) || (of != kNoTerm && not_working(c, of)))
    return c.kb.probability(node, t.failed_prior_plan).value_or(c.options.default_failed_prior);
  const double value = stated_value.value_or(1.0);
  if (!c.options.learning) return value;
  const double worked = c.kb.number(node, t.learned_successes).value_or(0.0);
  const double failed = c.kb.number(node, t.learned_failures).value_or(0.0);
  const double s = c.options.learning_strength;
  return (value * s + worked) / (s + worked + failed);
}

}  // namespace

double node_value(const Context& c, TermId node) {
  bool stated = false;
  return value_of(c, node, c.kb.object(node, c.terms.prior_of), stated);
}

namespace {

// Chooses the action type: the most specific subclass of the task's class whose
// airet:forGripperType / airet:forProductShape annotations the gripper and the object satisfy.
// `annotated` tells whether the task's classes use such annotations at all.
TermId gripper_type_of(const Context& c, TermId gripper) {
  if (gripper == kNoTerm) return kNoTerm;
  const auto types = c.kb.most_specific_types(gripper);
  for (TermId type : types)
    if (c.kb.is_subclass_of(type, c.terms.gripper_class)) return type;
  return types.empty() ? kNoTerm : types.front();
}

TypeChoice choose_type(const Context& c, const Candidate& cand) {
  const auto& kb = c.kb;
  const TermId root = task_class(c.terms, cand.task);
  TypeChoice choice;
  std::vector<TermId> matches;
  for (const TypeRule& rule : c.type_rules) {
    if (rule.root != root) continue;
    choice.annotated = true;
    const bool gripper_ok = rule.grippers.empty() ||
                            std::any_of(rule.grippers.begin(), rule.grippers.end(), [&](TermId g) {
                              return cand.gripper != kNoTerm && kb.is_instance_of(cand.gripper, g);
                            });
    const bool shape_ok =
        rule.shapes.empty() || std::any_of(rule.shapes.begin(), rule.shapes.end(), [&](TermId s) {
          return cand.object != kNoTerm && kb.is_instance_of(cand.object, s);
        });
    if (gripper_ok && shape_ok) matches.push_back(rule.type);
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
  std::vector<TermId> found;
  for (TermId a : c.kb.subjects(c.terms.action_of, cand.robot)) {
    if (cand.arm != kNoTerm && !contains(c.kb.objects(a, c.terms.uses_arm), cand.arm)) continue;
    if (cand.gripper != kNoTerm && !contains(c.kb.objects(a, c.terms.uses_gripper), cand.gripper))
      continue;
    if (c.kb.is_instance_of(a, type)) found.push_back(a);
  }
  if (found.empty()) return kNoTerm;
  return found.size() == 1 ? found.front() : sorted_by_name(c.kb, found).front();
}

std::string type_name(const Context& c, TermId individual, TermId root) {
  for (TermId type : c.kb.most_specific_types(individual))
    if (c.kb.is_subclass_of(type, root)) return local(c.kb, type);
  return local(c.kb, root);
}

// Prior nodes reachable along airet:hasPriorOverPlans, each once, depth first with children by
// name (a NetworkShape), plus which nodes are on the current depth-first path.
struct Graph {
  NetworkShape& shape;
  std::vector<char> on_path;  // node i is on the current depth-first path
};

// Node -> index in the graph: open addressing, no allocation per node (an unordered_map node per
// prior node was a tenth of an evaluation).
class NodeIndex {
 public:
  NodeIndex() : slots_(32, {knowledge::kNoTerm, -1}) {}
  [[nodiscard]] int find(TermId id) const {
    for (std::size_t i = hash(id) & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i].first == id) return slots_[i].second;
      if (slots_[i].first == knowledge::kNoTerm) return -1;
    }
  }
  [[nodiscard]] bool contains(TermId id) const { return find(id) >= 0; }
  [[nodiscard]] int at(TermId id) const { return find(id); }
  void emplace(TermId id, int value) {
    if ((size_ + 1) * 2 > slots_.size()) grow();
    put(id, value);
    ++size_;
  }

 private:
  static std::size_t hash(TermId id) { return static_cast<std::size_t>(id) * 0x9E3779B1u; }
  void put(TermId id, int value) {
    std::size_t i = hash(id) & (slots_.size() - 1);
    while (slots_[i].first != knowledge::kNoTerm) i = (i + 1) & (slots_.size() - 1);
    slots_[i] = {id, value};
  }
  void grow() {
    std::vector<std::pair<TermId, int>> old(slots_.size() * 2, {knowledge::kNoTerm, -1});
    old.swap(slots_);
    for (const auto& [id, value] : old)
      if (id != knowledge::kNoTerm) put(id, value);
  }
  std::vector<std::pair<TermId, int>> slots_;
  std::size_t size_ = 0;
};

void reach(const Context& c, TermId node, int parent, Graph& graph, NodeIndex& index,
           std::vector<TermId>& path) {
  NetworkShape& g = graph.shape;
  if (const int found = index.find(node); found >= 0) {
    if (graph.on_path[static_cast<std::size_t>(found)]) {  // O(1): linear in the network
      std::string cycle;
      for (auto p = std::find(path.begin(), path.end(), node); p != path.end(); ++p)
        cycle += c.kb.display(*p) + " -> ";
      cycle += c.kb.display(node);
      throw KnowledgeError(fmt::format("{}cycle in airet:hasPriorOverPlans: {}",
                                       where(c.kb, path.back(), c.terms.has_prior_over_plans, node),
                                       cycle));
    }
    if (parent >= 0) g.children[static_cast<std::size_t>(parent)].push_back(found);
    return;
  }
  const int id = static_cast<int>(g.nodes.size());
  index.emplace(node, id);
  g.nodes.push_back(node);
  g.first_parent.push_back(parent);
  g.children.emplace_back();
  graph.on_path.push_back(1);
  if (parent >= 0) g.children[static_cast<std::size_t>(parent)].push_back(id);
  path.push_back(node);
  for (TermId child : sorted_by_name(c.kb, c.kb.objects(node, c.terms.has_prior_over_plans)))
    reach(c, child, id, graph, index, path);
  path.pop_back();
  graph.on_path[static_cast<std::size_t>(id)] = 0;
}

// The shape of the network from `roots`, extended by the observed nodes outside it; `observed`
// gets their indices. A cycle leaves ok = false and the nodes reached until then.
NetworkShape shape_of(const Context& c, const std::vector<TermId>& roots,
                      const std::vector<NodeEvidence>& evidence,
                      std::vector<std::pair<int, bool>>& observed) {
  NetworkShape shape;
  Graph graph{shape, {}};
  try {
    NodeIndex index;
    std::vector<TermId> path;
    for (TermId r : roots) {
      reach(c, r, -1, graph, index, path);
      shape.root_index.push_back(index.at(r));
    }
    shape.action_nodes = shape.nodes.size();
    // Observed nodes outside the action's own network still matter when they share sub-factors.
    for (const NodeEvidence& e : evidence) {
      if (!index.contains(e.node)) reach(c, e.node, -1, graph, index, path);
      observed.emplace_back(index.at(e.node), e.works);
    }
  } catch (const KnowledgeError& e) {
    shape.ok = false;
    shape.error = e.what();
  }
  shape.of.resize(shape.nodes.size());
  for (std::size_t i = 0; i < shape.nodes.size(); ++i)
    shape.of[i] = c.kb.object(shape.nodes[i], c.terms.prior_of);
  if (shape.ok) {
    shape.names.reserve(shape.action_nodes);
    for (std::size_t i = 0; i < shape.action_nodes; ++i)
      shape.names.push_back(factor_name(c, shape.nodes[i], shape.of[i]));
  }
  return shape;
}

// P(action works | evidence) in the network where a node works with its value when all its
// sub-factors work and never otherwise. Exact: a node shared by several branches is one variable.
double network_probability(const Context& c, const NetworkShape& g, std::size_t action_nodes,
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

namespace {

bool is_out_of_service(const Context& c, TermId thing) {
  return contains(c.kb.objects(thing, c.terms.has_health), c.terms.out_of_service);
}

const Applicable& applicable_to(const Context& c, TermId type) {
  if (const auto it = c.applicable.find(type); it != c.applicable.end()) return it->second;
  Applicable out;
  auto applies = [&](const std::vector<TermId>& types) {
    return std::any_of(types.begin(), types.end(),
                       [&](TermId d) { return c.kb.is_subclass_of(type, d); });
  };
  for (const Constraint& k : c.constraints)
    if (applies(k.applies_to)) out.constraints.push_back(&k);
  for (const Requirement& r : c.requirements)
    if (applies(r.applies_to)) out.requirements.push_back(&r);
  std::vector<TermId> required;
  for (TermId cls : c.kb.superclasses(type))
    for (TermId r : c.kb.annotation_values(cls, c.terms.depends_on))
      if (!contains(required, r)) required.push_back(r);
  for (TermId r : c.kb.annotation_values(type, c.terms.depends_on))
    if (!contains(required, r)) required.push_back(r);
  out.robot_wide = sorted_by_name(c.kb, required);
  return c.applicable.emplace(type, std::move(out)).first->second;
}

void add_parts(const knowledge::KnowledgeBase& kb, const Terms& t, TermId part,
               std::vector<TermId>& used) {
  if (part == kNoTerm || contains(used, part)) return;
  used.push_back(part);
  for (TermId sub : kb.objects(part, t.has_part))
    if (!contains(used, sub)) used.push_back(sub);
}

// Components: the parts the action individual names, the scoped requirements of its type (and the
// robot-wide airet:dependsOn annotations of older stores); adds what it finds to `used`.
void check_components(const Context& c, const Candidate& cand, const Participants& who,
                      TermId effective_type, TermId individual, std::vector<TermId>& used,
                      Action& a) {
  const auto& kb = c.kb;
  const auto& t = c.terms;
  std::vector<Violation>& violations = a.violations;
  const auto robot_parts = kb.objects(cand.robot, t.has_part);
  const std::string needer = !a.id.empty() ? a.id : local(kb, effective_type);
  // The action individual's own dependencies name specific parts (usesArm, usesMobileBase, ...
  // are sub-properties of airet:dependsOn); its prior nodes are dealt with by the network.
  if (individual != kNoTerm) {
    for (TermId r : sorted_by_name(kb, kb.objects(individual, t.depends_on))) {
      if (kb.is_instance_of(r, t.prior_over_plans) || kb.is_instance_of(r, t.owl_class) ||
          r == cand.robot || contains(used, r))
        continue;
      if (!contains(robot_parts, r))
        violations.push_back(Violation{"ComponentPresent", "ComponentConstraint",
                                       local(kb, cand.robot), std::nullopt, std::nullopt,
                                       fmt::format("{} depends on {}, which is not a part of {}",
                                                   needer, local(kb, r), local(kb, cand.robot)),
                                       ""});
      add_parts(kb, t, r, used);
    }
  }
  // Scoped requirements: an arm action's servomotor must be a part of that arm, not of the other.
  // The types of each part of a scope are looked up once, for all the requirements in it.
  const auto& requirements = applicable_to(c, effective_type).requirements;
  std::vector<std::vector<TermId>> found_for(requirements.size());
  for (std::size_t i = 0; i < requirements.size(); ++i) {
    const TermId role = requirements[i]->within_role;
    if (std::any_of(requirements.begin(), requirements.begin() + static_cast<std::ptrdiff_t>(i),
                    [&](const Requirement* r) { return r->within_role == role; }))
      continue;  // that scope is already scanned
    const TermId scope = who.of(t, role);
    if (scope == kNoTerm) continue;
    auto scan = [&](TermId part) {
      const auto types = kb.types(part);
      for (std::size_t j = i; j < requirements.size(); ++j)
        if (requirements[j]->within_role == role &&
            contains(types, requirements[j]->component_class))
          found_for[j].push_back(part);
    };
    scan(scope);
    for (TermId p : kb.objects(scope, t.has_part)) scan(p);
  }
  for (std::size_t i = 0; i < requirements.size(); ++i) {
    const Requirement& req = *requirements[i];
    const TermId scope = who.of(t, req.within_role);
    const std::vector<TermId>& found = found_for[i];
    if (found.empty()) {
      violations.push_back(Violation{
          req.name, "ComponentRequirement", scope != kNoTerm ? local(kb, scope) : needer,
          std::nullopt, std::nullopt,
          fmt::format("{} has no {}, which {} needs ({})",
                      scope != kNoTerm ? local(kb, scope)
                                       : local(kb, cand.robot) + "'s " + local(kb, req.within_role),
                      local(kb, req.component_class), needer, req.name),
          ""});
      continue;
    }
    for (TermId p : found) add_parts(kb, t, p, used);
  }
  // Robot-wide requirements (airet:dependsOn annotations on the action type or its superclasses).
  for (TermId r : applicable_to(c, effective_type).robot_wide) {
    const bool among_used =
        std::any_of(used.begin(), used.end(), [&](TermId p) { return kb.is_instance_of(p, r); });
    if (among_used) continue;
    std::vector<TermId> found;
    for (TermId p : robot_parts)
      if (kb.is_instance_of(p, r)) found.push_back(p);
    if (found.empty())
      violations.push_back(Violation{
          "ComponentPresent", "ComponentConstraint", local(kb, cand.robot), std::nullopt,
          std::nullopt,
          fmt::format("{} has no {}, which {} needs", local(kb, cand.robot), local(kb, r), needer),
          ""});
    for (TermId p : found) add_parts(kb, t, p, used);
  }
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
  if (cand.gripper_type != kNoTerm) a.gripper_type = local(kb, cand.gripper_type);
  for (TermId d : {cand.robot, cand.arm, cand.gripper, cand.base, cand.object, cand.target})
    if (d != kNoTerm) ev.depends_on.push_back(d);

  // Action type and action individual.
  const TypeChoice choice{cand.chosen_type, cand.type_annotated};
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
  if (ev.individual != kNoTerm) {
    a.id = local(kb, ev.individual);
    ev.depends_on.push_back(ev.individual);
  }  // No action individual: no id (never an invented one); a violation says why below.

  std::vector<Violation>& violations = a.violations;
  ComponentCheck built_components;  // when the context keeps no component phases
  const std::string what =
      a.id.empty() ? fmt::format("the {} {} with {}", local(kb, cand.robot), to_string(cand.task),
                                 a.arm.empty() ? local(kb, cand.base) : a.arm)
                   : a.id;
  if (type == kNoTerm) {
    std::string shapes;
    for (TermId s : kb.most_specific_types(cand.object))
      shapes += (shapes.empty() ? "" : ", ") + local(kb, s);
    violations.push_back(
        Violation{"NoActionType", "NoActionType", a.gripper, std::nullopt, std::nullopt,
                  fmt::format("no {} action type is for a {} gripper and a {} object ({})",
                              to_string(cand.task), a.gripper_type, shapes.empty() ? "?" : shapes,
                              local(kb, cand.object)),
                  ""});
  }
  if (type != kNoTerm && ev.individual == kNoTerm) {
    // A type fits, but no action individual says the robot has this action or what its prior
    // network is: answering with a made-up one would compute E over the wrong nodes.
    violations.push_back(Violation{
        "NoActionIndividual", "NoActionIndividual", a.arm.empty() ? a.gripper : a.arm, std::nullopt,
        std::nullopt,
        fmt::format("no action individual of type {} is described for {} with {} (declare one "
                    "with airet:actionOf, airet:usesArm and airet:usesGripper)",
                    a.action_type, local(kb, cand.robot),
                    a.arm.empty() ? local(kb, cand.base) : a.arm),
        ""});
  }
  const TermId effective_type = type == kNoTerm ? root_class : type;

  Participants who;
  who.object = cand.task == Task::move ? kNoTerm : cand.object;
  who.gripper = cand.gripper;
  who.arm = cand.arm;
  who.target = cand.task == Task::move ? cand.object : cand.target;
  who.robot = cand.robot;
  who.base = cand.base != kNoTerm ? cand.base : kb.object(cand.robot, t.has_mobile_base);

  // Components must be present (in their scope) and in service; a failed one only when a prior
  // node says how likely the action still is.
  std::vector<TermId> used;
  {
    const std::array<TermId, 6> key{cand.robot, cand.arm,      cand.gripper,
                                    who.base,   ev.individual, effective_type};
    ComponentCheck* known = nullptr;
    if (c.components)
      if (auto it = c.components->find(key); it != c.components->end()) known = &it->second;
    if (!known) {
      ComponentCheck check;
      Action scratch;  // the phase's own violations, for this action's id
      scratch.id = a.id;
      for (TermId p : {cand.arm, cand.gripper, cand.base}) add_parts(kb, t, p, check.used);
      check_components(c, cand, who, effective_type, ev.individual, check.used, scratch);
      check.violations = std::move(scratch.violations);
      // What it read: the participants, the robot's parts, the individual's dependencies and
      // every part found (their parts and types).
      check.reads = check.used;
      for (TermId d : {cand.robot, cand.arm, cand.gripper, who.base, ev.individual})
        if (d != kNoTerm) check.reads.push_back(d);
      for (TermId scope : {cand.robot, cand.arm, cand.gripper, who.base}) {
        if (scope == kNoTerm) continue;
        const auto parts = kb.objects(scope, t.has_part);
        check.reads.insert(check.reads.end(), parts.begin(), parts.end());
      }
      if (ev.individual != kNoTerm) {
        const auto deps = kb.objects(ev.individual, t.depends_on);
        check.reads.insert(check.reads.end(), deps.begin(), deps.end());
      }
      std::sort(check.reads.begin(), check.reads.end());
      check.reads.erase(std::unique(check.reads.begin(), check.reads.end()), check.reads.end());
      if (c.components) {
        known = &c.components->insert_or_assign(key, std::move(check)).first->second;
      } else {
        built_components = std::move(check);
        known = &built_components;
      }
    }
    used = known->used;
    violations.insert(violations.end(), known->violations.begin(), known->violations.end());
    // The evaluation itself depends on the parts used (below), as before the phase was kept:
    // a fault on the other arm's servomotor forgets this phase but does not re-evaluate.
  }

  // Hard constraints declared in the ontology.
  for (const Constraint* k : applicable_to(c, effective_type).constraints) {
    ev.depends_on.push_back(k->id);
    check_constraint(c, *k, who, a);
  }
  // Facts read by the slot and hand constraints change with every pick and place.
  if (who.arm != kNoTerm) ev.depends_on.push_back(who.arm);
  if (who.target != kNoTerm)
    for (TermId slot : kb.objects(who.target, t.has_slot)) ev.depends_on.push_back(slot);

  // The network of prior nodes (Algorithm 2). A network that cannot be evaluated (a cycle, a leaf
  // without a value, a value outside [0, 1]) makes this action undecidable, not the query.
  std::vector<TermId> roots;
  if (ev.individual != kNoTerm) {
    roots = sorted_by_name(kb, kb.objects(ev.individual, t.has_prior_over_plans));
  } else if (type != kNoTerm) {
    // No action individual: the prior nodes of the parts the action uses.
    for (TermId p : {cand.arm, cand.gripper, cand.base})
      if (p != kNoTerm)
        for (TermId n : sorted_by_name(kb, kb.subjects(t.prior_of, p))) roots.push_back(n);
  }
  std::vector<std::pair<int, bool>> observed;
  NetworkShape built;
  const NetworkShape* shape = &built;
  if (evidence.empty() && c.networks) {
    auto it = c.networks->find(roots);
    if (it == c.networks->end())
      it = c.networks->emplace(roots, shape_of(c, roots, {}, observed)).first;
    shape = &it->second;
  } else {
    built = shape_of(c, roots, evidence, observed);
  }
  const NetworkShape& g = *shape;
  const std::size_t action_nodes = g.action_nodes;
  // Every node read decides the answer, also when the network cannot be evaluated: removing the
  // link that closed a cycle, or giving a leaf a value, must re-evaluate this action.
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    ev.depends_on.push_back(g.nodes[i]);
    if (g.of[i] != kNoTerm) ev.depends_on.push_back(g.of[i]);
  }
  bool network_ok = g.ok;
  try {
    if (!g.ok) throw KnowledgeError(g.error);
    std::vector<double> values(g.nodes.size());
    for (std::size_t i = 0; i < g.nodes.size(); ++i) {
      bool stated = false;
      values[i] = value_of(c, g.nodes[i], g.of[i], stated);
      if (g.children[i].empty() && !stated)
        throw KnowledgeError(
            fmt::format("{}prior node {} has no sub-factors and no airet:valuePriorPlan",
                        where(kb, g.nodes[i]), kb.display(g.nodes[i])));
    }
    // A component that has a prior node in the action's network is one the action uses: out of
    // service, it refuses the action like any required part (a fault report only lowers E).
    for (std::size_t i = 0; i < action_nodes; ++i)
      if (g.of[i] != kNoTerm && !contains(used, g.of[i])) used.push_back(g.of[i]);
    a.factors.reserve(action_nodes);
    ev.nodes.assign(g.nodes.begin(), g.nodes.begin() + static_cast<std::ptrdiff_t>(action_nodes));
    ev.values.assign(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(action_nodes));
    for (std::size_t i = 0; i < action_nodes; ++i) {
      const int parent = g.first_parent[i];
      // A first parent is reached before its sub-factors: its name is already there.
      a.factors.push_back(Factor{g.names[i], values[i],
                                 parent < 0 ? what : g.names[static_cast<std::size_t>(parent)]});
    }
    const double action_value =
        ev.individual != kNoTerm ? kb.probability(ev.individual, t.value_prior_plan).value_or(1.0)
                                 : 1.0;
    if (roots.empty()) {
      a.reliability = 0.0;
    } else if (observed.empty()) {
      // Without evidence the network is a noisy-AND: E is the product over its distinct nodes.
      // Linear in the nodes; the same number variable elimination gives.
      double e = action_value;
      for (std::size_t i = 0; i < action_nodes; ++i) e *= values[i];
      a.reliability = e;
    } else {
      a.reliability =
          network_probability(c, g, action_nodes, g.root_index, action_value, values, observed);
    }
  } catch (const KnowledgeError& e) {
    network_ok = false;
    a.decidable = false;
    a.reliability = 0.0;
    a.factors.clear();
    ev.nodes.clear();
    ev.values.clear();
    std::string missing;
    if (std::string_view(e.what()).find("airet:valuePriorPlan") != std::string_view::npos)
      missing = "airet:valuePriorPlan";
    violations.push_back(Violation{"PriorNetwork", "PriorConstraint", what, std::nullopt,
                                   std::nullopt, fmt::format("not decidable: {}", e.what()),
                                   missing});
  }
  for (TermId p : used) {
    ev.depends_on.push_back(p);
    if (is_out_of_service(c, p)) {
      violations.push_back(Violation{
          "ComponentInService", "ComponentConstraint", local(kb, p), std::nullopt, std::nullopt,
          fmt::format("{} is out of service and {} needs it", local(kb, p), what), ""});
      continue;
    }
    if (!is_failed(c, p)) continue;
    const bool has_prior =
        network_ok &&
        std::any_of(g.of.begin(), g.of.begin() + static_cast<std::ptrdiff_t>(action_nodes),
                    [&](TermId of) { return of == p; });
    if (!has_prior)
      violations.push_back(Violation{
          "ComponentHealthy", "ComponentConstraint", local(kb, p), std::nullopt, std::nullopt,
          fmt::format("{} is failed and {} needs it", local(kb, p), what), ""});
  }
  if (roots.empty() && type != kNoTerm) {
    a.decidable = false;
    violations.push_back(Violation{
        "PriorOverPlansDeclared", "PriorConstraint", what, std::nullopt, std::nullopt,
        fmt::format("not decidable: no prior nodes (airet:hasPriorOverPlans) describe how likely "
                    "{} is to succeed",
                    what),
        "airet:hasPriorOverPlans"});
  }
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
