// Terms, indices, queries, names and typed access of the KnowledgeBase.
#include "airet/knowledge/knowledge_base.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cctype>
#include <charconv>
#include <string>

#include "airet/knowledge/vocabulary.hpp"
#include "impl.hpp"

namespace airet::knowledge {

namespace detail {

namespace {
std::string cat(std::string_view a, std::string_view b) {
  std::string s(a);
  s += b;
  return s;
}
}  // namespace

// ---- TermIndex, TermStore ---------------------------------------------------------------

void TermIndex::insert(std::uint32_t hash, TermId id) {
  if ((size_ + 1) * 5 > slots_.size() * 4) rehash(std::max<std::size_t>(64, slots_.size() * 2));
  const std::size_t mask = slots_.size() - 1;
  std::size_t i = hash & mask;
  while (slots_[i].id != kNoTerm) i = (i + 1) & mask;
  slots_[i] = {id, hash};
  ++size_;
}

void TermIndex::reserve(std::size_t n) {
  if (n * 5 > slots_.size() * 4) rehash(std::bit_ceil(std::max<std::size_t>(64, n * 5 / 4 + 1)));
}

void TermIndex::rehash(std::size_t capacity) {
  std::vector<Slot> old(capacity);
  old.swap(slots_);
  const std::size_t mask = slots_.size() - 1;
  for (const Slot& s : old) {
    if (s.id == kNoTerm) continue;
    std::size_t i = s.hash & mask;
    while (slots_[i].id != kNoTerm) i = (i + 1) & mask;
    slots_[i] = s;
  }
}

static std::string_view local_of(std::string_view iri) {
  // One backward pass (find_last_of searched the three-character set once per character: the
  // reasoner asks for local names in its hot loop).
  std::size_t i = iri.size();
  while (i > 0) {
    const char c = iri[i - 1];
    if (c == '#' || c == '/' || c == ':') break;
    --i;
  }
  if (i == 0 || i >= iri.size()) return iri;
  return iri.substr(i);
}

TermStore::TermStore() {
  own_.emplace_back();  // id 0: no term
}

TermIndex& TermStore::index_of(TermKind kind) {
  return kind == TermKind::Iri ? iri_ : kind == TermKind::Blank ? blank_ : literal_;
}

TermId TermStore::find(TermKind kind, std::string_view text, TermId datatype,
                       std::string_view language, std::uint32_t hash) const {
  auto same = [&](TermId id) {
    const Term& t = (*this)[id];
    return t.text == text && t.datatype == datatype && t.language == language;
  };
  if (base_) {
    const TermIndex& in = kind == TermKind::Iri     ? base_->iri
                          : kind == TermKind::Blank ? base_->blank
                                                    : base_->literal;
    if (TermId id = in.find(hash, same)) return id;
  }
  const TermIndex& own = kind == TermKind::Iri ? iri_ : kind == TermKind::Blank ? blank_ : literal_;
  return own.find(hash, same);
}

TermId TermStore::add(Term term, std::uint32_t hash) {
  const auto id = static_cast<TermId>(size());
  index_of(term.kind).insert(hash, id);
  own_.push_back(std::move(term));
  return id;
}

void TermStore::reserve(std::size_t more_terms) {
  iri_.reserve(iri_.size() + more_terms);
  literal_.reserve(literal_.size() + more_terms / 2);
}

namespace {
// Puts term `id` (already in base.terms) into the base's indexes.
void index_in_base(TermBase& base, const Term& t, TermId id) {
  if (id == kNoTerm) return;
  TermIndex& in = t.kind == TermKind::Iri     ? base.iri
                  : t.kind == TermKind::Blank ? base.blank
                                              : base.literal;
  in.insert(t.kind == TermKind::Literal ? literal_hash(t.text, t.datatype, t.language)
                                        : text_hash(t.text),
            id);
  if (t.kind == TermKind::Iri) base.local_names.emplace_back(text_hash(local_of(t.text)), id);
}
}  // namespace

std::shared_ptr<const TermBase> TermStore::indexed(TermChunks terms) {
  auto base = std::make_shared<TermBase>();
  base->terms = std::move(terms);
  base->iri.reserve(base->terms.size());
  for (std::size_t i = 0; i < base->terms.size(); ++i)
    index_in_base(*base, base->terms[i], static_cast<TermId>(i));
  std::sort(base->local_names.begin(), base->local_names.end());
  return base;
}

std::shared_ptr<const TermBase> TermStore::frozen() const {
  if (base_ && own_.empty()) return base_;
  auto base = std::make_shared<TermBase>();
  if (base_) {
    base->terms = base_->terms;
    base->iri = base_->iri;
    base->blank = base_->blank;
    base->literal = base_->literal;
    base->local_names = base_->local_names;
  }
  for (std::size_t i = 0; i < own_.size(); ++i) {
    base->terms.push_back(own_[i]);
    index_in_base(*base, own_[i], static_cast<TermId>(base_size_ + i));
  }
  std::sort(base->local_names.begin(), base->local_names.end());
  return base;
}

void TermStore::reset_to(std::shared_ptr<const TermBase> base) {
  base_ = std::move(base);
  base_size_ = base_ ? base_->terms.size() : 0;
  own_.clear();
  if (!base_) own_.emplace_back();
  iri_ = {};
  blank_ = {};
  literal_ = {};
  own_local_.clear();
  own_local_done_ = 0;
}

void TermStore::build_own_local_index() const {
  for (; own_local_done_ < own_.size(); ++own_local_done_) {
    const Term& t = own_[own_local_done_];
    const auto id = static_cast<TermId>(base_size_ + own_local_done_);
    if (id == kNoTerm || t.kind != TermKind::Iri) continue;
    own_local_[std::string(local_of(t.text))].push_back(id);
  }
}

std::vector<TermId> TermStore::with_local_name(std::string_view local) const {
  build_own_local_index();
  std::vector<TermId> out;
  if (base_) {
    const auto& names = base_->local_names;
    const std::uint32_t hash = text_hash(local);
    for (auto it = std::lower_bound(names.begin(), names.end(), std::pair(hash, TermId{0}));
         it != names.end() && it->first == hash; ++it)
      if (local_of(base_->terms[it->second].text) == local) out.push_back(it->second);
  }
  const std::string key(local);
  if (auto it = own_local_.find(key); it != own_local_.end())
    out.insert(out.end(), it->second.begin(), it->second.end());
  return out;
}

std::unordered_map<std::string, std::vector<TermId>> TermStore::all_local_names() const {
  build_own_local_index();
  if (!base_) return own_local_;
  std::unordered_map<std::string, std::vector<TermId>> out;
  for (const auto& [hash, id] : base_->local_names)
    out[std::string(local_of(base_->terms[id].text))].push_back(id);
  for (const auto& [local, ids] : own_local_) {
    auto& v = out[local];
    v.insert(v.end(), ids.begin(), ids.end());
  }
  return out;
}

// ---- Impl -------------------------------------------------------------------------------------

Impl::Impl() {
  auto r = [&](std::string_view local) { return intern_iri(cat(vocab::rdf, local)); };
  auto rs = [&](std::string_view local) { return intern_iri(cat(vocab::rdfs, local)); };
  auto o = [&](std::string_view local) { return intern_iri(cat(vocab::owl, local)); };
  auto x = [&](std::string_view local) { return intern_iri(cat(vocab::xsd, local)); };
  wk.rdf_type = r("type");
  wk.rdf_property = r("Property");
  wk.rdf_lang_string = r("langString");
  wk.rdfs_subclass = rs("subClassOf");
  wk.rdfs_subproperty = rs("subPropertyOf");
  wk.rdfs_domain = rs("domain");
  wk.rdfs_range = rs("range");
  wk.rdfs_class = rs("Class");
  wk.owl_class = o("Class");
  wk.owl_equivalent_class = o("equivalentClass");
  wk.owl_equivalent_property = o("equivalentProperty");
  wk.owl_inverse_of = o("inverseOf");
  wk.owl_transitive = o("TransitiveProperty");
  wk.owl_symmetric = o("SymmetricProperty");
  wk.owl_imports = o("imports");
  wk.owl_ontology = o("Ontology");
  wk.owl_object_property = o("ObjectProperty");
  wk.owl_datatype_property = o("DatatypeProperty");
  wk.owl_annotation_property = o("AnnotationProperty");
  wk.owl_named_individual = o("NamedIndividual");
  wk.owl_thing = o("Thing");
  wk.owl_restriction = o("Restriction");
  wk.xsd_string = x("string");
  wk.xsd_double = x("double");
  wk.xsd_decimal = x("decimal");
  wk.xsd_integer = x("integer");
  wk.xsd_boolean = x("boolean");
  prefixes = {{"rdf", std::string(vocab::rdf)},      {"rdfs", std::string(vocab::rdfs)},
              {"owl", std::string(vocab::owl)},      {"xsd", std::string(vocab::xsd)},
              {"airet", std::string(vocab::airet)},  {"lab", std::string(vocab::lab)},
              {"cora", std::string(vocab::cora)},    {"corax", std::string(vocab::corax)},
              {"rparts", std::string(vocab::rparts)}};
  fresh_terms = terms.size();
}

Impl::~Impl() {
  if (journal_fd >= 0) ::close(journal_fd);
}

void Impl::copy_state_from(const Impl& other) {
  terms.reset_to(other.terms.frozen());
  prefixes = other.prefixes;
  wk = other.wk;
  facts = other.facts;
  sp_index = other.sp_index;
  po_index = other.po_index;
  subject_predicates = other.subject_predicates;
  locations = other.locations;
  asserted_count = other.asserted_count;
  inferred_count = other.inferred_count;
  schema = other.schema;
  ranges = other.ranges;
  files = other.files;
  diagnostics = other.diagnostics;
  load_ms = other.load_ms;
  entailment_ms = other.entailment_ms;
  fresh_terms = other.fresh_terms;
  version = other.version;
  subject_versions = other.subject_versions;
}

void Impl::reserve(std::size_t more_triples) {
  // Entailment roughly doubles the graph; reserving avoids rehashing while loading.
  facts.reserve(facts.size() + more_triples);                // asserted triples only
  sp_index.reserve(sp_index.size() + more_triples * 5 / 4);  // entailment adds (s,p) keys
  po_index.reserve(po_index.size() + more_triples);
  subject_predicates.reserve(subject_predicates.size() + more_triples / 4);
  locations.write().reserve(locations.get().size() + more_triples);
  terms.reserve(more_triples / 2);
}

void Impl::compact_indexes() {
  facts.write().shrink_to_fit();
  if (locations.get().capacity() > locations.get().size() + locations.get().size() / 8)
    locations.write().shrink_to_fit();
  sp_index.write().compact();
  po_index.write().compact();
  subject_predicates.write().compact();
}

TermId Impl::intern_iri(std::string_view iri) {
  const std::uint32_t hash = text_hash(iri);
  if (TermId id = terms.find(TermKind::Iri, iri, kNoTerm, {}, hash)) return id;
  Term t;
  t.kind = TermKind::Iri;
  t.text = std::string(iri);
  return terms.add(std::move(t), hash);
}

TermId Impl::intern_blank(std::string_view label) {
  const std::uint32_t hash = text_hash(label);
  if (TermId id = terms.find(TermKind::Blank, label, kNoTerm, {}, hash)) return id;
  Term t;
  t.kind = TermKind::Blank;
  t.text = std::string(label);
  return terms.add(std::move(t), hash);
}

TermId Impl::intern_literal(std::string_view lexical, TermId datatype, std::string_view language) {
  if (datatype == kNoTerm) datatype = language.empty() ? wk.xsd_string : wk.rdf_lang_string;
  const std::uint32_t hash = literal_hash(lexical, datatype, language);
  if (TermId id = terms.find(TermKind::Literal, lexical, datatype, language, hash)) return id;
  Term t;
  t.kind = TermKind::Literal;
  t.text = std::string(lexical);
  t.datatype = datatype;
  t.language = std::string(language);
  (void)check_lexical(t.text, terms[datatype].text, &t.number, &t.has_number);
  return terms.add(std::move(t), hash);
}

TermId Impl::find_iri(std::string_view iri) const {
  return terms.find(TermKind::Iri, iri, kNoTerm, {}, text_hash(iri));
}

std::pair<FactBits*, std::uint8_t> Impl::add_flag(const Triple& t, std::uint8_t flag) {
  FactBits* f = nullptr;
  if (flag & kAsserted) {
    auto [entry, fresh] = facts.try_emplace(t, FactBits(kAsserted));
    f = entry;
    if (!fresh) return {f, kAsserted};
    ++asserted_count;
    if (contains(t)) {  // was entailed: now counted once, as asserted
      --inferred_count;
      return {f, kInferred};
    }
  } else {
    if (contains(t)) return {nullptr, kInferred};  // (or asserted: not looked up)
    ++inferred_count;
  }
  if (sp_index.append(pair_key(t.subject, t.predicate), t.object))
    subject_predicates.append(t.subject, t.predicate);
  po_index.append(pair_key(t.predicate, t.object), t.subject);
  return {f, std::uint8_t{0}};
}

void Impl::erase(const Triple& t) {
  if (!contains(t)) return;
  if (facts.find_value(t)) {
    --asserted_count;
    facts.erase(t);
  } else {
    --inferred_count;
  }
  if (sp_index.remove(pair_key(t.subject, t.predicate), t.object))
    subject_predicates.remove(t.subject, t.predicate);
  po_index.remove(pair_key(t.predicate, t.object), t.subject);
}

bool Impl::assert_triple(const Triple& t, CompactLocation where) {
  auto [f, before] = add_flag(t, kAsserted);  // f: the asserted triple's entry
  // The first location read is kept (as for a triple asserted twice).
  if (where.file != 0 && f->location() == 0) {
    LocationList& list = locations.write();
    if (list.empty()) list.emplace_back();  // [0]: no location
    if (list.size() <= FactBits::kMaxLocation) {
      f->set_location(static_cast<std::uint32_t>(list.size()));
      list.push_back(where);
    }
  }
  return !(before & kAsserted);
}

std::optional<SourceLocation> Impl::location_of(const Triple& t) const {
  const FactBits* f = facts.find_value(t);
  if (!f || f->location() == 0) return std::nullopt;
  const CompactLocation& at = locations.get()[f->location()];
  if (at.file == 0) return std::nullopt;
  return SourceLocation{files[at.file - 1].string(), at.line};
}

std::string Impl::where(const Triple& t) const {
  auto loc = location_of(t);
  if (!loc) return {};
  return loc->file + ":" + std::to_string(loc->line) + ": ";
}

std::string Impl::display(TermId id) const {
  if (id == kNoTerm || id >= terms.size()) return "<?>";
  const Term& t = terms[id];
  switch (t.kind) {
    case TermKind::Blank:
      return "_:" + t.text;
    case TermKind::Literal: {
      std::string out = "\"" + escape_ntriples(t.text) + "\"";
      if (!t.language.empty()) return out + "@" + t.language;
      if (t.datatype != wk.xsd_string) out += "^^" + display(t.datatype);
      return out;
    }
    case TermKind::Iri:
      break;
  }
  std::string_view best_prefix;
  std::size_t best_len = 0;
  for (const auto& [prefix, ns] : prefixes) {
    if (ns.size() > best_len && t.text.size() > ns.size() &&
        t.text.compare(0, ns.size(), ns) == 0 &&
        t.text.find_first_of("/#", ns.size()) == std::string::npos) {
      best_prefix = prefix;
      best_len = ns.size();
    }
  }
  if (best_len > 0) return std::string(best_prefix) + ":" + t.text.substr(best_len);
  return "<" + t.text + ">";
}

std::string Impl::display(const Triple& t) const {
  return display(t.subject) + " " + display(t.predicate) + " " + display(t.object);
}

}  // namespace detail

using detail::Impl;
using detail::pair_key;

// ---- Value ----------------------------------------------------------------------------------

Value Value::resource(TermId term) {
  Value v;
  v.kind_ = Kind::Resource;
  v.term_ = term;
  return v;
}
Value Value::literal(std::string lexical, std::string datatype_iri) {
  Value v;
  v.kind_ = Kind::Literal;
  v.lexical_ = std::move(lexical);
  v.datatype_ = std::move(datatype_iri);
  return v;
}
Value Value::number(double value) {
  char buf[64];
  // Shortest text that reads back to the same double, in xsd:double form.
  auto res = std::to_chars(buf, buf + sizeof buf, value);
  std::string text(buf, res.ptr);
  if (text == "inf") text = "INF";
  if (text == "-inf") text = "-INF";
  if (text == "nan" || text == "-nan") text = "NaN";
  return literal(std::move(text), std::string(vocab::xsd) + "double");
}
Value Value::integer(std::int64_t value) {
  return literal(std::to_string(value), std::string(vocab::xsd) + "integer");
}
Value Value::boolean(bool value) {
  return literal(value ? "true" : "false", std::string(vocab::xsd) + "boolean");
}
Value Value::text(std::string value) {
  return literal(std::move(value), std::string(vocab::xsd) + "string");
}

// ---- Subscription -----------------------------------------------------------------------------

Subscription::Subscription(Subscription&& other) noexcept : cancel_(std::move(other.cancel_)) {
  other.cancel_ = nullptr;
}
Subscription& Subscription::operator=(Subscription&& other) noexcept {
  if (this != &other) {
    reset();
    cancel_ = std::move(other.cancel_);
    other.cancel_ = nullptr;
  }
  return *this;
}
Subscription::~Subscription() {
  reset();
}
void Subscription::reset() {
  if (cancel_) {
    auto cancel = std::move(cancel_);
    cancel_ = nullptr;
    cancel();
  }
}

// ---- KnowledgeBase: terms -------------------------------------------------------------------

KnowledgeBase::KnowledgeBase() : impl_(std::make_unique<Impl>()) {}
KnowledgeBase::KnowledgeBase(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
KnowledgeBase::~KnowledgeBase() = default;
KnowledgeBase::KnowledgeBase(KnowledgeBase&&) noexcept = default;
KnowledgeBase& KnowledgeBase::operator=(KnowledgeBase&&) noexcept = default;

const std::vector<Diagnostic>& KnowledgeBase::diagnostics() const {
  return impl_->diagnostics;
}
std::vector<std::filesystem::path> KnowledgeBase::loaded_files() const {
  return impl_->files;
}

TermId KnowledgeBase::iri(std::string_view full_iri) {
  return impl_->intern_iri(full_iri);
}
TermId KnowledgeBase::find_iri(std::string_view full_iri) const {
  return impl_->find_iri(full_iri);
}
const Term& KnowledgeBase::term(TermId id) const {
  if (id >= impl_->terms.size()) throw KnowledgeError("unknown term id " + std::to_string(id));
  return impl_->terms[id];
}
std::string_view KnowledgeBase::local_name(TermId id) const {
  const Term& t = term(id);
  if (t.kind != TermKind::Iri) return t.text;
  return detail::local_of(t.text);
}
std::string KnowledgeBase::display(TermId id) const {
  return impl_->display(id);
}
std::optional<std::string> KnowledgeBase::prefix_iri(std::string_view prefix) const {
  auto it = impl_->prefixes.find(std::string(prefix));
  if (it == impl_->prefixes.end()) return std::nullopt;
  return it->second;
}

// ---- names ----------------------------------------------------------------------------------

namespace {

bool described(const Impl& impl, TermId id) {
  for (TermId p : impl.predicates_of(id))
    if (const auto objs = impl.objects(id, p))
      for (TermId o : *objs)
        if (impl.flags({id, p, o}) & detail::kAsserted) return true;
  return false;
}

std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    std::size_t best = row[0];
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
      best = std::min(best, row[j]);
    }
    if (best > limit) return limit + 1;
  }
  return row[b.size()];
}

}  // namespace

