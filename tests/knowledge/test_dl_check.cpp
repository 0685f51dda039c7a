#include <gtest/gtest.h>
#include <unistd.h>

#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

bool konclude_installed() {
  return ::access("/usr/bin/Konclude", X_OK) == 0;
}

KnowledgeBase load_text(const std::string& text) {
  KnowledgeBase kb;
  kb.load_text(std::string(kPrefixes) + text, Syntax::Turtle, "dl.ttl");
  return kb;
}

}  // namespace

TEST(KnowledgeDlCheck, FixtureIsConsistent) {
  if (!konclude_installed()) GTEST_SKIP() << "Konclude not installed";
  const auto result = dl_check(load_mini());
  EXPECT_TRUE(result.reasoner_available);
  EXPECT_TRUE(result.ran);
  EXPECT_TRUE(result.consistent);
  EXPECT_TRUE(result.unsatisfiable_classes.empty());
  EXPECT_FALSE(has_errors(result.diagnostics));
}

TEST(KnowledgeDlCheck, DisjointMembershipIsInconsistent) {
  if (!konclude_installed()) GTEST_SKIP() << "Konclude not installed";
  const auto kb = load_text(
      "airet:VacuumGripper a owl:Class . airet:ServoElectricGripper a owl:Class .\n"
      "airet:VacuumGripper owl:disjointWith airet:ServoElectricGripper .\n"
      "lab:G a airet:VacuumGripper , airet:ServoElectricGripper .\n");
  const auto result = dl_check(kb);
  EXPECT_TRUE(result.ran);
  EXPECT_FALSE(result.consistent);
  EXPECT_TRUE(has_errors(result.diagnostics));
}

TEST(KnowledgeDlCheck, UnsatisfiableClassIsNamedWithItsLine) {
  if (!konclude_installed()) GTEST_SKIP() << "Konclude not installed";
  const auto kb = load_text(
      "airet:VacuumGripper a owl:Class . airet:ServoElectricGripper a owl:Class .\n"
      "airet:VacuumGripper owl:disjointWith airet:ServoElectricGripper .\n"
      "airet:HybridGripper a owl:Class ;\n"
      "  rdfs:subClassOf airet:VacuumGripper , airet:ServoElectricGripper .\n");
  const auto result = dl_check(kb);
  EXPECT_TRUE(result.consistent);
  ASSERT_EQ(result.unsatisfiable_classes.size(), 1U);
  EXPECT_EQ(result.unsatisfiable_classes[0], airet_iri("HybridGripper"));
  ASSERT_EQ(result.diagnostics.size(), 1U);
  EXPECT_EQ(result.diagnostics[0].file, "dl.ttl");
  EXPECT_EQ(result.diagnostics[0].line, 9U);
}

TEST(KnowledgeDlCheck, MissingReasonerIsReportedNotFatal) {
  DlCheckOptions options;
  options.konclude = "/nonexistent/Konclude";
  const auto result = dl_check(load_mini(), options);
  EXPECT_FALSE(result.reasoner_available);
  EXPECT_FALSE(result.ran);
  EXPECT_FALSE(has_errors(result.diagnostics));
  ASSERT_EQ(result.diagnostics.size(), 1U);
  EXPECT_NE(result.diagnostics[0].message.find("not installed"), std::string::npos);
}

TEST(KnowledgeDlCheck, ReasonerThatGivesNoVerdictIsAnError) {
  // /bin/true exits 0 and prints nothing, like Konclude on a file it could not read.
  DlCheckOptions options;
  options.konclude = "/bin/true";
  const auto result = dl_check(load_mini(), options);
  EXPECT_TRUE(result.reasoner_available);
  EXPECT_FALSE(result.ran);
  EXPECT_TRUE(has_errors(result.diagnostics));
}

TEST(KnowledgeDlCheck, HangingReasonerIsKilledAtTheTimeout) {
  TempDir dir;
  const auto script = dir.write("hang.sh", "#!/bin/sh\nexec sleep 30\n");
  std::filesystem::permissions(script, std::filesystem::perms::owner_all);
  DlCheckOptions options;
  options.konclude = script;
  options.timeout = std::chrono::milliseconds(300);
  const auto start = std::chrono::steady_clock::now();
  const auto result = dl_check(load_mini(), options);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_FALSE(result.ran);
  ASSERT_FALSE(result.diagnostics.empty());
  EXPECT_NE(result.diagnostics[0].message.find("within 300 ms"), std::string::npos);
}
