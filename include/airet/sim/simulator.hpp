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
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "airet/sim/world.hpp"
#include "airet/skills/backend.hpp"
#include "airet/skills/fault_signal.hpp"
#include "airet/skills/perception.hpp"
#include "airet/skills/skill.hpp"

namespace airet::sim {

enum class SkillKind : std::uint8_t { move_base, move_to_reach, pick, place, push, idle };
std::string_view to_string(SkillKind kind);
std::optional<SkillKind> skill_kind_from_name(std::string_view name);  // "pick" or "Pick", …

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

  // Back to the world's initial truth at time 0 with a new seed (default: the world's), keeping
  // the resolved names: cheap, for Monte-Carlo runs. Skill ids keep counting up.
  void reset(std::optional<std::uint64_t> seed = {});

  // Simulated time, seconds since the start (skills::RobotBackend).
  double now() const override { return now_; }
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
  const World& world() const { return world_; }  // current poses, slots and health
  const Robot& robot() const { return world_.robots[robot_]; }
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
  struct Record {
    skills::SkillId id = 0;
    SkillKind kind = SkillKind::idle;
    skills::SkillState state = skills::SkillState::failed;
    std::string_view cause;
    Index arm = no_index, product = no_index, location = no_index, slot = no_index;
    double start = 0, end = 0;
    bool stalled = false;  // started with a failed part: it will not move
  };
  struct ArmState {
    Index holding = no_index;
    bool busy = false;
    double heat = 0, heat_time = 0;
    double shutdown_until = -1;
  };
  struct ComponentState {
    int uses = 0;
    double failed_at = never;
    int failed_attempts = 0;
    bool reported = false;
    double report_at = never;
    Index fault = no_index;  // index into world_.faults (indices survive copies)
  };
  struct Entity {
    enum Type : std::uint8_t { location, place, slot, product, arm, gripper, component } type;
    Index index;
  };
  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };

  static constexpr std::size_t record_capacity = 1024;

  World world_;
  Index robot_;
  double now_ = 0;
  Index at_ = no_index;             // current location; no_index while travelling
  Index last_location_ = no_index;  // where travel started, for travel times
  bool base_busy_ = false;
  std::vector<ArmState> arms_;
  std::vector<ComponentState> comp_;
  std::vector<Index> slot_occupant_;
  std::vector<Record> records_;
  std::vector<std::string> errors_;  // why a request was invalid, by record slot
  std::vector<std::size_t> active_;  // record slots of running skills
  skills::SkillId next_id_ = 1;
  std::vector<skills::FaultSignal> signals_;
  std::unordered_map<std::string, Entity, NameHash, std::equal_to<>> names_;
  std::mt19937_64 outcome_rng_, perception_rng_, fault_rng_;
  double component_event_ = never;  // earliest pending fault or detection report
  std::vector<std::pair<Pose, Index>> initial_products_;  // the truth at time 0
  std::vector<Health> initial_health_;

  double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return p >= 1 || (p > 0 && uniform(outcome_rng_) < p); }

  const Entity* find(std::string_view name) const;
  Index arm_of(std::string_view name) const;
  Record& new_record();
  const Record* record(skills::SkillId id) const;
  skills::SkillId fail_now(Record& r, std::string_view cause);
  void finish(Record& r);
  void complete(Record& r);
  void complete_pick(Record& r);
  void complete_place(Record& r);
  void complete_push(Record& r);
  void release(const Record& r);
  bool parts_work(const std::vector<Index>& components) const;
  const Detection& detection_of(Index component) const;
  void use_components(const std::vector<Index>& components);
  void use(Index component);
  void fail_component(Index component, double time);
  void count_failed_attempt(const Record& r);
  double next_event_time() const;
  void refresh_component_event();
  void process_events_at(double time);
  bool within_reach(Index product, Index slot) const;
  bool fits(Index product, Index slot) const;
  void drop(Index product, Index slot, std::string_view& cause);
};

}  // namespace airet::sim
