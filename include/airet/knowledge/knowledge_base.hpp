#pragma once
// The knowledge base: an in-memory RDF graph with interned terms, the entailments the reasoner
// needs materialised (see docs/knowledge.md for the rules), typed value access, run-time updates
// with change notification, and an fsync'd journal so that acknowledged updates survive a crash.
//
// Units (docs/ontology.md): lengths in metres, masses in kilograms, priors are probabilities in
// [0, 1]. number() returns the stored value unchanged; the ontology states the unit.
//
// Thread safety: none inside. Readers may share a const KnowledgeBase; updates need exclusive
// access.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "airet/knowledge/diagnostic.hpp"

namespace airet::knowledge {

namespace detail {
struct Impl;
}

// Interned term id. 0 is "no term"; ids are stable for the lifetime of a KnowledgeBase.
using TermId = std::uint32_t;
inline constexpr TermId kNoTerm = 0;

enum class TermKind : std::uint8_t { Iri, Blank, Literal };

struct Term {
  TermKind kind = TermKind::Iri;
  std::string text;           // full IRI, blank-node label, or literal lexical form
  TermId datatype = kNoTerm;  // literals: datatype IRI (xsd:string when plain)
  std::string language;       // literals: language tag, else empty
  bool has_number = false;    // literal whose lexical form is a valid number of its datatype
  double number = 0;          //   ... and its value
};

struct Triple {
  TermId subject = kNoTerm;
  TermId predicate = kNoTerm;
  TermId object = kNoTerm;
  friend bool operator==(const Triple&, const Triple&) = default;
};

enum class Origin : std::uint8_t { Asserted, Inferred };

struct Fact {
  Triple triple;
  Origin origin = Origin::Asserted;  // asserted wins when a triple is both asserted and entailed
};

enum class Syntax : std::uint8_t { Guess, Turtle, NTriples, RdfXml };

struct LoadOptions {
  // Follow owl:imports to local files: first the catalogs (Protégé's catalog-v001.xml; the one
  // beside each loaded file is read automatically), then a sibling file whose name matches the
  // import IRI's last segment (with .ttl, .owl, .rdf, .nt). Never the network. An import that
  // cannot be resolved is an error.
  bool follow_imports = true;
  std::vector<std::filesystem::path> catalogs;
  // When false, syntax and import errors are collected (diagnostics()) and loading continues
  // with the next file; when true the first one throws KnowledgeError.
  bool throw_on_error = true;
  // Guards against hostile input (deep nesting, huge files).
  std::size_t max_nesting_depth = 256;
  std::size_t max_file_bytes = std::size_t{256} << 20;
  // Journal replayed after loading and appended to by every update (see open_journal()).
  std::optional<std::filesystem::path> journal;
  // Folder of the image cache (docs/knowledge.md, "Image cache"), e.g. default_image_cache();
  // empty: none. A load into an empty knowledge base that asks the file system the same
  // questions and gets the same answers as an earlier one (same paths, same bytes in every file
  // read, same folder listings, same options, same working folder) takes that load's image
  // instead of parsing; a load without errors leaves its image there. Never an error: a cache
  // that cannot be used is said in Stats::image_cache and the files are parsed.
  std::filesystem::path image_cache;
};

// $AIRET_CACHE_DIR, else $XDG_CACHE_HOME/airet, else $HOME/.cache/airet; empty when
// AIRET_CACHE_DIR is "off" or nothing is set.
[[nodiscard]] std::filesystem::path default_image_cache();

struct Stats {
  std::size_t asserted_triples = 0;
  std::size_t inferred_triples = 0;
  std::size_t terms = 0;
  std::size_t classes = 0;      // named classes (declared or used as a class)
  std::size_t properties = 0;   // named properties (declared or used as a predicate)
  std::size_t individuals = 0;  // named subjects typed with a class that is not an OWL/RDF built-in
  std::size_t files = 0;
  double load_ms = 0;        // parse + entailment of the last load() call
  double entailment_ms = 0;  // part of load_ms spent materialising
  // What the image cache did in the last load: "loaded from FILE", "written to FILE", or why
  // it was not used; empty without LoadOptions::image_cache.
  std::string image_cache;
};

// A literal or resource value for the update API.
class Value {
 public:
  static Value resource(TermId term);
  static Value number(double value);         // xsd:double
  static Value integer(std::int64_t value);  // xsd:integer
  static Value boolean(bool value);          // xsd:boolean
  static Value text(std::string value);      // xsd:string
  static Value literal(std::string lexical, std::string datatype_iri);

