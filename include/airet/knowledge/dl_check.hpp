#pragma once
// OWL 2 DL checking through the Konclude reasoner run as a subprocess (there is no library).
// Guards (docs/knowledge.md): always `-w 2`; Konclude exits 0 even for missing or broken input,
// so the input is written by us and its log is read; a timeout kills it.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "airet/knowledge/diagnostic.hpp"
#include "airet/knowledge/knowledge_base.hpp"

namespace airet::knowledge {

struct DlCheckOptions {
  std::filesystem::path konclude = "/usr/bin/Konclude";
  std::chrono::milliseconds timeout{30000};
  int workers = 2;                    // never 1: Konclude hangs with one worker
  bool unsatisfiable_classes = true;  // also run classification to list unsatisfiable classes
};

struct DlCheckResult {
  bool reasoner_available = false;  // false: Konclude not installed (our own checks still run)
  bool ran = false;                 // Konclude ran to completion and gave a verdict
  bool consistent = true;           // meaningful only when ran is true
  // When ran is false: why there is no verdict ("nothing was loaded", "Konclude crashed with
  // signal 11 (SIGSEGV)", "timed out after 30000 ms", "no verdict in its log", ...).
  std::string no_verdict_reason;
  std::vector<std::string> unsatisfiable_classes;  // IRIs
  double elapsed_ms = 0;
  std::vector<Diagnostic> diagnostics;  // check "dl": inconsistency, unsatisfiable, failures
};

// Checks the asserted graph of `kb` (imports already merged).
[[nodiscard]] DlCheckResult dl_check(const KnowledgeBase& kb, const DlCheckOptions& options = {});

}  // namespace airet::knowledge
