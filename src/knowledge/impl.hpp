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
#include "flat_tables.hpp"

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

// MurmurHash3's 64-bit finaliser.
inline std::uint64_t mix64(std::uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdULL;
  k ^= k >> 33;
  k *= 0xc4ceb9fe1a85ec53ULL;
  k ^= k >> 33;
  return k;
}

// For keys of two 32-bit ids (high, low), and for single ids (high = 0). The tables take the slot
// from the top bits of the hash. The low id goes through Fibonacci hashing: term ids are dense,
// and the golden-ratio sequence spreads any run of them evenly over a table of any size, so
// probe runs stay shorter than with a random hash (fewer cache lines per lookup in a big store).
// The high id shifts that sequence by a random offset. (One multiplication by a constant near 1,
// as before, laid small ids ~370 apart onto the same slots.)
struct IdHash {
  std::size_t operator()(std::uint64_t k) const noexcept {
    return static_cast<std::size_t>((k & 0xFFFFFFFFU) * 0x9E3779B97F4A7C15ULL + mix64(k >> 32));
  }
};

// For (s,p) keys: the home slot is the subject's, so the few keys of one subject (its
// predicates) sit side by side (loading and entailment touch a subject's keys together: one or
// two cache misses instead of one per key). The subject id goes through Fibonacci hashing (see
// IdHash), so subjects do not pile up and the runs stay about as long as a subject's keys.
struct SubjectHash {
  std::size_t operator()(std::uint64_t k) const noexcept {
    return static_cast<std::size_t>((k >> 32) * 0x9E3779B97F4A7C15ULL);
  }
};

inline constexpr std::uint8_t kAsserted = 1;
inline constexpr std::uint8_t kInferred = 2;

inline std::uint32_t text_hash(std::string_view s) {
  const std::uint64_t h = std::hash<std::string_view>{}(s);
  return static_cast<std::uint32_t>(h ^ (h >> 32));
}

inline std::uint32_t literal_hash(std::string_view lexical, TermId datatype,
                                  std::string_view language) {
  std::uint64_t h = std::hash<std::string_view>{}(lexical) ^ (datatype * 0x9E3779B97F4A7C15ULL);
  if (!language.empty()) h ^= std::hash<std::string_view>{}(language)*0xC2B2AE3D27D4EB4FULL;
  h ^= h >> 29;
  return static_cast<std::uint32_t>(h ^ (h >> 32));
}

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

// Interning index: open addressing over term ids with their 32-bit hash; the key text lives in
// the Term itself, so an entry is 8 bytes and a lookup allocates nothing.
class TermIndex {
 public:
  template <class Equal>
  TermId find(std::uint32_t hash, Equal&& equal) const {
    if (slots_.empty()) return kNoTerm;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
      const Slot& s = slots_[i];
      if (s.id == kNoTerm) return kNoTerm;
      if (s.hash == hash && equal(s.id)) return s.id;
    }
  }
  void insert(std::uint32_t hash, TermId id);  // id must be absent
  void reserve(std::size_t n);
  [[nodiscard]] std::size_t size() const { return size_; }

 private:
  struct Slot {
    TermId id = kNoTerm;
    std::uint32_t hash = 0;
  };
  void rehash(std::size_t capacity);
  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

// Terms in fixed-size chunks: O(1) indexing (cheaper than std::deque's) and stable addresses.
class TermChunks {
 public:
  TermChunks() = default;
  TermChunks(const TermChunks& other) { *this = other; }
  TermChunks& operator=(const TermChunks& other) {
    if (this == &other) return *this;
    clear();
    for (std::size_t i = 0; i < other.size(); ++i) push_back(other[i]);
    return *this;
  }
  TermChunks(TermChunks&&) noexcept = default;
  TermChunks& operator=(TermChunks&&) noexcept = default;

  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  const Term& operator[](std::size_t i) const { return chunks_[i >> kShift][i & kMask]; }
  void push_back(Term term) {
    if ((size_ >> kShift) == chunks_.size()) chunks_.push_back(std::make_unique<Term[]>(kChunk));
    chunks_[size_ >> kShift][size_ & kMask] = std::move(term);
    ++size_;
  }
  void emplace_back() { push_back(Term{}); }
  void clear() {
    chunks_.clear();
    size_ = 0;
  }