  enum class Kind : std::uint8_t { Resource, Literal };
  [[nodiscard]] Kind kind() const { return kind_; }
  [[nodiscard]] TermId term() const { return term_; }
  [[nodiscard]] const std::string& lexical() const { return lexical_; }
  [[nodiscard]] const std::string& datatype_iri() const { return datatype_; }

 private:
  Kind kind_ = Kind::Resource;
  TermId term_ = kNoTerm;
  std::string lexical_;
  std::string datatype_;
};

enum class ChangeKind : std::uint8_t { Added, Removed };

// One asserted triple added or removed by an update (entailed changes are not listed one by one;
// the subjects whose entailed facts changed are notified with an empty `asserted` list).
struct Change {
  TermId subject = kNoTerm;
  std::uint64_t version = 0;  // the global version after the update
  std::vector<std::pair<ChangeKind, Triple>> asserted;
};

using ChangeCallback = std::function<void(const Change&)>;

// Returned by subscribe(); unsubscribes when destroyed.
class Subscription {
 public:
  Subscription() = default;
  Subscription(Subscription&&) noexcept;
  Subscription& operator=(Subscription&&) noexcept;
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;
  ~Subscription();
  void reset();

 private:
  friend class KnowledgeBase;
  std::function<void()> cancel_;
};

class KnowledgeBase;

// A frozen copy of a knowledge base's state: terms, asserted and inferred triples with their
// provenance, versions, diagnostics. Cheap to copy (shared, immutable); see
// KnowledgeBase::snapshot().
class Snapshot {
 public:
  Snapshot() = default;
  [[nodiscard]] bool empty() const { return state_ == nullptr; }

 private:
  friend class KnowledgeBase;
  std::shared_ptr<const detail::Impl> state_;
};

class KnowledgeBase {
 public:
  KnowledgeBase();
  ~KnowledgeBase();
  KnowledgeBase(KnowledgeBase&&) noexcept;
  KnowledgeBase& operator=(KnowledgeBase&&) noexcept;
  KnowledgeBase(const KnowledgeBase&) = delete;
  KnowledgeBase& operator=(const KnowledgeBase&) = delete;

  // ---- loading ------------------------------------------------------------------------------
  // Files or folders (folders: every *.ttl, *.nt, *.owl, *.rdf, *.xml file except catalogs, in
  // name order, not recursive). Materialises entailment afterwards and replays the journal if
  // options.journal is set. Throws KnowledgeError "FILE:LINE: what" (unless throw_on_error is
  // false).
  static KnowledgeBase load(const std::vector<std::filesystem::path>& paths,
                            const LoadOptions& options = {});
  void load_paths(const std::vector<std::filesystem::path>& paths, const LoadOptions& options = {});
  // Parses text as if it were the file `name` (for tests and fuzzing).
  void load_text(std::string_view text, Syntax syntax, const std::string& name = "<text>",
                 const LoadOptions& options = {});
  // Errors and warnings met while loading (syntax, imports, literal lexical forms).
  [[nodiscard]] const std::vector<Diagnostic>& diagnostics() const;
  // Files actually read (including resolved imports), in load order.
  [[nodiscard]] std::vector<std::filesystem::path> loaded_files() const;

  // ---- terms --------------------------------------------------------------------------------
  [[nodiscard]] TermId iri(std::string_view full_iri);             // interns
  [[nodiscard]] TermId find_iri(std::string_view full_iri) const;  // kNoTerm if unknown
  [[nodiscard]] const Term& term(TermId id) const;
  [[nodiscard]] std::string_view local_name(TermId id) const;  // after the last '#', '/' or ':'
  // Prefixed name when a prefix is known ("lab:Tiago1"), else <full IRI>; literals in Turtle form.
  [[nodiscard]] std::string display(TermId id) const;
  // Namespace prefixes known (from the files read, plus rdf rdfs owl xsd airet lab cora ...).
  [[nodiscard]] std::optional<std::string> prefix_iri(std::string_view prefix) const;

