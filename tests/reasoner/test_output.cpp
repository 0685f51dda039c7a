// The `airet reason --json` document (ARCHITECTURE.md) and the readable table.
#include <gtest/gtest.h>

#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;

namespace {

std::vector<std::string> keys(const nlohmann::ordered_json& object) {
  std::vector<std::string> out;
  for (auto it = object.begin(); it != object.end(); ++it) out.push_back(it.key());
  return out;
}

}  // namespace

TEST(ReasonerJson, DocumentHasTheArchitectureShapeAndOrder) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  r.report_fault("ServomotorLeftTiago1");
  const auto doc = reasoner::to_json(r.reason(pick("Tiago1", "CerealBox1")));
  EXPECT_EQ(keys(doc), (std::vector<std::string>{"query", "actions", "idle", "elapsed_us"}));
  EXPECT_EQ(keys(doc["query"]), (std::vector<std::string>{"robot", "task", "object", "target"}));
  EXPECT_EQ(doc["query"]["robot"], "Tiago1");
  EXPECT_EQ(doc["query"]["task"], "pick");
  EXPECT_TRUE(doc["query"]["target"].is_null());
  EXPECT_EQ(doc["idle"]["prior"], 1.0);
  EXPECT_TRUE(doc["elapsed_us"].is_number());
  ASSERT_EQ(doc["actions"].size(), 2u);
  const auto& a = doc["actions"][0];
  EXPECT_EQ(keys(a),
            (std::vector<std::string>{"id", "action_type", "arm", "side", "gripper", "gripper_type",
                                      "feasible", "decidable", "prior", "violations", "factors"}));
  EXPECT_EQ(a["id"], "PickServoBoxTiago1Left");
  EXPECT_EQ(a["side"], "left");
  EXPECT_EQ(a["gripper_type"], "ServoElectricGripper");
  EXPECT_EQ(a["feasible"], false);
  EXPECT_EQ(a["prior"], r.options().infeasible_prior);
  const auto& v = a["violations"][0];
  for (const char* key : {"constraint", "subject", "value", "limit", "message"})
    EXPECT_TRUE(v.contains(key)) << key;
  EXPECT_EQ(v["constraint"], "ServoGripperMaxWidth");
  EXPECT_EQ(v["value"], 0.2);
  EXPECT_EQ(v["limit"], 0.15);
  bool servo = false;
  for (const auto& f : a["factors"]) {
    EXPECT_EQ(keys(f), (std::vector<std::string>{"node", "value", "parent"}));
    if (f["node"] == "ServomotorLeftTiago1") {
      servo = true;
      EXPECT_EQ(f["value"], 0.03);
      EXPECT_EQ(f["parent"], "LeftArmTiago1");
    }
  }
  EXPECT_TRUE(servo);
}

TEST(ReasonerJson, SameKnowledgeSameBytes) {
  auto kb1 = load_airlab();
  auto kb2 = load_airlab();
  reasoner::Reasoner r1(kb1), r2(kb2);
  for (const char* object : {"CerealBox1", "YoghurtBottle1", "TomatoBox1"}) {
    const auto a = reasoner::to_json(r1.reason(pick("Tiago2", object)), false).dump(2);
    const auto b = reasoner::to_json(r2.reason(pick("Tiago2", object)), false).dump(2);
    EXPECT_EQ(a, b);
    // Cached and fresh answers agree as well.
    EXPECT_EQ(reasoner::to_json(r1.reason(pick("Tiago2", object)), false).dump(2), a);
  }
}

TEST(ReasonerJson, PlaceQueryNamesItsTarget) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  reasoner::Query q;
  q.robot = "lab:Tiago1";  // prefixed names resolve too
  q.task = reasoner::Task::place;
  q.object = "TomatoBox1";
  q.target = std::string(knowledge::vocab::lab) + "ShelfB";
  const auto doc = reasoner::to_json(r.reason(q));
  EXPECT_EQ(doc["query"]["robot"], "Tiago1");
  EXPECT_EQ(doc["query"]["target"], "ShelfB");
  EXPECT_EQ(doc["actions"][0]["action_type"], "PlaceAction");
}

TEST(ReasonerTable, ListsActionFeasiblePriorAndWhy) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  const auto table = reasoner::to_table(r.reason(pick("Tiago2", "CerealBox1")));
  for (const char* text : {"action", "feasible", "prior", "why", "PickVacBoxTiago2Left",
                           "PickServoBoxTiago2Right", "gripMaxWidth", "idle", "0.8768"})
    EXPECT_NE(table.find(text), std::string::npos) << text << "\n" << table;
}

TEST(ReasonerQuery, UnknownNamesAreNamedWithTheClosest) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  try {
    (void)r.reason(pick("Tiago3", "CerealBox1"));
    FAIL();
  } catch (const reasoner::QueryError& e) {
    EXPECT_EQ(e.name(), "Tiago3");
    ASSERT_GE(e.suggestions().size(), 2u);
    EXPECT_TRUE(e.suggestions()[0] == "Tiago1" || e.suggestions()[0] == "Tiago2");
  }
  try {
    (void)r.reason(pick("Tiago1", "CerealBx1"));
    FAIL();
  } catch (const reasoner::QueryError& e) {
    EXPECT_EQ(e.suggestions().at(0), "CerealBox1");
  }
  try {
    (void)r.reason(pick("CerealBox1", "TomatoBox1"));
    FAIL();
  } catch (const reasoner::QueryError& e) {
    EXPECT_NE(std::string(e.what()).find("not a robot"), std::string::npos) << e.what();
  }
  reasoner::Query q = pick("Tiago1", "TomatoBox1");
  q.task = reasoner::Task::place;
  EXPECT_THROW((void)r.reason(q), reasoner::QueryError);  // no target
  q.target = "ShelfZ";
  EXPECT_THROW((void)r.reason(q), reasoner::QueryError);
  EXPECT_EQ(reasoner::parse_task("move"), reasoner::Task::move);
  EXPECT_FALSE(reasoner::parse_task("fly").has_value());
  // idle is a word of the shared vocabulary (an action), but no query's task.
  EXPECT_FALSE(reasoner::parse_task("idle").has_value());
  q.task = reasoner::Task::idle;
  try {
    (void)r.reason(q);
    FAIL() << "an idle query was answered";
  } catch (const reasoner::QueryError& e) {
    EXPECT_NE(std::string(e.what()).find("idle is no task"), std::string::npos) << e.what();
  }
}
