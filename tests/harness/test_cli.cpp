// `airet cases`, `airet run`, `airet sweep` and `airet demo` as a user calls them.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <random>

#include "support/run_cli.hpp"

namespace {

using airet::testing::read_file_text;
using airet::testing::run_cli;
using airet::testing::source_path;

TEST(CasesCli, JsonFollowsTheContract) {
  const auto r = run_cli({"cases", "--json", "--only", "1-B", "2-A", "--trials", "3"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["scenarios"].size(), 2u);
  const auto& s = doc["scenarios"][1];
  EXPECT_EQ(s["id"], "2-A");
  EXPECT_EQ(s["framework"], "airet");
  EXPECT_EQ(s["robot"], "Tiago2");
  EXPECT_EQ(s["task"], "pick CerealBox1");
  EXPECT_EQ(s["result"], "success");
  EXPECT_EQ(s["irrecoverable"], false);
  EXPECT_EQ(s["trials"], 3);
  ASSERT_FALSE(s["actions"].empty());
  EXPECT_EQ(s["actions"][0]["task"], "pick");
  EXPECT_EQ(s["actions"][0]["side"], "left");
  EXPECT_EQ(s["actions"][0]["gripper_type"], "VacuumGripper");
  EXPECT_EQ(doc["scenarios"][0]["actions"][0]["task"], "idle");
}

// A row that differs from what its scenario expects fails the command (exit 1), so a script or CI
// calling `airet cases` sees it.
TEST(CasesCli, ARowThatDiffersExitsOne) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("airet-cases-differs-" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(dir);
  std::string text = read_file_text(source_path("scenarios/2-A.yaml"));
  for (const std::string from : {"../trees", "../worlds", "../ontology"})
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at))
      text.replace(at, from.size(), source_path(from.substr(3)).string());
  const auto result = text.find("result: success");
  ASSERT_NE(result, std::string::npos);
  std::ofstream(dir / "2-A.yaml") << text;
  const auto same = run_cli({"cases", "--scenarios", dir.string()});
  EXPECT_EQ(same.status, 0) << same.out << same.err;
  EXPECT_NE(same.out.find("as expected"), std::string::npos) << same.out;
  text.replace(result, std::string("result: success").size(), "result: fail");
  std::ofstream(dir / "2-A.yaml") << text;
  const auto differs = run_cli({"cases", "--scenarios", dir.string()});
  EXPECT_EQ(differs.status, 1) << differs.out << differs.err;
  EXPECT_NE(differs.out.find("DIFFERS"), std::string::npos) << differs.out;
  std::filesystem::remove_all(dir);
}

TEST(RunCli, NarratesAndReportsJson) {
  const auto r = run_cli(
      {"run", "--tree", source_path("trees/pick.xml"), "--world",
       source_path("worlds/airlab/world.yaml"), "--kb", source_path("ontology/airet.ttl"), "--kb",
       source_path("ontology/airet-constraints.ttl"), "--kb", source_path("worlds/airlab"),
       "--robot", "Tiago2", "--object", "CerealBox1", "--json", "--trials", "2"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["trials"], 2);
  EXPECT_EQ(doc["runs"].size(), 2u);
  EXPECT_EQ(doc["runs"][0]["actions"].back()["gripper_type"], "VacuumGripper");
}

TEST(RunCli, WritesATraceOfJsonLines) {
  const auto trace = std::filesystem::temp_directory_path() / "airet-trace-test.jsonl";
  const auto r = run_cli(
      {"run", "--tree", source_path("trees/pick.xml"), "--world",
       source_path("worlds/airlab/world.yaml"), "--kb", source_path("ontology/airet.ttl"), "--kb",
       source_path("ontology/airet-constraints.ttl"), "--kb", source_path("worlds/airlab"),
       "--object", "CerealBox1", "--quiet", "--trace", trace.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto text = read_file_text(trace);
  std::filesystem::remove(trace);
  ASSERT_FALSE(text.empty());
  std::size_t lines = 0, reasons = 0;
  for (std::size_t start = 0, end; (end = text.find('\n', start)) != std::string::npos;
       start = end + 1) {
    const auto line = nlohmann::json::parse(text.substr(start, end - start));
    ++lines;
    if (line["kind"] == "reason") ++reasons;
  }
  EXPECT_GE(lines, 3u);
  EXPECT_GE(reasons, 1u);
}

TEST(RunCli, BadInputExitsWithTheRightStatus) {
  EXPECT_EQ(run_cli({"run", "--tree", "/no/such.xml", "--world", "/no/such.yaml"}).status, 2);
  const auto bad = run_cli({"run", "--tree", source_path("scenarios/1-A.yaml"), "--world",
                            source_path("worlds/airlab/world.yaml"), "--mode", "baseline"});
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("1-A.yaml"), std::string::npos) << bad.err;
  EXPECT_EQ(run_cli({"run", "--tree", source_path("trees/pick.xml"), "--world",
                     source_path("worlds/airlab/world.yaml"), "--mode", "magic"})
                .status,
            2);
  // Sides are separate words: "left,right" names no arm and is refused, not silently ignored.
  EXPECT_EQ(run_cli({"run", "--tree", source_path("trees/pick.xml"), "--world",
                     source_path("worlds/airlab/world.yaml"), "--mode", "baseline",
                     "--baseline-order", "left,right"})
                .status,
            2);
}

TEST(SweepCli, WritesTheSvgAndReportsTheCrossing) {
  const auto svg = std::filesystem::temp_directory_path() / "airet-sweep-test.svg";
  const auto r = run_cli({"sweep", "--figure", "4-7", "--svg", svg.string(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_NEAR(doc["crossing"].get<double>(), 0.37, 0.01);
  EXPECT_NE(read_file_text(svg).find("</svg>"), std::string::npos);
  std::filesystem::remove(svg);
  EXPECT_EQ(run_cli({"sweep", "--figure", "9-9"}).status, 2);
}

TEST(DemoCli, StocksTheShelvesAdaptsAndDeclinesTheCerealBox) {
  const auto r = run_cli({"demo", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_TRUE(doc["completed"].get<bool>());
  EXPECT_GE(doc["stocked"].size(), 3u);
  EXPECT_EQ(doc["declined"], nlohmann::json::array({"CerealBox1"}));
  EXPECT_FALSE(doc["adapted"].empty());
  EXPECT_FALSE(doc["mission"]["irrecoverable"].get<bool>());
}

}  // namespace

namespace {

TEST(BtCli, ChecksTheMissionTreesAndListsTheAiretNodes) {
  for (const char* tree : {"trees/pick.xml", "trees/pick-left-then-right.xml",
                           "trees/pick-and-place.xml", "trees/stock-shelves.xml"}) {
    const auto r = run_cli({"bt", "check", source_path(tree)});
    EXPECT_EQ(r.status, 0) << tree << ": " << r.err;
  }
  const auto nodes = run_cli({"bt", "nodes"});
  ASSERT_EQ(nodes.status, 0);
  for (const char* id :
       {"ID=\"Reason\"", "ID=\"DesiredState\"", "ID=\"UpdateKnowledge\"", "ID=\"IsHolding\""})
    EXPECT_NE(nodes.out.find(id), std::string::npos) << id;
}

}  // namespace
