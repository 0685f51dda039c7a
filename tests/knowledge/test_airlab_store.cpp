// The real AIR-lab store (worlds/airlab, ontology/airet.ttl): it loads the same from Turtle and
// from its RDF/XML copy, passes our checks and Konclude, and holds the facts and the priors the
// thesis case studies rely on (products of the Bayesian networks computed here by walking
// airet:hasPriorOverPlans, independently of the reasoner room).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

std::filesystem::path repo(const std::string& relative) {
  return std::filesystem::path(AIRET_SOURCE_DIR) / relative;
}

// The store folder alone: its owl:imports pull in the TBox through worlds/airlab/catalog-v001.xml.
KnowledgeBase load_store() {
  return KnowledgeBase::load({repo("worlds/airlab")});
}

std::string sumo_iri(const std::string& local) {
  return "http://purl.org/ieee1872-owl/sumo-cora#" + local;
}
std::string cora_iri(const std::string& local) {
  return std::string(vocab::cora) + local;
}

TermId ind(const KnowledgeBase& kb, const std::string& local) {
  const TermId id = kb.find_iri(lab_iri(local));
  EXPECT_NE(id, kNoTerm) << "lab:" << local << " is not in the store";
  return id;
}
TermId ont(const KnowledgeBase& kb, const std::string& local) {
  const TermId id = kb.find_iri(airet_iri(local));
  EXPECT_NE(id, kNoTerm) << "airet:" << local << " is not in the ontology";
  return id;
}

std::set<std::string> asserted_triples(const KnowledgeBase& kb) {
  std::set<std::string> out;
  kb.for_each_fact([&](const Fact& f) {
    if (f.origin == Origin::Asserted)
      out.insert(kb.display(f.triple.subject) + " " + kb.display(f.triple.predicate) + " " +
                 kb.display(f.triple.object));
  });
  return out;
}

std::string describe(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) text += d.to_string() + "\n";
  return text;
}

// E of an action: the product of the values of every prior node reachable from it through
// airet:hasPriorOverPlans, each node once (the network is a DAG). A node whose component has
// airet:hasHealth airet:Failed takes its airet:failedPriorPlan (0.03 when absent).
struct PriorWalk {
  double product = 1.0;
  std::vector<double> factors;  // values below 1 (aggregate nodes have 1.0)
  std::size_t nodes = 0;
};

PriorWalk walk_prior(const KnowledgeBase& kb, TermId action) {
  const TermId has_prior = ont(kb, "hasPriorOverPlans");
  const TermId value = ont(kb, "valuePriorPlan");
  const TermId failed_value = ont(kb, "failedPriorPlan");
  const TermId prior_of = ont(kb, "priorOf");
  const TermId has_health = ont(kb, "hasHealth");
  const TermId failed = ont(kb, "Failed");
  PriorWalk walk;
  std::unordered_set<TermId> seen;
  std::vector<TermId> stack(kb.objects(action, has_prior).begin(),
                            kb.objects(action, has_prior).end());
  while (!stack.empty()) {
    const TermId node = stack.back();
    stack.pop_back();
    if (!seen.insert(node).second) continue;
    ++walk.nodes;
    double v = kb.probability(node, value).value_or(-1.0);
    EXPECT_GE(v, 0.0) << kb.display(node) << " has no airet:valuePriorPlan";
    const TermId component = kb.object(node, prior_of);
    if (component != kNoTerm && kb.object(component, has_health) == failed)
      v = kb.probability(node, failed_value).value_or(0.03);
    walk.product *= v;
    if (v < 1.0) walk.factors.push_back(v);
    for (TermId child : kb.objects(node, has_prior)) stack.push_back(child);
  }
  return walk;
}

double prior_of_action(const KnowledgeBase& kb, const std::string& action) {
  return walk_prior(kb, ind(kb, action)).product;
}

}  // namespace

// ---- loading -----------------------------------------------------------------------------------

TEST(AirlabStore, LoadsFromTurtleWithTheTBoxThroughItsCatalog) {
  const auto kb = load_store();
  EXPECT_TRUE(kb.diagnostics().empty()) << describe(kb.diagnostics());
  const auto files = kb.loaded_files();
  const bool tbox_loaded = std::any_of(files.begin(), files.end(), [](const auto& f) {
    return std::filesystem::path(f).filename() == "airet.ttl";
  });
  EXPECT_TRUE(tbox_loaded) << "owl:imports <http://purl.org/airet/ontology> was not followed";
  EXPECT_GT(kb.stats().asserted_triples, 1000U);
  EXPECT_GT(kb.stats().inferred_triples, 0U);
}

