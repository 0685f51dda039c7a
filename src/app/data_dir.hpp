#pragma once
// Where Airet's data lives (ontology/, worlds/, trees/, scenarios/): the one place every command
// that runs a bundled mission asks. No source path is compiled into the binary.
#include <filesystem>

namespace airet::app {

// In order: $AIRET_DATA_DIR; <prefix>/share/airet beside the running binary (<prefix>/bin/airet,
// installed or in a build tree, where the configure step links share/airet to the sources);
// the current directory. Throws when none has the data.
std::filesystem::path data_directory();

}  // namespace airet::app
