#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

using airet::testing::run_cli;

namespace {
std::string example(const char* name) {
  return std::string(AIRET_SOURCE_DIR) + "/examples/models/" + name;
}
}  // namespace

TEST(CliAif, JsonOutputFollowsTheContract) {
  const auto r = run_cli({"aif", "--model", example("pick_or_idle.json"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["steps"].size(), 3u);
  const auto& s0 = doc["steps"][0];
  for (const char* key : {"qs", "fpi_iterations", "neg_efe", "q_pi", "action_marginals",
                          "p_actions", "p_policies", "action"})
    EXPECT_TRUE(s0.contains(key)) << key;
  EXPECT_EQ(doc["policies"].size(), 2u);
  // pick (policy 0) reaches the preferred outcome: it wins and is executed.
  EXPECT_GT(s0["q_pi"][0].get<double>(), 0.99);
  EXPECT_EQ(s0["action"][0].get<int>(), 1);
}

TEST(CliAif, TextOutputAndLearningModel) {
  const auto r = run_cli({"aif", "--model", example("two_factor_learning.json")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("fpi iterations"), std::string::npos);
}

TEST(CliAif, InvalidModelExitsOneWithFileAndPath) {
  const std::string path = ::testing::TempDir() + "/bad_model.json";
  std::ofstream(path)
      << R"({"A": [[[0.9, 0.2], [0.2, 0.8]]], "B": [[[[1.0], [0.0]], [[0.0], [1.0]]]], "obs": [[0]]})";
  const auto r = run_cli({"aif", "--model", path, "--json"});
  EXPECT_EQ(r.status, 1);
  // With --json the failure is one JSON error document on stdout (issue #11).
  // The file is its own member; the message does not repeat it.
  const auto error = nlohmann::json::parse(r.out)["error"];
  EXPECT_EQ(error["file"], path) << r.out;
  EXPECT_EQ(error["message"].get<std::string>().rfind("A[0][:][0]: column sums to 1.1", 0), 0U)
      << r.out;
  EXPECT_NE(r.err.find(path + ": A[0][:][0]: column sums to 1.1, not 1"), std::string::npos)
      << r.err;
}

TEST(CliAif, SyntaxErrorNamesTheLine) {
  const std::string path = ::testing::TempDir() + "/broken_model.json";
  std::ofstream(path) << "{\n  \"A\": [1,\n}\n";
  const auto r = run_cli({"aif", "--model", path});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(path + ":3:1: syntax error"), std::string::npos) << r.err;
}

TEST(CliAif, ANumberOutOfDoubleRangeNamesFileAndLine) {
  const std::string path = ::testing::TempDir() + "/overflow_model.json";
  std::ofstream(path) << "{\n  \"A\": [[[1.0]]],\n  \"B\": [[[[1e999]]]],\n  \"obs\": [[0]]\n}\n";
  const auto r = run_cli({"aif", "--model", path, "--json"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(path + ":3:12: number overflow parsing '1e999'"), std::string::npos)
      << r.err;
  const auto e = nlohmann::json::parse(r.out)["error"];
  EXPECT_EQ(e["kind"], "model");
  EXPECT_EQ(e["file"], path);
  EXPECT_EQ(e["line"], 3);
  EXPECT_EQ(e["column"], 12);
}

TEST(CliAif, AFileTooLargeIsRefusedByItsSizeBeforeReading) {
  const std::string path = ::testing::TempDir() + "/huge_model.json";
  std::ofstream(path) << "{}";
  std::filesystem::resize_file(path, std::uintmax_t{65} << 20);  // sparse: nothing is written
  const auto r = run_cli({"aif", "--model", path});
  std::filesystem::remove(path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(path + ": the file is larger than a model file may be (64 MiB)"),
            std::string::npos)
      << r.err;
}

TEST(CliAif, APolicySpaceTooLargeIsRefusedAtOnceWithItsSize) {
  // 4 controls, policy_len 30: 4^30 policies would take terabytes.
  const std::string path = ::testing::TempDir() + "/huge_policy_model.json";
  std::ofstream(path) << R"({"A": [[[1.0]]], "B": [[[[1.0, 1.0, 1.0, 1.0]]]], "obs": [[0]],
                            "params": {"policy_len": 30}})";
  const auto r = run_cli({"aif", "--model", path});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("params.policy_len: the policy space (4)^30 is larger than 1048576"),
            std::string::npos)
      << r.err;
}

TEST(CliAif, MissingModelOptionIsUsageError) {
  EXPECT_EQ(run_cli({"aif"}).status, 2);
}

TEST(CliAif, TextOutputNamesEachPolicyBesideItsProbability) {
  const auto r = run_cli({"aif", "--model", example("pick_or_idle.json")});
  ASSERT_EQ(r.status, 0) << r.err;
  // The model's two one-step policies, pick ([1]) then idle ([0]), each with its q_pi; pick wins.
  const std::string pick_row = "  policy 0   [1]              q_pi ";
  const auto pick = r.out.find(pick_row);
  ASSERT_NE(pick, std::string::npos) << r.out;
  EXPECT_GT(std::stod(r.out.substr(pick + pick_row.size(), 6)), 0.99) << r.out;
  EXPECT_EQ(r.out.find("<- most probable"), r.out.find('\n', pick) - 16) << r.out;
  const std::string idle_row = "  policy 1   [0]              q_pi ";
  const auto idle = r.out.find(idle_row);
  ASSERT_NE(idle, std::string::npos) << r.out;
  EXPECT_LT(std::stod(r.out.substr(idle + idle_row.size(), 6)), 0.01) << r.out;
}
