// Fault reports go through the knowledge room; answers are cached and recomputed only where the
// knowledge changed.
#include <gtest/gtest.h>

#include <algorithm>

#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;

TEST(ReasonerFaults, FaultReportUpdatesTheKnowledgeAndTheNextAnswer) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  const double before = action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").prior;
  r.report_fault("ServomotorLeftTiago1");
  const auto servo = kb.require("ServomotorLeftTiago1");
  const auto health = kb.objects(servo, kb.require("airet:hasHealth"));
  ASSERT_EQ(health.size(), 1u);
  EXPECT_EQ(health[0], kb.require("airet:Failed"));
  const double after = action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").prior;
  EXPECT_NEAR(after, before / 0.996 * 0.03, 1e-12);
  r.report_repair("ServomotorLeftTiago1");
  EXPECT_DOUBLE_EQ(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").prior, before);
}

TEST(ReasonerFaults, FaultByPriorNodeNameAndFailedPriorPlanOfTheNode) {
  auto kb = load_airlab();
  kb.set(kb.require("E_ServomotorLeftTiago1"), kb.require("airet:failedPriorPlan"),
         knowledge::Value::number(0.5));
  reasoner::Reasoner r(kb);
  const double before = action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").prior;
  r.report_fault("E_ServomotorLeftTiago1");  // the node's component is what fails
  EXPECT_FALSE(
      kb.objects(kb.require("ServomotorLeftTiago1"), kb.require("airet:hasHealth")).empty());
  EXPECT_NEAR(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").prior, before / 0.996 * 0.5,
              1e-12);
}

TEST(ReasonerFaults, UnknownComponentNamesTheClosest) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  try {
    r.report_fault("ServomotorLeftTiago");
    FAIL() << "expected QueryError";
  } catch (const reasoner::QueryError& e) {
    EXPECT_EQ(e.name(), "ServomotorLeftTiago");
    ASSERT_FALSE(e.suggestions().empty());
    EXPECT_NE(std::string(e.what()).find("ServomotorLeftTiago1"), std::string::npos) << e.what();
  }
}

TEST(ReasonerCache, OnlyActionsReadingTheChangedKnowledgeAreRecomputed) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  const auto first = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_EQ(r.evaluations(), 2u);
  (void)r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_EQ(r.evaluations(), 2u);           // cached
  r.report_fault("ServomotorRightTiago2");  // another robot: nothing to redo
  (void)r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_EQ(r.evaluations(), 2u);
  r.report_fault("ServomotorLeftTiago1");
  const auto after = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_EQ(r.evaluations(), 3u);  // the left pick only
  EXPECT_EQ(action_on(after, "right").prior, action_on(first, "right").prior);
  EXPECT_LT(action_on(after, "left").prior, action_on(first, "left").prior);
  // A product's dimensions feed both picks of that product.
  kb.set(kb.require("TomatoBox1"), kb.require("airet:width"), knowledge::Value::number(0.5));
  const auto wide = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_EQ(r.evaluations(), 5u);
  for (const auto& a : wide.actions) EXPECT_FALSE(a.feasible);
}

TEST(ReasonerCache, ANewConstraintThroughTheUpdateApiInvalidatesEveryAnswer) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  EXPECT_TRUE(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").feasible);
  const auto id = kb.iri(airet_iri("NarrowPicksOnly"));
  auto resource = [&](const std::string& local) {
    return knowledge::Value::resource(kb.iri(airet_iri(local)));
  };
  kb.add(id, kb.require("rdf:type"), resource("MaxGripWidth"));
  kb.add(id, kb.iri(airet_iri("appliesToActionType")), resource("PickAction"));
  kb.add(id, kb.iri(airet_iri("quantityRole")), resource("ObjectRole"));
  kb.add(id, kb.iri(airet_iri("quantityProperty")), resource("width"));
  kb.add(id, kb.iri(airet_iri("comparator")), resource("LessThan"));
  kb.add(id, kb.iri(airet_iri("limitRole")), resource("GripperRole"));
  kb.add(id, kb.iri(airet_iri("limitProperty")), resource("gripMaxWidth"));
  // The gripper opens exactly as wide as the box: at most, but not less.
  const double width = kb.number(kb.require("TomatoBox1"), kb.require("airet:width")).value();
  kb.set(kb.require("ServoGripLeftTiago1"), kb.require("airet:gripMaxWidth"),
         knowledge::Value::number(width));
  const auto answer = r.reason(pick("Tiago1", "TomatoBox1"));
  const auto& left = action_on(answer, "left");
  EXPECT_FALSE(left.feasible);
  ASSERT_EQ(left.violations.size(), 1u);
  EXPECT_EQ(left.violations[0].constraint, "NarrowPicksOnly");
  EXPECT_TRUE(action_on(answer, "right").feasible);  // its gripper opens 0.15 m
}

TEST(ReasonerCache, InvalidateAfterLoadingMoreFiles) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  EXPECT_TRUE(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").feasible);
  kb.load_text(R"(@prefix airet: <http://purl.org/airet/ontology#> .
@prefix lab: <http://purl.org/airet/airlab#> .
lab:ServomotorLeftTiago1 airet:hasHealth airet:Failed .
)",
               knowledge::Syntax::Turtle, "fault.ttl");
  r.invalidate();
  EXPECT_NEAR(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").prior, 0.026, 0.001);
}

// invalidate() keeps the constraints read only while the knowledge is provably the same: a
// constraint loaded from a file afterwards (not notified) is read and applied.
TEST(ReasonerCache, InvalidateReadsAConstraintLoadedLater) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  const auto before = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_TRUE(action_on(before, "left").feasible);
  r.invalidate();  // nothing changed: the same answer, every candidate evaluated again
  const auto again = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_EQ(reasoner::to_json(again, false).dump(), reasoner::to_json(before, false).dump());
  EXPECT_EQ(r.evaluations(), 4u);
  kb.load_text(R"(@prefix airet: <http://purl.org/airet/ontology#> .
@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
airet:TinyPicksOnly a airet:MaxGripWidth ;
    airet:appliesToActionType airet:PickAction ;
    airet:quantityRole airet:ObjectRole ; airet:quantityProperty airet:width ;
    airet:limitRole airet:GripperRole ; airet:limitProperty airet:gripMaxWidth ;
    airet:comparator airet:GreaterThan .
)",
               knowledge::Syntax::Turtle, "tiny.ttl");
  r.invalidate();
  const auto after = r.reason(pick("Tiago1", "TomatoBox1"));
  for (const auto& a : after.actions) {
    EXPECT_FALSE(a.feasible) << a.id;
    EXPECT_TRUE(std::any_of(a.violations.begin(), a.violations.end(), [](const auto& v) {
      return v.constraint == "TinyPicksOnly";
    })) << a.id;
  }
}

TEST(ReasonerFaults, FaultSurvivesARestartThroughTheJournal) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("airet-reasoner-journal-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  knowledge::LoadOptions options;
  options.journal = dir / "journal";
  {
    auto kb = knowledge::KnowledgeBase::load(airlab_paths(), options);
    reasoner::Reasoner r(kb);
    r.report_fault("ServomotorLeftTiago1");
  }
  auto kb = knowledge::KnowledgeBase::load(airlab_paths(), options);
  reasoner::Reasoner r(kb);
  EXPECT_NEAR(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").prior, 0.026, 0.001);
  std::filesystem::remove_all(dir);
}