  // ---- names --------------------------------------------------------------------------------
  // Local name ("Tiago1"), prefixed name ("lab:Tiago1") or full IRI (with or without <>).
  // A local name shared by several IRIs resolves to the one that is described (subject of an
  // asserted triple) if there is exactly one. Returns kNoTerm when it matches nothing.
  [[nodiscard]] TermId resolve(std::string_view name) const;
  // As resolve(), but throws UnknownNameError listing the closest names.
  [[nodiscard]] TermId require(std::string_view name) const;
  // Known names closest to `name` by edit distance (case-insensitive), best first.
  [[nodiscard]] std::vector<std::string> closest_names(std::string_view name,
                                                       std::size_t max_results = 3) const;

  // ---- queries (entailment included; all O(1) hash lookups plus the result) ---------------------
  // Objects of (s, p, ?) including values entailed through sub-properties, inverses, symmetry,
  // transitivity and equivalences. The span is valid until the next update or load.
  [[nodiscard]] std::span<const TermId> objects(TermId subject, TermId predicate) const;
  [[nodiscard]] std::span<const TermId> subjects(TermId predicate, TermId object) const;
  [[nodiscard]] TermId object(TermId subject, TermId predicate) const;  // first, or kNoTerm
  // Every fact about a subject, (s, ?, ?), with its origin.
  [[nodiscard]] std::vector<Fact> facts_about(TermId subject) const;
  [[nodiscard]] bool contains(const Triple& triple) const;
  [[nodiscard]] bool is_asserted(const Triple& triple) const;
  [[nodiscard]] std::optional<Origin> origin(const Triple& triple) const;
  // Calls fn for every fact (asserted and inferred) in an unspecified order.
  void for_each_fact(const std::function<void(const Fact&)>& fn) const;

  // Classes and individuals (entailed: rdf:type closed under rdfs:subClassOf etc.).
  [[nodiscard]] bool is_instance_of(TermId individual, TermId cls) const;
  [[nodiscard]] std::span<const TermId> types(TermId individual) const;
  // Types with no strict subclass among the individual's types (owl:Thing and built-ins left out),
  // sorted by local name.
  [[nodiscard]] std::vector<TermId> most_specific_types(TermId individual) const;
  [[nodiscard]] std::span<const TermId> instances_of(TermId cls) const;
  [[nodiscard]] bool is_subclass_of(TermId sub, TermId super) const;  // reflexive
  [[nodiscard]] std::span<const TermId> superclasses(TermId cls) const;
  [[nodiscard]] std::span<const TermId> subclasses(TermId cls) const;
  [[nodiscard]] bool is_subproperty_of(TermId sub, TermId super) const;  // reflexive
  // Annotation (or any asserted) values on a class, e.g. airet:forGripperType: asserted only,
  // since annotations do not take part in entailment.
  [[nodiscard]] std::vector<TermId> annotation_values(TermId subject, TermId property) const;

  // ---- typed access ---------------------------------------------------------------------------
  // The value of a functional data property. nullopt when absent. Throws KnowledgeError naming
  // the triple (file:line) when the value is not a literal of a numeric datatype with a valid
  // lexical form, or when there are several different values.
  [[nodiscard]] std::optional<double> number(TermId subject, TermId property) const;
  [[nodiscard]] std::optional<std::int64_t> integer(TermId subject, TermId property) const;
  [[nodiscard]] std::optional<bool> boolean(TermId subject, TermId property) const;
  [[nodiscard]] std::optional<std::string> text(TermId subject, TermId property) const;
  // number() restricted to [0, 1]; throws naming the triple otherwise.
  [[nodiscard]] std::optional<double> probability(TermId subject, TermId property) const;
  // Where an asserted triple was read (file and line); nullopt for inferred or updated ones.
  [[nodiscard]] std::optional<SourceLocation> location(const Triple& triple) const;