TEST(AirlabStore, RdfXmlCopyLoadsToTheSameTriples) {
  const auto turtle = load_store();
  const auto xml = KnowledgeBase::load({repo("worlds/airlab/rdfxml")});
  EXPECT_TRUE(xml.diagnostics().empty()) << describe(xml.diagnostics());
  const auto files = xml.loaded_files();
  EXPECT_TRUE(std::none_of(files.begin(), files.end(), [](const auto& f) {
    return std::filesystem::path(f).extension() == ".ttl";
  })) << "the RDF/XML copy must import the RDF/XML TBox";
  const auto a = asserted_triples(turtle);
  const auto b = asserted_triples(xml);
  std::vector<std::string> only_turtle, only_xml;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(only_turtle));
  std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(only_xml));
  EXPECT_TRUE(only_turtle.empty())
      << only_turtle.size() << " triples only in Turtle, e.g. " << only_turtle.front()
      << " (run scripts/make-rdfxml.sh after editing the Turtle)";
  EXPECT_TRUE(only_xml.empty()) << only_xml.size() << " triples only in RDF/XML, e.g. "
                                << only_xml.front();
  EXPECT_EQ(turtle.stats().inferred_triples, xml.stats().inferred_triples);
}

TEST(AirlabStore, TBoxRdfXmlCopyMatchesTheTurtle) {
  const auto turtle = KnowledgeBase::load({repo("ontology/airet.ttl")});
  const auto xml = KnowledgeBase::load({repo("ontology/rdfxml")});
  EXPECT_TRUE(xml.diagnostics().empty()) << describe(xml.diagnostics());
  EXPECT_EQ(asserted_triples(turtle), asserted_triples(xml));
}

// `--kb ontology` reads the Turtle files only (the RDF/XML copy lives in ontology/rdfxml/, as the
// store's does in worlds/airlab/rdfxml/): no duplicate of the TBox to parse and skip.
TEST(AirlabStore, OntologyFolderHoldsTurtleOnly) {
  const auto kb = KnowledgeBase::load({repo("ontology")});
  EXPECT_TRUE(kb.diagnostics().empty()) << describe(kb.diagnostics());
  const auto files = kb.loaded_files();
  EXPECT_EQ(files.size(), 2U);
  for (const auto& f : files) EXPECT_EQ(std::filesystem::path(f).extension(), ".ttl") << f;
}

// ---- checks ------------------------------------------------------------------------------------

TEST(AirlabStore, PassesOurChecksWithTheConstraints) {
  auto kb = KnowledgeBase::load(
      {repo("ontology/airet.ttl"), repo("ontology/airet-constraints.ttl"), repo("worlds/airlab")});
  const auto diagnostics = kb.validate();
  EXPECT_TRUE(diagnostics.empty()) << describe(diagnostics);
}

TEST(AirlabStore, KoncludeFindsItConsistentAndCatchesAContradiction) {
  auto kb = load_store();
  const auto result = dl_check(kb);
  if (!result.reasoner_available) GTEST_SKIP() << "Konclude is not installed";
  ASSERT_TRUE(result.ran) << describe(result.diagnostics);
  EXPECT_TRUE(result.consistent) << describe(result.diagnostics);
  EXPECT_TRUE(result.unsatisfiable_classes.empty()) << result.unsatisfiable_classes.front();

  // Servo-electric and vacuum grippers are disjoint: a gripper typed as both is a contradiction.
  kb.add(ind(kb, "VacuumGripTiago2"), kb.find_iri(std::string(vocab::rdf) + "type"),
         Value::resource(ont(kb, "ServoElectricGripper")));
  const auto broken = dl_check(kb);
  ASSERT_TRUE(broken.ran) << describe(broken.diagnostics);
  EXPECT_FALSE(broken.consistent);
}

