#pragma once
// Everything an agent needs from a robot, whatever drives it: skills, symbolic perception, fault
// signals and a clock. The simulator implements it with simulated time; a ROS backend would
// implement `wait` by sleeping while its controllers run.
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
};

}  // namespace airet::skills