 private:
  static constexpr std::size_t kShift = 8;
  static constexpr std::size_t kChunk = std::size_t{1} << kShift;
  static constexpr std::size_t kMask = kChunk - 1;
  std::vector<std::unique_ptr<Term[]>> chunks_;
  std::size_t size_ = 0;
};

// Terms frozen for sharing: snapshots and the knowledge bases restored from them read the same
// terms instead of copying every string. Never changed once shared.
struct TermBase {
  TermChunks terms;  // index = TermId; [0] is "no term"
  TermIndex iri, blank, literal;
  // Every IRI as (text_hash of its local name, id), sorted: local names found without a string
  // per IRI (an image's terms are indexed in one pass and a sort).
  std::vector<std::pair<std::uint32_t, TermId>> local_names;
};

// The term table: a shared frozen base plus the terms interned since (stable addresses, so
// `const Term&` stays valid while more terms are interned).
struct Unfilled {};  // tag: construct empty, to be filled by copy_state_from()

class TermStore {
 public:
  TermStore();
  explicit TermStore(Unfilled) {}
  [[nodiscard]] std::size_t size() const { return base_size_ + own_.size(); }
  const Term& operator[](std::size_t id) const {
    return id < base_size_ ? base_->terms[id] : own_[id - base_size_];
  }
  TermId find(TermKind kind, std::string_view text, TermId datatype, std::string_view language,
              std::uint32_t hash) const;
  TermId add(Term term, std::uint32_t hash);
  void reserve(std::size_t more_terms);
  // The terms as a shared base (a new one when terms were interned since the last freeze).
  [[nodiscard]] std::shared_ptr<const TermBase> frozen() const;
  // A base of the given terms ([0] is "no term"), indexed (a store image's terms).
  static std::shared_ptr<const TermBase> indexed(TermChunks terms);
  void reset_to(std::shared_ptr<const TermBase> base);
  // IRIs whose local name (after the last '#', '/' or ':') is `local`.
  [[nodiscard]] std::vector<TermId> with_local_name(std::string_view local) const;
  // Every local name with its IRIs.
  [[nodiscard]] std::unordered_map<std::string, std::vector<TermId>> all_local_names() const;

 private:
  TermIndex& index_of(TermKind kind);
  void build_own_local_index() const;

  std::shared_ptr<const TermBase> base_;
  std::size_t base_size_ = 0;
  TermChunks own_;
  TermIndex iri_, blank_, literal_;  // own terms only
  mutable std::unordered_map<std::string, std::vector<TermId>> own_local_;
  mutable std::size_t own_local_done_ = 0;
};

// Entailment rules that apply to a term, one bit each (Schema::rules, indexed by TermId).
inline constexpr std::uint8_t kRuleSupers = 1;        // property with super-properties
inline constexpr std::uint8_t kRuleInverse = 2;       // property with inverses
inline constexpr std::uint8_t kRuleSymmetric = 4;     // symmetric property
inline constexpr std::uint8_t kRuleTransitive = 8;    // transitive property
inline constexpr std::uint8_t kRuleDomain = 16;       // property with a domain
inline constexpr std::uint8_t kRuleRange = 32;        // property with a (class) range
inline constexpr std::uint8_t kRuleClassSupers = 64;  // class with superclasses

// The closed schema, rebuilt as a whole from the asserted schema triples (so copies of a
// knowledge base share it until one of them changes its schema).
struct Schema {
  std::unordered_map<TermId, std::vector<TermId>> class_supers, class_subs;  // strict, closed
  std::unordered_map<TermId, std::vector<TermId>> property_supers;           // strict, closed
  std::unordered_map<TermId, std::vector<TermId>> property_subs;             // strict, closed
  std::unordered_map<TermId, std::vector<TermId>> inverses, domains;
  std::unordered_map<TermId, std::vector<TermId>> domain_of_class, range_of_class;  // reverse
  std::unordered_set<TermId> transitive, symmetric;
  std::vector<std::uint8_t> rules;  // kRule* bits by TermId; ids past the end: none

