#pragma once
// Conventions shared by every subcommand of the `airet` command line.
//
// Exit status: 0 success; 1 the input was read but is invalid or the request cannot be satisfied;
// 2 usage error. A command that has printed its own report ends with `throw ExitStatus{1}`; any
// other exception is printed on stderr as "airet: <what()>" and ends with status 1, so room
// errors should carry "FILE:LINE: what is wrong" in what().
#include <CLI/CLI.hpp>

#include "json_error.hpp"  // every command that fails with --json prints error_document()

namespace airet::app {

struct ExitStatus {
  int code;
};

void register_commands(CLI::App& app, CLI::App& bench);

}  // namespace airet::app
