// Incremental entailment after updates (additions forward, removals delete-and-rederive) must give
// exactly the graph a full recomputation gives.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "airet/testkit/synthetic.hpp"
#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

std::set<std::string> all_facts(const KnowledgeBase& kb) {
  std::set<std::string> out;
  kb.for_each_fact([&](const Fact& f) {
    out.insert(kb.display(f.triple.subject) + " " + kb.display(f.triple.predicate) + " " +
               kb.display(f.triple.object) + (f.origin == Origin::Inferred ? " (inferred)" : ""));
  });
  return out;
}

}  // namespace

TEST(KnowledgeIncremental, RandomUpdatesMatchFullRecomputation) {
  TempDir dir;
  auto kb = load_mini();
  const std::vector<std::string> parts = {"Tiago2",
                                          "LeftArmTiago2",
                                          "RightArmTiago2",
                                          "VacuumGripTiago2",
                                          "ServoGripRightTiago2",
                                          "ServomotorLeftTiago2",
                                          "ShelfA",
                                          "ShelfB"};
  const std::vector<std::string> properties = {"hasArm",  "hasGripper", "hasComponent",
                                               "hasPart", "isPartOf",   "adjacentTo"};
  const std::vector<std::string> classes = {"airet:Arm", "airet:Gripper", "airet:Servomotor",
                                            "airet:VacuumGripper", "airet:Product"};
  std::mt19937 rng(12345);
  auto pick = [&](const std::vector<std::string>& v) { return v[rng() % v.size()]; };
  for (int step = 0; step < 120; ++step) {
    const TermId s = kb.require(pick(parts));
    const int action = static_cast<int>(rng() % 5);
    if (action == 0) {
      kb.add(s, kb.require("rdf:type"), Value::resource(kb.require(pick(classes))));
    } else if (action == 1) {
      kb.clear(s, kb.require("rdf:type"));
    } else if (action == 2) {
      kb.set(s, kb.require(pick(properties)), Value::resource(kb.require(pick(parts))));
    } else if (action == 3) {
      kb.remove(s, kb.require(pick(properties)), Value::resource(kb.require(pick(parts))));
    } else {
      kb.add(s, kb.require(pick(properties)), Value::resource(kb.require(pick(parts))));
    }
    if (step % 10 == 9) {
      const auto snapshot = dir.path() / ("step" + std::to_string(step) + ".nt");
      kb.save_turtle(snapshot);
      const auto fresh = KnowledgeBase::load({snapshot});
      ASSERT_EQ(all_facts(kb), all_facts(fresh)) << "after step " << step;
    }
  }
}

TEST(KnowledgeIncremental, NumberUpdateOnALargeStoreIsLocal) {
  KnowledgeBase kb;
  kb.load_text(airet::testkit::synthetic_triples_turtle(20000), Syntax::Turtle, "generated.ttl");
  const TermId item = kb.require("lab:I5"), width = kb.require("airet:width");
  const auto before = kb.stats().inferred_triples;
  std::vector<TermId> changed;
  auto sub = kb.subscribe_all([&](const Change& c) { changed.push_back(c.subject); });
  kb.set(item, width, Value::number(0.123));
  EXPECT_DOUBLE_EQ(*kb.number(item, width), 0.123);
  EXPECT_EQ(kb.stats().inferred_triples, before);
  EXPECT_EQ(changed, std::vector<TermId>{item});
}