TermId KnowledgeBase::resolve(std::string_view name) const {
  if (name.empty()) return kNoTerm;
  if (name.front() == '<' && name.back() == '>' && name.size() >= 2)
    return impl_->find_iri(name.substr(1, name.size() - 2));
  if (name.find("://") != std::string_view::npos || name.rfind("urn:", 0) == 0)
    return impl_->find_iri(name);
  const auto colon = name.find(':');
  if (colon != std::string_view::npos) {
    auto it = impl_->prefixes.find(std::string(name.substr(0, colon)));
    if (it == impl_->prefixes.end()) return kNoTerm;
    return impl_->find_iri(it->second + std::string(name.substr(colon + 1)));
  }
  const std::vector<TermId> ids = impl_->terms.with_local_name(name);
  if (ids.empty()) return kNoTerm;
  if (ids.size() == 1) return ids.front();
  TermId chosen = kNoTerm;
  for (TermId id : ids) {
    if (!described(*impl_, id)) continue;
    if (chosen != kNoTerm) return kNoTerm;  // ambiguous
    chosen = id;
  }
  return chosen;
}

std::vector<std::string> KnowledgeBase::closest_names(std::string_view name,
                                                      std::size_t max_results) const {
  std::string_view key = name;
  if (auto colon = key.find(':'); colon != std::string_view::npos && key.find("://") == key.npos)
    key = key.substr(colon + 1);
  const std::size_t limit = std::max<std::size_t>(2, (key.size() + 2) / 3);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& [local, ids] : impl_->terms.all_local_names()) {
    if (local.empty()) continue;
    const std::size_t diff =
        local.size() > key.size() ? local.size() - key.size() : key.size() - local.size();
    if (diff > limit) continue;
    const std::size_t d = edit_distance(key, local, limit);
    if (d > limit) continue;
    if (ids.size() == 1 || d == 0) {
      for (TermId id : ids) scored.emplace_back(d, ids.size() == 1 ? local : impl_->display(id));
    } else {
      scored.emplace_back(d, local);
    }
  }
  std::sort(scored.begin(), scored.end());
  scored.erase(std::unique(scored.begin(), scored.end()), scored.end());
  std::vector<std::string> out;
  for (auto& [d, s] : scored) {
    if (out.size() >= max_results) break;
    out.push_back(std::move(s));
  }
  return out;
}

