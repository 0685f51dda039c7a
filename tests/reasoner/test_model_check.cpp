// Airet's rules about a store (reasoner/model_check.hpp): each mistake reported at its line. The
// quantity, prior and cycle cases moved here from the knowledge room's validate() tests.
#include "airet/reasoner/model_check.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <fstream>
#include <set>

#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;
namespace kn = airet::knowledge;

namespace {

const char* kPrefixes =
    "@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .\n"
    "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
    "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
    "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
    "@prefix airet: <http://purl.org/airet/ontology#> .\n"
    "@prefix lab: <http://purl.org/airet/airlab#> .\n";  // the ABox starts at line 7

struct Checked {
  std::filesystem::path file;
  std::vector<kn::Diagnostic> all;
  std::vector<kn::Diagnostic> of(const std::string& check) const {
    std::vector<kn::Diagnostic> out;
    std::copy_if(all.begin(), all.end(), std::back_inserter(out),
                 [&](const kn::Diagnostic& d) { return d.check == check; });
    return out;
  }
};

std::string describe(const std::vector<kn::Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += d.to_string() + "\n";
  return s;
}

// A fresh folder removed at the end of the test.
struct TempDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("airet-model-check-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
  TempDir() { std::filesystem::create_directories(path); }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  static int& counter() {
    static int n = 0;
    return n;
  }
};

// `abox` written to a file (after the prefixes) and loaded after `base`.
Checked check(const std::vector<std::filesystem::path>& base, const std::string& abox) {
  TempDir dir;
  Checked c;
  c.file = dir.path / "abox.ttl";
  std::ofstream(c.file) << kPrefixes << abox;
  kn::LoadOptions options;
  options.throw_on_error = false;
  auto paths = base;
  paths.push_back(c.file);
  const auto kb = kn::KnowledgeBase::load(paths, options);
  c.all = reasoner::check_model(kb);
  return c;
}

Checked check_mini(const std::string& abox) {
  return check({source_path("tests/knowledge/data/mini-tbox.ttl")}, abox);
}

}  // namespace

TEST(ModelCheck, TheAirlabStoreIsClean) {
  const auto ds = reasoner::check_model(load_airlab());
  EXPECT_TRUE(ds.empty()) << describe(ds);
}

TEST(ModelCheck, PriorOutsideUnitInterval) {
  const auto c = check_mini(
      "lab:E_A a airet:PriorOverPlans ; airet:valuePriorPlan 1.2e0 .\n"
      "lab:E_B a airet:PriorOverPlans ; airet:valuePriorPlan -0.1e0 .\n"
      "lab:E_C a airet:PriorOverPlans ; airet:valuePriorPlan 1.0e0 .\n");
  const auto ds = c.of("prior-range");
  ASSERT_EQ(ds.size(), 2U) << describe(c.all);
  EXPECT_EQ(ds[0].line, 7U);
  EXPECT_EQ(ds[0].file, c.file.string());
  EXPECT_NE(ds[0].message.find("lab:E_A"), std::string::npos);
  EXPECT_NE(ds[0].message.find("outside [0, 1]"), std::string::npos);
  EXPECT_EQ(ds[1].line, 8U);
}

