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

TEST(KnowledgeValidate, PriorOutsideUnitInterval) {
  const auto c = check(
      "lab:E_A a airet:PriorOverPlans ; airet:valuePriorPlan 1.2e0 .\n"
      "lab:E_B a airet:PriorOverPlans ; airet:valuePriorPlan -0.1e0 .\n"
      "lab:E_C a airet:PriorOverPlans ; airet:valuePriorPlan 1.0e0 .\n");
  const auto ds = c.of("prior-range");
  ASSERT_EQ(ds.size(), 2U) << describe(c.all);
  EXPECT_EQ(ds[0].line, 7U);
  EXPECT_NE(ds[0].message.find("lab:E_A"), std::string::npos);
  EXPECT_NE(ds[0].message.find("outside [0, 1]"), std::string::npos);
  EXPECT_EQ(ds[1].line, 8U);
}

TEST(KnowledgeValidate, NegativeOrMissingDimension) {
  const auto c = check(
      "lab:Box1 a airet:BoxProduct ; airet:width -0.1e0 ; airet:height 0.1e0 ; airet:depth 0.1e0 "
      ".\n"
      "lab:Box2 a airet:BoxProduct ; airet:height 0.1e0 ; airet:depth 0.1e0 .\n"
      "lab:Grip a airet:ServoElectricGripper .\n"
      "lab:Vac a airet:VacuumGripper ; airet:gripMinWidth -0.04e0 .\n");
  const auto ds = c.of("dimension");
  const std::string text = describe(ds);
  EXPECT_NE(text.find(":7: error: airet:width of lab:Box1 is negative"), std::string::npos) << text;
  EXPECT_NE(text.find(":8: error: lab:Box2 (a product) has no airet:width"), std::string::npos)
      << text;
  EXPECT_NE(text.find(":9: error: lab:Grip (a servo-electric gripper) has no airet:gripMaxWidth"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(":10: error: airet:gripMinWidth of lab:Vac is negative"), std::string::npos)
      << text;
}

TEST(KnowledgeValidate, CycleInPriorsIsNamed) {
  const auto c = check(
      "lab:E_A a airet:PriorOverPlans ; airet:valuePriorPlan 0.9e0 ; airet:hasPriorOverPlans "
      "lab:E_B .\n"
      "lab:E_B a airet:PriorOverPlans ; airet:valuePriorPlan 0.9e0 ; airet:hasPriorOverPlans "
      "lab:E_C .\n"
      "lab:E_C a airet:PriorOverPlans ; airet:valuePriorPlan 0.9e0 ; airet:hasPriorOverPlans "
      "lab:E_A .\n"
      "lab:E_D a airet:PriorOverPlans ; airet:valuePriorPlan 0.9e0 ; airet:hasPriorOverPlans "
      "lab:E_B .\n");
  const auto ds = c.of("prior-cycle");
  ASSERT_EQ(ds.size(), 1U) << describe(c.all);
  EXPECT_NE(ds[0].message.find("lab:E_A -> lab:E_B -> lab:E_C -> lab:E_A"), std::string::npos)
      << ds[0].message;
  EXPECT_EQ(ds[0].line, 9U);  // the edge that closes the cycle
}

TEST(KnowledgeValidate, SharedPriorNodeIsNotACycle) {
  const auto c = check(
      "lab:E_A a airet:PriorOverPlans ; airet:valuePriorPlan 0.9e0 ;\n"
      "  airet:hasPriorOverPlans lab:E_B , lab:E_C .\n"
      "lab:E_B a airet:PriorOverPlans ; airet:valuePriorPlan 0.9e0 ; airet:hasPriorOverPlans "
      "lab:E_Bat .\n"
      "lab:E_C a airet:PriorOverPlans ; airet:valuePriorPlan 0.9e0 ; airet:hasPriorOverPlans "
      "lab:E_Bat .\n"
      "lab:E_Bat a airet:PriorOverPlans ; airet:valuePriorPlan 0.99e0 .\n");
  EXPECT_TRUE(c.of("prior-cycle").empty()) << describe(c.all);
  EXPECT_FALSE(has_errors(c.all)) << describe(c.all);
}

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