TermId KnowledgeBase::require(std::string_view name) const {
  const TermId id = resolve(name);
  if (id != kNoTerm) return id;
  std::string message;
  const std::vector<TermId> same_local = impl_->terms.with_local_name(name);
  std::vector<std::string> suggestions;
  if (same_local.size() > 1) {
    message = "ambiguous name '" + std::string(name) + "': it could be";
    for (TermId cand : same_local) {
      suggestions.push_back(impl_->display(cand));
      message += " " + suggestions.back();
    }
    message += "; use a prefixed name or the full IRI";
  } else {
    suggestions = closest_names(name);
    message = "unknown name '" + std::string(name) + "'";
    if (!suggestions.empty()) {
      message += "; did you mean";
      for (std::size_t i = 0; i < suggestions.size(); ++i)
        message += (i ? ", " : " ") + suggestions[i];
      message += "?";
    }
  }
  throw UnknownNameError(std::string(name), std::move(suggestions), message);
}

// ---- queries --------------------------------------------------------------------------------

std::span<const TermId> KnowledgeBase::objects(TermId subject, TermId predicate) const {
  const auto v = impl_->objects(subject, predicate);
  return v ? std::span<const TermId>(v.data(), v.size()) : std::span<const TermId>();
}
std::span<const TermId> KnowledgeBase::subjects(TermId predicate, TermId object) const {
  const auto v = impl_->subjects(predicate, object);
  return v ? std::span<const TermId>(v.data(), v.size()) : std::span<const TermId>();
}
TermId KnowledgeBase::object(TermId subject, TermId predicate) const {
  const auto v = impl_->objects(subject, predicate);
  return v ? v.front() : kNoTerm;
}
std::vector<Fact> KnowledgeBase::facts_about(TermId subject) const {
  std::vector<Fact> out;
  for (TermId p : impl_->predicates_of(subject))
    for (TermId o : objects(subject, p)) {
      const Triple t{subject, p, o};
      out.push_back(
          {t, (impl_->flags(t) & detail::kAsserted) ? Origin::Asserted : Origin::Inferred});
    }
  return out;
}
bool KnowledgeBase::contains(const Triple& triple) const {
  return impl_->flags(triple) != 0;
}
bool KnowledgeBase::is_asserted(const Triple& triple) const {
  return (impl_->flags(triple) & detail::kAsserted) != 0;
}
std::optional<Origin> KnowledgeBase::origin(const Triple& triple) const {
  const auto f = impl_->flags(triple);
  if (f == 0) return std::nullopt;
  return (f & detail::kAsserted) ? Origin::Asserted : Origin::Inferred;
}
void KnowledgeBase::for_each_fact(const std::function<void(const Fact&)>& fn) const {
  impl_->for_each_triple([&](const Triple& t) {
    fn({t, impl_->facts.find_value(t) ? Origin::Asserted : Origin::Inferred});
  });
}

