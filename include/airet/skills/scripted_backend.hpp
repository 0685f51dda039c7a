#pragma once
// A robot backend driven by a script instead of a robot: each skill ends as the script says
// (success or a failure cause, after a duration), its effects change what perception reports,
// and fault signals arrive at scripted times. The clock is a fake one that `wait` advances, or
// the wall clock (wait sleeps). Tests and examples run the agent on it with no simulator at all.
//
//   skills::ScriptedBackend robot;
//   robot.set_fact({Predicate::is_reachable, "Cup1"}, true);
//   robot.script("pick", {.succeeds = true, .duration = 4, .effects = {{{Predicate::is_holding,
//                "Cup1"}, true}}});
#include <chrono>
#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "airet/skills/backend.hpp"

namespace airet::skills {

// A predicate about a subject (and an argument, e.g. the arm); an empty argument means "any".
struct Fact {
  Predicate predicate = Predicate::is_holding;
  std::string subject;
  std::string argument;
  auto operator<=>(const Fact&) const = default;
};

// How one scripted skill execution ends.
struct ScriptedOutcome {
  bool succeeds = true;
  std::string cause = "gripper_failed";        // the failure cause when it fails (a skills::cause)
  double duration = 1.0;                       // seconds from start to end
  std::vector<std::pair<Fact, bool>> effects;  // facts set when the skill ends (success only)
};

class ScriptedBackend final : public RobotBackend {
 public:
  enum class Clock { fake, wall };
  explicit ScriptedBackend(Clock clock = Clock::fake);

  // The next executions of `skill` end as `outcomes` says, in order (appended to what is already
  // scripted). A skill with nothing scripted succeeds after 1 s without effects; "idle" always
  // lasts its `duration` parameter.
  ScriptedBackend& script(const std::string& skill, std::vector<ScriptedOutcome> outcomes);
  ScriptedBackend& script(const std::string& skill, ScriptedOutcome outcome) {
    return script(skill, std::vector<ScriptedOutcome>{std::move(outcome)});
  }
  // What perception reports (noiselessly). Unset facts are false.
  void set_fact(const Fact& fact, bool value);
  bool fact(const Fact& fact) const;
  // A fault signal reported at backend time `signal.time`.
  void report_fault(FaultSignal signal);

  // Every request started, in order (idle included).
  const std::vector<SkillRequest>& started() const { return started_; }
  std::size_t started_count(const std::string& skill) const;

  // RobotBackend
  double now() const override;
  void wait(double seconds) override;
  void wait_until(double time) override;
  std::optional<double> next_skill_end() const override;
  SkillId start(const SkillRequest& request) override;
  SkillStatus status(SkillId id) const override;
  bool cancel(SkillId id) override;
  Observation observe(const PerceptionQuery& query) override;
  std::vector<FaultSignal> poll_fault_signals() override;

 private:
  struct Execution {
    SkillStatus status;
    ScriptedOutcome outcome;
  };
  void settle() const;  // ends the executions whose time has come

  Clock clock_;
  std::chrono::steady_clock::time_point started_at_;
  double fake_now_ = 0;
  std::map<std::string, std::deque<ScriptedOutcome>> script_;
  mutable std::map<Fact, bool> facts_;
  mutable std::map<SkillId, Execution> executions_;
  std::vector<SkillRequest> started_;
  std::vector<FaultSignal> pending_faults_;
  SkillId next_id_ = 1;
};

}  // namespace airet::skills
