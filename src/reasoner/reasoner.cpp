#include "airet/reasoner/reasoner.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <unordered_map>

#include <fmt/format.h>

#include "airet/bayes/learning.hpp"
#include "evaluate.hpp"
#include "terms.hpp"

namespace airet::reasoner {

using detail::Candidate;
using detail::Evaluation;
using knowledge::kNoTerm;
using knowledge::TermId;

std::optional<Task> parse_task(std::string_view text) {
  const auto task = airet::from_string<Task>(text);
  if (task == Task::idle) return std::nullopt;
  return task;
}

QueryError::QueryError(const std::string& message, std::string name,
                       std::vector<std::string> suggestions)
    : airet::Error(message, "query"),
      name_(std::move(name)),
      suggestions_(std::move(suggestions)) {}

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::vector<std::string> closest(std::string_view name, std::vector<std::string> candidates,
                                 std::size_t max_results = 3) {
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](const std::string& x, const std::string& y) {
                     return edit_distance(name, x) < edit_distance(name, y);
                   });
  if (candidates.size() > max_results) candidates.resize(max_results);
  return candidates;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none known)" : out;
}

}  // namespace

struct Reasoner::Impl {
  knowledge::KnowledgeBase& kb;
  Options options;
  detail::Terms terms;
  knowledge::Subscription subscription;

  std::vector<detail::Constraint> constraints;
  std::vector<detail::Requirement> requirements;
  std::vector<detail::TypeRule> type_rules;
  mutable detail::ApplicableCache applicable;
  // Network shapes by roots: forgotten when a change names one of their nodes.
  mutable detail::NetworkCache networks;
  // Component phases by candidate: forgotten when a change names a subject they read.
  mutable detail::ComponentCache components;
  bool constraints_dirty = true;
  // The structure phase (constraints, requirements, action types) is read once per knowledge
  // state: a notified change marks it dirty when structural; invalidate() (for loads, which are
  // not notified) only when the knowledge may differ from what was read: another version, or
  // another file parsed since.
  struct Fingerprint {
    std::uint64_t version = 0;
    std::size_t files = 0;
    bool operator==(const Fingerprint&) const = default;
  };
  std::optional<Fingerprint> structure_read_at;
  Fingerprint fingerprint() const { return {kb.version(), kb.loaded_files().size()}; }

  struct Entry {
    Query names;  // the query as local names
    Task task = Task::pick;
    TermId robot = kNoTerm, object = kNoTerm, target = kNoTerm;
    std::vector<detail::NodeEvidence> evidence;
    std::vector<TermId> depends_on;  // what the list of candidates depends on
    bool dirty = true;
    std::uint64_t generation = 0;
    std::vector<Candidate> candidates;
    std::vector<Evaluation> evaluations;
    std::vector<bool> evaluation_dirty;
  };
  std::unordered_map<std::string, Entry> cache;
  // For record_outcome: the prior nodes of each action last answered (not the whole evaluation:
  // copying its strings on every evaluation was a tenth of one).
  std::unordered_map<std::string, std::vector<TermId>> last_by_action;
  std::uint64_t evaluations = 0;

  Impl(knowledge::KnowledgeBase& k, Options o) : kb(k), options(o), terms(k) {
    subscription = kb.subscribe_all([this](const knowledge::Change& change) { on_change(change); });
  }

  // Every entry older than this generation is recomputed on its next use (O(1) invalidation).
  std::uint64_t generation = 0;

  void invalidate_all() {
    constraints_dirty = true;
    networks.clear();
    components.clear();
    structure_read_at.reset();
    ++generation;
  }

  // invalidate(): every answer is recomputed; the structure phase is read again unless the
  // knowledge is provably the one it was read from.
  void invalidate_answers() {
    ++generation;
    if (!structure_read_at || !(*structure_read_at == fingerprint())) invalidate_all();
  }