bool KnowledgeBase::is_instance_of(TermId individual, TermId cls) const {
  return impl_->flags({individual, impl_->wk.rdf_type, cls}) != 0;
}
std::span<const TermId> KnowledgeBase::types(TermId individual) const {
  return objects(individual, impl_->wk.rdf_type);
}
std::span<const TermId> KnowledgeBase::instances_of(TermId cls) const {
  return subjects(impl_->wk.rdf_type, cls);
}
bool KnowledgeBase::is_subclass_of(TermId sub, TermId super) const {
  if (sub == super) return true;
  auto it = impl_->schema->class_supers.find(sub);
  if (it == impl_->schema->class_supers.end()) return false;
  return std::find(it->second.begin(), it->second.end(), super) != it->second.end();
}
std::span<const TermId> KnowledgeBase::superclasses(TermId cls) const {
  auto it = impl_->schema->class_supers.find(cls);
  return it == impl_->schema->class_supers.end() ? std::span<const TermId>()
                                                 : std::span<const TermId>(it->second);
}
std::span<const TermId> KnowledgeBase::subclasses(TermId cls) const {
  auto it = impl_->schema->class_subs.find(cls);
  return it == impl_->schema->class_subs.end() ? std::span<const TermId>()
                                               : std::span<const TermId>(it->second);
}
bool KnowledgeBase::is_subproperty_of(TermId sub, TermId super) const {
  if (sub == super) return true;
  auto it = impl_->schema->property_supers.find(sub);
  if (it == impl_->schema->property_supers.end()) return false;
  return std::find(it->second.begin(), it->second.end(), super) != it->second.end();
}

