#pragma once
// The retail-store simulator: one robot of a World acting in simulated time. It is the truth the
// robot acts in; it implements skills::RobotBackend (skills, perception, fault signals, clock)
// and offers noiseless truth queries for evaluating missions and for tests.
//
//   auto sim = Simulator::from_file("worlds/airlab/world.yaml", "Tiago1", /*seed=*/7);
//   auto id = sim.start(
//       SkillRequest("pick").with("arm", "RightArmTiago1").with("object", "TomatoBox1"));
//   sim.advance(1.0);  // step simulated time, or sim.run(id) to its end
//   sim.status(id).state;  // running | succeeded | failed (with a cause) | cancelled
//   sim.observe({Predicate::is_holding, "TomatoBox1", ""});
//   for (auto& f : sim.poll_fault_signals()) { ... }
//
// Not thread-safe: drive one Simulator from one thread (run several for parallel Monte-Carlo).
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "airet/sim/world.hpp"
#include "airet/skills/backend.hpp"
#include "airet/skills/fault_signal.hpp"
#include "airet/skills/perception.hpp"
#include "airet/skills/skill.hpp"
#include "airet/vocabulary.hpp"

namespace airet::sim {

// The skills the simulator runs: the shared vocabulary's (names "pick" or "Pick", …).
using SkillKind = airet::SkillKind;
using airet::skill_kind_from_name;
using airet::to_string;

// A skill request with its names resolved to indices (the fast path: resolve once, start often).
struct PreparedSkill {
  SkillKind kind = SkillKind::idle;
  Index arm = no_index;       // arm index within the robot
  Index product = no_index;   // pick / move_to_reach
  Index location = no_index;  // move_base
  Index place = no_index;     // place / push target given as a place
  Index slot = no_index;      // place / push target given as a slot
  double duration = -1;       // idle; < 0 = the world's default
  std::string error;          // non-empty: the request is invalid (the skill fails at once)
};

// A perception query with its names resolved.
struct PreparedQuery {
  skills::Predicate predicate = skills::Predicate::is_holding;
  Index subject = no_index;   // product, location, slot or place (by predicate)
  Index argument = no_index;  // arm, place or slot
  bool subject_is_place = false;
  bool argument_is_place = false;
};

class Simulator final : public skills::RobotBackend {
 public:
  // Throws std::invalid_argument if the world has no robot of that name. The seed defaults to
  // the world file's `seed`. Same world, same seed, same calls → same run.
  Simulator(World world, std::string_view robot, std::optional<std::uint64_t> seed = {});
  static Simulator from_file(const std::filesystem::path& world_file, std::string_view robot,
                             std::optional<std::uint64_t> seed = {});
  // A copy continues independently from the same truth, time and random streams.
  Simulator(const Simulator& other);
  Simulator& operator=(const Simulator& other);
  Simulator(Simulator&& other) noexcept;
  Simulator& operator=(Simulator&& other) noexcept;
  ~Simulator() override;

  // Back to the world's initial truth at time 0 with a new seed (default: the world's), keeping
  // the resolved names: cheap, for Monte-Carlo runs. Skill ids keep counting up.
  void reset(std::optional<std::uint64_t> seed = {});

  // Simulated time, seconds since the start (skills::RobotBackend).
  double now() const override;
  void wait(double seconds) override { advance(seconds); }
  void advance(double seconds);
  void advance_to(double time);
  // Advances until the skill is no longer running and returns its final status.
  skills::SkillStatus run(skills::SkillId id);
  skills::SkillStatus execute(const skills::SkillRequest& request) { return run(start(request)); }

  // skills::SkillExecutor
  skills::SkillId start(const skills::SkillRequest& request) override;
  skills::SkillStatus status(skills::SkillId id) const override;
  bool cancel(skills::SkillId id) override;
  // Human-readable account of a skill's outcome ("pick of CerealBox1 with RightArmTiago1: …").
  std::string describe(skills::SkillId id) const;

  PreparedSkill prepare(const skills::SkillRequest& request) const;
  skills::SkillId start(const PreparedSkill& skill);

  // skills::Perception: noisy observation (flipped with the world's per-predicate noise).
  skills::Observation observe(const skills::PerceptionQuery& query) override;
  skills::Observation observe(const PreparedQuery& query);
  // The noiseless truth of the same query.
  bool truth(const skills::PerceptionQuery& query) const { return truth(resolve(query)); }
  bool truth(const PreparedQuery& query) const;
  PreparedQuery resolve(const skills::PerceptionQuery& query) const;  // throws invalid_argument

  // skills::FaultSignalSource
  std::vector<skills::FaultSignal> poll_fault_signals() override;

  // Truth inspection.
  const World& world() const;  // current poses, slots and health
  const Robot& robot() const;
  Pose pose_of(std::string_view product) const;
  Health health_of(std::string_view component) const;
  std::string robot_location() const;                   // "" while travelling
  std::string held_by(std::string_view arm) const;      // product name or ""
  std::string slot_of(std::string_view product) const;  // "" while held
  bool gripper_shut_down(std::string_view arm) const;
  int uses_of(std::string_view component) const;

  // Changes the truth directly (a test or a scenario script breaking something on purpose).
  void fail_component(std::string_view component);

 private:
  struct State;  // everything the simulation tracks (simulator.cpp)
  std::unique_ptr<State> s_;
};

}  // namespace airet::sim
