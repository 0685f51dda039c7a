#include <gtest/gtest.h>

#include "airet/skills/fault_signal.hpp"
#include "airet/skills/perception.hpp"
#include "airet/skills/skill.hpp"

using namespace airet::skills;

TEST(SkillRequest, ParametersAreFoundByKey) {
  const auto r = SkillRequest("pick").with("arm", "LeftArmTiago1").with("object", "TomatoBox1");
  EXPECT_EQ(r.skill, "pick");
  ASSERT_TRUE(r.parameter("object"));
  EXPECT_EQ(*r.parameter("object"), "TomatoBox1");
  EXPECT_EQ(*r.parameter("arm"), "LeftArmTiago1");
  EXPECT_FALSE(r.parameter("target"));
}

TEST(SkillState, NamesAndTerminality) {
  EXPECT_EQ(to_string(SkillState::running), "running");
  EXPECT_EQ(to_string(SkillState::failed), "failed");
  EXPECT_FALSE(is_terminal(SkillState::running));
  EXPECT_TRUE(is_terminal(SkillState::succeeded));
  EXPECT_TRUE(is_terminal(SkillState::cancelled));
}

TEST(Predicate, NamesRoundTripWithTheBaselineFactors) {
  for (int i = 0; i < predicate_count; ++i) {
    const auto p = static_cast<Predicate>(i);
    EXPECT_EQ(predicate_from_name(to_string(p)), p);
  }
  EXPECT_EQ(predicate_from_name("isHolding"), Predicate::is_holding);
  EXPECT_EQ(predicate_from_name("isSpotEmpty"), Predicate::is_spot_empty);
  EXPECT_EQ(predicate_from_name("isPlacedAt"), Predicate::is_placed_at);
  EXPECT_FALSE(predicate_from_name("isholding"));
}

namespace {
// A trivial backend proves the interfaces can be implemented without the simulator.
class Instant final : public SkillExecutor, public Perception, public FaultSignalSource {
 public:
  SkillId start(const SkillRequest& r) override {
    last_ok_ = r.skill == "idle";
    return ++id_;
  }
  SkillStatus status(SkillId id) const override {
    if (id != id_) throw std::out_of_range("id");
    return {last_ok_ ? SkillState::succeeded : SkillState::failed,
            last_ok_ ? cause::none : cause::invalid_request, 0, 0};
  }
  bool cancel(SkillId) override { return false; }
  Observation observe(const PerceptionQuery& q) override {
    return {q.predicate == Predicate::is_at, 1.0};
  }
  std::vector<FaultSignal> poll_fault_signals() override {
    return {{"X", airet::FaultKind::failed, 0.9, 1.0}};
  }

 private:
  SkillId id_ = 0;
  bool last_ok_ = false;
};
}  // namespace

TEST(Interfaces, AreImplementableByAnyBackend) {
  Instant backend;
  SkillExecutor& exec = backend;
  const auto id = exec.start(SkillRequest("idle"));
  EXPECT_EQ(exec.status(id).state, SkillState::succeeded);
  const auto bad = exec.start(SkillRequest("fly"));
  EXPECT_EQ(exec.status(bad).cause, cause::invalid_request);
  EXPECT_THROW(exec.status(bad + 5), std::out_of_range);
  Perception& perception = backend;
  EXPECT_TRUE(perception.observe({Predicate::is_at, "ShelfA", ""}).value);
  FaultSignalSource& faults = backend;
  const auto signals = faults.poll_fault_signals();
  ASSERT_EQ(signals.size(), 1u);
  EXPECT_EQ(signals[0].kind, airet::FaultKind::failed);
}