TEST(ModelCheck, NegativeOrMissingDimension) {
  const auto c = check_mini(
      "lab:Box1 a airet:BoxProduct ; airet:width -0.1e0 ; airet:height 0.1e0 ; airet:depth 0.1e0 "
      ".\n"
      "lab:Box2 a airet:BoxProduct ; airet:height 0.1e0 ; airet:depth 0.1e0 .\n"
      "lab:Grip a airet:ServoElectricGripper .\n"
      "lab:Vac a airet:VacuumGripper ; airet:gripMinWidth -0.04e0 .\n");
  const std::string text = describe(c.of("dimension"));
  EXPECT_NE(text.find(":7: error: airet:width of lab:Box1 is negative"), std::string::npos) << text;
  EXPECT_NE(text.find(":8: error: lab:Box2 (a product) has no airet:width"), std::string::npos)
      << text;
  EXPECT_NE(text.find(":9: error: lab:Grip (a servo-electric gripper) has no airet:gripMaxWidth"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(":10: error: airet:gripMinWidth of lab:Vac is negative"), std::string::npos)
      << text;
}

TEST(ModelCheck, AQuantityMustBeANumber) {
  const auto c = check_mini(
      "lab:Box1 a airet:BoxProduct ; airet:height 0.1e0 ; airet:depth 0.1e0 ;\n"
      "  airet:width \"narrow\" .\n");
  const auto ds = c.of("datatype");
  ASSERT_EQ(ds.size(), 1U) << describe(c.all);
  EXPECT_EQ(ds[0].line, 8U);
  EXPECT_NE(ds[0].message.find("airet:width of lab:Box1 must be a number"), std::string::npos);
}

TEST(ModelCheck, NonFiniteQuantitiesAreReported) {
  const auto c = check({},
                       "lab:Box a owl:NamedIndividual ;\n"
                       "  airet:width \"NaN\"^^xsd:double ;\n"
                       "  airet:height \"INF\"^^xsd:double .\n");
  std::set<unsigned> lines;
  for (const auto& d : c.of("dimension"))
    if (d.message.find("finite") != std::string::npos) lines.insert(d.line);
  EXPECT_EQ(lines, (std::set<unsigned>{8U, 9U})) << describe(c.all);
}

TEST(ModelCheck, CycleInPriorsIsNamed) {
  const auto c = check_mini(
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

TEST(ModelCheck, SharedPriorNodeIsNotACycle) {
  const auto c = check_mini(
      "lab:E_A a airet:PriorOverPlans ; airet:valuePriorPlan 0.9e0 ;\n"
      "  airet:hasPriorOverPlans lab:E_B , lab:E_C .\n"
      "lab:E_B a airet:PriorOverPlans ; airet:valuePriorPlan 0.9e0 ; airet:hasPriorOverPlans "
      "lab:E_Bat .\n"
      "lab:E_C a airet:PriorOverPlans ; airet:valuePriorPlan 0.9e0 ; airet:hasPriorOverPlans "
      "lab:E_Bat .\n"
      "lab:E_Bat a airet:PriorOverPlans ; airet:valuePriorPlan 0.99e0 .\n");
  EXPECT_TRUE(c.all.empty()) << describe(c.all);
}

// The newcomer's mistake of issue 17: a servo pick on the vacuum gripper of Tiago2's left arm.
TEST(ModelCheck, AnActionTypeForAnotherGripperIsRefusedAtItsLine) {
  const auto c = check(airlab_paths(),
                       "lab:PickServoCylinderTiago2LeftTypo\n"
                       "    a owl:NamedIndividual , airet:PickServoCylinder ;\n"
                       "    airet:actionOf lab:Tiago2 ;\n"
                       "    airet:usesArm lab:LeftArmTiago2 ;\n"
                       "    airet:usesGripper lab:VacuumGripTiago2 ;\n"
                       "    airet:hasPriorOverPlans lab:E_LeftArmTiago2 , lab:E_ServoCylProd .\n");
  const auto ds = c.of("action-type");
  ASSERT_EQ(ds.size(), 1U) << describe(c.all);
  EXPECT_EQ(ds[0].file, c.file.string());
  EXPECT_EQ(ds[0].line, 8U);  // where it is typed airet:PickServoCylinder
  EXPECT_NE(ds[0].message.find("an action for a airet:ServoElectricGripper, but it uses "
                               "lab:VacuumGripTiago2 (airet:VacuumGripper): type it "
                               "airet:PickVacCylinder"),
            std::string::npos)
      << ds[0].message;
}

TEST(ModelCheck, TwoActionTypesForDifferentShapes) {
  const auto c =
      check(airlab_paths(),
            "lab:PickTwoShapes\n"
            "    a owl:NamedIndividual , airet:PickServoCylinder , airet:PickServoBox ;\n"
            "    airet:actionOf lab:Tiago1 ;\n"
            "    airet:usesArm lab:LeftArmTiago1 ;\n"
            "    airet:usesGripper lab:ServoGripLeftTiago1 ;\n"
            "    airet:hasPriorOverPlans lab:E_LeftArmTiago1 .\n");
  const auto ds = c.of("action-type");
  ASSERT_EQ(ds.size(), 1U) << describe(c.all);
  EXPECT_EQ(ds[0].line, 8U);
  EXPECT_NE(ds[0].message.find("is both"), std::string::npos) << ds[0].message;
}

TEST(ModelCheck, PartsThatDoNotBelongTogether) {
  const auto c = check(airlab_paths(),
                       "lab:PickMixed\n"
                       "    a owl:NamedIndividual , airet:PickServoBox ;\n"
                       "    airet:actionOf lab:Tiago1 ;\n"
                       "    airet:usesArm lab:RightArmTiago1 ;\n"
                       "    airet:usesGripper lab:ServoGripLeftTiago1 ;\n"
                       "    airet:hasPriorOverPlans lab:E_LeftArmTiago1 , lab:E_Missing .\n");
  const std::string types = describe(c.of("action-type"));
  EXPECT_NE(types.find(":11: error: lab:PickMixed uses lab:ServoGripLeftTiago1, which is not a "
                       "gripper of its arm lab:RightArmTiago1"),
            std::string::npos)
      << describe(c.all);
  const std::string side = describe(c.of("prior-side"));
  EXPECT_NE(side.find(":12: error: lab:PickMixed uses lab:RightArmTiago1 but its prior node "
                      "lab:E_LeftArmTiago1 is about lab:LeftArmTiago1"),
            std::string::npos)
      << describe(c.all);
  const std::string node = describe(c.of("prior-node"));
  EXPECT_NE(node.find(":12: error: lab:E_Missing (a prior node of lab:PickMixed) is described "
                      "nowhere"),
            std::string::npos)
      << describe(c.all);
}
