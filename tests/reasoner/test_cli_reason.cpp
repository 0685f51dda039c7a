// `airet reason` from the command line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>

#include "airet/knowledge/knowledge.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "support/run_cli.hpp"

using airet::testing::run_cli;
using airet::testing::source_path;

namespace {

std::vector<std::string> reason_args(const std::string& robot, const std::string& object) {
  return {"reason",
          "--kb",
          source_path("ontology").string(),
          "--kb",
          source_path("worlds/airlab").string(),
          "--robot",
          robot,
          "--task",
          "pick",
          "--object",
          object};
}

}  // namespace

TEST(CliReason, Case2JsonDocument) {
  auto args = reason_args("Tiago2", "CerealBox1");
  args.push_back("--json");
  const auto result = run_cli(args);
  ASSERT_EQ(result.status, 0) << result.err;
  const auto doc = nlohmann::json::parse(result.out);
  ASSERT_EQ(doc["actions"].size(), 2u);
  EXPECT_EQ(doc["actions"][0]["id"], "PickVacBoxTiago2Left");
  EXPECT_NEAR(doc["actions"][0]["prior"].get<double>(), 0.877, 5e-4);
  EXPECT_EQ(doc["actions"][1]["feasible"], false);
  EXPECT_EQ(doc["idle"]["prior"], 1.0);
}

TEST(CliReason, FailedComponentBeforeReasoning) {
  auto args = reason_args("Tiago1", "TomatoBox1");
  for (const char* extra : {"--failed", "ServomotorLeftTiago1", "--json"}) args.push_back(extra);
  const auto result = run_cli(args);
  ASSERT_EQ(result.status, 0) << result.err;
  const auto doc = nlohmann::json::parse(result.out);
  EXPECT_NEAR(doc["actions"][0]["prior"].get<double>(), 0.026, 0.001);
  EXPECT_GT(doc["actions"][1]["prior"].get<double>(), 0.37);
}

TEST(CliReason, DeterministicBytesWithoutTiming) {
  auto args = reason_args("Tiago1", "YoghurtBottle1");
  args.push_back("--json");
  args.push_back("--no-timing");
  const auto a = run_cli(args), b = run_cli(args);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out.find("\"elapsed_us\": 0.0"), std::string::npos);
}

TEST(CliReason, ReadableTable) {
  const auto result = run_cli(reason_args("Tiago1", "CerealBox1"));
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("PickServoBoxTiago1Left"), std::string::npos);
  EXPECT_NE(result.out.find("gripMaxWidth"), std::string::npos);
  EXPECT_NE(result.out.find("idle"), std::string::npos);
}

TEST(CliReason, UnknownRobotExitsOneWithClosestNames) {
  const auto result = run_cli(reason_args("Tiago9", "CerealBox1"));
  EXPECT_EQ(result.status, 1);
  EXPECT_TRUE(result.out.empty());
  EXPECT_NE(result.err.find("Tiago9"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("Tiago1"), std::string::npos) << result.err;
}

TEST(CliReason, UnknownFailedComponentExitsOne) {
  auto args = reason_args("Tiago1", "TomatoBox1");
  args.push_back("--failed");
  args.push_back("Servomotor");
  const auto result = run_cli(args);
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("Servomotor"), std::string::npos) << result.err;
}

TEST(CliReason, BadTaskIsAUsageError) {
  auto args = reason_args("Tiago1", "TomatoBox1");
  args[8] = "fly";
  EXPECT_EQ(run_cli(args).status, 2);
}

TEST(CliReason, MissingKbFileIsAnError) {
  const auto result = run_cli({"reason", "--kb", "/nonexistent/store.ttl", "--robot", "Tiago1",
                               "--task", "pick", "--object", "CerealBox1"});
  EXPECT_NE(result.status, 0);
}

TEST(CliReason, OutOfServiceIsNotAFaultReport) {
  auto failed = reason_args("Tiago1", "TomatoBox1");
  for (const char* extra : {"--failed", "ServomotorLeftTiago1", "--json"}) failed.push_back(extra);
  auto out = reason_args("Tiago1", "TomatoBox1");
  for (const char* extra : {"--out-of-service", "ServomotorLeftTiago1", "--json"})
    out.push_back(extra);
  const auto a = run_cli(failed), b = run_cli(out);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto reported = nlohmann::json::parse(a.out), known = nlohmann::json::parse(b.out);
  EXPECT_EQ(reported["actions"][0]["feasible"], true);
  EXPECT_EQ(known["actions"][0]["feasible"], false);
  EXPECT_EQ(known["actions"][0]["violations"][0]["constraint"], "ComponentInService");
  EXPECT_EQ(known["actions"][1]["feasible"], true);
}

TEST(CliReason, PickWithATargetChecksIt) {
  auto args = reason_args("Tiago2", "CerealBox1");
  for (const char* extra : {"--target", "Basket1", "--json"}) args.push_back(extra);
  const auto result = run_cli(args);
  ASSERT_EQ(result.status, 0) << result.err;
  const auto doc = nlohmann::json::parse(result.out);
  EXPECT_EQ(doc["actions"][0]["feasible"], false);
  EXPECT_NE(result.out.find("TargetHeightFit"), std::string::npos);
}

TEST(CliReason, KbSetAcceptsBothHealthTerms) {
  const auto journal = std::filesystem::temp_directory_path() /
                       ("airet-health-" + std::to_string(::getpid()) + ".journal");
  for (const char* health : {"Failed", "OutOfService"}) {
    std::filesystem::remove(journal);
    const auto set = run_cli({"kb", "set", "--kb", source_path("ontology").string(), "--kb",
                              source_path("worlds/airlab").string(), "--journal", journal.string(),
                              "ServomotorLeftTiago1", "hasHealth", health});
    ASSERT_EQ(set.status, 0) << set.err;
    auto kb = airet::knowledge::KnowledgeBase::load(
        {source_path("ontology"), source_path("worlds/airlab")});
    kb.open_journal(journal);
    airet::reasoner::Reasoner r(kb);
    airet::reasoner::Query q;
    q.robot = "Tiago1";
    q.object = "TomatoBox1";
    const auto left = r.reason(q).actions.at(0);
    EXPECT_EQ(left.feasible, std::string(health) == "Failed") << health;
  }
  std::filesystem::remove(journal);
}
