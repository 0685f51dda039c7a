#include <gtest/gtest.h>

#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const KnowledgeError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(KnowledgeTypedAccess, NumbersInMetresWhateverTheNumericDatatype) {
  const auto kb = load_mini();
  const TermId width = kb.require("airet:width");
  EXPECT_DOUBLE_EQ(*kb.number(kb.require("CerealBox1"), width), 0.20);  // xsd:double
  EXPECT_DOUBLE_EQ(*kb.number(kb.require("YoghurtBottle1"), width), 0.07);
  KnowledgeBase other;
  other.load_text(std::string(kPrefixes) + "lab:B airet:width 0.07 ; airet:mass 2 .\n",
                  Syntax::Turtle);
  EXPECT_DOUBLE_EQ(*other.number(other.require("B"), other.require("width")), 0.07);  // decimal
  EXPECT_DOUBLE_EQ(*other.number(other.require("B"), other.require("mass")), 2.0);    // integer
  EXPECT_DOUBLE_EQ(*kb.number(kb.require("ServoGripRightTiago2"), kb.require("gripMaxWidth")),
                   0.15);
  EXPECT_FALSE(kb.number(kb.require("Tiago2"), width).has_value());
}

TEST(KnowledgeTypedAccess, ProbabilityAndText) {
  const auto kb = load_mini();
  EXPECT_DOUBLE_EQ(*kb.probability(kb.require("E_LeftArmTiago2"), kb.require("valuePriorPlan")),
                   0.996);
  EXPECT_EQ(*kb.text(kb.require("LeftArmTiago2"), kb.require("airet:side")), "left");
}

TEST(KnowledgeTypedAccess, WidthThatIsNotANumberNamesTheTriple) {
  TempDir dir;
  const auto file = dir.write("w.ttl", std::string(kPrefixes) +
                                           "lab:Box a owl:Thing ;\n"
                                           "  airet:width \"wide\" .\n");
  const auto kb = KnowledgeBase::load({file});
  const auto what =
      error_of([&] { (void)kb.number(kb.require("lab:Box"), kb.require("airet:width")); });
  EXPECT_EQ(what.rfind(file.string() + ":8: ", 0), 0U) << what;
  EXPECT_NE(what.find("airet:width"), std::string::npos) << what;
  EXPECT_NE(what.find("lab:Box"), std::string::npos) << what;
  EXPECT_NE(what.find("\"wide\""), std::string::npos) << what;
}

TEST(KnowledgeTypedAccess, InvalidLexicalFormIsAnErrorOnAccess) {
  KnowledgeBase kb;
  kb.load_text(std::string(kPrefixes) + "lab:Box airet:width \"1.2.3\"^^xsd:double .\n",
               Syntax::Turtle, "t.ttl");
  const auto what =
      error_of([&] { (void)kb.number(kb.require("lab:Box"), kb.require("airet:width")); });
  EXPECT_NE(what.find("not a valid xsd:double"), std::string::npos) << what;
}

TEST(KnowledgeTypedAccess, ProbabilityOutsideUnitIntervalThrows) {
  KnowledgeBase kb;
  kb.load_text(std::string(kPrefixes) + "lab:E airet:valuePriorPlan 1.5 .\n", Syntax::Turtle);
  EXPECT_THROW((void)kb.probability(kb.require("lab:E"), kb.require("airet:valuePriorPlan")),
               KnowledgeError);
}

TEST(KnowledgeTypedAccess, TwoDifferentValuesForOneQuantityThrow) {
  KnowledgeBase kb;
  kb.load_text(std::string(kPrefixes) + "lab:B airet:width 0.1 , 0.2 .\n", Syntax::Turtle);
  EXPECT_THROW((void)kb.number(kb.require("lab:B"), kb.require("airet:width")), KnowledgeError);
}

TEST(KnowledgeNames, LocalPrefixedAndFullIri) {
  const auto kb = load_mini();
  const TermId id = kb.find_iri(lab_iri("Tiago2"));
  EXPECT_EQ(kb.resolve("Tiago2"), id);
  EXPECT_EQ(kb.resolve("lab:Tiago2"), id);
  EXPECT_EQ(kb.resolve(lab_iri("Tiago2")), id);
  EXPECT_EQ(kb.resolve("<" + lab_iri("Tiago2") + ">"), id);
  EXPECT_EQ(kb.local_name(id), "Tiago2");
  EXPECT_EQ(kb.display(id), "lab:Tiago2");
  EXPECT_EQ(kb.resolve("Tiago9"), kNoTerm);
  EXPECT_EQ(kb.resolve("nope:Tiago2"), kNoTerm);
}

TEST(KnowledgeNames, UnknownNameSuggestsClosestNames) {
  const auto kb = load_mini();
  try {
    (void)kb.require("Tiago3");
    FAIL() << "no exception";
  } catch (const UnknownNameError& e) {
    ASSERT_FALSE(e.suggestions().empty());
    EXPECT_EQ(e.suggestions().front(), "Tiago2");
    EXPECT_NE(std::string(e.what()).find("did you mean"), std::string::npos);
  }
  const auto close = kb.closest_names("cerealbox1");
  ASSERT_FALSE(close.empty());
  EXPECT_EQ(close.front(), "CerealBox1");  // case-insensitive
  EXPECT_TRUE(kb.closest_names("CompletelyDifferentThing").empty());
}

TEST(KnowledgeNames, AmbiguousLocalNamePrefersTheDescribedTerm) {
  KnowledgeBase kb;
  kb.load_text(std::string(kPrefixes) +
                   "lab:Gripper a owl:NamedIndividual .\n"
                   "lab:X airet:p airet:Gripper .\n",
               Syntax::Turtle);
  EXPECT_EQ(kb.resolve("Gripper"), kb.find_iri(lab_iri("Gripper")));
  KnowledgeBase both;
  both.load_text(std::string(kPrefixes) +
                     "lab:Gripper a owl:NamedIndividual .\n"
                     "airet:Gripper a owl:Class .\n",
                 Syntax::Turtle);
  EXPECT_EQ(both.resolve("Gripper"), kNoTerm);
  try {
    (void)both.require("Gripper");
    FAIL();
  } catch (const UnknownNameError& e) {
    EXPECT_NE(std::string(e.what()).find("ambiguous"), std::string::npos);
    EXPECT_EQ(e.suggestions().size(), 2U);
  }
}
