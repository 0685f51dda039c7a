// Our own checks, independent of any DL reasoner: they catch the defects that broke the thesis's
// PMK ontology and the numeric mistakes a DL reasoner does not (or, with Konclude's datatype
// incompleteness, cannot reliably) see.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <unordered_set>

#include "airet/knowledge/vocabulary.hpp"
#include "impl.hpp"

namespace airet::knowledge {

using detail::Impl;

namespace {

bool starts_with(const std::string& s, std::string_view prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

bool builtin(const std::string& iri) {
  return starts_with(iri, vocab::owl) || starts_with(iri, vocab::rdf) ||
         starts_with(iri, vocab::rdfs) || starts_with(iri, vocab::xsd);
}

struct Checker {
  const Impl& impl;
  std::vector<Diagnostic> out;

  TermId airet(std::string_view local) const {
    return impl.find_iri(std::string(vocab::airet) + std::string(local));
  }

  // Earliest asserted location for each term, by role.
  void report(const Triple& t, std::string check, std::string message,
              Severity severity = Severity::Error) {
    Diagnostic d{severity, {}, 0, std::move(check), std::move(message)};
    if (auto loc = impl.location_of(t)) {
      d.file = loc->file;
      d.line = loc->line;
    }
    out.push_back(std::move(d));
  }

  // Location where a subject is first described (for "missing" diagnostics).
  std::optional<Triple> first_triple_about(TermId s) const {
    std::optional<Triple> best;
    std::optional<SourceLocation> best_loc;
    auto it = impl.subject_predicates.find(s);
    if (it == impl.subject_predicates.end()) return best;
    for (TermId p : it->second)
      if (const auto* objs = impl.objects(s, p))
        for (TermId o : *objs) {
          const Triple t{s, p, o};
          auto loc = impl.location_of(t);
          if (!loc) continue;
          if (!best_loc ||
              std::pair(loc->file, loc->line) < std::pair(best_loc->file, best_loc->line)) {
            best = t;
            best_loc = loc;
          }
        }
    return best;
  }

  std::vector<Triple> asserted() const {
    std::vector<Triple> v;
    for (const auto& [t, f] : impl.facts)
      if (f & detail::kAsserted) v.push_back(t);
    return v;
  }

  bool is_user_datatype(TermId range) const {
    const TermId datatype = impl.find_iri(std::string(vocab::rdfs) + "Datatype");
    return datatype != kNoTerm && impl.flags({range, impl.wk.rdf_type, datatype}) != 0;
  }

  bool ours(TermId id) const {
    const Term& t = impl.term(id);
    return t.kind == TermKind::Iri &&
           (starts_with(t.text, vocab::airet) || starts_with(t.text, vocab::lab));
  }

  // ---- a term used but never declared (in our namespaces) ----
  void undeclared(const std::vector<Triple>& triples) {
    std::unordered_set<TermId> declared;
    for (const auto& t : triples)
      if (t.predicate == impl.wk.rdf_type) declared.insert(t.subject);
    // First use of each undeclared term, in file and line order.
    std::map<TermId, std::pair<std::pair<std::string, unsigned>, Triple>> first_use;
    auto consider = [&](TermId id, const Triple& t) {
      if (!ours(id) || declared.count(id)) return;
      auto loc = impl.location_of(t);
      const auto key = loc ? std::pair(loc->file, loc->line) : std::pair(std::string(), 0U);
      auto it = first_use.find(id);
      if (it == first_use.end() || key < it->second.first) first_use[id] = {key, t};
    };
    for (const auto& t : triples) {
      consider(t.subject, t);
      consider(t.predicate, t);
      consider(t.object, t);
    }
    for (const auto& [id, use] : first_use)
      report(use.second, "undeclared",
             impl.display(id) + " is used but never declared (no rdf:type for it in any file)");
  }

  // ---- datatype mismatches ----
  void datatypes(const std::vector<Triple>& triples) {
    static const char* quantity_names[] = {
        "width",        "height",      "depth",      "mass",           "gripMaxWidth",
        "gripMinWidth", "gripPayload", "armPayload", "valuePriorPlan", "failedPriorPlan"};
    std::unordered_set<TermId> numeric_properties;
    for (const char* n : quantity_names)
      if (TermId p = airet(n)) numeric_properties.insert(p);
    for (const auto& t : triples) {
      const Term& o = impl.term(t.object);
      if (t.predicate == impl.wk.rdfs_range || t.predicate == impl.wk.rdf_type) continue;
      if (numeric_properties.count(t.predicate) &&
          (o.kind != TermKind::Literal || !detail::is_numeric_datatype(impl.term(o.datatype).text)))
        report(t, "datatype",
               impl.display(t.predicate) + " of " + impl.display(t.subject) +
                   " must be a number (xsd:double), not " + impl.display(t.object));
      auto range_it = impl.ranges.find(t.predicate);
      // Ranges that are datatypes are kept out of impl.ranges only if literal; look them up here.
      (void)range_it;
      if (const auto* ranges = impl.objects(t.predicate, impl.wk.rdfs_range)) {
        for (TermId r : *ranges) {
          const Term& range = impl.term(r);
          if (range.kind != TermKind::Iri) continue;
          const bool datatype_range = starts_with(range.text, vocab::xsd) ||
                                      r == impl.wk.rdf_lang_string ||
                                      range.text == std::string(vocab::rdfs) + "Literal";
          if (datatype_range) {
            if (range.text == std::string(vocab::rdfs) + "Literal") {
              if (o.kind != TermKind::Literal)
                report(t, "datatype",
                       impl.display(t.predicate) + " expects a literal, got " +
                           impl.display(t.object));
              continue;
            }
            if (o.kind != TermKind::Literal) {
              report(t, "datatype",
                     impl.display(t.predicate) + " has range " + impl.display(r) +
                         " but the value " + impl.display(t.object) + " is not a literal");
              continue;
            }
            const bool want_number = detail::is_numeric_datatype(range.text);
            const std::string& got = impl.term(o.datatype).text;
            const bool is_number = detail::is_numeric_datatype(got);
            // OWL keeps the value spaces of xsd:double, xsd:float and xsd:decimal apart (a
            // reasoner finds 0.15, which Turtle types xsd:decimal, inconsistent with a range
            // xsd:double); integers are decimals.
            const bool integer_range =
                detail::lexical_kind(range.text) == detail::LexicalKind::Integer;
            const bool compatible_number =
                o.datatype == r ||
                (range.text == std::string(vocab::xsd) + "decimal" &&
                 detail::lexical_kind(got) == detail::LexicalKind::Integer) ||
                (integer_range && detail::lexical_kind(got) == detail::LexicalKind::Integer);
            if (want_number && is_number && !compatible_number) {
              report(t, "datatype",
                     impl.display(t.predicate) + " of " + impl.display(t.subject) + " has range " +
                         impl.display(r) + " but " + impl.display(t.object) + " is " +
                         impl.display(o.datatype) +
                         " (Turtle types a bare 0.15 as xsd:decimal); write \"" + o.text + "\"^^" +
                         impl.display(r));
            } else if ((want_number && !is_number) ||
                       (!want_number && o.datatype != r &&
                        !(r == impl.wk.xsd_string && o.datatype == impl.wk.rdf_lang_string)))
              report(t, "datatype",
                     impl.display(t.predicate) + " of " + impl.display(t.subject) + " has range " +
                         impl.display(r) + " but the value is " + impl.display(t.object));
          } else if (is_user_datatype(r)) {
            // rdfs:Datatype (e.g. an owl:onDatatype restriction): a data range, not a class
            if (o.kind != TermKind::Literal)
              report(t, "datatype",
                     impl.display(t.predicate) + " has the datatype " + impl.display(r) +
                         " as range but the value " + impl.display(t.object) + " is not a literal");
          } else if (o.kind == TermKind::Literal && !builtin(range.text)) {
            report(t, "datatype",
                   impl.display(t.predicate) + " has the class " + impl.display(r) +
                       " as range but the value " + impl.display(t.object) + " is a literal");
          }
        }
      }
    }
  }

  // ---- priors outside [0, 1] ----
  void priors(const std::vector<Triple>& triples) {
    const TermId value = airet("valuePriorPlan"), failed = airet("failedPriorPlan");
    for (const auto& t : triples) {
      if (t.predicate == kNoTerm || (t.predicate != value && t.predicate != failed)) continue;
      const Term& o = impl.term(t.object);
      if (!o.has_number) continue;  // reported by datatypes()
      if (!std::isfinite(o.number))
        report(t, "prior-range",
               impl.display(t.predicate) + " of " + impl.display(t.subject) + " is " + o.text +
                   ": a prior must be a finite number in [0, 1]");
      else if (!(o.number >= 0.0 && o.number <= 1.0))
        report(t, "prior-range",
               impl.display(t.predicate) + " of " + impl.display(t.subject) + " is " + o.text +
                   ", outside [0, 1]");
    }
  }

  // ---- negative or missing dimensions ----
  void dimensions(const std::vector<Triple>& triples) {
    static const char* names[] = {"width",        "height",       "depth",       "mass",
                                  "gripMaxWidth", "gripMinWidth", "gripPayload", "armPayload"};
    std::unordered_set<TermId> quantities;
    for (const char* n : names)
      if (TermId p = airet(n)) quantities.insert(p);
    for (const auto& t : triples) {
      if (!quantities.count(t.predicate)) continue;
      const Term& o = impl.term(t.object);
      if (o.has_number && !std::isfinite(o.number))
        report(t, "dimension",
               impl.display(t.predicate) + " of " + impl.display(t.subject) + " is " + o.text +
                   ": a quantity must be a finite number");
      else if (o.has_number && o.number < 0)
        report(t, "dimension",
               impl.display(t.predicate) + " of " + impl.display(t.subject) + " is negative (" +
                   o.text + ")");
    }
    auto require = [&](TermId cls, std::vector<std::string_view> any_of, const char* what) {
      if (cls == kNoTerm) return;
      const auto* members = impl.subjects(impl.wk.rdf_type, cls);
      if (!members) return;
      std::vector<TermId> sorted(members->begin(), members->end());
      std::sort(sorted.begin(), sorted.end());
      for (TermId ind : sorted) {
        if (impl.term(ind).kind != TermKind::Iri) continue;
        // Only individuals (not classes typed by punning): something declared it.
        bool present = false;
        std::string wanted;
        for (auto name : any_of) {
          wanted += (wanted.empty() ? "" : " or ") + std::string("airet:") + std::string(name);
          const TermId p = airet(name);
          if (p && impl.objects(ind, p) && !impl.objects(ind, p)->empty()) present = true;
        }
        if (present) continue;
        auto where = first_triple_about(ind);
        Diagnostic d{Severity::Error,
                     {},
                     0,
                     "dimension",
                     impl.display(ind) + " (" + what + ") has no " + wanted};
        if (where)
          if (auto loc = impl.location_of(*where)) {
            d.file = loc->file;
            d.line = loc->line;
          }
        out.push_back(std::move(d));
      }
    };
    const TermId product = airet("Product");
    require(product, {"width"}, "a product");
    require(product, {"height"}, "a product");
    require(product, {"depth"}, "a product");
    require(airet("ServoElectricGripper"), {"gripMaxWidth"}, "a servo-electric gripper");
    require(airet("VacuumGripper"), {"gripMinWidth"}, "a vacuum gripper");
    require(airet("Gripper"), {"gripMaxWidth", "gripMinWidth"}, "a gripper");
    (void)triples;
  }

  // ---- cycles in hasPriorOverPlans ----
  void prior_cycles(const std::vector<Triple>& triples) {
    const TermId has_prior = airet("hasPriorOverPlans");
    if (has_prior == kNoTerm) return;
    std::map<TermId, std::vector<TermId>> edges;
    for (const auto& t : triples)
      if (t.predicate == has_prior) edges[t.subject].push_back(t.object);
    for (auto& [s, v] : edges) std::sort(v.begin(), v.end());
    std::map<TermId, int> state;  // 0 new, 1 on stack, 2 done
    std::vector<TermId> path;
    std::set<std::vector<TermId>> reported;
    std::function<void(TermId)> visit = [&](TermId at) {
      state[at] = 1;
      path.push_back(at);
      for (TermId next : edges[at]) {
        if (state[next] == 1) {
          auto from = std::find(path.begin(), path.end(), next);
          std::vector<TermId> cycle(from, path.end());
          auto canon = cycle;
          std::rotate(canon.begin(), std::min_element(canon.begin(), canon.end()), canon.end());
          if (!reported.insert(canon).second) continue;
          std::string text;
          for (TermId c : cycle) text += impl.display(c) + " -> ";
          text += impl.display(next);
          report({at, has_prior, next}, "prior-cycle",
                 "cycle in airet:hasPriorOverPlans: " + text + " (the priors must form a DAG)");
        } else if (state[next] == 0) {
          visit(next);
        }
      }
      path.pop_back();
      state[at] = 2;
    };
    for (const auto& [s, v] : edges)
      if (state[s] == 0) visit(s);
  }

  // ---- an IRI used both as a class and as a property ----
  void class_and_property(const std::vector<Triple>& triples) {
    const auto& wk = impl.wk;
    std::map<TermId, Triple> as_class, as_property;
    auto note = [](std::map<TermId, Triple>& m, TermId id, const Triple& t) {
      m.try_emplace(id, t);
    };
    for (const auto& t : triples) {
      if (impl.term(t.predicate).kind == TermKind::Iri && !builtin(impl.term(t.predicate).text))
        note(as_property, t.predicate, t);
      if (t.predicate == wk.rdf_type) {
        if (t.object == wk.owl_class || t.object == wk.rdfs_class)
          note(as_class, t.subject, t);
        else if (t.object == wk.owl_object_property || t.object == wk.owl_datatype_property ||
                 t.object == wk.owl_annotation_property || t.object == wk.rdf_property ||
                 t.object == wk.owl_transitive || t.object == wk.owl_symmetric)
          note(as_property, t.subject, t);
        else
          note(as_class, t.object, t);
      } else if (t.predicate == wk.rdfs_subclass || t.predicate == wk.owl_equivalent_class) {
        note(as_class, t.subject, t);
        note(as_class, t.object, t);
      } else if (t.predicate == wk.rdfs_subproperty || t.predicate == wk.owl_inverse_of ||
                 t.predicate == wk.owl_equivalent_property) {
        note(as_property, t.subject, t);
        note(as_property, t.object, t);
      } else if (t.predicate == wk.rdfs_domain) {
        note(as_property, t.subject, t);
        note(as_class, t.object, t);
      }
    }
    for (const auto& [id, t] : as_class) {
      const Term& term = impl.term(id);
      if (term.kind != TermKind::Iri || builtin(term.text)) continue;
      auto p = as_property.find(id);
      if (p == as_property.end()) continue;
      std::string where_property;
      if (auto loc = impl.location_of(p->second))
        where_property = " (" + loc->file + ":" + std::to_string(loc->line) + ")";
      report(t, "class-property",
             impl.display(id) + " is used both as a class (" + impl.display(t) +
                 ") and as a property (" + impl.display(p->second) + where_property + ")");
    }
  }
};

}  // namespace

std::vector<Diagnostic> KnowledgeBase::validate() const {
  Checker c{*impl_, {}};
  for (const auto& d : impl_->diagnostics) c.out.push_back(d);
  const auto triples = c.asserted();
  c.undeclared(triples);
  c.datatypes(triples);
  c.priors(triples);
  c.dimensions(triples);
  c.prior_cycles(triples);
  c.class_and_property(triples);
  std::stable_sort(c.out.begin(), c.out.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.file, a.line) < std::tie(b.file, b.line);
  });
  // The same defect found twice (e.g. a datatype error at load and in the range check).
  c.out.erase(std::unique(c.out.begin(), c.out.end(),
                          [](const Diagnostic& a, const Diagnostic& b) {
                            return a.file == b.file && a.line == b.line && a.message == b.message;
                          }),
              c.out.end());
  return c.out;
}

}  // namespace airet::knowledge
