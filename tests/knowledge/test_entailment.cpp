#include <gtest/gtest.h>

#include <algorithm>

#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

struct Mini : ::testing::Test {
  KnowledgeBase kb = load_mini();
  TermId id(const std::string& name) const { return kb.require(name); }
  bool has(const std::string& s, const std::string& p, const std::string& o) const {
    return kb.contains({id(s), id(p), id(o)});
  }
  bool inferred(const std::string& s, const std::string& p, const std::string& o) const {
    return kb.origin({id(s), id(p), id(o)}) == Origin::Inferred;
  }
};

}  // namespace

TEST_F(Mini, SubclassHierarchyIsClosed) {
  EXPECT_TRUE(kb.is_subclass_of(id("airet:PickVacBox"), id("airet:ActionType")));
  EXPECT_TRUE(inferred("airet:PickVacBox", "rdfs:subClassOf", "airet:ActionType"));
  EXPECT_FALSE(kb.is_subclass_of(id("airet:ActionType"), id("airet:PickVacBox")));
  const auto subs = kb.subclasses(id("airet:Gripper"));
  EXPECT_NE(std::find(subs.begin(), subs.end(), id("airet:VacuumGripper")), subs.end());
}

TEST_F(Mini, TypesPropagateUpTheHierarchy) {
  EXPECT_TRUE(kb.is_instance_of(id("CerealBox1"), id("airet:Product")));
  EXPECT_TRUE(inferred("CerealBox1", "rdf:type", "airet:Product"));
  EXPECT_FALSE(inferred("CerealBox1", "rdf:type", "airet:BoxProduct"));  // asserted
  EXPECT_TRUE(kb.is_instance_of(id("Tiago2"), id("cora:Robot")));
}

TEST_F(Mini, EquivalentClassesShareInstances) {
  EXPECT_TRUE(kb.is_instance_of(id("VacuumGripTiago2"), id("airet:EndEffector")));
  EXPECT_TRUE(kb.is_subclass_of(id("airet:EndEffector"), id("airet:Gripper")));
  EXPECT_TRUE(kb.is_subclass_of(id("airet:Gripper"), id("airet:EndEffector")));
}

TEST_F(Mini, SubPropertyValuesAreEntailed) {
  // hasArm ⊑ hasPart ⊑ cora:robotPart
  const auto parts = kb.objects(id("Tiago2"), id("cora:robotPart"));
  EXPECT_NE(std::find(parts.begin(), parts.end(), id("LeftArmTiago2")), parts.end());
  EXPECT_TRUE(inferred("Tiago2", "airet:hasPart", "LeftArmTiago2"));
}

TEST_F(Mini, TransitivePartOfReachesComponents) {
  // Tiago2 hasArm LeftArm hasGripper VacuumGrip: hasPart is transitive.
  EXPECT_TRUE(has("Tiago2", "airet:hasPart", "VacuumGripTiago2"));
  EXPECT_TRUE(has("Tiago2", "airet:hasPart", "ServomotorLeftTiago2"));
  EXPECT_FALSE(has("Tiago2", "airet:hasGripper", "VacuumGripTiago2"));  // not transitive
}

TEST_F(Mini, InversesAreEntailed) {
  EXPECT_TRUE(inferred("VacuumGripTiago2", "airet:isPartOf", "LeftArmTiago2"));
  EXPECT_TRUE(has("VacuumGripTiago2", "airet:isPartOf", "Tiago2"));
}

TEST_F(Mini, SymmetricPropertiesGoBothWays) {
  EXPECT_TRUE(inferred("ShelfB", "airet:adjacentTo", "ShelfA"));
}

TEST_F(Mini, DomainAndRangeType) {
  // LeftArmTiago2 is only a NamedIndividual in the file; hasArm's range makes it an Arm.
  EXPECT_TRUE(inferred("LeftArmTiago2", "rdf:type", "airet:Arm"));
  EXPECT_TRUE(kb.is_instance_of(id("LeftArmTiago2"), id("airet:RobotPart")));
  // hasArm's domain
  EXPECT_TRUE(kb.is_instance_of(id("Tiago2"), id("cora:Robot")));
}

TEST_F(Mini, MostSpecificTypes) {
  const auto types = kb.most_specific_types(id("VacuumGripTiago2"));
  ASSERT_EQ(types.size(), 1U);
  EXPECT_EQ(kb.local_name(types[0]), "VacuumGripper");
  const auto arm = kb.most_specific_types(id("LeftArmTiago2"));
  ASSERT_EQ(arm.size(), 1U);
  EXPECT_EQ(kb.local_name(arm[0]), "Arm");
}

TEST_F(Mini, AnnotationValuesOnClasses) {
  const auto grippers = kb.annotation_values(id("airet:PickVacBox"), id("airet:forGripperType"));
  ASSERT_EQ(grippers.size(), 1U);
  EXPECT_EQ(grippers[0], id("airet:VacuumGripper"));
}

TEST_F(Mini, InferredFactsAreMarkedInFactsAbout) {
  const auto facts = kb.facts_about(id("Tiago2"));
  const auto asserted = std::count_if(facts.begin(), facts.end(),
                                      [](const Fact& f) { return f.origin == Origin::Asserted; });
  EXPECT_EQ(asserted, 3);  // a TIAGoPlusPlus, two hasArm
  EXPECT_GT(facts.size(), 3U);
}

TEST(KnowledgeEntailment, TransitiveChainOfFiveIsClosed) {
  KnowledgeBase kb;
  kb.load_text(
      "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
      "<http://x/p> a owl:TransitiveProperty .\n"
      "<http://x/a> <http://x/p> <http://x/b> . <http://x/c> <http://x/p> <http://x/d> .\n"
      "<http://x/b> <http://x/p> <http://x/c> . <http://x/d> <http://x/p> <http://x/e> .\n",
      Syntax::Turtle);
  const TermId p = kb.find_iri("http://x/p");
  EXPECT_EQ(kb.objects(kb.find_iri("http://x/a"), p).size(), 4U);
  EXPECT_EQ(kb.subjects(p, kb.find_iri("http://x/e")).size(), 4U);
}
