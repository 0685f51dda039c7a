// The command-line contract every subcommand shares (ARCHITECTURE.md): exit statuses and help.
#include <gtest/gtest.h>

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
