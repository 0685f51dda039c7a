#include <array>

#include "airet/skills/fault_signal.hpp"
#include "airet/skills/perception.hpp"
#include "airet/skills/skill.hpp"

namespace airet::skills {

std::string_view to_string(SkillState state) {
  switch (state) {
    case SkillState::running:
      return "running";
    case SkillState::succeeded:
      return "succeeded";
    case SkillState::failed:
      return "failed";
    case SkillState::cancelled:
      return "cancelled";
  }
  return "unknown";
}

std::optional<std::string_view> SkillRequest::parameter(std::string_view key) const {
  for (const auto& [k, v] : parameters)
    if (k == key) return std::string_view(v);
  return std::nullopt;
}

namespace {
constexpr std::array<std::string_view, predicate_count> predicate_names = {
    "isHolding", "isReachable", "isAt", "isSpotEmpty", "isPlacedAt", "isUpright", "isTipped"};
}

std::string_view to_string(Predicate predicate) {
  return predicate_names[static_cast<std::size_t>(predicate)];
}

std::optional<Predicate> predicate_from_name(std::string_view name) {
  for (std::size_t i = 0; i < predicate_names.size(); ++i)
    if (predicate_names[i] == name) return static_cast<Predicate>(i);
  return std::nullopt;
}

}  // namespace airet::skills