TEST(AirlabStore, EveryAiretTermHasALabelAndAComment) {
  const auto kb = KnowledgeBase::load({repo("ontology/airet.ttl")});
  const TermId type = kb.find_iri(std::string(vocab::rdf) + "type");
  const TermId label = kb.find_iri(std::string(vocab::rdfs) + "label");
  const TermId comment = kb.find_iri(std::string(vocab::rdfs) + "comment");
  std::size_t declared = 0;
  for (const char* kind : {"Class", "ObjectProperty", "DatatypeProperty", "AnnotationProperty"}) {
    for (TermId term : kb.subjects(type, kb.find_iri(std::string(vocab::owl) + kind))) {
      ++declared;
      EXPECT_FALSE(kb.objects(term, label).empty()) << kb.display(term) << " has no rdfs:label";
      EXPECT_FALSE(kb.objects(term, comment).empty()) << kb.display(term) << " has no rdfs:comment";
    }
  }
  EXPECT_GT(declared, 100U);
  // Table 4-1's Airet terms and the vocabulary contract.
  for (const char* local : {"PickVacBox",
                            "PickServoBox",
                            "PickVacCylinder",
                            "PickServoCylinder",
                            "MoveBase",
                            "PickPlace",
                            "TIAGoPlusPlus",
                            "Gripper",
                            "ServoElectricGripper",
                            "VacuumGripper",
                            "MobileBase",
                            "AlgorithmParameters",
                            "ActiveInferenceParam",
                            "EncodedDesires",
                            "PriorOverPlans",
                            "MaxGripWeight",
                            "MaxGripWidth",
                            "MinGripWidth",
                            "hasActionType",
                            "hasPriorOverPlans",
                            "dependsOn",
                            "valuePriorPlan",
                            "failedPriorPlan",
                            "algorithmParam",
                            "activeInferenceDataParam"})
    EXPECT_NE(kb.find_iri(airet_iri(local)), kNoTerm) << "airet:" << local << " missing";
}

// ---- key facts
// -----------------------------------------------------------------------------------

TEST(AirlabStore, ProductAndGripperQuantities) {
  const auto kb = load_store();
  const TermId width = ont(kb, "width");
  EXPECT_DOUBLE_EQ(kb.number(ind(kb, "CerealBox1"), width).value_or(-1), 0.20);
  const double servo_max =
      kb.number(ind(kb, "ServoGripLeftTiago1"), ont(kb, "gripMaxWidth")).value_or(-1);
  const double vacuum_min =
      kb.number(ind(kb, "VacuumGripTiago2"), ont(kb, "gripMinWidth")).value_or(-1);
  EXPECT_DOUBLE_EQ(servo_max, 0.15);
  EXPECT_DOUBLE_EQ(vacuum_min, 0.04);
  // Case 1/2: the cereal box is too wide for the servo-electric grippers, fine for the vacuum.
  EXPECT_GT(kb.number(ind(kb, "CerealBox1"), width).value_or(-1), servo_max);
  EXPECT_GE(kb.number(ind(kb, "CerealBox1"), width).value_or(-1), vacuum_min);
  // Cases 3 and 4: the tomato box and the yoghurt bottle fit the servo-electric grippers.
  for (const char* product : {"TomatoBox1", "YoghurtBottle1"}) {
    const double w = kb.number(ind(kb, product), width).value_or(-1);
    EXPECT_GT(w, 0.0) << product;
    EXPECT_LE(w, servo_max) << product;
  }
  EXPECT_TRUE(kb.is_instance_of(ind(kb, "CerealBox1"), ont(kb, "BoxProduct")));
  EXPECT_TRUE(kb.is_instance_of(ind(kb, "TomatoBox1"), ont(kb, "BoxProduct")));
  EXPECT_TRUE(kb.is_instance_of(ind(kb, "YoghurtBottle1"), ont(kb, "CylinderProduct")));
  // Every product: positive dimensions and mass, a shape, a material, a shelf it fits.
  const TermId height = ont(kb, "height");
  const TermId depth = ont(kb, "depth");
  const TermId belongs_on = ont(kb, "belongsOn");
  std::size_t products = 0;
  for (TermId product : kb.instances_of(ont(kb, "Product"))) {
    ++products;
    const std::string name = kb.display(product);
    for (TermId q : {width, height, depth, ont(kb, "mass")})
      EXPECT_GT(kb.number(product, q).value_or(-1), 0.0) << name << " " << kb.display(q);
    EXPECT_TRUE(kb.is_instance_of(product, ont(kb, "BoxProduct")) ||
                kb.is_instance_of(product, ont(kb, "CylinderProduct")))
        << name;
    EXPECT_NE(kb.object(product, ont(kb, "hasMaterial")), kNoTerm) << name;
    const TermId shelf = kb.object(product, belongs_on);
    ASSERT_NE(shelf, kNoTerm) << name << " has no airet:belongsOn";
    EXPECT_TRUE(kb.is_instance_of(shelf, ont(kb, "Shelf"))) << name;
    for (TermId q : {width, height, depth})
      EXPECT_LE(kb.number(product, q).value_or(1e9), kb.number(shelf, q).value_or(-1))
          << name << " does not fit " << kb.display(shelf) << " (" << kb.display(q) << ")";
  }
  EXPECT_EQ(products, 6U);
}

