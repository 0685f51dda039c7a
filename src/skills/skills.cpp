#include <array>
#include <stdexcept>
#include <string>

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

SkillRequest parse_skill_request(std::string_view spec) {
  const auto colon = spec.find(':');
  SkillRequest request{std::string(spec.substr(0, colon))};
  if (colon == std::string_view::npos) return request;
  const std::string_view rest = spec.substr(colon + 1);
  std::size_t pos = 0;
  for (;;) {
    const auto comma = rest.find(',', pos);
    const std::string_view kv =
        rest.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
    const auto eq = kv.find('=');
    if (eq == std::string_view::npos)
      throw std::invalid_argument("expected key=value in '" + std::string(spec) + "'");
    request.with(std::string(kv.substr(0, eq)), std::string(kv.substr(eq + 1)));
    if (comma == std::string_view::npos) return request;
    pos = comma + 1;
  }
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
