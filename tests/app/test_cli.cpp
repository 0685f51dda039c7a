// The command-line contract every subcommand shares (ARCHITECTURE.md): exit statuses and help.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "support/run_cli.hpp"

using airet::testing::run_cli;

TEST(Cli, HelpExitsZeroAndListsBench) {
  const auto r = run_cli({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("bench"), std::string::npos);
}

TEST(Cli, UnknownSubcommandIsAUsageError) {
  const auto r = run_cli({"no-such-command"});
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(r.err.empty());
}

TEST(Cli, MissingSubcommandIsAUsageError) {
  EXPECT_EQ(run_cli({}).status, 2);
}

// --help describes options, never the machine the binary was built on: no source or build path.
TEST(Cli, HelpShowsNoBuildMachinePaths) {
  const std::string source = AIRET_SOURCE_DIR;
  const std::string binary = AIRET_CLI;
  const std::string build = binary.substr(0, binary.rfind("/bin/"));
  for (const std::vector<std::string>& command :
       std::vector<std::vector<std::string>>{{},
                                             {"reason"},
                                             {"aif"},
                                             {"kb", "check"},
                                             {"kb", "show"},
                                             {"kb", "set"},
                                             {"kb", "stats"},
                                             {"bt", "check"},
                                             {"bt", "run"},
                                             {"bt", "nodes"},
                                             {"sim", "check"},
                                             {"sim", "run"},
                                             {"run"},
                                             {"cases"},
                                             {"sweep"},
                                             {"demo"},
                                             {"bench", "kb"},
                                             {"bench", "reason"},
                                             {"bench", "aif"},
                                             {"bench", "bt"},
                                             {"bench", "sim"},
                                             {"bench", "decide"}}) {
    auto args = command;
    args.push_back("--help");
    const auto r = run_cli(args);
    std::string name;
    for (const auto& a : command) name += a + " ";
    // A subcommand this build leaves out is a usage error; every one that exists has help.
    if (r.status == 2) continue;
    EXPECT_EQ(r.status, 0) << name << r.err;
    EXPECT_EQ(r.out.find(source), std::string::npos) << name << r.out;
    EXPECT_EQ(r.out.find(build), std::string::npos) << name << r.out;
  }
}

// Start-up (issue 11): `airet` loads only the libraries every run needs. raptor2 (RDF/XML),
// libzmq (the Groot2 monitor) and OpenSSL (`--server`) are opened on first use, and the
// executable has no RUNPATH entry that makes the loader search the working directory. Read from
// the dynamic loader's own trace of a run that reads the AIR-lab store (--kb ontology is Turtle
// only) and answers a query.
TEST(Cli, LoadsOnlyWhatEveryRunNeeds) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("airet-ld-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto trace = dir / "ld.txt";
  const std::string command =
      "cd " + airet::testing::shell_quote(dir.string()) + " && LD_DEBUG=libs " +
      airet::testing::shell_quote(AIRET_CLI) + " reason --kb " +
      airet::testing::shell_quote(airet::testing::source_path("ontology").string()) + " --kb " +
      airet::testing::shell_quote(airet::testing::source_path("worlds/airlab").string()) +
      " --robot Tiago2 --task pick --object CerealBox1 >/dev/null 2>" +
      airet::testing::shell_quote(trace.string());
  const int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << command;
  std::ifstream in(trace);
  std::vector<std::string> loaded, relative;
  for (std::string line; std::getline(in, line);) {
    if (const auto at = line.find("calling init: "); at != std::string::npos)
      loaded.push_back(line.substr(at + 14));
    if (const auto at = line.find("trying file=");
        at != std::string::npos && line.compare(at + 12, 1, "/") != 0)
      relative.push_back(line.substr(at + 12));
  }
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(loaded.empty()) << "no LD_DEBUG trace";
  EXPECT_TRUE(relative.empty()) << "a library was searched in the working directory: "
                                << relative.front();
#if AIRET_DEFER_LIBRARIES
  for (const auto& object : loaded)
    for (const char* deferred : {"libraptor2", "libxml2", "libzmq", "libssl", "libcrypto"})
      EXPECT_EQ(object.find(deferred), std::string::npos) << object << " was loaded at start-up";
#endif
}

// The command line is built lazily (src/app/command.hpp): a run builds only the subcommand it
// names, and every other way in still lists what exists. A group's help lists all its
// subcommands, wherever -h stands; a name that is no subcommand is a usage error.
TEST(Cli, GroupsListTheirSubcommandsWhenNoneIsNamed) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> groups = {
      {"kb", {"check", "show", "set", "stats"}},
      {"bt", {"check", "run", "nodes"}},
      {"sim", {"check", "run"}},
      {"bench", {"kb", "reason", "aif", "bt", "sim", "decide"}}};
  for (const auto& [group, children] : groups) {
    for (const auto& args :
         std::vector<std::vector<std::string>>{{group, "--help"}, {"-h", group}}) {
      const auto r = run_cli(args);
      ASSERT_EQ(r.status, 0) << group << r.err;
      for (const auto& child : children)
        EXPECT_NE(r.out.find("\n  " + child + " "), std::string::npos)
            << group << " help lacks " << child << ":\n"
            << r.out;
    }
    const auto missing = run_cli({group});
    EXPECT_EQ(missing.status, 2) << group;
    EXPECT_NE(missing.err.find("A subcommand is required"), std::string::npos) << missing.err;
    EXPECT_EQ(run_cli({group, "no-such-command"}).status, 2) << group;
  }
  const auto top = run_cli({"--help"});
  for (const char* name :
       {"bench", "kb", "reason", "aif", "bt", "sim", "run", "cases", "missions", "sweep", "demo"})
    EXPECT_NE(top.out.find(std::string("\n  ") + name + " "), std::string::npos) << name;
}