TEST(AirlabStore, Tiago2LeftGripperIsAVacuumGripperAndAnInferredRobotPart) {
  const auto kb = load_store();
  const TermId tiago2 = ind(kb, "Tiago2");
  EXPECT_TRUE(kb.is_instance_of(tiago2, kb.find_iri(cora_iri("Robot"))));  // via TIAGoPlusPlus
  TermId left_gripper = kNoTerm;
  for (TermId arm : kb.objects(tiago2, ont(kb, "hasArm")))
    if (kb.text(arm, ont(kb, "side")) == "left")
      left_gripper = kb.object(arm, ont(kb, "hasGripper"));
  ASSERT_EQ(left_gripper, ind(kb, "VacuumGripTiago2"));
  EXPECT_TRUE(kb.is_instance_of(left_gripper, ont(kb, "VacuumGripper")));
  EXPECT_TRUE(kb.is_instance_of(left_gripper, ont(kb, "Gripper")));
  EXPECT_FALSE(kb.is_instance_of(left_gripper, ont(kb, "ServoElectricGripper")));
  // hasGripper ⊑ hasPart (transitive) and hasArm ⊑ hasPart: the robot has the gripper as a part,
  // and through the inverse airet:isPartOf ⊑ cora:robotPart it is a CORA robot part of Tiago2.
  const Triple has_part{tiago2, ont(kb, "hasPart"), left_gripper};
  EXPECT_EQ(kb.origin(has_part), Origin::Inferred);
  const Triple robot_part{left_gripper, kb.find_iri(cora_iri("robotPart")), tiago2};
  EXPECT_EQ(kb.origin(robot_part), Origin::Inferred);
  // Tiago1 has servo-electric grippers on both arms.
  for (TermId arm : kb.objects(ind(kb, "Tiago1"), ont(kb, "hasArm")))
    EXPECT_TRUE(
        kb.is_instance_of(kb.object(arm, ont(kb, "hasGripper")), ont(kb, "ServoElectricGripper")));
  // A robot component is an artifact (SUMO), by the class hierarchy.
  EXPECT_TRUE(
      kb.is_instance_of(ind(kb, "ServomotorLeftTiago1"), kb.find_iri(sumo_iri("Artifact"))));
}

TEST(AirlabStore, EveryPriorNodeIsAProbability) {
  const auto kb = load_store();
  std::size_t nodes = 0;
  for (TermId node : kb.instances_of(ont(kb, "PriorOverPlans"))) {
    ++nodes;
    const auto v = kb.probability(node, ont(kb, "valuePriorPlan"));
    ASSERT_TRUE(v.has_value()) << kb.display(node) << " has no airet:valuePriorPlan";
    EXPECT_GE(*v, 0.0);
    EXPECT_LE(*v, 1.0);
    if (const auto f = kb.probability(node, ont(kb, "failedPriorPlan"))) {
      EXPECT_LT(*f, *v) << kb.display(node) << ": a failed component must lower the prior";
    }
  }
  EXPECT_GT(nodes, 50U);
}

// Every usable (robot, arm, gripper, pick type) has exactly one action; each action's gripper is on
// its arm, of the class its type asks for, and its prior network is non-empty.
TEST(AirlabStore, OneActionPerRobotArmGripperAndFittingActionType) {
  const auto kb = load_store();
  const TermId action_of = ont(kb, "actionOf");
  const TermId uses_arm = ont(kb, "usesArm");
  const TermId uses_gripper = ont(kb, "usesGripper");
  const TermId for_gripper = ont(kb, "forGripperType");
  std::size_t picks = 0;
  for (const char* robot_name : {"Tiago1", "Tiago2"}) {
    const TermId robot = ind(kb, robot_name);
    for (TermId arm : kb.objects(robot, ont(kb, "hasArm"))) {
      const TermId gripper = kb.object(arm, ont(kb, "hasGripper"));
      for (const char* type_name :
           {"PickVacBox", "PickServoBox", "PickVacCylinder", "PickServoCylinder"}) {
        const TermId type = ont(kb, type_name);
        const auto wanted = kb.annotation_values(type, for_gripper);
        ASSERT_EQ(wanted.size(), 1U) << type_name << " needs one airet:forGripperType";
        const bool fits = kb.is_instance_of(gripper, wanted.front());
        std::size_t found = 0;
        for (TermId action : kb.instances_of(type)) {
          if (kb.object(action, action_of) != robot || kb.object(action, uses_arm) != arm) continue;
          ++found;
          EXPECT_EQ(kb.object(action, uses_gripper), gripper) << kb.display(action);
          EXPECT_GT(walk_prior(kb, action).nodes, 0U) << kb.display(action);
        }
        EXPECT_EQ(found, fits ? 1U : 0U)
            << robot_name << " " << kb.display(arm) << " " << type_name;
        picks += found;
      }
    }
  }
  EXPECT_EQ(picks, 8U);
  // Robots see their actions through the inverse airet:hasActionType.
  EXPECT_EQ(kb.objects(ind(kb, "Tiago2"), ont(kb, "hasActionType")).size(), 7U);
}