  // ---- updates (the thesis's CRUD) ------------------------------------------------------------
  // Each call is one atomic update: journalled (fsync'd) before it returns when a journal is
  // open, then applied, entailment brought up to date, the version bumped and subscribers
  // notified. Literals are checked against their datatype (KnowledgeError when invalid).
  void add(TermId subject, TermId property, const Value& value);
  // Replaces every asserted value of (subject, property) by `value`.
  void set(TermId subject, TermId property, const Value& value);
  // Returns false when the triple was not asserted (entailed triples cannot be removed).
  bool remove(TermId subject, TermId property, const Value& value);
  // Removes every asserted value of (subject, property); returns how many.
  std::size_t clear(TermId subject, TermId property);

  // Global version: incremented by every update that changed something.
  [[nodiscard]] std::uint64_t version() const;
  // Version at which facts about the subject (asserted or entailed) last changed; 0 = never.
  [[nodiscard]] std::uint64_t version_of(TermId subject) const;
  // Called after each update that changes facts about `subject` (asserted or entailed).
  [[nodiscard]] Subscription subscribe(TermId subject, ChangeCallback callback);
  // Called once per changed subject for every update.
  [[nodiscard]] Subscription subscribe_all(ChangeCallback callback);

  // ---- persistence ----------------------------------------------------------------------------
  // Replays the journal at `path` (creating it if absent) and appends every later update to it,
  // fsync'd before the update returns. A torn or corrupt last record (crash while writing) is
  // ignored and cut off; corruption before the last record is an error. Format: docs/knowledge.md.
  void open_journal(const std::filesystem::path& path);
  [[nodiscard]] std::optional<std::filesystem::path> journal_path() const;
  // Replays the journal at `path` if it exists, reading only (later updates go to the journal
  // opened with open_journal(), if any): a torn last record is ignored with a warning in
  // diagnostics() and left in the file (the writer that opens it cuts it). Returns the number of
  // records replayed.
  std::size_t replay_journal(const std::filesystem::path& path);
  // Writes the asserted graph as N-Triples-compatible Turtle, atomically (temp + fsync + rename).
  void save_turtle(const std::filesystem::path& path) const;

  // ---- checks ---------------------------------------------------------------------------------
  // Our own checks (no DL reasoner): load diagnostics plus undeclared terms, datatype mismatches,
  // priors outside [0, 1], negative or missing dimensions, cycles in airet:hasPriorOverPlans,
  // IRIs used both as a class and a property. Sorted by file and line.
  [[nodiscard]] std::vector<Diagnostic> validate() const;

  [[nodiscard]] Stats stats() const;

  // ---- snapshots (Monte-Carlo trials start each from the same loaded state) -------------------
  // The state as it is now. Taking it copies the flat tables once; the terms are shared with
  // every knowledge base later restored from it.
  [[nodiscard]] Snapshot snapshot() const;
  // Back to exactly the snapshot's facts (triples, entailments, provenance, term ids). Spans and
  // Term references from before are invalid afterwards. Versions never go back: every subject
  // whose facts may differ (those updated since this knowledge base was equal to the snapshot;
  // every subject when that is unknown) gets a new version, and subscribers are notified for it
  // like for an update (an empty `asserted` list), so caches kept by subscribers (a Reasoner)
  // stay right. Restoring a state equal to the snapshot changes and notifies nothing.
  // Throws KnowledgeError when a journal is open (it could not describe the jump back).
  void restore(const Snapshot& snapshot);
  // A new knowledge base in the snapshot's state, with no subscribers and no journal.
  [[nodiscard]] static KnowledgeBase from_snapshot(const Snapshot& snapshot);
  // An independent copy of this one (no subscribers, no journal); updates to either do not show
  // in the other.
  [[nodiscard]] KnowledgeBase copy() const;

 private:
  explicit KnowledgeBase(std::unique_ptr<detail::Impl> impl);
  std::unique_ptr<detail::Impl> impl_;
};

}  // namespace airet::knowledge
