#pragma once
// Loading knowledge for a command: the --kb paths plus the journals that belong to them, so that
// every command that reads knowledge (kb show|check|set, reason) sees the same state.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "airet/knowledge/knowledge_base.hpp"

namespace airet::app {

// The journal that belongs to one --kb path (a folder's airet-updates.journal, FILE.journal).
std::filesystem::path journal_beside(const std::filesystem::path& path);

// Loads `paths` and replays `journal` if given, else the journal beside every path, except
// `skip` (which the caller opens itself). Each replay is announced on stderr when `announce`.
knowledge::KnowledgeBase load_with_journals(const std::vector<std::filesystem::path>& paths,
                                            const std::vector<std::filesystem::path>& catalogs,
                                            const std::filesystem::path& journal,
                                            bool collect_errors,
                                            const std::optional<std::filesystem::path>& skip,
                                            bool announce);

}  // namespace airet::app