// ---- the thesis numbers
// --------------------------------------------------------------------------

TEST(AirlabStore, Case2VacuumPickOfTheCerealBoxIsTheThesisProduct) {
  const auto kb = load_store();
  const auto walk = walk_prior(kb, ind(kb, "PickVacBoxTiago2Left"));
  // 0.996·0.996·0.99·0.998·0.98·0.96·0.99·0.99·0.99·0.98 (thesis §5-2-2)
  std::vector<double> thesis{0.996, 0.996, 0.99, 0.998, 0.98, 0.96, 0.99, 0.99, 0.99, 0.98};
  auto factors = walk.factors;
  std::sort(factors.begin(), factors.end());
  std::sort(thesis.begin(), thesis.end());
  ASSERT_EQ(factors.size(), 10U);
  for (std::size_t i = 0; i < thesis.size(); ++i) EXPECT_DOUBLE_EQ(factors[i], thesis[i]);
  EXPECT_NEAR(walk.product, 0.877, 5e-4);
}

TEST(AirlabStore, Case4FailedLeftServomotorDropsTheLeftPickOnly) {
  auto kb = load_store();
  const double left_before = prior_of_action(kb, "PickServoBoxTiago1Left");
  const double right_before = prior_of_action(kb, "PickServoBoxTiago1Right");
  kb.set(ind(kb, "ServomotorLeftTiago1"), ont(kb, "hasHealth"), Value::resource(ont(kb, "Failed")));
  const double left = prior_of_action(kb, "PickServoBoxTiago1Left");
  const double right = prior_of_action(kb, "PickServoBoxTiago1Right");
  EXPECT_NEAR(left, 0.0259, 2e-4);  // thesis §5-2-4: 0.03 replaces 0.996
  EXPECT_NEAR(left / left_before, 0.03 / 0.996, 1e-9);
  EXPECT_LT(left, 0.37);  // below the idle threshold of §4-3
  EXPECT_DOUBLE_EQ(right, right_before);
  EXPECT_GT(right, 0.37);
  EXPECT_EQ(walk_prior(kb, ind(kb, "PickServoBoxTiago1Left")).factors.size(), 10U);
}

TEST(AirlabStore, Case3RightServoGripperIsPreferredForTheYoghurtBottle) {
  const auto kb = load_store();
  const double left = prior_of_action(kb, "PickServoCylinderTiago1Left");
  const double right = prior_of_action(kb, "PickServoCylinderTiago1Right");
  EXPECT_GT(left, 0.37);
  EXPECT_GT(right, left);
  const TermId value = ont(kb, "valuePriorPlan");
  EXPECT_LT(kb.number(ind(kb, "E_ServoGripLeftTiago1"), value).value_or(1),
            kb.number(ind(kb, "E_ServoGripRightTiago1"), value).value_or(0));
}

TEST(AirlabStore, Section451VacuumCylinderPickIsAbout085) {
  const auto kb = load_store();
  // Thesis 0.99·0.995·0.995·0.96·0.90 = 0.8468; this store's Tiago2 left arm and vacuum gripper
  // give 0.98013 (arm) · 0.98 (gripper) · 0.90 (round face) · 0.98 (suction) = 0.8472.
  EXPECT_NEAR(prior_of_action(kb, "PickVacCylinderTiago2Left"), 0.8468, 1e-3);
  // For a cylinder the servo-electric gripper is the better choice on Tiago2.
  EXPECT_GT(prior_of_action(kb, "PickServoCylinderTiago2Right"),
            prior_of_action(kb, "PickVacCylinderTiago2Left"));
}

TEST(AirlabStore, SharedBatteryNodeCountsOnceInTheMoveAction) {
  const auto kb = load_store();
  const auto walk = walk_prior(kb, ind(kb, "MoveBaseTiago1"));
  const TermId battery = ind(kb, "E_BatteryTiago1");
  EXPECT_EQ(kb.subjects(ont(kb, "hasPriorOverPlans"), battery).size(), 2U);  // two parents
  EXPECT_EQ(walk.factors.size(), 5U);
  EXPECT_NEAR(walk.product, 0.995 * 0.998 * 0.999 * 0.998 * 0.99, 1e-12);
}