  // A change to a class, a constraint or a type can alter any answer; any other change only the
  // evaluations that read the changed subject.
  void on_change(const knowledge::Change& change) {
    bool structural = kb.is_instance_of(change.subject, terms.hard_constraint) ||
                      kb.is_instance_of(change.subject, terms.component_requirement) ||
                      kb.is_instance_of(change.subject, terms.owl_class) ||
                      !kb.subclasses(change.subject).empty();
    for (const auto& [kind, triple] : change.asserted) {
      const TermId p = triple.predicate;
      if (p == terms.rdf_type || p == terms.for_gripper_type || p == terms.for_product_shape ||
          p == terms.depends_on || p == terms.applies_to_action_type || p == terms.action_of)
        structural = true;
    }
    if (structural) {
      invalidate_all();
      return;
    }
    // Not structural: the structure phase read stays true for the knowledge after this change.
    if (structure_read_at && structure_read_at->version + 1 == change.version)
      structure_read_at->version = change.version;
    // A shape reads (node, hasPriorOverPlans) and (node, priorOf) only: a change to a node's
    // value, learning counts or health keeps it. Anything else (also a change known only as
    // "entailed facts changed") may touch what it read.
    bool shape_read = change.asserted.empty();
    // The component phase reads types (a structural change), parts and dependencies (airet:hasPart,
    // airet:dependsOn and their sub-properties) of its subjects, never a health, a prior value or
    // a comment: a fault report, a repair or a learned count keeps it (the in-service and health
    // checks run on every evaluation). Entailed parts that changed come as an empty `asserted`.
    bool component_read = change.asserted.empty();
    // The candidates read the robot's arms and base and the arms' grippers (and types: structural).
    bool candidates_read = change.asserted.empty();
    for (const auto& [kind, triple] : change.asserted) {
      const TermId p = triple.predicate;
      const bool value_only = p == terms.value_prior_plan || p == terms.failed_prior_plan ||
                              p == terms.learned_successes || p == terms.learned_failures ||
                              p == terms.has_health;
      if (triple.subject != change.subject || kb.is_subproperty_of(p, terms.has_part) ||
          kb.is_subproperty_of(p, terms.depends_on))
        component_read = true;
      if (triple.subject != change.subject || kb.is_subproperty_of(p, terms.has_arm) ||
          kb.is_subproperty_of(p, terms.has_gripper) ||
          kb.is_subproperty_of(p, terms.has_mobile_base))
        candidates_read = true;
      if (triple.subject != change.subject || !value_only ||
          kb.is_subproperty_of(p, terms.has_prior_over_plans) ||
          kb.is_subproperty_of(p, terms.prior_of))
        shape_read = true;
    }
    for (auto it = networks.begin(); shape_read && it != networks.end();) {
      const auto& nodes = it->second.nodes;
      if (std::find(nodes.begin(), nodes.end(), change.subject) != nodes.end())
        it = networks.erase(it);
      else
        ++it;
    }
    // The component phases read types and parts of their subjects: such a change forgets it.
    for (auto it = components.begin(); component_read && it != components.end();) {
      if (std::binary_search(it->second.reads.begin(), it->second.reads.end(), change.subject))
        it = components.erase(it);
      else
        ++it;
    }
    for (auto& [key, entry] : cache) {
      if (entry.dirty || entry.generation != generation) continue;
      // Otherwise the evaluations that read the subject (the robot and the arm are participants of
      // theirs) are made again below, the candidates kept.
      if (candidates_read &&
          std::binary_search(entry.depends_on.begin(), entry.depends_on.end(), change.subject)) {
        entry.dirty = true;
        continue;
      }
      for (std::size_t i = 0; i < entry.evaluations.size(); ++i) {
        const auto& deps = entry.evaluations[i].depends_on;
        if (std::binary_search(deps.begin(), deps.end(), change.subject))
          entry.evaluation_dirty[i] = true;
      }
    }
  }

  detail::Context context() const {
    return {kb,         terms,      options,   constraints, requirements,
            type_rules, applicable, &networks, &components};
  }

  std::vector<std::string> local_names_of(std::initializer_list<TermId> classes) const {
    std::vector<std::string> names;
    for (TermId cls : classes)
      for (TermId i : kb.instances_of(cls)) names.emplace_back(kb.local_name(i));
    return names;
  }

  TermId resolve(std::string_view name, std::string_view what,
                 std::initializer_list<TermId> expected) const {
    const TermId id = kb.resolve(name);
    if (id != kNoTerm && kb.term(id).kind == knowledge::TermKind::Iri &&
        (!kb.types(id).empty() || !kb.facts_about(id).empty()))  // types(): cheap, usual
      return id;
    auto suggestions = closest(name, local_names_of(expected));
    if (suggestions.empty()) suggestions = kb.closest_names(name);
    throw QueryError(
        fmt::format("unknown {} '{}'; closest names: {}", what, name, join(suggestions)),
        std::string(name), suggestions);
  }

  TermId resolve_robot(std::string_view name) const {
    const TermId id = resolve(name, "robot", {terms.robot_class, terms.tiago_class});
    if (kb.is_instance_of(id, terms.robot_class) || kb.is_instance_of(id, terms.tiago_class) ||
        !kb.objects(id, terms.has_arm).empty() || !kb.objects(id, terms.has_mobile_base).empty())
      return id;
    auto robots = closest(name, local_names_of({terms.robot_class, terms.tiago_class}));
    throw QueryError(fmt::format("'{}' is not a robot; robots: {}", name, join(robots)),
                     std::string(name), robots);
  }

