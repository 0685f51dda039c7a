#pragma once
// Updates written as text, as `airet kb set` and airetd take them: the journals that belong to
// the --kb paths, a value typed by its property, and the check that refuses an update which
// would make `airet kb check` fail.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "airet/knowledge/diagnostic.hpp"
#include "airet/knowledge/knowledge_base.hpp"

namespace airet::knowledge {

// The journal that belongs to one --kb path (a folder's airet-updates.journal, FILE.journal).
std::filesystem::path journal_beside(const std::filesystem::path& path);

// True when `path` is the shipped vocabulary folder `vocabulary` or a file in it (never when
// `vocabulary` is empty). The shipped vocabulary never holds a journal.
bool is_in_vocabulary(const std::filesystem::path& path, const std::filesystem::path& vocabulary);

// The journals a reader replays for `paths` when no --journal is given: beside every path but
// the shipped vocabulary, sorted (the order of --kb does not matter), each once. A journal left
// inside the vocabulary folder is named in a warning on stderr when `warn`, and not read.
std::vector<std::filesystem::path> default_journals(const std::vector<std::filesystem::path>& paths,
                                                    const std::filesystem::path& vocabulary,
                                                    bool warn = true);

// Loads `paths` (through the image cache `image_cache`, if not empty: LoadOptions::image_cache)
// and replays `journal` if given, else default_journals(), except `skip` (which the caller opens
// itself). Each replay is announced on stderr when `announce`.
KnowledgeBase load_with_journals(const std::vector<std::filesystem::path>& paths,
                                 const std::vector<std::filesystem::path>& catalogs,
                                 const std::filesystem::path& journal, bool collect_errors,
                                 const std::optional<std::filesystem::path>& skip, bool announce,
                                 const std::filesystem::path& vocabulary = {},
                                 const std::filesystem::path& image_cache = {});

// The value for `property` written as `text`: a resource for object properties (or a known
// name), else a literal typed by the property's declared range, else a number or a string.
// Throws KnowledgeError (NaN, infinities, a non-number for a numeric range) or UnknownNameError.
Value parse_value(const KnowledgeBase& kb, TermId property, const std::string& text);

// The errors of `after` that `before` does not have (same check and message): what an update
// would add to `airet kb check`.
std::vector<Diagnostic> new_errors(const std::vector<Diagnostic>& before,
                                   const std::vector<Diagnostic>& after);

}  // namespace airet::knowledge
