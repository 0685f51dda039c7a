// Our own checks, independent of any DL reasoner: they catch the defects that broke the thesis's
// PMK ontology and the datatype mistakes a DL reasoner does not (or, with Konclude's datatype
// incompleteness, cannot reliably) see. They know RDF and OWL only: Airet's own rules (grippers,
// products, prior nodes) are the reasoner room's (airet/reasoner/model_check.hpp).
#include <algorithm>
#include <map>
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

  std::vector<Triple> asserted() const {
    std::vector<Triple> v;
    for (const auto& [t, f] : impl.facts)
      if (f.flags() & detail::kAsserted) v.push_back(t);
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
    for (const auto& t : triples) {
      const Term& o = impl.term(t.object);
      if (t.predicate == impl.wk.rdfs_range || t.predicate == impl.wk.rdf_type) continue;
      auto range_it = impl.ranges.find(t.predicate);
      // Ranges that are datatypes are kept out of impl.ranges only if literal; look them up here.
      (void)range_it;
      if (const auto ranges = impl.objects(t.predicate, impl.wk.rdfs_range)) {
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
            const bool floating_range =
                r == impl.wk.xsd_double || range.text == std::string(vocab::xsd) + "float";
            const bool bare_decimal = floating_range && o.datatype == impl.wk.xsd_decimal &&
                                      o.text.find_first_of("eE") == std::string::npos;
            if (want_number && bare_decimal && !compatible_number) {
              // The newcomer's mistake: `airet:width 0.07` in Turtle is an xsd:decimal.
              report(t, "datatype",
                     impl.display(t.predicate) + " of " + impl.display(t.subject) +
                         " is the xsd:decimal " + o.text + " (a bare " + o.text +
                         " in Turtle is one) where its range " + impl.display(r) +
                         " is expected; write \"" + o.text + "\"^^" + impl.display(r));
            } else if (want_number && is_number && !compatible_number) {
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