static bool builtin_iri(const std::string& iri) {
  // All four namespaces are under http://www.w3.org/: one comparison settles most IRIs.
  constexpr std::string_view w3 = "http://www.w3.org/";
  if (iri.compare(0, w3.size(), w3) != 0) return false;
  return iri.rfind(vocab::owl, 0) == 0 || iri.rfind(vocab::rdf, 0) == 0 ||
         iri.rfind(vocab::rdfs, 0) == 0 || iri.rfind(vocab::xsd, 0) == 0;
}

std::vector<TermId> KnowledgeBase::most_specific_types(TermId individual) const {
  std::vector<TermId> named;
  for (TermId c : types(individual)) {
    const Term& t = impl_->term(c);
    if (t.kind == TermKind::Iri && !builtin_iri(t.text)) named.push_back(c);
  }
  // c is left out when another named type d is a strict subclass of it (c among d's closed
  // superclasses, d not among c's). Each type's superclasses are looked up once (the reasoner
  // asks this for every candidate: a pairwise is_subclass_of was most of its cost).
  std::vector<std::span<const TermId>> supers;
  supers.reserve(named.size());
  for (TermId c : named) supers.push_back(superclasses(c));
  auto among = [](std::span<const TermId> list, TermId id) {
    return std::find(list.begin(), list.end(), id) != list.end();
  };
  std::vector<TermId> out;
  for (std::size_t i = 0; i < named.size(); ++i) {
    bool has_strict_sub = false;
    for (std::size_t j = 0; j < named.size() && !has_strict_sub; ++j)
      has_strict_sub =
          named[j] != named[i] && among(supers[j], named[i]) && !among(supers[i], named[j]);
    if (!has_strict_sub) out.push_back(named[i]);
  }
  std::sort(out.begin(), out.end(), [&](TermId a, TermId b) {
    return std::pair(local_name(a), a) < std::pair(local_name(b), b);
  });
  return out;
}

