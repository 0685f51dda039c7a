#pragma once
// Small helpers shared by the reasoner's evaluation files.
#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "airet/knowledge/knowledge_base.hpp"

namespace airet::reasoner::detail {

using knowledge::TermId;

inline std::string local(const knowledge::KnowledgeBase& kb, TermId id) {
  return id == knowledge::kNoTerm ? std::string() : std::string(kb.local_name(id));
}

inline bool contains(std::span<const TermId> ids, TermId id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

// Deduplicated and ordered by local name (then full IRI): output order must not depend on
// interning order. Names are looked up once each; no allocation beyond the result for up to 16
// ids (the reasoner sorts arms, grippers and sub-factors: a handful each).
inline std::vector<TermId> sorted_by_name(const knowledge::KnowledgeBase& kb,
                                          std::span<const TermId> ids) {
  if (ids.size() <= 1) return {ids.begin(), ids.end()};
  using Key = std::pair<std::string_view, TermId>;
  auto less = [&](const Key& a, const Key& b) {
    if (a.first != b.first) return a.first < b.first;
    return a.second != b.second && kb.term(a.second).text < kb.term(b.second).text;
  };
  std::vector<TermId> out;
  out.reserve(ids.size());
  auto emit = [&](Key* begin, Key* end) {
    std::sort(begin, end, less);
    for (Key* k = begin; k != end; ++k)
      if (out.empty() || out.back() != k->second) out.push_back(k->second);
  };
  if (ids.size() <= 16) {
    std::array<Key, 16> keyed;
    for (std::size_t i = 0; i < ids.size(); ++i) keyed[i] = {kb.local_name(ids[i]), ids[i]};
    emit(keyed.data(), keyed.data() + ids.size());
    return out;
  }
  std::vector<Key> keyed;
  keyed.reserve(ids.size());
  for (TermId id : ids) keyed.emplace_back(kb.local_name(id), id);
  emit(keyed.data(), keyed.data() + keyed.size());
  return out;
}

inline std::string where(const knowledge::SourceLocation& loc) {
  if (loc.file.empty()) return {};
  return loc.line ? fmt::format("{}:{}: ", loc.file, loc.line) : loc.file + ": ";
}

// "FILE:LINE: " of a triple, for error messages (empty when it was not read from a file).
inline std::string where(const knowledge::KnowledgeBase& kb, TermId subject, TermId predicate,
                         TermId object) {
  if (const auto loc = kb.location({subject, predicate, object})) return where(*loc);
  return {};
}

// "FILE:LINE: " of the first asserted statement about `subject`.
inline std::string where(const knowledge::KnowledgeBase& kb, TermId subject) {
  std::optional<knowledge::SourceLocation> best;
  for (const auto& fact : kb.facts_about(subject)) {
    if (fact.origin != knowledge::Origin::Asserted) continue;
    const auto loc = kb.location(fact.triple);
    if (loc && !loc->file.empty() && (!best || loc->line < best->line)) best = loc;
  }
  return best ? where(*best) : std::string();
}

inline std::string number_text(double x) {
  return fmt::format("{:g}", x);
}

}  // namespace airet::reasoner::detail
