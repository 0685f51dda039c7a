#include <gtest/gtest.h>

#include <algorithm>

#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

TEST(KnowledgeUpdates, SetReplacesTheValueAndBumpsVersions) {
  auto kb = load_mini();
  const TermId box = kb.require("CerealBox1"), width = kb.require("airet:width");
  const TermId other = kb.require("YoghurtBottle1");
  const auto v0 = kb.version();
  kb.set(box, width, Value::number(0.25));
  EXPECT_DOUBLE_EQ(*kb.number(box, width), 0.25);
  EXPECT_EQ(kb.objects(box, width).size(), 1U);
  EXPECT_EQ(kb.version(), v0 + 1);
  EXPECT_EQ(kb.version_of(box), v0 + 1);
  EXPECT_EQ(kb.version_of(other), 0U);
  kb.set(box, width, Value::number(0.25));  // no change: no new version
  EXPECT_EQ(kb.version(), v0 + 1);
}

TEST(KnowledgeUpdates, AddAndRemoveKeepEntailmentCurrent) {
  auto kb = load_mini();
  const TermId arm = kb.require("RightArmTiago2"), has_component = kb.require("hasComponent");
  const TermId motor = kb.iri(lab_iri("ServomotorRightTiago2"));
  const TermId robot = kb.require("Tiago2"), has_part = kb.require("hasPart");
  kb.add(motor, kb.require("rdf:type"), Value::resource(kb.require("airet:Servomotor")));
  kb.add(arm, has_component, Value::resource(motor));
  // incremental: sub-property, transitivity and inverse all followed
  EXPECT_TRUE(kb.contains({robot, has_part, motor}));
  EXPECT_TRUE(kb.contains({motor, kb.require("isPartOf"), robot}));
  EXPECT_TRUE(kb.is_instance_of(motor, kb.require("airet:RobotPart")));
  EXPECT_TRUE(kb.remove(arm, has_component, Value::resource(motor)));
  EXPECT_FALSE(kb.contains({robot, has_part, motor}));
  EXPECT_FALSE(kb.contains({motor, kb.require("isPartOf"), arm}));
  // an entailed fact cannot be removed
  EXPECT_FALSE(kb.remove(robot, has_part, Value::resource(kb.require("VacuumGripTiago2"))));
  EXPECT_TRUE(kb.contains({robot, has_part, kb.require("VacuumGripTiago2")}));
}

TEST(KnowledgeUpdates, SchemaChangeRecomputesEntailment) {
  auto kb = load_mini();
  const TermId product = kb.require("airet:Product");
  const TermId thing = kb.iri(airet_iri("PhysicalThing"));
  kb.add(product, kb.require("rdfs:subClassOf"), Value::resource(thing));
  EXPECT_TRUE(kb.is_instance_of(kb.require("CerealBox1"), thing));
  kb.clear(product, kb.require("rdfs:subClassOf"));
  EXPECT_FALSE(kb.is_instance_of(kb.require("CerealBox1"), thing));
}

TEST(KnowledgeUpdates, CallbacksFireOnlyForChangedSubjects) {
  auto kb = load_mini();
  const TermId box = kb.require("CerealBox1"), bottle = kb.require("YoghurtBottle1");
  int box_calls = 0, bottle_calls = 0, all_calls = 0;
  Change last;
  auto s1 = kb.subscribe(box, [&](const Change& c) {
    ++box_calls;
    last = c;
  });
  auto s2 = kb.subscribe(bottle, [&](const Change&) { ++bottle_calls; });
  {
    auto s3 = kb.subscribe_all([&](const Change&) { ++all_calls; });
    kb.set(box, kb.require("airet:width"), Value::number(0.3));
  }
  EXPECT_EQ(box_calls, 1);
  EXPECT_EQ(bottle_calls, 0);
  EXPECT_EQ(all_calls, 1);
  EXPECT_EQ(last.subject, box);
  EXPECT_EQ(last.version, kb.version());
  ASSERT_EQ(last.asserted.size(), 2U);  // old value removed, new added
  kb.set(box, kb.require("airet:width"), Value::number(0.4));
  EXPECT_EQ(all_calls, 1);  // unsubscribed when s3 went out of scope
  EXPECT_EQ(box_calls, 2);
}

TEST(KnowledgeUpdates, EntailedChangesNotifyDependents) {
  auto kb = load_mini();
  const TermId robot = kb.require("Tiago2");
  int robot_calls = 0;
  auto sub = kb.subscribe(robot, [&](const Change&) { ++robot_calls; });
  // a new component under the left arm is entailed to be part of the robot
  const TermId battery = kb.iri(lab_iri("BatteryTiago2"));
  kb.add(kb.require("LeftArmTiago2"), kb.require("hasComponent"), Value::resource(battery));
  EXPECT_EQ(robot_calls, 1);
}

TEST(KnowledgeUpdates, InvalidLiteralIsRejectedBeforeAnythingChanges) {
  auto kb = load_mini();
  const auto v = kb.version();
  EXPECT_THROW(kb.set(kb.require("CerealBox1"), kb.require("airet:width"),
                      Value::literal("0.2.0", std::string(vocab::xsd) + "double")),
               KnowledgeError);
  EXPECT_EQ(kb.version(), v);
  EXPECT_DOUBLE_EQ(*kb.number(kb.require("CerealBox1"), kb.require("airet:width")), 0.20);
}

TEST(KnowledgeUpdates, HealthFailureAsTheAgentWritesIt) {
  auto kb = load_mini();
  const TermId motor = kb.require("ServomotorLeftTiago2");
  const TermId has_health = kb.iri(airet_iri("hasHealth"));
  const TermId failed = kb.iri(airet_iri("Failed"));
  kb.set(motor, has_health, Value::resource(failed));
  EXPECT_EQ(kb.object(motor, has_health), failed);
  EXPECT_EQ(kb.local_name(kb.object(motor, has_health)), "Failed");
}
