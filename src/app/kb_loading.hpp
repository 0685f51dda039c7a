#pragma once
// Loading knowledge for a command: the --kb paths plus the journals that belong to them, so that
// every command that reads knowledge (kb show|check|set, reason) sees the same state. The
// knowledge room holds these (airetd loads the same way).
#include "airet/knowledge/update_text.hpp"

namespace airet::app {

using knowledge::journal_beside;
using knowledge::load_with_journals;

}  // namespace airet::app
