#pragma once
// Loading knowledge for a command: the --kb paths plus the journals that belong to them, so that
// every command that reads knowledge (kb show|check|set, reason, run, cases) sees the same state
// (docs/knowledge.md, "Journals"):
// - a journal belongs to one --kb path: <folder>/airet-updates.journal or <file>.journal;
// - the shipped vocabulary (data_directory()/ontology, or a file in it) never holds one: it is
//   neither read nor written there;
// - readers replay the journal of every other --kb path, in path order (so the order of --kb does
//   not matter), reading only, and say so on stderr; an explicit --journal replaces them all;
// - `kb set` writes to the journal of the path that describes the subject (update_journal_for).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "airet/knowledge/knowledge_base.hpp"
#include "airet/knowledge/update_text.hpp"
#include "data_dir.hpp"

namespace airet::app {

using knowledge::journal_beside;

inline bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

// The shipped vocabulary folder (data_directory()/ontology); empty without a data directory.
inline std::filesystem::path shipped_vocabulary() {
  try {
    return data_directory() / "ontology";
  } catch (const std::exception&) {
    return {};  // no data directory: nothing is the shipped vocabulary
  }
}

// True for the shipped vocabulary folder and the files in it.
inline bool is_shipped_vocabulary(const std::filesystem::path& path) {
  return knowledge::is_in_vocabulary(path, shipped_vocabulary());
}

// The journals a reader replays for `paths` when no --journal is given (knowledge room's
// default_journals with the shipped vocabulary left out).
inline std::vector<std::filesystem::path> default_journals(
    const std::vector<std::filesystem::path>& paths, bool warn = true) {
  return knowledge::default_journals(paths, shipped_vocabulary(), warn);
}

// The journals a command replays (`journal` if given, else default_journals()) that exist and
// hold records, each announced once per process on stderr when `announce`.
inline std::vector<std::filesystem::path> journals_to_replay(
    const std::vector<std::filesystem::path>& paths, const std::filesystem::path& journal,
    bool announce) {
  std::vector<std::filesystem::path> out;
  for (const auto& j : journal.empty() ? default_journals(paths, announce)
                                       : std::vector<std::filesystem::path>{journal}) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(j, ec) || std::filesystem::file_size(j, ec) <= 16)
      continue;  // absent, or only the header
    out.push_back(j);
    static std::vector<std::filesystem::path> announced;
    if (announce && std::find(announced.begin(), announced.end(), j) == announced.end()) {
      announced.push_back(j);
      std::cerr << "airet: replaying the knowledge updates in " << j.string()
                << " (delete it to return to the files as written)\n";
    }
  }
  return out;
}

// Loads `paths` (through the image cache, knowledge::default_image_cache()) and replays `journal`
// if given, else default_journals(), except `skip` (which the caller opens itself). Each replay is
// announced on stderr when `announce`.
inline knowledge::KnowledgeBase load_with_journals(
    const std::vector<std::filesystem::path>& paths,
    const std::vector<std::filesystem::path>& catalogs, const std::filesystem::path& journal,
    bool collect_errors, const std::optional<std::filesystem::path>& skip, bool announce) {
  return knowledge::load_with_journals(paths, catalogs, journal, collect_errors, skip, announce,
                                       shipped_vocabulary(), knowledge::default_image_cache());
}

// Where `kb set` journals an update of `subject` without --journal: the journal of the --kb path
// that holds most of the subject's asserted triples (ties: the first in path order), never the
// shipped vocabulary's; a subject described only there goes to the one other path, if there is
// exactly one. nullopt when no store can be told (the caller asks for --journal).
inline std::optional<std::filesystem::path> update_journal_for(
    const std::vector<std::filesystem::path>& paths, const knowledge::KnowledgeBase& kb,
    knowledge::TermId subject) {
  namespace fs = std::filesystem;
  std::vector<fs::path> stores;
  for (const auto& p : paths)
    if (!is_shipped_vocabulary(p)) stores.push_back(p);
  std::sort(stores.begin(), stores.end());
  std::map<fs::path, std::size_t> triples_in;  // store path -> asserted triples about subject
  for (const auto& fact : kb.facts_about(subject)) {
    if (fact.origin != knowledge::Origin::Asserted) continue;
    const auto where = kb.location(fact.triple);
    if (!where) continue;
    const fs::path file = where->file;
    for (const auto& p : stores) {
      std::error_code ec;
      const bool inside =
          fs::is_directory(p, ec) ? same_file(file.parent_path(), p) : same_file(file, p);
      if (inside) ++triples_in[p];
    }
  }
  if (triples_in.empty()) {
    if (stores.size() == 1) return journal_beside(stores.front());
    return std::nullopt;
  }
  const auto best =
      std::max_element(triples_in.begin(), triples_in.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; });
  return journal_beside(best->first);
}

}  // namespace airet::app
