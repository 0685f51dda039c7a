#pragma once
// Internal state of a KnowledgeBase: the term table, the triple indices, entailment schema,
// provenance, subscriptions and the journal. Not part of the public API.
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "airet/knowledge/knowledge_base.hpp"

namespace airet::knowledge::detail {

inline std::uint64_t pair_key(TermId a, TermId b) {
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

struct TripleHash {
  std::size_t operator()(const Triple& t) const noexcept {
    std::uint64_t h = pair_key(t.subject, t.predicate) * 0x9E3779B97F4A7C15ULL;
    h ^= (static_cast<std::uint64_t>(t.object) + 0x632BE59BD9B4E019ULL) * 0xC2B2AE3D27D4EB4FULL;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

struct IdHash {
  std::size_t operator()(std::uint64_t k) const noexcept {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
};

inline constexpr std::uint8_t kAsserted = 1;
inline constexpr std::uint8_t kInferred = 2;

// Lets the term tables be searched with a string_view (no allocation per lookup).
struct StringHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const noexcept {
    return std::hash<std::string_view>{}(s);
  }
};
using TermTable = std::unordered_map<std::string, TermId, StringHash, std::equal_to<>>;

struct CompactLocation {
  std::uint32_t file = 0;  // index into Impl::files + 1; 0 = unknown
  std::uint32_t line = 0;
};

// Well-known term ids, interned when the KnowledgeBase is created.
struct WellKnown {
  TermId rdf_type, rdfs_subclass, rdfs_subproperty, rdfs_domain, rdfs_range, rdfs_class,
      rdf_property, owl_class, owl_equivalent_class, owl_equivalent_property, owl_inverse_of,
      owl_transitive, owl_symmetric, owl_imports, owl_ontology, owl_object_property,
      owl_datatype_property, owl_annotation_property, owl_named_individual, owl_thing,
      owl_restriction, xsd_string, xsd_double, xsd_decimal, xsd_integer, xsd_boolean,
      rdf_lang_string;
};

struct Subscriber {
  std::uint64_t id;
  TermId subject;  // kNoTerm: every subject
  ChangeCallback callback;
};

struct Impl {
  // ---- terms
  std::deque<Term> terms;  // deque: stable addresses; index = TermId
  TermTable iri_ids, blank_ids, literal_ids;
  std::string key_buffer;                                            // scratch for literal keys
  std::unordered_map<std::string, std::vector<TermId>> local_index;  // built lazily
  std::size_t local_indexed = 1;
  std::map<std::string, std::string> prefixes;  // prefix -> namespace IRI
  WellKnown wk{};

  // ---- triples
  std::unordered_map<Triple, std::uint8_t, TripleHash> facts;
  std::unordered_map<std::uint64_t, std::vector<TermId>, IdHash> sp_index, po_index;
  std::unordered_map<TermId, std::vector<TermId>> subject_predicates;
  std::unordered_map<Triple, CompactLocation, TripleHash> locations;
  std::size_t asserted_count = 0;
  std::size_t inferred_count = 0;

  // ---- entailment schema (recomputed from the asserted schema triples)
  std::unordered_map<TermId, std::vector<TermId>> class_supers, class_subs;  // strict, closed
  std::unordered_map<TermId, std::vector<TermId>> property_supers;           // strict, closed
  std::unordered_map<TermId, std::vector<TermId>> property_subs;             // strict, closed
  std::unordered_map<TermId, std::vector<TermId>> inverses, domains, ranges;
  std::unordered_map<TermId, std::vector<TermId>> domain_of_class, range_of_class;  // reverse
  std::unordered_set<TermId> transitive, symmetric;

  // ---- files and diagnostics
  std::vector<std::filesystem::path> files;
  std::vector<Diagnostic> diagnostics;
  double load_ms = 0;
  double entailment_ms = 0;

  // ---- updates
  std::uint64_t version = 0;
  std::unordered_map<TermId, std::uint64_t> subject_versions;
  std::vector<Subscriber> subscribers;
  std::shared_ptr<int> alive =
      std::make_shared<int>(0);  // subscriptions check it before cancelling
  std::uint64_t next_subscriber = 1;
  int journal_fd = -1;
  std::optional<std::filesystem::path> journal;

  Impl();
  ~Impl();

  // terms
  TermId intern_iri(std::string_view iri);
  TermId intern_blank(std::string_view label);
  TermId intern_literal(std::string_view lexical, TermId datatype, std::string_view language);
  TermId find_iri(std::string_view iri) const;
  void reserve(std::size_t more_triples);
  const Term& term(TermId id) const { return terms[id]; }
  bool is_literal(TermId id) const { return terms[id].kind == TermKind::Literal; }
  void build_local_index();

  // triples: low-level index maintenance
  bool insert(const Triple& t, std::uint8_t flag);  // true if the triple is new to the graph
  void erase(const Triple& t);
  std::uint8_t flags(const Triple& t) const {
    auto it = facts.find(t);
    return it == facts.end() ? 0 : it->second;
  }
  const std::vector<TermId>* objects(TermId s, TermId p) const {
    auto it = sp_index.find(pair_key(s, p));
    return it == sp_index.end() ? nullptr : &it->second;
  }
  const std::vector<TermId>* subjects(TermId p, TermId o) const {
    auto it = po_index.find(pair_key(p, o));
    return it == po_index.end() ? nullptr : &it->second;
  }

  // asserted triples, with provenance
  bool assert_triple(const Triple& t, CompactLocation where);

  // entailment (entailment.cpp)
  bool is_schema_predicate(TermId p) const;
  bool affects_schema(const Triple& t) const;
  void rebuild_schema();
  // Recomputes every inferred triple; returns the subjects whose facts changed.
  std::unordered_set<TermId> materialise_all();
  // Adds the consequences of newly asserted triples (monotonic); collects changed subjects.
  void materialise_from(std::vector<Triple> queue, std::unordered_set<TermId>* changed);
  // Delete-and-rederive after the asserted triples `removed` were erased (no schema change):
  // removes what may have depended on them, then puts back what still follows.
  void retract(const std::vector<Triple>& removed, std::unordered_set<TermId>* changed);
  bool derivable(const Triple& t) const;  // in one rule step from the current graph

  // provenance and messages
  std::optional<SourceLocation> location_of(const Triple& t) const;
  std::string where(const Triple& t) const;  // "FILE:LINE: " or "" when unknown
  std::string display(TermId id) const;
  std::string display(const Triple& t) const;
};

// Literal lexical-form checks (literal.cpp).
enum class LexicalKind : std::uint8_t { Unchecked, Number, Integer, Boolean, String };
LexicalKind lexical_kind(std::string_view datatype_iri);
// Returns an error message when the lexical form is invalid for the datatype, else empty; sets
// number/has_number for numeric datatypes.
std::string check_lexical(std::string_view lexical, std::string_view datatype_iri, double* number,
                          bool* has_number);
bool is_numeric_datatype(std::string_view datatype_iri);

// N-Triples term syntax, used by the journal and save_turtle().
std::string ntriples_term(const Impl& impl, TermId id);
std::string escape_ntriples(std::string_view text);

std::uint32_t crc32(std::string_view data);

}  // namespace airet::knowledge::detail