std::vector<TermId> KnowledgeBase::annotation_values(TermId subject, TermId property) const {
  std::vector<TermId> out;
  for (TermId o : objects(subject, property))
    if (impl_->flags({subject, property, o}) & detail::kAsserted) out.push_back(o);
  return out;
}

// ---- typed access ---------------------------------------------------------------------------

namespace {

[[noreturn]] void value_error(const Impl& impl, const Triple& t, const std::string& what) {
  throw KnowledgeError(impl.where(t) + "the value of " + impl.display(t.predicate) + " on " +
                       impl.display(t.subject) + " " + what + " (triple " + impl.display(t) + ")");
}

// The single value of (s, p), or kNoTerm; several distinct values are an error.
TermId single_value(const Impl& impl, TermId s, TermId p) {
  const auto objs = impl.objects(s, p);
  if (!objs || objs->empty()) return kNoTerm;
  if (objs->size() > 1) {
    // Equal numbers written differently ("0.2" and "0.20"^^xsd:double) are not a conflict.
    const Term& first = impl.term(objs->front());
    for (TermId o : *objs) {
      const Term& t = impl.term(o);
      if (!(first.has_number && t.has_number && first.number == t.number))
        value_error(impl, {s, p, o},
                    "has " + std::to_string(objs->size()) + " values where one is expected");
    }
  }
  return objs->front();
}

}  // namespace