  // Sets `rules` from the maps (every id below term_count; `ranges` is Impl::ranges).
  void mark_rules(const std::unordered_map<TermId, std::vector<TermId>>& ranges,
                  std::size_t term_count);
  [[nodiscard]] std::uint8_t rules_of(TermId id) const {
    return id < rules.size() ? rules[id] : std::uint8_t{0};
  }
  static const std::vector<TermId>* find(const std::unordered_map<TermId, std::vector<TermId>>& m,
                                         TermId id) {
    auto it = m.find(id);
    return it == m.end() ? nullptr : &it->second;
  }
};

struct Subscriber {
  std::uint64_t id;
  TermId subject;  // kNoTerm: every subject
  ChangeCallback callback;
};

// What the fact table keeps per triple, in the 4 bytes the 12-byte key leaves free in a 16-byte
// slot: the kAsserted/kInferred bits and, for a triple read from a file, the index of its
// location in Impl::locations (0: none). No second table keyed by triple for provenance.
struct FactBits {
  std::uint32_t word = 0;
  FactBits() = default;
  explicit FactBits(std::uint8_t flags) : word(flags) {}
  [[nodiscard]] std::uint8_t flags() const { return static_cast<std::uint8_t>(word & 3U); }
  [[nodiscard]] std::uint32_t location() const { return word >> 2; }
  void set_flags(std::uint8_t flags) { word = (word & ~3U) | flags; }
  void add_flags(std::uint8_t flags) { word |= flags; }
  void set_location(std::uint32_t index) { word = (word & 3U) | (index << 2); }
  static constexpr std::uint32_t kMaxLocation = (std::uint32_t{1} << 30) - 1;
};

using FactTable = FlatMap<Triple, FactBits, TripleHash>;
// Locations of asserted triples read from a file, indexed by FactBits::location(); [0] unused.
// Only appended to (an erased triple leaves its entry behind).
using LocationList = std::vector<CompactLocation>;
using IdIndex = IdListMap<IdHash>;
using SubjectIndex = IdListMap<SubjectHash>;

struct Impl {
  // ---- terms
  TermStore terms;
  std::map<std::string, std::string> prefixes;  // prefix -> namespace IRI
  WellKnown wk{};

  // ---- triples: flat tables (flat_tables.hpp), no heap node per triple
  // (copy-on-write: a snapshot and the knowledge bases restored from it share them)
  // The graph is the (s,p) lists: every triple, asserted or entailed, is one id in sp_index and
  // one in po_index. The fact table holds the asserted triples only (with their location), so
  // the entailed ones, about two thirds of a store, cost no slot there: a triple in the lists
  // but not in the table is inferred.
  Cow<FactTable> facts;             // asserted triple -> kAsserted, location index
  Cow<SubjectIndex> sp_index;       // (s,p) -> objects
  Cow<IdIndex> po_index;            // (p,o) -> subjects
  Cow<IdIndex> subject_predicates;  // s -> predicates with a non-empty (s,p) list
  Cow<LocationList> locations;      // of asserted triples read from a file (FactBits)
  std::size_t asserted_count = 0;
  std::size_t inferred_count = 0;

  // ---- entailment schema (recomputed from the asserted schema triples)
  std::shared_ptr<const Schema> schema = std::make_shared<Schema>();
  std::unordered_map<TermId, std::vector<TermId>> ranges;  // class ranges (also read by checks)

  // ---- files and diagnostics
  std::vector<std::filesystem::path> files;
  std::vector<Diagnostic> diagnostics;
  double load_ms = 0;
  double entailment_ms = 0;
  std::string image_status;     // what the image cache did in the last load (Stats::image_cache)
  std::size_t fresh_terms = 0;  // terms interned by the constructor

  // ---- updates
  std::uint64_t version = 0;
  std::unordered_map<TermId, std::uint64_t> subject_versions;
  // Not copied by snapshots: they belong to one KnowledgeBase object.
  std::vector<Subscriber> subscribers;
  std::shared_ptr<int> alive =
      std::make_shared<int>(0);  // subscriptions check it before cancelling
  std::uint64_t next_subscriber = 1;
  int journal_fd = -1;
  std::optional<std::filesystem::path> journal;

