// Snapshots (issue 10, "snapshots for trials") and the flat indexes: restore() gives back exactly
// the triples, origins, versions and entailments of the snapshot; updates after a restore or on a
// copy never reach the snapshot; and objects()/subjects()/facts_about()/contains() agree with the
// fact list on the AIR-lab store and on a generated store, also after many updates.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "airet/testkit/synthetic.hpp"
#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;

namespace {

std::filesystem::path repo(const std::string& relative) {
  return std::filesystem::path(AIRET_SOURCE_DIR) / relative;
}

KnowledgeBase load_airlab() {
  return KnowledgeBase::load({repo("worlds/airlab")});
}

// A term as text, independent of ids and known prefixes.
std::string canonical(const KnowledgeBase& kb, TermId id) {
  const Term& t = kb.term(id);
  if (t.kind != TermKind::Literal) return (t.kind == TermKind::Iri ? "<" : "_:") + t.text;
  return "\"" + t.text + "\"^^" + kb.term(t.datatype).text + "@" + t.language;
}

// Every fact by term text (ids are compared separately), with its origin.
using FactKey = std::tuple<std::string, std::string, std::string, bool>;
std::set<FactKey> facts_of(const KnowledgeBase& kb) {
  std::set<FactKey> out;
  kb.for_each_fact([&](const Fact& f) {
    out.emplace(canonical(kb, f.triple.subject), canonical(kb, f.triple.predicate),
                canonical(kb, f.triple.object), f.origin == Origin::Asserted);
  });
  return out;
}

std::set<std::tuple<TermId, TermId, TermId>> ids_of(const KnowledgeBase& kb) {
  std::set<std::tuple<TermId, TermId, TermId>> out;
  kb.for_each_fact(
      [&](const Fact& f) { out.emplace(f.triple.subject, f.triple.predicate, f.triple.object); });
  return out;
}

TermId lab(const KnowledgeBase& kb, const std::string& local) {
  const TermId id = kb.find_iri(lab_iri(local));
  EXPECT_NE(id, kNoTerm) << local;
  return id;
}

// The indexes against the fact list: every fact is found through each of them, and they hold
// nothing else (sizes add up, no duplicates).
void expect_indexes_agree(const KnowledgeBase& kb) {
  const auto all = ids_of(kb);
  std::map<std::pair<TermId, TermId>, std::set<TermId>> sp, po;
  std::map<TermId, std::size_t> per_subject;
  for (const auto& [s, p, o] : all) {
    sp[{s, p}].insert(o);
    po[{p, o}].insert(s);
    ++per_subject[s];
    ASSERT_TRUE(kb.contains({s, p, o}));
  }
  for (const auto& [key, objects] : sp) {
    const auto got = kb.objects(key.first, key.second);
    ASSERT_EQ(got.size(), objects.size()) << kb.display(key.first) << " " << kb.display(key.second);
    EXPECT_EQ(std::set<TermId>(got.begin(), got.end()), objects);
  }
  for (const auto& [key, subjects] : po) {
    const auto got = kb.subjects(key.first, key.second);
    ASSERT_EQ(got.size(), subjects.size())
        << kb.display(key.first) << " " << kb.display(key.second);
    EXPECT_EQ(std::set<TermId>(got.begin(), got.end()), subjects);
  }
  for (const auto& [s, n] : per_subject) {
    const auto about = kb.facts_about(s);
    ASSERT_EQ(about.size(), n) << kb.display(s);
    for (const auto& f : about) {
      EXPECT_EQ(f.triple.subject, s);
      EXPECT_TRUE(all.count({s, f.triple.predicate, f.triple.object}));
      EXPECT_EQ(f.origin, kb.origin(f.triple));
    }
  }
  const Stats st = kb.stats();
  EXPECT_EQ(st.asserted_triples + st.inferred_triples, all.size());
}

// Updates that change asserted facts, entailments (hasPart is transitive with an inverse) and
// intern new terms.
void churn(KnowledgeBase& kb) {
  const TermId health = kb.require("airet:hasHealth");
  const TermId part = kb.require("airet:hasPart");
  kb.set(lab(kb, "ServomotorLeftTiago1"), health, Value::resource(kb.require("airet:Failed")));
  kb.add(lab(kb, "Tiago2"), part, Value::resource(kb.iri(lab_iri("SpareWheelTiago2"))));
  kb.set(lab(kb, "CerealBox1"), kb.require("airet:width"), Value::number(0.4242));
  (void)kb.clear(lab(kb, "Tiago1"), kb.require("airet:hasArm"));
}

TEST(Snapshot, RestoreGivesBackTheExactStateAfterUpdates) {
  KnowledgeBase kb = load_airlab();
  const auto before = facts_of(kb);
  const auto before_ids = ids_of(kb);
  const Stats before_stats = kb.stats();
  const TermId servo = lab(kb, "ServomotorLeftTiago1");
  const TermId tiago1 = lab(kb, "Tiago1");
  const std::uint64_t v0 = kb.version(), vs0 = kb.version_of(servo), vt0 = kb.version_of(tiago1);

  const Snapshot snap = kb.snapshot();
  churn(kb);
  ASSERT_NE(facts_of(kb), before);  // the updates did change something
  ASSERT_GT(kb.version(), v0);
  ASSERT_NE(kb.find_iri(lab_iri("SpareWheelTiago2")), kNoTerm);

  const std::uint64_t v_churned = kb.version();
  const TermId box = lab(kb, "CerealBox1");
  const std::uint64_t vbox = kb.version_of(box);
  kb.restore(snap);
  EXPECT_EQ(facts_of(kb), before);
  EXPECT_EQ(ids_of(kb), before_ids);
  // Versions never go back: the restore is one more change of every subject it gave back.
  EXPECT_EQ(kb.version(), v_churned + 1);
  EXPECT_GT(kb.version_of(servo), vs0);
  EXPECT_GT(kb.version_of(tiago1), vt0);
  EXPECT_GT(kb.version_of(box), vbox);
  EXPECT_EQ(kb.version_of(servo), kb.version());
  EXPECT_EQ(kb.stats().asserted_triples, before_stats.asserted_triples);
  EXPECT_EQ(kb.stats().inferred_triples, before_stats.inferred_triples);
  EXPECT_EQ(kb.stats().terms, before_stats.terms);
  EXPECT_EQ(kb.find_iri(lab_iri("SpareWheelTiago2")), kNoTerm);  // interned after the snapshot
  // Entailment and provenance came back too: the arms are parts of Tiago1 again, read from a file.
  const TermId left_arm = lab(kb, "LeftArmTiago1");
  EXPECT_TRUE(kb.contains({tiago1, kb.require("airet:hasPart"), left_arm}));
  const auto where = kb.location({tiago1, kb.require("airet:hasArm"), left_arm});
  ASSERT_TRUE(where.has_value());
  EXPECT_NE(where->file.find("robots.ttl"), std::string::npos);
  expect_indexes_agree(kb);

  // The same again from the restored state: restoring twice is as good as once.
  churn(kb);
  kb.restore(snap);
  EXPECT_EQ(facts_of(kb), before);
}

TEST(Snapshot, UpdatesAfterRestoreOrOnACopyDoNotLeakIntoTheSnapshot) {
  KnowledgeBase original = load_airlab();
  const auto before = facts_of(original);
  const Snapshot snap = original.snapshot();

  KnowledgeBase trial = KnowledgeBase::from_snapshot(snap);
  EXPECT_EQ(facts_of(trial), before);
  churn(trial);
  EXPECT_EQ(facts_of(original), before);
  EXPECT_EQ(facts_of(KnowledgeBase::from_snapshot(snap)), before);

  KnowledgeBase copy = original.copy();
  churn(copy);
  EXPECT_EQ(facts_of(original), before);
  EXPECT_NE(facts_of(copy), before);
  churn(original);
  EXPECT_EQ(facts_of(KnowledgeBase::from_snapshot(snap)), before);
  // The snapshot taken from a restored knowledge base shares its terms and is just as exact.
  trial.restore(snap);
  const Snapshot again = trial.snapshot();
  EXPECT_EQ(facts_of(KnowledgeBase::from_snapshot(again)), before);
}

TEST(Snapshot, RestoreNotifiesWhatItGaveBackAndJournalledBasesRefuse) {
  KnowledgeBase kb = load_airlab();
  const Snapshot snap = kb.snapshot();
  int calls = 0;
  auto sub = kb.subscribe_all([&](const Change&) { ++calls; });
  churn(kb);
  const int during = calls;
  EXPECT_GT(during, 0);
  std::set<TermId> notified;
  bool restoring = true;
  auto who = kb.subscribe_all([&](const Change& c) {
    if (!restoring) return;
    notified.insert(c.subject);
    EXPECT_TRUE(c.asserted.empty());
    EXPECT_EQ(c.version, kb.version());
  });
  kb.restore(snap);
  restoring = false;
  // Restoring notifies the subjects it gave back, like an update, so that caches follow.
  EXPECT_GT(calls, during);
  EXPECT_TRUE(notified.count(lab(kb, "ServomotorLeftTiago1")));
  EXPECT_TRUE(notified.count(lab(kb, "Tiago1")));
  EXPECT_TRUE(notified.count(lab(kb, "CerealBox1")));
  EXPECT_LT(notified.size(), 40U);  // only those: not every subject of the store
  // A state equal to the snapshot: nothing to tell.
  const int after_restore = calls;
  kb.restore(snap);
  EXPECT_EQ(calls, after_restore);
  kb.set(lab(kb, "ServomotorLeftTiago1"), kb.require("airet:hasHealth"),
         Value::resource(kb.require("airet:Failed")));
  EXPECT_GT(calls, after_restore);  // later updates still do
  // A knowledge base that was never equal to the snapshot: every subject may differ.
  KnowledgeBase other = load_airlab();
  notified.clear();
  restoring = true;
  auto who2 = other.subscribe_all([&](const Change& c) { notified.insert(c.subject); });
  other.restore(snap);
  EXPECT_GT(notified.size(), 40U);

  TempDir dir;
  KnowledgeBase journalled = load_airlab();
  journalled.open_journal(dir.path() / "updates.journal");
  EXPECT_THROW(journalled.restore(snap), KnowledgeError);
  EXPECT_THROW(kb.restore(Snapshot{}), KnowledgeError);
}

TEST(FlatIndexes, AgreeWithTheFactsOnTheAirlabStore) {
  KnowledgeBase kb = load_airlab();
  expect_indexes_agree(kb);
  churn(kb);
  expect_indexes_agree(kb);
}

TEST(FlatIndexes, AgreeWithTheFactsOnAGeneratedStoreThroughManyUpdates) {
  std::ifstream in(repo("ontology/airet.ttl"), std::ios::binary);
  const std::string tbox((std::istreambuf_iterator<char>(in)), {});
  KnowledgeBase kb;
  kb.load_text(airet::testkit::synthetic_airlab_store_turtle(5000, tbox), Syntax::Turtle,
               "generated.ttl");
  ASSERT_GT(kb.stats().asserted_triples, 4000u);
  expect_indexes_agree(kb);

  // Remove and re-add many part links and values (exercises deletion inside the hash tables and
  // delete-and-rederive), then compare with a fresh load of the same asserted triples.
  const TermId arm = kb.require("airet:hasArm");
  const TermId health = kb.require("airet:hasHealth");
  const TermId failed = kb.require("airet:Failed");
  for (int r = 0; r < 12; ++r) {
    const TermId robot = kb.find_iri(lab_iri("Robot" + std::to_string(r)));
    ASSERT_NE(robot, kNoTerm);
    const TermId left = kb.find_iri(lab_iri("Robot" + std::to_string(r) + "Left"));
    if (r % 2) {
      EXPECT_TRUE(kb.remove(robot, arm, Value::resource(left)));
    } else {
      kb.set(left, health, Value::resource(failed));
      kb.set(left, kb.require("airet:armPayload"), Value::number(1.0 + r));
    }
  }
  expect_indexes_agree(kb);

  TempDir dir;
  const auto saved = dir.path() / "saved.ttl";
  kb.save_turtle(saved);
  KnowledgeBase fresh;
  std::ifstream saved_in(saved, std::ios::binary);
  fresh.load_text(std::string((std::istreambuf_iterator<char>(saved_in)), {}), Syntax::Turtle,
                  "saved.ttl");
  EXPECT_EQ(facts_of(fresh), facts_of(kb));
}

}  // namespace