std::optional<double> KnowledgeBase::number(TermId subject, TermId property) const {
  const TermId o = single_value(*impl_, subject, property);
  if (o == kNoTerm) return std::nullopt;
  const Term& t = impl_->terms[o];
  if (t.has_number) [[likely]]
    return t.number;
  if (t.kind != TermKind::Literal) value_error(*impl_, {subject, property, o}, "is not a number");
  if (detail::is_numeric_datatype(impl_->terms[t.datatype].text))
    value_error(*impl_, {subject, property, o},
                "is not a valid " + impl_->display(t.datatype) + " lexical form");
  value_error(*impl_, {subject, property, o},
              "is not a number (datatype " + impl_->display(t.datatype) + ")");
}

std::optional<std::int64_t> KnowledgeBase::integer(TermId subject, TermId property) const {
  const TermId o = single_value(*impl_, subject, property);
  if (o == kNoTerm) return std::nullopt;
  const Term& t = impl_->terms[o];
  if (t.kind != TermKind::Literal ||
      detail::lexical_kind(impl_->terms[t.datatype].text) != detail::LexicalKind::Integer ||
      !t.has_number)
    value_error(*impl_, {subject, property, o}, "is not an integer");
  return static_cast<std::int64_t>(t.number);
}

std::optional<bool> KnowledgeBase::boolean(TermId subject, TermId property) const {
  const TermId o = single_value(*impl_, subject, property);
  if (o == kNoTerm) return std::nullopt;
  const Term& t = impl_->terms[o];
  if (t.kind == TermKind::Literal && t.datatype == impl_->wk.xsd_boolean) {
    if (t.text == "true" || t.text == "1") return true;
    if (t.text == "false" || t.text == "0") return false;
  }
  value_error(*impl_, {subject, property, o}, "is not an xsd:boolean");
}

std::optional<std::string> KnowledgeBase::text(TermId subject, TermId property) const {
  const TermId o = single_value(*impl_, subject, property);
  if (o == kNoTerm) return std::nullopt;
  const Term& t = impl_->terms[o];
  if (t.kind != TermKind::Literal) value_error(*impl_, {subject, property, o}, "is not a literal");
  return t.text;
}

std::optional<double> KnowledgeBase::probability(TermId subject, TermId property) const {
  auto v = number(subject, property);
  if (v && !(*v >= 0.0 && *v <= 1.0))
    value_error(*impl_, {subject, property, single_value(*impl_, subject, property)},
                "is not a probability in [0, 1]");
  return v;
}

std::optional<SourceLocation> KnowledgeBase::location(const Triple& triple) const {
  return impl_->location_of(triple);
}

