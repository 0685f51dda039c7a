// Materialised entailment: the OWL 2 RL rules the reasoner needs (docs/knowledge.md lists them).
// The schema (class and property hierarchies, inverses, characteristics, domains and ranges) is
// read from the asserted triples and closed first; then every instance triple is pushed through
// the rules with a work list until nothing new follows. Adding facts is incremental (only the new
// triples go through the work list); removing facts or changing the schema recomputes.
#include <algorithm>
#include <chrono>
#include <unordered_set>

#include "impl.hpp"

namespace airet::knowledge::detail {

namespace {

// Strict reflexive-free transitive closure of a directed graph given as adjacency lists.
std::unordered_map<TermId, std::vector<TermId>> close(
    const std::unordered_map<TermId, std::vector<TermId>>& edges) {
  std::unordered_map<TermId, std::vector<TermId>> closed;
  for (const auto& [start, direct] : edges) {
    (void)direct;
    std::unordered_set<TermId> seen;
    std::vector<TermId> stack{start};
    std::vector<TermId> out;
    while (!stack.empty()) {
      const TermId at = stack.back();
      stack.pop_back();
      auto it = edges.find(at);
      if (it == edges.end()) continue;
      for (TermId next : it->second)
        if (seen.insert(next).second) {
          if (next != start) out.push_back(next);
          stack.push_back(next);
        }
    }
    if (!out.empty()) closed.emplace(start, std::move(out));
  }
  return closed;
}

void add_edge(std::unordered_map<TermId, std::vector<TermId>>& edges, TermId a, TermId b) {
  auto& v = edges[a];
  if (std::find(v.begin(), v.end(), b) == v.end()) v.push_back(b);
}

}  // namespace

bool Impl::is_schema_predicate(TermId p) const {
  return p == wk.rdfs_subclass || p == wk.rdfs_subproperty || p == wk.owl_equivalent_class ||
         p == wk.owl_equivalent_property || p == wk.owl_inverse_of || p == wk.rdfs_domain ||
         p == wk.rdfs_range;
}

bool Impl::affects_schema(const Triple& t) const {
  return is_schema_predicate(t.predicate) ||
         (t.predicate == wk.rdf_type &&
          (t.object == wk.owl_transitive || t.object == wk.owl_symmetric));
}

void Impl::rebuild_schema() {
  auto next = std::make_shared<Schema>();
  Schema& sc = *next;
  std::unordered_map<TermId, std::vector<TermId>> class_edges, property_edges;
  ranges.clear();
  for (const auto& [t, f] : facts) {
    if (!(f.flags() & kAsserted)) continue;
    if (t.predicate == wk.rdfs_subclass) {
      add_edge(class_edges, t.subject, t.object);
    } else if (t.predicate == wk.owl_equivalent_class) {
      add_edge(class_edges, t.subject, t.object);
      add_edge(class_edges, t.object, t.subject);
    } else if (t.predicate == wk.rdfs_subproperty) {
      add_edge(property_edges, t.subject, t.object);
    } else if (t.predicate == wk.owl_equivalent_property) {
      add_edge(property_edges, t.subject, t.object);
      add_edge(property_edges, t.object, t.subject);
    } else if (t.predicate == wk.owl_inverse_of) {
      add_edge(sc.inverses, t.subject, t.object);
      add_edge(sc.inverses, t.object, t.subject);
    } else if (t.predicate == wk.rdfs_domain) {
      add_edge(sc.domains, t.subject, t.object);
    } else if (t.predicate == wk.rdfs_range) {
      if (!is_literal(t.object)) add_edge(ranges, t.subject, t.object);
    } else if (t.predicate == wk.rdf_type) {
      if (t.object == wk.owl_transitive) sc.transitive.insert(t.subject);
      if (t.object == wk.owl_symmetric) sc.symmetric.insert(t.subject);
    }
  }
  sc.class_supers = close(class_edges);
  sc.property_supers = close(property_edges);
  // A property equivalent to (or a super-property of) a transitive/symmetric one does not inherit
  // the characteristic; but equivalent properties share it.
  for (const auto& [p, supers] : sc.property_supers)
    for (TermId q : supers) {
      // (an init-capture: clang 14 cannot capture a structured binding)
      const bool equivalent = [&, p = p] {
        auto it = sc.property_supers.find(q);
        return it != sc.property_supers.end() &&
               std::find(it->second.begin(), it->second.end(), p) != it->second.end();
      }();
      if (!equivalent) continue;
      if (sc.transitive.count(q)) sc.transitive.insert(p);
      if (sc.symmetric.count(q)) sc.symmetric.insert(p);
    }
  // Inverses carry over to equivalent properties through the sub-property rule at instance level.
  for (const auto& [c, supers] : sc.class_supers)
    for (TermId d : supers) sc.class_subs[d].push_back(c);
  for (const auto& [p, supers] : sc.property_supers)
    for (TermId q : supers) sc.property_subs[q].push_back(p);
  for (const auto& [p, classes] : sc.domains)
    for (TermId c : classes) sc.domain_of_class[c].push_back(p);
  for (const auto& [p, classes] : ranges)
    for (TermId c : classes) sc.range_of_class[c].push_back(p);
  sc.mark_rules(ranges, terms.size());
  schema = std::move(next);
}

void Schema::mark_rules(const std::unordered_map<TermId, std::vector<TermId>>& ranges,
                        std::size_t term_count) {
  // One byte per term says which rules can fire, so most triples skip the map lookups.
  rules.assign(term_count, 0);
  auto mark = [&](const std::unordered_map<TermId, std::vector<TermId>>& m, std::uint8_t bit) {
    for (const auto& [id, v] : m)
      if (!v.empty()) rules[id] |= bit;
  };
  mark(property_supers, kRuleSupers);
  mark(inverses, kRuleInverse);
  mark(domains, kRuleDomain);
  mark(ranges, kRuleRange);
  mark(class_supers, kRuleClassSupers);
  for (TermId p : symmetric) rules[p] |= kRuleSymmetric;
  for (TermId p : transitive) rules[p] |= kRuleTransitive;
}

bool Impl::derivable(const Triple& t) const {
  const Schema& sc = *schema;
  const TermId s = t.subject, q = t.predicate, o = t.object;
  auto present = [&](const Triple& x) { return flags(x) != 0; };
  if (q == wk.rdf_type) {
    if (const auto* subs = Schema::find(sc.class_subs, o))
      for (TermId d : *subs)
        if (present({s, q, d})) return true;
    if (const auto* props = Schema::find(sc.domain_of_class, o))
      for (TermId p : *props)
        if (objects(s, p)) return true;
    if (const auto* props = Schema::find(sc.range_of_class, o))
      for (TermId p : *props)
        if (subjects(p, s)) return true;
    return false;
  }
  if (const auto* subs = Schema::find(sc.property_subs, q))
    for (TermId p : *subs)
      if (present({s, p, o})) return true;
  if (!is_literal(o)) {
    if (const auto* inv = Schema::find(sc.inverses, q))
      for (TermId p : *inv)
        if (present({o, p, s})) return true;
    if (sc.symmetric.count(q) && present({o, q, s})) return true;
    if (sc.transitive.count(q))
      if (const auto mids = objects(s, q))
        for (TermId z : *mids)
          if (z != o && present({z, q, o})) return true;
  }
  return false;
}

void Impl::retract(const std::vector<Triple>& removed, std::unordered_set<TermId>* changed) {
  const Schema& sc = *schema;
  // Over-delete: every inferred-only triple reachable from the removed ones by a rule.
  std::unordered_set<Triple, TripleHash> doomed;
  std::vector<Triple> queue(removed.begin(), removed.end());
  auto consider = [&](const Triple& x) {
    if (flags(x) == kInferred && doomed.insert(x).second) queue.push_back(x);
  };
  std::vector<TermId> scratch;
  while (!queue.empty()) {
    const Triple t = queue.back();
    queue.pop_back();
    const TermId s = t.subject, p = t.predicate, o = t.object;
    if (p == wk.rdf_type) {
      if (const auto* supers = Schema::find(sc.class_supers, o))
        for (TermId d : *supers) consider({s, p, d});
      continue;
    }
    if (is_schema_predicate(p)) continue;
    if (const auto* supers = Schema::find(sc.property_supers, p))
      for (TermId q : *supers) consider({s, q, o});
    const bool resource_object = !is_literal(o);
    if (resource_object) {
      if (const auto* inv = Schema::find(sc.inverses, p))
        for (TermId q : *inv) consider({o, q, s});
      if (sc.symmetric.count(p)) consider({o, p, s});
      if (sc.transitive.count(p)) {
        if (const auto next = objects(o, p)) {
          scratch.assign(next->begin(), next->end());
          for (TermId z : scratch) consider({s, p, z});
        }
        if (const auto prev = subjects(p, s)) {
          scratch.assign(prev->begin(), prev->end());
          for (TermId w : scratch) consider({w, p, o});
        }
      }
      if (auto it = ranges.find(p); it != ranges.end())
        for (TermId c : it->second) consider({o, wk.rdf_type, c});
    }
    if (const auto* doms = Schema::find(sc.domains, p))
      for (TermId c : *doms) consider({s, wk.rdf_type, c});
  }
  for (const auto& t : doomed) erase(t);
  // Re-derive: what still follows in one step goes back, and its consequences with it.
  std::vector<Triple> candidates(doomed.begin(), doomed.end());
  candidates.insert(candidates.end(), removed.begin(), removed.end());
  std::vector<Triple> back;
  bool progress = true;
  std::unordered_set<Triple, TripleHash> restored;
  while (progress) {
    progress = false;
    for (const auto& t : candidates) {
      if (restored.count(t) || flags(t) != 0 || !derivable(t)) continue;
      insert(t, kInferred);
      restored.insert(t);
      back.push_back(t);
      progress = true;
    }
    if (!back.empty()) {
      materialise_from(std::move(back), nullptr);
      back.clear();
      // materialise_from may have restored other candidates through longer chains
      for (const auto& t : candidates)
        if (flags(t) != 0) restored.insert(t);
    }
  }
  if (changed) {
    for (const auto& t : doomed)
      if (flags(t) == 0) changed->insert(t.subject);
    for (const auto& t : removed) changed->insert(t.subject);
  }
}

void Impl::materialise_from(std::vector<Triple> queue, std::unordered_set<TermId>* changed) {
  const Schema& sc = *schema;
  auto derive = [&](const Triple& t) {
    if (is_literal(t.subject)) return;
    if (insert(t, kInferred)) {
      queue.push_back(t);
      if (changed) changed->insert(t.subject);
    }
  };
  std::vector<TermId> scratch;
  while (!queue.empty()) {
    const Triple t = queue.back();
    queue.pop_back();
    const TermId s = t.subject, p = t.predicate, o = t.object;
    if (p == wk.rdf_type) {
      // A type derived here needs no work of its own: the only rule on types is this one, and
      // the closed superclasses of a superclass D of o are among o's (and o itself), all
      // derived by this loop. (Queueing them made a deep hierarchy quadratic per individual.)
      if (sc.rules_of(o) & kRuleClassSupers)
        for (TermId d : sc.class_supers.find(o)->second) {
          const Triple x{s, p, d};
          if (!is_literal(s) && insert(x, kInferred) && changed) changed->insert(s);
        }
      continue;
    }
    const std::uint8_t rules = sc.rules_of(p);
    if (rules == 0) continue;  // also every schema predicate: closed in rebuild_schema()
    if (is_schema_predicate(p)) continue;
    if (rules & kRuleSupers)
      for (TermId q : sc.property_supers.find(p)->second) derive({s, q, o});
    const bool resource_object = !is_literal(o);
    if (resource_object) {
      if (rules & kRuleInverse)
        for (TermId q : sc.inverses.find(p)->second) derive({o, q, s});
      if (rules & kRuleSymmetric) derive({o, p, s});
    }
    if (resource_object && (rules & kRuleTransitive)) {
      if (const auto next = objects(o, p)) {
        scratch.assign(next->begin(), next->end());
        for (TermId z : scratch) derive({s, p, z});
      }
      if (const auto prev = subjects(p, s)) {
        scratch.assign(prev->begin(), prev->end());
        for (TermId w : scratch) derive({w, p, o});
      }
    }
    if (rules & kRuleDomain)
      for (TermId c : sc.domains.find(p)->second) derive({s, wk.rdf_type, c});
    if (resource_object && (rules & kRuleRange))
      for (TermId c : ranges.find(p)->second) derive({o, wk.rdf_type, c});
  }
}

std::unordered_set<TermId> Impl::materialise_all(bool report_changes) {
  const auto start = std::chrono::steady_clock::now();
  // Remember what was inferred to report which subjects changed.
  FactTable before;
  if (inferred_count > 0) {  // (a first load has nothing inferred yet)
    std::vector<Triple> inferred_only;
    for_each_triple([&](const Triple& t) {
      if (!facts.find_value(t)) inferred_only.push_back(t);
    });
    if (report_changes)
      for (const Triple& t : inferred_only) before.try_emplace(t, FactBits(1));
    for (const auto& t : inferred_only) erase(t);
  }
  inferred_count = 0;

  rebuild_schema();
  const Schema& sc = *schema;
  std::vector<Triple> queue;
  queue.reserve(facts.size());
  // Every triple left is asserted; in index order, a subject's triples come together.
  for_each_triple([&](const Triple& t) { queue.push_back(t); });
  // Schema closure as triples, so that queries on rdfs:subClassOf see the hierarchy.
  for (const auto& [c, supers] : sc.class_supers)
    for (TermId d : supers) insert({c, wk.rdfs_subclass, d}, kInferred);
  for (const auto& [p, supers] : sc.property_supers)
    for (TermId q : supers) insert({p, wk.rdfs_subproperty, q}, kInferred);
  materialise_from(std::move(queue), nullptr);
  compact_indexes();

  std::unordered_set<TermId> changed;
  if (report_changes) {
    for_each_triple([&](const Triple& t) {
      if (!facts.find_value(t) && !before.count(t)) changed.insert(t.subject);
    });
    for (const auto& [t, unused] : before) {
      (void)unused;
      if (flags(t) != kInferred) changed.insert(t.subject);
    }
  }
  entailment_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return changed;
}

}  // namespace airet::knowledge::detail
