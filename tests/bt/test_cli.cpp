// airet bt check | run | nodes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

using airet::testing::run_cli;
using airet::testing::source_path;

TEST(BtCli, RunPrintsStatusTicksAndBlackboard) {
  auto r =
      run_cli({"bt", "run", source_path("examples/trees/03_reactive_fallback_loop.xml"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "SUCCESS");
  EXPECT_EQ(j["ticks"], 5);
  EXPECT_EQ(j["blackboard"]["sum"], "10");
  EXPECT_EQ(j["blackboard"]["attempts"], "3");
  auto once = nlohmann::json::parse(
      run_cli({"bt", "run", source_path("examples/trees/03_reactive_fallback_loop.xml"), "--json",
               "--exactly-once"})
          .out);
  EXPECT_EQ(once["ticks"], 7);  // Retry yields between attempts
}

TEST(BtCli, DoublesAndStringsAsBehaviorTreeCppPrintsThem) {
  auto r = run_cli({"bt", "run", source_path("examples/trees/01_sequence_script.xml"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["blackboard"]["ratio"], "1.500000");
  EXPECT_EQ(j["blackboard"]["greeting"], "hello world");
  EXPECT_EQ(j["blackboard"]["count"], "3");
}

TEST(BtCli, MaxTicksStopsARunningTree) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("airet-bt-cli-" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><KeepRunningUntilFailure>"
                         "<AlwaysSuccess/></KeepRunningUntilFailure></BehaviorTree></root>";
  auto j = nlohmann::json::parse(run_cli({"bt", "run", path, "--json", "--max-ticks", "7"}).out);
  EXPECT_EQ(j["status"], "RUNNING");
  EXPECT_EQ(j["ticks"], 7);
  std::filesystem::remove(path);
}

TEST(BtCli, LoadErrorsAreJsonAndExitOne) {
  auto r = run_cli({"bt", "run", source_path("examples/trees/04_bad_unknown_node.xml"), "--json"});
  EXPECT_EQ(r.status, 1);
  auto j = nlohmann::json::parse(r.out);
  // The one --json error shape (issue #11): {"error": {kind, message, file, line, column}}.
  EXPECT_NE(j["error"]["file"].get<std::string>().find("04_bad_unknown_node.xml"),
            std::string::npos);
  EXPECT_EQ(j["error"]["line"], 6) << r.out;
  auto c = run_cli({"bt", "check", source_path("examples/trees/04_bad_unknown_node.xml")});
  EXPECT_EQ(c.status, 1);
  EXPECT_NE(c.err.find(":6: unknown node ID \"OpenGripper\""), std::string::npos) << c.err;
  EXPECT_EQ(run_cli({"bt", "check", source_path("examples/trees/02_subtree_remap.xml")}).status, 0);
}

TEST(BtCli, NodesPrintsTheModel) {
  auto r = run_cli({"bt", "nodes"});
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("<TreeNodesModel>"), std::string::npos);
  EXPECT_NE(r.out.find("ID=\"ReactiveSequence\""), std::string::npos);
}