  std::vector<detail::NodeEvidence> resolve_evidence(
      const std::vector<Observation>& observed) const {
    std::vector<detail::NodeEvidence> out;
    for (const Observation& o : observed) {
      const TermId id = resolve(o.component, "component", {terms.prior_over_plans});
      if (kb.is_instance_of(id, terms.prior_over_plans)) {
        out.push_back({id, o.works});
        continue;
      }
      const auto nodes = kb.subjects(terms.prior_of, id);
      if (nodes.empty())
        throw QueryError(
            fmt::format("'{}' has no prior node (airet:priorOf) to observe", o.component),
            o.component, {});
      for (TermId n : nodes) out.push_back({n, o.works});
    }
    return out;
  }

  // A component is an individual: not a class or a property (which also have names and facts).
  TermId resolve_component(std::string_view component) const {
    const Impl& m = *this;
    const TermId id = m.resolve(component, "component", {});
    const TermId owl_property =
        m.kb.find_iri(std::string(knowledge::vocab::owl) + "ObjectProperty");
    const TermId rdf_property = m.kb.find_iri(std::string(knowledge::vocab::rdf) + "Property");
    const bool is_term = m.kb.is_instance_of(id, m.terms.owl_class) ||
                         !m.kb.subclasses(id).empty() ||
                         (owl_property != kNoTerm && m.kb.is_instance_of(id, owl_property)) ||
                         (rdf_property != kNoTerm && m.kb.is_instance_of(id, rdf_property));
    if (!is_term) return id;
    std::vector<std::string> parts;
    for (TermId robot : m.kb.instances_of(m.terms.robot_class))
      for (TermId part : m.kb.objects(robot, m.terms.has_part))
        parts.emplace_back(m.kb.local_name(part));
    auto suggestions = closest(component, parts);
    throw QueryError(
        fmt::format("'{}' is a class or property, not a component; closest components: "
                    "{}",
                    component, join(suggestions)),
        std::string(component), suggestions);
  }

  void refresh(Entry& entry) {
    if (constraints_dirty) {
      constraints = detail::read_constraints(kb, terms);
      requirements = detail::read_requirements(kb, terms);
      type_rules = detail::read_type_rules(kb, terms);
      applicable.clear();
      constraints_dirty = false;
      structure_read_at = fingerprint();
    }
    const auto ctx = context();
    if (entry.dirty || entry.generation != generation) {
      entry.generation = generation;
      entry.candidates =
          detail::candidates(ctx, entry.task, entry.robot, entry.object, entry.target);
      entry.depends_on = {entry.robot};
      for (const auto& cand : entry.candidates)
        if (cand.arm != kNoTerm) entry.depends_on.push_back(cand.arm);
      std::sort(entry.depends_on.begin(), entry.depends_on.end());
      entry.depends_on.erase(std::unique(entry.depends_on.begin(), entry.depends_on.end()),
                             entry.depends_on.end());
      entry.evaluations.assign(entry.candidates.size(), Evaluation{});
      entry.evaluation_dirty.assign(entry.candidates.size(), true);
      entry.dirty = false;
    }
    for (std::size_t i = 0; i < entry.candidates.size(); ++i) {
      if (!entry.evaluation_dirty[i]) continue;
      entry.evaluations[i] = detail::evaluate(ctx, entry.candidates[i], entry.evidence);
      entry.evaluation_dirty[i] = false;
      ++evaluations;
      if (!entry.evaluations[i].action.id.empty()) {
        auto& nodes = last_by_action[entry.evaluations[i].action.id];
        nodes.assign(entry.evaluations[i].nodes.begin(), entry.evaluations[i].nodes.end());
      }
    }
  }
};

Reasoner::Reasoner(knowledge::KnowledgeBase& kb, Options options)
    : impl_(std::make_unique<Impl>(kb, options)) {}

Reasoner::~Reasoner() = default;

void Reasoner::invalidate() {
  impl_->invalidate_answers();
}

std::uint64_t Reasoner::evaluations() const {
  return impl_->evaluations;
}

knowledge::KnowledgeBase& Reasoner::knowledge() const {
  return impl_->kb;
}

const Options& Reasoner::options() const {
  return impl_->options;
}

void Reasoner::set_options(const Options& options) {
  impl_->options = options;
  impl_->cache.clear();
  impl_->last_by_action.clear();
  impl_->constraints_dirty = true;
  impl_->applicable.clear();
  impl_->networks.clear();
  impl_->components.clear();
}