// ---- snapshots -------------------------------------------------------------------------------

namespace {
std::uint64_t next_snapshot_id() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}
}  // namespace

Snapshot KnowledgeBase::snapshot() const {
  auto state = std::make_shared<Impl>(detail::Unfilled{});
  state->copy_state_from(*impl_);
  state->snapshot_id = next_snapshot_id();
  impl_->origin = state->snapshot_id;  // this knowledge base equals the snapshot now
  impl_->touched.clear();
  Snapshot snap;
  snap.state_ = std::move(state);
  return snap;
}

void KnowledgeBase::restore(const Snapshot& snapshot) {
  if (!snapshot.state_) throw KnowledgeError("restore: the snapshot is empty");
  if (impl_->journal_fd >= 0)
    throw KnowledgeError("restore: a journal is open (" + impl_->journal->string() +
                         "); it could not record going back to a snapshot");
  Impl& impl = *impl_;
  const Impl& to = *snapshot.state_;
  // The subjects whose facts may differ: those updated since this state was equal to the
  // snapshot, else every subject of either state.
  std::vector<TermId> differ;
  const bool known = impl.origin != 0 && impl.origin == to.snapshot_id;
  if (known) {
    differ = std::move(impl.touched);
  } else {
    for (const auto& [s, list] : impl.subject_predicates) differ.push_back(static_cast<TermId>(s));
    for (const auto& [s, list] : to.subject_predicates) differ.push_back(static_cast<TermId>(s));
  }
  std::sort(differ.begin(), differ.end());
  differ.erase(std::unique(differ.begin(), differ.end()), differ.end());
  const std::uint64_t version = std::max(impl.version, to.version) + (differ.empty() ? 0 : 1);
  impl.copy_state_from(to);
  impl.origin = to.snapshot_id;
  impl.touched.clear();
  if (differ.empty()) return;
  // Versions never go back: a cache keyed on them sees the restore as one more change.
  impl.version = version;
  for (TermId s : differ) impl.subject_versions[s] = version;
  const auto subscribers = impl.subscribers;
  for (TermId s : differ) {
    const Change change{s, version, {}};
    for (const auto& sub : subscribers)
      if (sub.subject == kNoTerm || sub.subject == s) sub.callback(change);
  }
}

KnowledgeBase KnowledgeBase::from_snapshot(const Snapshot& snapshot) {
  if (!snapshot.state_) throw KnowledgeError("from_snapshot: the snapshot is empty");
  KnowledgeBase kb(std::make_unique<Impl>(detail::Unfilled{}));
  kb.impl_->copy_state_from(*snapshot.state_);
  kb.impl_->origin = snapshot.state_->snapshot_id;
  return kb;
}

KnowledgeBase KnowledgeBase::copy() const {
  KnowledgeBase kb(std::make_unique<Impl>(detail::Unfilled{}));
  kb.impl_->copy_state_from(*impl_);
  return kb;
}

// ---- stats ----------------------------------------------------------------------------------

Stats KnowledgeBase::stats() const {
  Stats s;
  const auto& wk = impl_->wk;
  s.asserted_triples = impl_->asserted_count;
  s.inferred_triples = impl_->inferred_count;
  s.terms = impl_->terms.size() - 1;
  s.files = impl_->files.size();
  s.load_ms = impl_->load_ms;
  s.entailment_ms = impl_->entailment_ms;
  s.image_cache = impl_->image_status;
  std::unordered_set<TermId> classes, properties, individuals;
  impl_->for_each_triple([&](const Triple& t) {
    if (impl_->term(t.predicate).kind == TermKind::Iri &&
        !builtin_iri(impl_->term(t.predicate).text))
      properties.insert(t.predicate);
    if (t.predicate == wk.rdf_type) {
      const Term& cls = impl_->term(t.object);
      if (t.object == wk.owl_class || t.object == wk.rdfs_class) {
        if (impl_->term(t.subject).kind == TermKind::Iri) classes.insert(t.subject);
      } else if (t.object == wk.owl_object_property || t.object == wk.owl_datatype_property ||
                 t.object == wk.owl_annotation_property || t.object == wk.rdf_property) {
        properties.insert(t.subject);
      } else if (cls.kind == TermKind::Iri && !builtin_iri(cls.text) &&
                 impl_->term(t.subject).kind == TermKind::Iri) {
        individuals.insert(t.subject);
        classes.insert(t.object);
      } else if (t.object == wk.owl_named_individual) {
        individuals.insert(t.subject);
      }
    }
  });
  s.classes = classes.size();
  s.properties = properties.size();
  s.individuals = individuals.size();
  return s;
}

}  // namespace airet::knowledge