  // ---- restore(): which subjects may differ from a snapshot, so that restoring notifies
  // exactly those (caches such as the Reasoner's stay right) and versions never go back.
  std::uint64_t snapshot_id = 0;  // this state's id when it is a snapshot's
  // The snapshot this state was equal to (taken from, restored to, created from), 0 = none or
  // unknown; touched = subjects changed by updates since. Not copied by copy_state_from().
  mutable std::uint64_t origin = 0;
  mutable std::vector<TermId> touched;
  void touch(TermId subject) {
    if (origin == 0) return;
    touched.push_back(subject);
    if (touched.size() > 4096) forget_origin();  // many changes: restore() compares everything
  }
  void forget_origin() const {
    origin = 0;
    touched.clear();
  }

  Impl();
  explicit Impl(Unfilled) : terms(Unfilled{}) {}
  ~Impl();
  // Everything but subscribers and the journal, which belong to one KnowledgeBase object.
  void copy_state_from(const Impl& other);
  // As constructed: nothing loaded, interned, updated or journalled (what an image replaces).
  [[nodiscard]] bool is_fresh() const {
    return files.empty() && facts.empty() && sp_index.empty() && diagnostics.empty() &&
           version == 0 && journal_fd < 0 && terms.size() == fresh_terms;
  }

  // terms
  TermId intern_iri(std::string_view iri);
  TermId intern_blank(std::string_view label);
  TermId intern_literal(std::string_view lexical, TermId datatype, std::string_view language);
  TermId find_iri(std::string_view iri) const;
  void reserve(std::size_t more_triples);
  const Term& term(TermId id) const { return terms[id]; }
  bool is_literal(TermId id) const { return terms[id].kind == TermKind::Literal; }

  // triples: low-level index maintenance
  bool insert(const Triple& t, std::uint8_t flag) {  // true if the triple is new to the graph
    return add_flag(t, flag).second == 0;
  }
  // Adds the triple as asserted (kAsserted) or entailed (kInferred); an asserted triple stays
  // asserted. Returns its fact-table entry (asserted only; valid until the table changes) and
  // its flags before (0: new to the graph; adding kInferred to a present triple reads kInferred
  // whether or not it is asserted).
  std::pair<FactBits*, std::uint8_t> add_flag(const Triple& t, std::uint8_t flag);
  void erase(const Triple& t);
  // In the graph (asserted or entailed): one scan of the shorter of its two lists.
  bool contains(const Triple& t) const {
    const IdView objs = objects(t.subject, t.predicate);
    if (objs.size() <= 16) return std::find(objs.begin(), objs.end(), t.object) != objs.end();
    const IdView subs = subjects(t.predicate, t.object);
    if (subs.size() < objs.size())
      return std::find(subs.begin(), subs.end(), t.subject) != subs.end();
    return std::find(objs.begin(), objs.end(), t.object) != objs.end();
  }
  // kAsserted, kInferred (entailed only) or 0 (absent).
  std::uint8_t flags(const Triple& t) const {
    if (!contains(t)) return 0;
    return facts.find_value(t) ? kAsserted : kInferred;
  }
  // Every triple of the graph (asserted or entailed), in index order.
  template <class Fn>
  void for_each_triple(Fn&& fn) const {
    const SubjectIndex& sp = sp_index.get();
    for (const auto& [key, list] : sp) {
      const auto s = static_cast<TermId>(key >> 32);
      const auto p = static_cast<TermId>(key & 0xFFFFFFFFU);
      for (TermId o : sp.view(list)) fn(Triple{s, p, o});
    }
  }
  IdView objects(TermId s, TermId p) const { return sp_index.find_list(pair_key(s, p)); }
  IdView subjects(TermId p, TermId o) const { return po_index.find_list(pair_key(p, o)); }
  IdView predicates_of(TermId s) const { return subject_predicates.find_list(s); }
  // Lays the index lists out contiguously and fits the tables after a bulk load.
  void compact_indexes();

  // asserted triples, with provenance
  bool assert_triple(const Triple& t, CompactLocation where);

  // entailment (entailment.cpp)
  bool is_schema_predicate(TermId p) const;
  bool affects_schema(const Triple& t) const;
  void rebuild_schema();
  // Recomputes every inferred triple; returns the subjects whose facts changed (only when
  // report_changes: a fresh load has no one to tell).
  std::unordered_set<TermId> materialise_all(bool report_changes = true);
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
