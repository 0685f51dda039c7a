// Learning reliabilities from outcomes (Beta posterior per factor), off by default.
#include <gtest/gtest.h>

#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;

namespace {

reasoner::Options learning_on(double strength = 20.0) {
  reasoner::Options o;
  o.learning = true;
  o.learning_strength = strength;
  return o;
}

double factor(const reasoner::Action& a, const std::string& node) {
  for (const auto& f : a.factors)
    if (f.node == node) return f.value;
  return -1;
}

}  // namespace

TEST(ReasonerLearning, OffByDefaultChangesNothing) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb);
  EXPECT_FALSE(r.options().learning);
  const auto before = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_FALSE(r.record_outcome("PickServoBoxTiago1Left", false));
  const auto after = r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_EQ(action_on(after, "left").prior, action_on(before, "left").prior);
  EXPECT_TRUE(kb.objects(kb.require("E_ServomotorLeftTiago1"), kb.iri(airet_iri("learnedFailures")))
                  .empty());
}

TEST(ReasonerLearning, FailuresLowerTheActionAndBlameTheWeakestFactorMost) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb, learning_on());
  const auto before = action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left");
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(r.record_outcome("PickServoBoxTiago1Left", false));
  const auto after = action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left");
  EXPECT_LT(after.prior, before.prior - 0.1);
  // The gripper (0.96) is blamed more than the servomotor (0.996), so it drops further.
  const double grip_drop =
      factor(before, "ServoGripLeftTiago1") - factor(after, "ServoGripLeftTiago1");
  const double servo_drop =
      factor(before, "ServomotorLeftTiago1") - factor(after, "ServomotorLeftTiago1");
  EXPECT_GT(grip_drop, servo_drop);
  EXPECT_GT(servo_drop, 0);
  // Successes move it back up.
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(r.record_outcome("PickServoBoxTiago1Left", true));
  EXPECT_GT(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").prior, after.prior);
}

TEST(ReasonerLearning, StrengthSetsHowFastBeliefsMove) {
  auto weak_kb = load_airlab();
  auto strong_kb = load_airlab();
  reasoner::Reasoner weak(weak_kb, learning_on(5));
  reasoner::Reasoner strong(strong_kb, learning_on(500));
  const double start = action_on(weak.reason(pick("Tiago1", "TomatoBox1")), "left").prior;
  (void)strong.reason(pick("Tiago1", "TomatoBox1"));
  for (int i = 0; i < 3; ++i) {
    weak.record_outcome("PickServoBoxTiago1Left", false);
    strong.record_outcome("PickServoBoxTiago1Left", false);
  }
  const double w = action_on(weak.reason(pick("Tiago1", "TomatoBox1")), "left").prior;
  const double s = action_on(strong.reason(pick("Tiago1", "TomatoBox1")), "left").prior;
  EXPECT_LT(w, s);
  EXPECT_LT(s, start);
}

TEST(ReasonerLearning, LearnedCountsPersistThroughTheKnowledgeJournal) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("airet-reasoner-learn-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  knowledge::LoadOptions options;
  options.journal = dir / "journal";
  double learned = 0;
  {
    auto kb = knowledge::KnowledgeBase::load(airlab_paths(), options);
    reasoner::Reasoner r(kb, learning_on());
    (void)r.reason(pick("Tiago1", "TomatoBox1"));
    r.record_outcome("PickServoBoxTiago1Left", false);
    learned = action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").prior;
  }
  auto kb = knowledge::KnowledgeBase::load(airlab_paths(), options);
  reasoner::Reasoner r(kb, learning_on());
  EXPECT_DOUBLE_EQ(action_on(r.reason(pick("Tiago1", "TomatoBox1")), "left").prior, learned);
  reasoner::Reasoner off(kb);  // learning off: the ontology values again
  EXPECT_GT(action_on(off.reason(pick("Tiago1", "TomatoBox1")), "left").prior, learned);
  std::filesystem::remove_all(dir);
}

TEST(ReasonerLearning, UnknownActionIdIsAQueryError) {
  auto kb = load_airlab();
  reasoner::Reasoner r(kb, learning_on());
  (void)r.reason(pick("Tiago1", "TomatoBox1"));
  EXPECT_THROW(r.record_outcome("PickServoBoxTiago1Middle", true), reasoner::QueryError);
}