Answer Reasoner::reason(const Query& query) {
  const auto start = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  if (query.task == Task::idle)
    throw QueryError("idle is no task to reason about (pick, place, move)", "", {});
  const TermId robot = m.resolve_robot(query.robot);
  const TermId object = query.task == Task::move
                            ? m.resolve(query.object, "destination",
                                        {m.terms.place_class, m.terms.shelf_class,
                                         m.terms.table_class, m.terms.basket_class})
                            : m.resolve(query.object, "object", {m.terms.product_class});
  TermId target = kNoTerm;
  if (query.task == Task::place && !query.target)
    throw QueryError("a place task needs a target (where the object goes)", "", {});
  if (query.target)
    target = m.resolve(
        *query.target, "target",
        {m.terms.place_class, m.terms.shelf_class, m.terms.table_class, m.terms.basket_class});
  auto evidence = m.resolve_evidence(query.evidence);

  std::string key = fmt::format("{}|{}|{}|{}", robot, static_cast<int>(query.task), object, target);
  for (const auto& e : evidence) key += fmt::format("|{}{}", e.node, e.works ? '+' : '-');
  auto [it, inserted] = m.cache.try_emplace(key);
  Impl::Entry& entry = it->second;
  if (inserted) {
    entry.task = query.task;
    entry.robot = robot;
    entry.object = object;
    entry.target = target;
    entry.evidence = std::move(evidence);
    entry.names.robot = m.kb.local_name(robot);
    entry.names.task = query.task;
    entry.names.object = m.kb.local_name(object);
    if (target != kNoTerm) entry.names.target = std::string(m.kb.local_name(target));
    for (const auto& o : query.evidence) entry.names.evidence.push_back(o);
  }
  m.refresh(entry);

  Answer answer;
  answer.query = entry.names;
  answer.actions.reserve(entry.evaluations.size());
  for (const auto& e : entry.evaluations) answer.actions.push_back(e.action);
  answer.idle_prior = m.options.idle_prior;
  const std::chrono::duration<double, std::micro> elapsed =
      std::chrono::steady_clock::now() - start;
  answer.elapsed_us = elapsed.count();
  return answer;
}

namespace {

TermId component_of(knowledge::KnowledgeBase& kb, const detail::Terms& t, TermId id) {
  if (kb.is_instance_of(id, t.prior_over_plans))
    if (const TermId of = kb.object(id, t.prior_of); of != kNoTerm) return of;
  return id;
}

}  // namespace

void Reasoner::report_fault(std::string_view component) {
  Impl& m = *impl_;
  const TermId id = component_of(m.kb, m.terms, m.resolve_component(component));
  // A component already known out of service stays so: a fault report says less.
  if (m.kb.object(id, m.terms.has_health) == m.terms.out_of_service) return;
  m.kb.set(id, m.terms.has_health, knowledge::Value::resource(m.terms.failed));
}

void Reasoner::report_out_of_service(std::string_view component) {
  Impl& m = *impl_;
  const TermId id = m.resolve_component(component);
  m.kb.set(component_of(m.kb, m.terms, id), m.terms.has_health,
           knowledge::Value::resource(m.terms.out_of_service));
}

void Reasoner::report_repair(std::string_view component) {
  Impl& m = *impl_;
  const TermId id = m.resolve_component(component);
  const TermId healthy = m.kb.iri(std::string(knowledge::vocab::airet) + "Healthy");
  m.kb.set(component_of(m.kb, m.terms, id), m.terms.has_health,
           knowledge::Value::resource(healthy));
}

bool Reasoner::record_outcome(std::string_view action_id, bool success) {
  Impl& m = *impl_;
  if (!m.options.learning) return false;
  const auto it = m.last_by_action.find(std::string(action_id));
  if (it == m.last_by_action.end()) {
    std::vector<std::string> known;
    for (const auto& [id, e] : m.last_by_action) known.push_back(id);
    auto suggestions = closest(action_id, known);
    throw QueryError(fmt::format("unknown action '{}' (an id from a previous answer); closest: {}",
                                 action_id, join(suggestions)),
                     std::string(action_id), suggestions);
  }
  const std::vector<TermId> nodes = it->second;  // copy: updates below refresh the map
  std::vector<TermId> learnable;
  std::vector<double> values;
  const auto ctx = m.context();
  for (TermId n : nodes) {
    if (!m.kb.probability(n, m.terms.value_prior_plan)) continue;  // a pure grouping node
    learnable.push_back(n);
    values.push_back(detail::node_value(ctx, n));
  }
  const auto blame =
      success ? std::vector<double>(values.size(), 0.0) : bayes::failure_responsibilities(values);
  for (std::size_t i = 0; i < learnable.size(); ++i) {
    const double worked = m.kb.number(learnable[i], m.terms.learned_successes).value_or(0.0);
    const double failed = m.kb.number(learnable[i], m.terms.learned_failures).value_or(0.0);
    m.kb.set(learnable[i], m.terms.learned_successes,
             knowledge::Value::number(worked + 1.0 - blame[i]));
    if (blame[i] > 0)
      m.kb.set(learnable[i], m.terms.learned_failures, knowledge::Value::number(failed + blame[i]));
  }
  return true;
}

}  // namespace airet::reasoner
