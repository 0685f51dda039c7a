#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "kb_test_support.hpp"
#include "support/run_cli.hpp"

using airet::testing::run_cli;
using namespace airet::knowledge::testing;

namespace {

// A writable copy of the fixture store (kb set writes a journal beside it).
struct StoreCopy {
  TempDir dir;
  StoreCopy() {
    std::filesystem::copy_file(data("mini-tbox.ttl"), dir.path() / "tbox.ttl");
    std::filesystem::copy_file(data("mini-abox.ttl"), dir.path() / "abox.ttl");
  }
  std::string path() const { return dir.path().string(); }
};

}  // namespace

TEST(KbCli, CheckPassesOnTheFixture) {
  StoreCopy store;
  const auto r = run_cli({"kb", "check", "--kb", store.path()});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("0 error(s)"), std::string::npos) << r.out;
}

TEST(KbCli, CheckJsonIsOneDocument) {
  StoreCopy store;
  const auto r = run_cli({"kb", "check", "--json", "--no-dl", "--kb", store.path()});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_TRUE(doc["ok"].get<bool>());
  EXPECT_EQ(doc["files"].size(), 2U);
  EXPECT_GT(doc["inferred_triples"].get<int>(), 0);
}

TEST(KbCli, CheckRejectsABrokenStoreWithFileAndLine) {
  StoreCopy store;
  store.dir.write("bad.ttl", std::string(kPrefixes) +
                                 "lab:E a airet:PriorOverPlans ;\n"
                                 "  airet:valuePriorPlan \"1.5\"^^xsd:double .\n");
  const auto r = run_cli({"kb", "check", "--no-dl", "--kb", store.path()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find((store.dir.path() / "bad.ttl").string() + ":8: error: "), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("outside [0, 1]"), std::string::npos) << r.err;
}

TEST(KbCli, CheckSaysWhenKoncludeIsMissing) {
  StoreCopy store;
  const auto r =
      run_cli({"kb", "check", "--konclude", "/nonexistent/Konclude", "--kb", store.path()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Konclude not installed"), std::string::npos) << r.out;
}

TEST(KbCli, ShowMarksInferredFacts) {
  StoreCopy store;
  const auto r = run_cli({"kb", "show", "--kb", store.path(), "VacuumGripTiago2"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("[inferred] airet:isPartOf"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("most specific types: airet:VacuumGripper"), std::string::npos) << r.out;
  const auto j = run_cli({"kb", "show", "--json", "--kb", store.path(), "lab:VacuumGripTiago2"});
  ASSERT_EQ(j.status, 0) << j.err;
  const auto doc = nlohmann::json::parse(j.out);
  bool inferred_part = false, asserted_type = false;
  for (const auto& f : doc["facts"]) {
    if (f["property"] == "airet:isPartOf" && f["value"] == "Tiago2" && f["inferred"] == true)
      inferred_part = true;
    if (f["property"] == "rdf:type" && f["value"] == "VacuumGripper" && f["inferred"] == false)
      asserted_type = f.contains("source");
  }
  EXPECT_TRUE(inferred_part);
  EXPECT_TRUE(asserted_type);
}

TEST(KbCli, ShowUnknownNameSuggests) {
  StoreCopy store;
  const auto r = run_cli({"kb", "show", "--kb", store.path(), "Tiago3"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("did you mean Tiago2"), std::string::npos) << r.err;
}

TEST(KbCli, SetIsPersisted) {
  StoreCopy store;
  const auto set = run_cli({"kb", "set", "--kb", store.path(), "CerealBox1", "width", "0.25"});
  ASSERT_EQ(set.status, 0) << set.err;
  EXPECT_TRUE(std::filesystem::exists(store.dir.path() / "airet-updates.journal"));
  const auto health = run_cli(
      {"kb", "set", "--add", "--kb", store.path(), "ShelfB", "airet:adjacentTo", "lab:ShelfA"});
  ASSERT_EQ(health.status, 0) << health.err;
  const auto show = run_cli({"kb", "show", "--json", "--kb", store.path(), "CerealBox1"});
  ASSERT_EQ(show.status, 0) << show.err;
  const auto doc = nlohmann::json::parse(show.out);
  int widths = 0;
  for (const auto& f : doc["facts"])
    if (f["property"] == "airet:width") {
      ++widths;
      EXPECT_EQ(f["value"], "0.25");
    }
  EXPECT_EQ(widths, 1);
  const auto stats = run_cli({"kb", "stats", "--json", "--kb", store.path()});
  EXPECT_EQ(nlohmann::json::parse(stats.out)["version"], 2);
}

TEST(KbCli, SetRejectsANonNumberForANumericProperty) {
  StoreCopy store;
  const auto r = run_cli({"kb", "set", "--kb", store.path(), "CerealBox1", "width", "wide"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("not a number"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(store.dir.path() / "airet-updates.journal") &&
               std::filesystem::file_size(store.dir.path() / "airet-updates.journal") > 16);
}

TEST(KbCli, StatsReportsCounts) {
  StoreCopy store;
  const auto r = run_cli({"kb", "stats", "--json", "--kb", store.path()});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_GT(doc["asserted_triples"].get<int>(), 100);
  EXPECT_GT(doc["inferred_triples"].get<int>(), 0);
  EXPECT_GT(doc["classes"].get<int>(), 10);
  EXPECT_GT(doc["individuals"].get<int>(), 10);
  EXPECT_GE(doc["load_ms"].get<double>(), 0.0);
}

TEST(KbCli, MissingKbIsAUsageError) {
  const auto r = run_cli({"kb", "stats"});
  EXPECT_EQ(r.status, 2);
}
