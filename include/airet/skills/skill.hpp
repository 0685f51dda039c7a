#pragma once
// The backend-agnostic skill interface: a skill is started with parameters, its status is polled
// (running, succeeded, failed with a cause, cancelled) and it can be cancelled. The retail
// simulator implements it today; a ROS or physics backend can implement it later without changing
// callers.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace airet::skills {

enum class SkillState : std::uint8_t { running, succeeded, failed, cancelled };

std::string_view to_string(SkillState state);
inline bool is_terminal(SkillState state) {
  return state != SkillState::running;
}

// Machine-readable failure causes. Backends report one of these (or a backend-specific code);
// the strings are stable so that logs and tests can name them.
namespace cause {
inline constexpr std::string_view none = "";
inline constexpr std::string_view cancelled = "cancelled";
inline constexpr std::string_view invalid_request = "invalid_request";  // unknown skill/name
inline constexpr std::string_view busy = "busy";  // the arm or base is used by another skill
inline constexpr std::string_view arm_does_not_move = "arm_does_not_move";
inline constexpr std::string_view base_does_not_move = "base_does_not_move";
inline constexpr std::string_view gripper_failed = "gripper_failed";  // a gripper component failed
inline constexpr std::string_view gripper_overheated = "gripper_overheated";
inline constexpr std::string_view not_reachable = "not_reachable";
inline constexpr std::string_view hand_not_free = "hand_not_free";
inline constexpr std::string_view not_holding = "not_holding";
inline constexpr std::string_view object_not_graspable = "object_not_graspable";  // tipped, broken
inline constexpr std::string_view object_tipped = "object_tipped";  // pushed over while grasping
inline constexpr std::string_view grip_failed = "grip_failed";      // grasp did not hold
inline constexpr std::string_view object_dropped = "object_dropped";
inline constexpr std::string_view object_broken = "object_broken";
inline constexpr std::string_view target_occupied = "target_occupied";
inline constexpr std::string_view does_not_fit = "does_not_fit";
inline constexpr std::string_view nothing_to_push = "nothing_to_push";
inline constexpr std::string_view no_room_to_push = "no_room_to_push";
}  // namespace cause

// A skill name and its named parameters, e.g. {"pick",
// {{"arm","LeftArmTiago1"},{"object","TomatoBox1"}}}. Names of things are the local names of the
// world's individuals.
struct SkillRequest {
  std::string skill;
  std::vector<std::pair<std::string, std::string>> parameters;

  SkillRequest() = default;
  explicit SkillRequest(std::string skill_name) : skill(std::move(skill_name)) {}
  SkillRequest& with(std::string key, std::string value) {
    parameters.emplace_back(std::move(key), std::move(value));
    return *this;
  }
  std::optional<std::string_view> parameter(std::string_view key) const;
};

// A request written NAME[:key=value,…], as `airet sim run --skill` takes it, e.g.
// "pick:arm=RightArmTiago1,object=CerealBox1" (values may contain '=' but not ','). Throws
// std::invalid_argument "expected key=value in 'SPEC'" for an entry without '=' (an empty one too).
SkillRequest parse_skill_request(std::string_view spec);

using SkillId = std::uint64_t;

struct SkillStatus {
  SkillState state = SkillState::running;
  std::string_view cause;  // one of skills::cause (static storage); empty unless failed/cancelled
  double started_at = 0;   // backend time, seconds
  double finishes_at = 0;  // expected end while running; actual end once terminal
};

class SkillExecutor {
 public:
  virtual ~SkillExecutor() = default;
  // Starts a skill. Never throws on a bad request: the returned skill is failed with
  // cause::invalid_request (or busy) so that callers handle every failure the same way.
  virtual SkillId start(const SkillRequest& request) = 0;
  // Throws std::out_of_range for an id this executor never issued (or has forgotten).
  virtual SkillStatus status(SkillId id) const = 0;
  // Returns true if the skill was running and is now cancelled (it has no further effect).
  virtual bool cancel(SkillId id) = 0;
};

}  // namespace airet::skills
