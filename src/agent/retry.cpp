#include "airet/agent/retry.hpp"

#include <array>

#include "airet/skills/skill.hpp"

namespace airet::agent {

FailureKind classify_failure(std::string_view cause) {
  namespace c = skills::cause;
  if (cause == c::cancelled) return FailureKind::NotAFailure;
  // Each of these stays true however often the same action is repeated: the product does not
  // fit the slot, the slot is taken, the hand holds something else or nothing, the request names
  // nothing the robot can do, or the product lies tipped or broken.
  static constexpr std::array permanent = {
      c::does_not_fit,    c::target_occupied,      c::hand_not_free,  c::not_holding,
      c::invalid_request, c::object_not_graspable, c::object_tipped,  c::object_dropped,
      c::object_broken,   c::no_room_to_push,      c::nothing_to_push};
  for (auto p : permanent)
    if (cause == p) return FailureKind::Permanent;
  return FailureKind::Transient;
}

}  // namespace airet::agent
