#include <gtest/gtest.h>

#include <algorithm>

#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

// Loads the mini TBox plus `abox` (written to a file) and returns the diagnostics of `check`.
struct Checked {
  std::filesystem::path file;
  std::vector<Diagnostic> all;
  std::vector<Diagnostic> of(const std::string& check) const {
    std::vector<Diagnostic> out;
    std::copy_if(all.begin(), all.end(), std::back_inserter(out),
                 [&](const Diagnostic& d) { return d.check == check; });
    return out;
  }
};

Checked check(const std::string& abox) {
  TempDir dir;
  Checked c;
  c.file = dir.write("abox.ttl", std::string(kPrefixes) + abox);
  LoadOptions options;
  options.throw_on_error = false;
  const auto kb = KnowledgeBase::load({data("mini-tbox.ttl"), c.file}, options);
  c.all = kb.validate();
  return c;
}

std::string describe(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += d.to_string() + "\n";
  return s;
}

}  // namespace

TEST(KnowledgeValidate, TheFixtureIsClean) {
  const auto kb = load_mini();
  const auto ds = kb.validate();
  EXPECT_FALSE(has_errors(ds)) << describe(ds);
}

TEST(KnowledgeValidate, SyntaxErrorIsADiagnosticWithLine) {
  const auto c = check("lab:A a airet:Product ;\n  airet:width 0.1e0 ,, .\n");
  const auto ds = c.of("syntax");
  ASSERT_FALSE(ds.empty()) << describe(c.all);
  EXPECT_EQ(ds[0].file, c.file.string());
  EXPECT_EQ(ds[0].line, 8U);
}

TEST(KnowledgeValidate, UndeclaredTermInOurNamespaces) {
  const auto c = check(
      "lab:Box1 a airet:BoxProduct ; airet:width 0.1e0 ; airet:height 0.1e0 ; airet:depth 0.1e0 ;\n"
      "  airet:colour \"red\" ;\n"
      "  airet:onShelf lab:ShelfZ .\n");
  const auto ds = c.of("undeclared");
  ASSERT_EQ(ds.size(), 3U) << describe(c.all);
  std::string text = describe(ds);
  EXPECT_NE(text.find("airet:colour is used but never declared"), std::string::npos) << text;
  EXPECT_NE(text.find("lab:ShelfZ"), std::string::npos) << text;
  EXPECT_EQ(ds[0].line, 8U);
}

TEST(KnowledgeValidate, DatatypeMismatchAndBadLexicalForm) {
  const auto c = check(
      "lab:Box1 a airet:BoxProduct ; airet:height 0.1e0 ; airet:depth 0.1e0 ;\n"
      "  airet:width \"narrow\" .\n"
      "lab:Box2 a airet:BoxProduct ; airet:width \"0.1.2\"^^xsd:double ; airet:height 0.1e0 ;\n"
      "  airet:depth 0.1e0 .\n"
      "lab:Arm9 a airet:Arm ; airet:side 3 .\n");
  const auto ds = c.of("datatype");
  const std::string text = describe(ds);
  ASSERT_GE(ds.size(), 3U) << describe(c.all);
  EXPECT_NE(text.find(":8: error: airet:width of lab:Box1"), std::string::npos) << text;
  EXPECT_NE(text.find(":9: error: \"0.1.2\" is not a valid xsd:double"), std::string::npos) << text;
  EXPECT_NE(text.find(":11: error: airet:side of lab:Arm9 has range xsd:string"), std::string::npos)
      << text;
}

TEST(KnowledgeValidate, DecimalForADoubleRangeIsAMismatch) {
  const auto c = check(
      "lab:Box1 a airet:BoxProduct ; airet:height \"0.1\"^^xsd:double ;\n"
      "  airet:depth \"0.1\"^^xsd:double ; airet:width 0.2 .\n");
  const auto ds = c.of("datatype");
  ASSERT_EQ(ds.size(), 1U) << describe(c.all);
  EXPECT_EQ(ds[0].line, 8U);
  EXPECT_NE(ds[0].message.find("write \"0.2\"^^xsd:double"), std::string::npos) << ds[0].message;
}

// Quantities, priors and prior cycles are Airet rules: tests/reasoner/test_model_check.cpp.

TEST(KnowledgeValidate, IriUsedAsClassAndProperty) {
  // The PMK defect: the same IRI as a class and a property.
  const auto c = check(
      "airet:hasGripperClass a owl:Class .\n"
      "lab:Arm1 a airet:Arm ; airet:hasGripperClass lab:Vac1 .\n"
      "lab:Vac1 a airet:VacuumGripper ; airet:gripMinWidth 0.04e0 .\n");
  const auto ds = c.of("class-property");
  ASSERT_EQ(ds.size(), 1U) << describe(c.all);
  EXPECT_EQ(ds[0].line, 7U);
  EXPECT_NE(ds[0].message.find("airet:hasGripperClass is used both as a class"), std::string::npos)
      << ds[0].message;
  EXPECT_NE(ds[0].message.find(":8)"), std::string::npos) << ds[0].message;
}
