#pragma once
// The retail-store world as it truly is (not what the robot believes): places, slots, products,
// robots with their components and true health, faults, outcome rules and perception noise.
// Read from YAML (docs/world.md); a world that fails validation is never returned half-read.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "airet/error.hpp"
#include "airet/vocabulary.hpp"

namespace airet::sim {

using Index = std::uint32_t;
inline constexpr Index no_index = std::numeric_limits<Index>::max();
inline constexpr double never = std::numeric_limits<double>::infinity();

// "FILE:LINE: what is wrong" (LINE is 1-based; 0 when the problem has no line).
class WorldError : public airet::Error {
 public:
  WorldError(std::string file, int line, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

enum class Shape : std::uint8_t { box, cylinder };
enum class Pose : std::uint8_t { upright, tipped, held, broken };
enum class GripperType : std::uint8_t { servo_electric, vacuum };
enum class Health : std::uint8_t { healthy, failed };
enum class PlaceType : std::uint8_t { shelf, table, basket, other };

std::string_view to_string(Shape shape);
std::string_view to_string(Pose pose);
std::string_view to_string(GripperType type);
std::string_view to_string(Health health);
std::string_view to_string(PlaceType type);

struct Location {
  std::string name;
  double x = 0, y = 0;
  Index place = no_index;  // the place standing here, if the location is a place
};

struct Slot {
  std::string name;
  Index place = no_index;
  double width = 0, height = 0, depth = 0;  // free space of the slot, metres
  double elevation = 0;                     // height of the slot floor above the ground
};

struct Place {
  std::string name;
  PlaceType type = PlaceType::other;
  Index location = no_index;
  double width = 0, height = 0, depth = 0;  // overall dimensions (0 = not given)
  std::vector<Index> slots;
};

struct Product {
  std::string name;
  Shape shape = Shape::box;
  double width = 0, height = 0, depth = 0;  // cylinder: width = depth = diameter
  double mass = 0;
  std::string material;
  bool fragile = false;
  Pose pose = Pose::upright;
  Index slot = no_index;  // where it stands (or lies, when tipped/broken)
};

// The size of the face a gripper takes: servo-electric fingers close across the width, a vacuum
// cup seals on the smaller of width and depth. The ontology's constraints ServoGripperMaxWidth and
// VacuumGripperMinWidth say the same (tests/reasoner/test_world_agreement.cpp checks it).
[[nodiscard]] inline double gripped_face(const Product& p, GripperType type) {
  return type == GripperType::vacuum ? std::min(p.width, p.depth) : p.width;
}

// Which part of a robot a component belongs to.
enum class PartKind : std::uint8_t { base, arm, gripper };

struct Component {
  std::string name;
  std::string kind;  // servomotor, hardware_controller, software_controller, mechanical_parts, …
  Health health = Health::healthy;
  Index robot = no_index;
  PartKind part = PartKind::base;
  Index arm = no_index;  // arm index within the robot for arm and gripper components
};

struct Overheat {
  bool enabled = false;
  double heat_per_grip = 1;       // heat units added by every grasp attempt
  double cooling_per_second = 0;  // heat units lost per simulated second
  double shutdown_at = 1;         // shuts down when the heat reaches this
  double cooldown = 60;           // seconds shut down; the heat is then back to zero
};

struct Gripper {
  std::string name;
  GripperType type = GripperType::servo_electric;
  double max_opening = 0;                   // servo-electric: widest object it can close on, metres
  double min_contact_width = 0;             // vacuum: narrowest flat face it seals on, metres
  double payload = 0;                       // kg
  double success_probability = 1;           // nominal grasp success on a suitable object
  std::vector<std::string> holds_surfaces;  // vacuum: materials it seals on (others: porous)
  Overheat overheat;
  std::vector<Index> components;
};

struct Arm {
  std::string name;
  std::string side;  // "left" | "right"
  double payload = 0;
  std::vector<Index> components;
  Gripper gripper;
};

struct MobileBase {
  std::string name;
  double speed = 0.5;  // m/s along the straight line between locations
  std::vector<Index> components;
};

struct Torso {
  std::string name;
  double reach_min = 0, reach_max = 2;  // heights the grippers reach (object centre), metres
};

struct Robot {
  std::string name;
  Index start = no_index;  // location
  MobileBase base;
  Torso torso;
  std::vector<Arm> arms;
};

struct Detection {
  double delay = never;     // report this long after the fault occurred (never: not by time)
  int failed_attempts = 0;  // or after this many failed skills that used it (0: not by count)
  double confidence = 0.95;
};

enum class FaultTrigger : std::uint8_t { at_time, at_use, rate, per_use };

struct Fault {
  Index component = no_index;
  FaultKind kind = FaultKind::failed;  // failed (permanent): the only kind a world schedules
  FaultTrigger trigger = FaultTrigger::at_time;
  double value = 0;  // time (s), use number (1-based), rate (1/s) or probability per use
  Detection detection;
};

struct Rules {
  double servo_too_wide_tip_probability = 1.0;  // closing on an object wider than the opening
  double payload_slip_probability = 0.9;        // object heavier than gripper or arm payload
  double vacuum_narrow_factor = 0.2;       // success multiplier: contact narrower than the minimum
  double vacuum_cylinder_factor = 0.6;     // curved surface
  double vacuum_porous_factor = 0.3;       // material not in the gripper's holds_surfaces
  double place_success_probability = 1.0;  // else the object drops at the target
  double push_tip_probability = 0.0;       // the pushed object falls over
};

struct Durations {
  double pick = 6, place = 5, push = 4, align = 2, idle = 1;
  double arm_stall = 3;    // a commanded arm that does not move is given up after this long
  double base_settle = 1;  // added to every base motion
};

struct PerceptionNoise {
  // Probability that an observation of this predicate is flipped, indexed by skills::Predicate.
  double flip[7] = {0, 0, 0, 0, 0, 0, 0};
};

struct TravelTime {
  Index from = no_index, to = no_index;
  double time = 0;  // seconds, both directions
};

struct World {
  std::string name;
  std::string source;  // file it was read from
  std::uint64_t seed = 1;
  std::vector<Location> locations;
  std::vector<Place> places;
  std::vector<Slot> slots;
  std::vector<Product> products;
  std::vector<Robot> robots;
  std::vector<Component> components;
  std::vector<Fault> faults;
  std::vector<TravelTime> travel;
  Detection detection;  // default for faults that do not set their own
  Rules rules;
  Durations durations;
  PerceptionNoise perception;

  // Lookups by local name; no_index if absent.
  Index location_index(std::string_view name) const;
  Index place_index(std::string_view name) const;
  Index slot_index(std::string_view name) const;
  Index product_index(std::string_view name) const;
  Index robot_index(std::string_view name) const;
  Index component_index(std::string_view name) const;
  // Seconds for a base at `speed` from one location to another (override, else straight line).
  double travel_time(Index from, Index to, double speed) const;
};

// Reads and validates a world file. Throws WorldError ("FILE:LINE: what") on any problem.
World load_world(const std::filesystem::path& path);
// Same, from text (`source_name` is used in messages and to resolve `extends`).
World parse_world(const std::string& text, const std::string& source_name);

}  // namespace airet::sim
