// The command-line contract every subcommand shares (ARCHITECTURE.md): exit statuses and help.
#include <gtest/gtest.h>

#include <string>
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
