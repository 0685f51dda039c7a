#pragma once
// The symbolic-perception interface: the planner asks whether a predicate holds and receives an
// observation (possibly wrong: perception is noisy). Predicate names follow the baseline's
// factors (isHolding, isReachable, isAt, isSpotEmpty, isPlacedAt) plus the object's pose.
#include <cstdint>
#include <optional>
#include <string_view>

namespace airet::skills {

enum class Predicate : std::uint8_t {
  is_holding,     // subject = object (empty: anything), argument = arm (empty: any arm)
  is_reachable,   // subject = object, argument = arm (empty: any arm)
  is_at,          // subject = location or place
  is_spot_empty,  // subject = slot, or a place (true if it has a free slot)
  is_placed_at,   // subject = object, argument = place or slot; true if it stands upright there
  is_upright,     // subject = object
  is_tipped,      // subject = object (lying down: irrecoverable for a pick)
};
inline constexpr int predicate_count = 7;

std::string_view to_string(Predicate predicate);  // "isHolding", …
std::optional<Predicate> predicate_from_name(std::string_view name);

struct PerceptionQuery {
  Predicate predicate = Predicate::is_holding;
  std::string_view subject;
  std::string_view argument;
};

struct Observation {
  bool value = false;
  // The probability that `value` is the truth, as the sensor model states it (1 − noise).
  double confidence = 1.0;
};

class Perception {
 public:
  virtual ~Perception() = default;
  // Throws std::invalid_argument for a name the backend does not know.
  virtual Observation observe(const PerceptionQuery& query) = 0;
};

}  // namespace airet::skills
