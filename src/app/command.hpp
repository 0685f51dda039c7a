#pragma once
// Conventions shared by every subcommand of the `airet` command line.
//
// Exit status: 0 success; 1 the input was read but is invalid or the request cannot be satisfied;
// 2 usage error. A command that has printed its own report ends with `throw ExitStatus{1}`; any
// other exception is printed on stderr as "airet: <what()>" and ends with status 1, so room
// errors should carry "FILE:LINE: what is wrong" in what().
#include <string_view>

#include <CLI/CLI.hpp>

#include "json_error.hpp"  // every command that fails with --json prints error_document()

namespace airet::app {

struct ExitStatus {
  int code;
};

// The subcommands of one run, built lazily (issue 11, start-up): a run constructs only the
// subcommand its command line names, with its options; the others are not built at all. Each
// room's add_<room>_commands declares its subcommands through add():
//
//   if (CLI::App* reason = commands.add("reason", "The reasoner's answer …")) {
//     reason->add_option(…);  // only when the command line is `airet reason …`
//     reason->callback(…);
//   }
//
// When the command line names no subcommand of a level (`airet --help`, `airet kb`, a typo),
// main() declares them all again as bare names and descriptions, for CLI11's help and errors.
class Commands {
 public:
  Commands(int argc, const char* const* argv);

  // Starts a declaration pass into `app` (main() calls it, then register_commands()).
  void begin(CLI::App& app);
  // A top-level subcommand: created when the command line names it (or, on the second pass,
  // names no top-level subcommand); returned only when it is the one to build.
  CLI::App* add(std::string_view name, std::string_view description);
  // A subcommand of `group` (kb, bt, sim, bench; nullptr when the group is not being built).
  CLI::App* add(CLI::App* group, std::string_view name, std::string_view description);
  // The `bench` group (nullptr unless the command line is `airet bench …`).
  [[nodiscard]] CLI::App* bench() const { return bench_; }
  void set_bench(CLI::App* bench) { bench_ = bench; }
  // After a pass: true when every level the command line names was found; otherwise the next
  // pass declares that level's subcommands as bare names (call begin() on a fresh app).
  bool complete();

 private:
  CLI::App* create(CLI::App& parent, std::string_view name, std::string_view description,
                   std::string_view wanted, bool all, bool& found);

  std::string_view first_, second_;  // the first two non-option arguments (empty when absent)
  bool all_first_ = false, all_second_ = false;
  bool found_first_ = false, found_second_ = false;
  bool children_ = false;  // the named top-level subcommand declared children: it is a group
  CLI::App* app_ = nullptr;
  CLI::App* group_ = nullptr;  // the top-level subcommand being built, when it is a group
  CLI::App* bench_ = nullptr;
};

void register_commands(Commands& commands);

}  // namespace airet::app
