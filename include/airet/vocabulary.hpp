#pragma once
// The words every room shares: what an action does (task), which arm side, how it ended
// (outcome), what a mission event is about, what a fault report says, which skill a backend runs.
// They are enums inside the rooms; strings appear only where a room reads or writes text or JSON,
// and every spelling is written here once (to_string / from_string), so that the reasoner's
// "pick", the agent's log, the scenarios and the trace all mean the same thing by it.
//
// Header-only, dependency-free and C++17 (the ROS 1 bridge compiles the skills headers as C++17):
// every room may include it, whatever its place in the data flow
// knowledge → reasoner → priors → inference → bt → skills → world.
//
//   airet::to_string(airet::Task::pick)            // "pick"
//   airet::from_string<airet::Side>("left")        // Side::left; nullopt for "up"
//   airet::skill_kind_from_name("MoveBase")        // SkillKind::move_base (node-style name too)
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace airet {

// What an action does. A reasoner query asks for pick, place or move; idle (doing nothing, or
// declining the task) is the action every decision may also choose.
enum class Task : std::uint8_t { pick, place, move, idle };

// The side of an arm; none for what no arm does (a move, idle).
enum class Side : std::uint8_t { none, left, right };

// How an executed action ended: declined is an idle decision that rejects the task.
enum class Outcome : std::uint8_t { success, fail, declined };

// What a line of a mission's story is about.
enum class EventKind : std::uint8_t { reason, decision, skill, fault, knowledge, mission };

// What fault detection reports about a component (skills::FaultSignal).
enum class FaultKind : std::uint8_t { failed, overheated, recovered };

// The skills a robot backend runs (skills::SkillRequest::skill names one).
enum class SkillKind : std::uint8_t { move_base, move_to_reach, pick, place, push, idle };

// The spelling of each value at text and JSON boundaries, in enumerator order.
template <class E>
struct Spelling;
template <>
struct Spelling<Task> {
  static constexpr std::array<std::string_view, 4> names{"pick", "place", "move", "idle"};
};
template <>
struct Spelling<Side> {
  static constexpr std::array<std::string_view, 3> names{"", "left", "right"};
};
template <>
struct Spelling<Outcome> {
  static constexpr std::array<std::string_view, 3> names{"success", "fail", "declined"};
};
template <>
struct Spelling<EventKind> {
  static constexpr std::array<std::string_view, 6> names{"reason", "decision",  "skill",
                                                         "fault",  "knowledge", "mission"};
};
template <>
struct Spelling<FaultKind> {
  static constexpr std::array<std::string_view, 3> names{"failed", "overheated", "recovered"};
};
template <>
struct Spelling<SkillKind> {
  static constexpr std::array<std::string_view, 6> names{"move_base", "move_to_reach", "pick",
                                                         "place",     "push",          "idle"};
  // The behaviour-tree style of the same names, also accepted by skill_kind_from_name.
  static constexpr std::array<std::string_view, 6> node_names{"MoveBase", "MoveToReach", "Pick",
                                                              "Place",    "Push",        "Idle"};
};

// Only the enums above have a spelling: to_string and from_string take no other type.
template <class E>
using IfWord = decltype(Spelling<E>::names, void());

template <class E, class = IfWord<E>>
[[nodiscard]] constexpr std::string_view to_string(E value) {
  const auto i = static_cast<std::size_t>(value);
  return i < Spelling<E>::names.size() ? Spelling<E>::names[i] : std::string_view{};
}

// The value spelled `text` exactly (case matters); nullopt for any other text. Side: "" is none.
template <class E, class = IfWord<E>>
[[nodiscard]] constexpr std::optional<E> from_string(std::string_view text) {
  for (std::size_t i = 0; i < Spelling<E>::names.size(); ++i)
    if (Spelling<E>::names[i] == text) return static_cast<E>(i);
  return std::nullopt;
}

// A skill by its name ("pick", "move_base") or its node-style name ("Pick", "MoveBase").
[[nodiscard]] constexpr std::optional<SkillKind> skill_kind_from_name(std::string_view name) {
  if (const auto kind = from_string<SkillKind>(name)) return kind;
  const auto& node_names = Spelling<SkillKind>::node_names;
  for (std::size_t i = 0; i < node_names.size(); ++i)
    if (node_names[i] == name) return static_cast<SkillKind>(i);
  return std::nullopt;
}

}  // namespace airet
