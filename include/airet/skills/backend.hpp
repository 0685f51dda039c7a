#pragma once
// Everything an agent needs from a robot, whatever drives it: skills, symbolic perception, fault
// signals and a clock. The simulator implements it with simulated time; a real robot implements
// `wait` by sleeping while its controllers run. Waiting is the backend's job: the agent asks when
// the next running skill is expected to end and lets the backend wait until then.
#include <optional>

#include "airet/skills/fault_signal.hpp"
#include "airet/skills/perception.hpp"
#include "airet/skills/skill.hpp"

namespace airet::skills {

class RobotBackend : public SkillExecutor, public Perception, public FaultSignalSource {
 public:
  // Seconds since the backend started.
  virtual double now() const = 0;
  // Lets `seconds` pass: running skills progress, faults happen, signals arrive.
  virtual void wait(double seconds) = 0;
  // Lets time pass until `time` (backend seconds); nothing when it has passed already.
  virtual void wait_until(double time) {
    if (time > now()) wait(time - now());
  }
  // When the earliest running skill is expected to end (backend seconds); nullopt when no skill
  // runs, or when the backend cannot tell (the agent then wakes once per perception period).
  virtual std::optional<double> next_skill_end() const { return std::nullopt; }
};

}  // namespace airet::skills
