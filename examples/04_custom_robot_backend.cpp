// Example 04 — drive the Airet agent with a robot backend of your own. A backend is how Airet
// talks to a robot: start/status/cancel skills, observe predicates, report faults, tell time and
// wait. Here a toy one-armed robot that always succeeds, on a fake clock; a real one would call
// its controllers and sleep in wait().
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "airet/agent/agent.hpp"
#include "airet/agent/strategy.hpp"
#include "airet/skills/backend.hpp"

namespace sk = airet::skills;

class ToyRobot : public sk::RobotBackend {
 public:
  // --- time: the agent asks when the next skill ends and lets the backend wait until then.
  double now() const override { return now_; }
  void wait(double seconds) override { now_ += seconds; }
  std::optional<double> next_skill_end() const override {
    std::optional<double> next;
    for (const auto& [id, s] : skills_)
      if (s.status.state == sk::SkillState::running && (!next || s.status.finishes_at < *next))
        next = s.status.finishes_at;
    return next;
  }

  // --- skills: every skill takes 2 s and succeeds; a pick makes the robot hold the object.
  sk::SkillId start(const sk::SkillRequest& request) override {
    std::printf("[%4.1f s] robot: %s", now_, request.skill.c_str());
    for (const auto& [key, value] : request.parameters)
      std::printf(" %s=%s", key.c_str(), value.c_str());
    std::printf("\n");
    Skill s{request, {sk::SkillState::running, sk::cause::none, now_, now_ + 2.0}};
    skills_[next_id_] = s;
    return next_id_++;
  }
  sk::SkillStatus status(sk::SkillId id) const override {
    auto& s = skills_.at(id);
    if (s.status.state == sk::SkillState::running && now_ >= s.status.finishes_at) {
      s.status.state = sk::SkillState::succeeded;
      if (s.request.skill == "pick") holding_.insert(std::string(*s.request.parameter("object")));
    }
    return s.status;
  }
  bool cancel(sk::SkillId id) override {
    auto& s = skills_.at(id);
    if (s.status.state != sk::SkillState::running) return false;
    s.status.state = sk::SkillState::cancelled;
    return true;
  }

  // --- perception: the object is always within reach; holding is what the picks achieved.
  sk::Observation observe(const sk::PerceptionQuery& q) override {
    if (q.predicate == sk::Predicate::is_reachable) return {true, 1.0};
    if (q.predicate == sk::Predicate::is_holding)
      return {holding_.contains(std::string(q.subject)), 1.0};
    return {false, 1.0};
  }
  std::vector<sk::FaultSignal> poll_fault_signals() override { return {}; }

 private:
  struct Skill {
    sk::SkillRequest request;
    sk::SkillStatus status;
  };
  double now_ = 0;
  sk::SkillId next_id_ = 1;
  mutable std::map<sk::SkillId, Skill> skills_;
  mutable std::set<std::string> holding_;
};

int main(int argc, char** argv) {
  const std::filesystem::path data = argc > 1 ? argv[1] : ".";
  ToyRobot robot;

  // The baseline strategy needs no knowledge base: we declare the robot's one arm.
  airet::agent::BaselineStrategy strategy(
      {"Toy", {{"Arm", "right", "Hand", "ServoElectricGripper"}}}, {"right"});

  // The agent ticks the bundled pick tree (thesis Figure 4-5) until the object is held.
  airet::agent::AgentOptions options;
  options.tree = data / "trees/pick.xml";
  options.robot = "Toy";
  options.blackboard["object"] = "Mug";
  airet::agent::Agent agent(robot, strategy, options);
  const auto outcome = agent.run();

  std::printf("tree %s after %zu ticks, %.1f s\n", airet::bt::toStr(outcome.status), outcome.ticks,
              outcome.elapsed_s);
  return outcome.status == airet::bt::NodeStatus::SUCCESS ? 0 : 1;
}
