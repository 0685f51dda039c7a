// With --json, every failing command prints one JSON error document of the same shape on stdout
// ({"error": {"kind", "message", "file", "line", "column"}}) besides the message on stderr; the
// exit statuses stay 0/1/2.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "support/run_cli.hpp"

namespace {

using airet::testing::run_cli;
using airet::testing::source_path;

nlohmann::json error_of(const airet::testing::CliResult& r) {
  const auto doc = nlohmann::json::parse(r.out);  // exactly one document on stdout
  EXPECT_TRUE(doc.contains("error")) << r.out;
  const auto& e = doc.at("error");
  for (const char* key : {"kind", "message", "file", "line", "column"})
    EXPECT_TRUE(e.contains(key)) << key << " missing in " << r.out;
  return e;
}

TEST(JsonErrors, AnUnknownRobotIsAQueryErrorDocument) {
  const auto r = run_cli({"reason", "--kb", source_path("ontology").string(), "--kb",
                          source_path("worlds/airlab").string(), "--robot", "Tiago9", "--task",
                          "pick", "--object", "CerealBox1", "--json"});
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(r.err.empty());
  const auto e = error_of(r);
  EXPECT_NE(e["message"].get<std::string>().find("Tiago9"), std::string::npos);
}

TEST(JsonErrors, ABrokenWorldNamesFileAndLine) {
  const auto dir = std::filesystem::temp_directory_path() / "airet-json-errors";
  std::filesystem::create_directories(dir);
  const auto world = dir / "broken.yaml";
  std::ofstream(world) << "robots:\n  - name: R\n    arms: 7\n";
  const auto r = run_cli({"run", "--tree", source_path("trees/pick.xml").string(), "--world",
                          world.string(), "--mode", "baseline", "--json"});
  EXPECT_EQ(r.status, 1);
  const auto e = error_of(r);
  EXPECT_EQ(e["file"], world.string());
  EXPECT_TRUE(e["line"].is_number_integer()) << r.out;
  EXPECT_EQ(e["kind"], "world");
}

TEST(JsonErrors, AUsageErrorIsADocumentWithStatusTwo) {
  const auto r = run_cli({"reason", "--no-such-option", "--json"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(error_of(r)["kind"], "usage");
}

TEST(JsonErrors, WithoutJsonNothingIsPrintedOnStdout) {
  const auto r = run_cli({"reason", "--kb", source_path("ontology").string(), "--robot", "Tiago9",
                          "--task", "pick", "--object", "X"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(r.err.empty());
}

}  // namespace
