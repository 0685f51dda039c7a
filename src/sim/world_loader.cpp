// Reads a world YAML file strictly: every key is known, every required value is present, every
// value is possible. Problems are reported as "FILE:LINE: what" from yaml-cpp's marks.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "airet/bounded_input.hpp"
#include "airet/sim/world.hpp"
#include "airet/skills/perception.hpp"

namespace airet::sim {

WorldError::WorldError(std::string file, int line, const std::string& what)
    : airet::Error(line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what,
                   "world", airet::SourceLocation{file, line, 0}),
      file_(std::move(file)),
      line_(line) {}

std::string_view to_string(Shape shape) {
  return shape == Shape::box ? "box" : "cylinder";
}
std::string_view to_string(Pose pose) {
  switch (pose) {
    case Pose::upright:
      return "upright";
    case Pose::tipped:
      return "tipped";
    case Pose::held:
      return "held";
    case Pose::broken:
      return "broken";
  }
  return "?";
}
std::string_view to_string(GripperType type) {
  return type == GripperType::vacuum ? "vacuum" : "servo_electric";
}
std::string_view to_string(Health health) {
  return health == Health::healthy ? "healthy" : "failed";
}
std::string_view to_string(PlaceType type) {
  switch (type) {
    case PlaceType::shelf:
      return "shelf";
    case PlaceType::table:
      return "table";
    case PlaceType::basket:
      return "basket";
    case PlaceType::other:
      return "other";
  }
  return "?";
}

namespace {

constexpr std::size_t kMaxWorldBytes = std::size_t{4} << 20;  // the AIR-lab world is 8 kB
constexpr std::size_t kMaxNameLength = 256;
constexpr int kMaxExtendsDepth = 8;

template <class T>
Index find_by_name(const std::vector<T>& items, std::string_view name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<Index>(i);
  return no_index;
}

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

// A YAML node together with the file it came from, so that every message names both.
struct Src {
  YAML::Node node;
  std::string file;
  [[noreturn]] void fail(const std::string& what) const {
    throw WorldError(file, line_of(node), what);
  }
};

// A mapping key as text; a complex key (a list or a mapping used as a key) is refused.
std::string key_text(const Src& key, const std::string& where) {
  if (!key.node.IsScalar())
    key.fail("a key in " + where + " must be a single word, not a list or mapping");
  return key.node.Scalar();
}

std::string in_quotes(std::string_view value) {
  return "'" + airet::shortened(value) + "'";
}

// Reads one mapping: takes the keys it knows, then `done()` rejects any other key.
class MapReader {
 public:
  MapReader(Src src, std::string what) : src_(std::move(src)), what_(std::move(what)) {
    if (!src_.node.IsMap()) src_.fail(what_ + " must be a mapping");
    std::set<std::string> keys;
    for (auto it = src_.node.begin(); it != src_.node.end(); ++it) {
      const auto key = key_text({it->first, src_.file}, what_);
      if (!keys.insert(key).second)
        Src{it->first, src_.file}.fail("duplicate key " + in_quotes(key) + " in " + what_);
    }
  }

  bool has(const std::string& key) {
    known_.insert(key);
    return static_cast<bool>(src_.node[key]);
  }
  Src at(const std::string& key) {
    known_.insert(key);
    const YAML::Node child = src_.node[key];
    if (!child) src_.fail(what_ + ": missing required key '" + key + "'");
    return {child, src_.file};
  }
  std::string text(const std::string& key) { return scalar_text(at(key), key); }
  std::string text(const std::string& key, const std::string& fallback) {
    return has(key) ? text(key) : fallback;
  }
  double number(const std::string& key) { return to_number(at(key), key); }
  double number(const std::string& key, double fallback) {
    return has(key) ? number(key) : fallback;
  }
  double positive(const std::string& key) {
    const double v = number(key);
    if (!(v > 0)) at(key).fail(what_ + ": '" + key + "' must be > 0");
    return v;
  }
  double non_negative(const std::string& key, double fallback) {
    const double v = number(key, fallback);
    if (v < 0) at(key).fail(what_ + ": '" + key + "' must be >= 0");
    return v;
  }
  double probability(const std::string& key, double fallback) {
    const double v = number(key, fallback);
    if (v < 0 || v > 1) at(key).fail(what_ + ": '" + key + "' must be a probability in [0, 1]");
    return v;
  }
  bool boolean(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const Src s = at(key);
    const std::string t = scalar_text(s, key);
    if (t == "true") return true;
    if (t == "false") return false;
    s.fail(what_ + ": '" + key + "' must be true or false");
  }
  Src sequence(const std::string& key) {
    Src s = at(key);
    if (!s.node.IsSequence()) s.fail(what_ + ": '" + key + "' must be a list");
    return s;
  }
  const Src& src() const { return src_; }
  const std::string& what() const { return what_; }

  void done() const {
    for (auto it = src_.node.begin(); it != src_.node.end(); ++it) {
      const auto key = key_text({it->first, src_.file}, what_);
      if (!known_.count(key)) {
        std::string allowed;
        for (const auto& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
        Src{it->first, src_.file}.fail("unknown key " + in_quotes(key) + " in " + what_ +
                                       " (known: " + allowed + ")");
      }
    }
  }

  std::string scalar_text(const Src& s, const std::string& key) const {
    if (!s.node.IsScalar()) s.fail(what_ + ": '" + key + "' must be a single value");
    return s.node.Scalar();
  }
  double to_number(const Src& s, const std::string& key) const {
    const std::string t = scalar_text(s, key);
    double v = 0;
    std::istringstream in(t);
    in >> v;
    if (!in || !(in >> std::ws).eof() || !std::isfinite(v))
      s.fail(what_ + ": '" + key + "' must be a finite number, not " + in_quotes(t));
    return v;
  }

 private:
  Src src_;
  std::string what_;
  std::set<std::string> known_;
};

std::vector<Src> items(const Src& list) {
  std::vector<Src> out;
  for (const auto& n : list.node) out.push_back({n, list.file});
  return out;
}

template <class E>
E choose(MapReader& r, const std::string& key,
         const std::vector<std::pair<std::string, E>>& options,
         std::optional<E> fallback = std::nullopt) {
  if (fallback && !r.has(key)) return *fallback;
  const Src s = r.at(key);
  const std::string t = r.scalar_text(s, key);
  std::string allowed;
  for (const auto& [name, value] : options) {
    if (name == t) return value;
    allowed += (allowed.empty() ? "" : ", ") + name;
  }
  s.fail(r.what() + ": '" + key + "' is " + in_quotes(t) + ", expected one of " + allowed);
}

// Where each named thing was declared, for messages about cross-references.
struct Marks {
  std::map<std::string, Src> by_name;
};

// The sections of a world after `extends`: single sections replaced whole, the named lists
// (locations, places, products, robots, faults) merged item by item.
struct Sections {
  std::map<std::string, Src> single;
  std::map<std::string, std::vector<Src>> lists;
};

class Loader {
 public:
  World world;

  explicit Loader(Sections sections) : sections_(std::move(sections)) {}

  void load() {
    auto get = [&](const std::string& key) -> const Src* {
      auto it = sections_.single.find(key);
      return it == sections_.single.end() ? nullptr : &it->second;
    };
    auto list = [&](const std::string& key) -> const std::vector<Src>* {
      auto it = sections_.lists.find(key);
      return it == sections_.lists.end() ? nullptr : &it->second;
    };
    if (const Src* s = get("name")) world.name = s->node.Scalar();
    if (const auto* s = list("locations")) read_locations(*s);
    if (const auto* s = list("places"))
      read_places(*s);
    else
      fail_top("missing required section 'places'");
    if (const Src* s = get("travel")) read_travel(*s);
    if (const auto* s = list("products")) read_products(*s);
    if (const auto* s = list("robots"))
      read_robots(*s);
    else
      fail_top("missing required section 'robots'");
    if (const Src* s = get("detection")) world.detection = read_detection(*s, "detection", {});
    if (const auto* s = list("faults")) read_faults(*s);
    if (const Src* s = get("rules")) read_rules(*s);
    if (const Src* s = get("durations")) read_durations(*s);
    if (const Src* s = get("perception")) read_perception(*s);
  }

  std::string top_file;

 private:
  Sections sections_;
  std::set<std::string> names_;  // every declared name: they must be unique across the world

  [[noreturn]] void fail_top(const std::string& what) { throw WorldError(top_file, 0, what); }

  void declare(MapReader& r, const std::string& name) {
    if (name.empty()) r.at("name").fail(r.what() + ": 'name' must not be empty");
    if (name.size() > kMaxNameLength)
      r.at("name").fail(r.what() + ": the name " + in_quotes(name) + " is longer than " +
                        std::to_string(kMaxNameLength) + " characters");
    if (!names_.insert(name).second)
      r.at("name").fail("the name " + in_quotes(name) + " is declared twice");
  }

  static Src list_of(const Src& s, const std::string& what) {
    if (!s.node.IsSequence()) s.fail("'" + what + "' must be a list");
    return s;
  }

  std::pair<double, double> position(MapReader& r) {
    const Src p = r.at("position");
    if (!p.node.IsSequence() || p.node.size() != 2)
      p.fail(r.what() + ": 'position' must be [x, y] in metres");
    MapReader dummy(Src{YAML::Node(YAML::NodeType::Map), p.file}, r.what());
    return {dummy.to_number({p.node[0], p.file}, "position"),
            dummy.to_number({p.node[1], p.file}, "position")};
  }

  void read_locations(const std::vector<Src>& list) {
    for (const Src& item : list) {
      MapReader r(item, "location");
      Location loc;
      loc.name = r.text("name");
      declare(r, loc.name);
      std::tie(loc.x, loc.y) = position(r);
      r.done();
      world.locations.push_back(loc);
    }
  }

  void read_places(const std::vector<Src>& list) {
    for (const Src& item : list) {
      MapReader r(item, "place");
      Place place;
      place.name = r.text("name");
      declare(r, place.name);
      place.type = choose<PlaceType>(r, "type",
                                     {{"shelf", PlaceType::shelf},
                                      {"table", PlaceType::table},
                                      {"basket", PlaceType::basket},
                                      {"other", PlaceType::other}});
      Location loc;
      loc.name = place.name;
      std::tie(loc.x, loc.y) = position(r);
      place.width = r.non_negative("width", 0);
      place.height = r.non_negative("height", 0);
      place.depth = r.non_negative("depth", 0);
      const Index place_index = static_cast<Index>(world.places.size());
      loc.place = place_index;
      place.location = static_cast<Index>(world.locations.size());
      world.locations.push_back(loc);
      for (const Src& slot_item : items(r.sequence("slots"))) {
        MapReader sr(slot_item, "slot of " + place.name);
        Slot slot;
        slot.name = sr.text("name");
        declare(sr, slot.name);
        slot.place = place_index;
        slot.width = sr.positive("width");
        slot.height = sr.positive("height");
        slot.depth = sr.positive("depth");
        slot.elevation = sr.non_negative("elevation", 0);
        sr.done();
        place.slots.push_back(static_cast<Index>(world.slots.size()));
        world.slots.push_back(slot);
      }
      if (place.slots.empty()) r.at("slots").fail("place " + place.name + " has no slots");
      // Slots must fit inside the place's declared size (when given): no slot taller or deeper
      // than the place, and the slots of one board no wider together than the place.
      std::map<double, double> width_per_board;
      for (Index si : place.slots) {
        const Slot& slot = world.slots[si];
        auto too_big = [&](const char* dim, double have, double room) {
          if (room > 0 && have > room + 1e-9)
            r.at("slots").fail("slot " + slot.name + " is larger than its place " + place.name +
                               ": " + dim + " " + fmt(have) + " m > " + fmt(room) + " m");
        };
        too_big("height", slot.height, place.height);
        too_big("depth", slot.depth, place.depth);
        width_per_board[slot.elevation] += slot.width;
        too_big("total width of the slots at one elevation", width_per_board[slot.elevation],
                place.width);
      }
      r.done();
      world.places.push_back(place);
    }
  }

  Index location_ref(MapReader& r, const std::string& key) {
    const std::string name = r.text(key);
    const Index i = world.location_index(name);
    if (i == no_index) r.at(key).fail(r.what() + ": unknown location or place " + in_quotes(name));
    return i;
  }

  void read_travel(const Src& s) {
    for (const Src& item : items(list_of(s, "travel"))) {
      MapReader r(item, "travel entry");
      TravelTime t;
      t.from = location_ref(r, "from");
      t.to = location_ref(r, "to");
      t.time = r.number("time");
      if (t.time < 0) r.at("time").fail("travel entry: 'time' must be >= 0");
      r.done();
      world.travel.push_back(t);
    }
  }

  void read_products(const std::vector<Src>& list) {
    std::vector<bool> slot_taken(world.slots.size(), false);
    for (const Src& item : list) {
      MapReader r(item, "product");
      Product p;
      p.name = r.text("name");
      declare(r, p.name);
      p.shape = choose<Shape>(r, "shape", {{"box", Shape::box}, {"cylinder", Shape::cylinder}});
      p.height = r.positive("height");
      if (p.shape == Shape::cylinder) {
        p.width = p.depth = r.positive("diameter");
      } else {
        p.width = r.positive("width");
        p.depth = r.positive("depth");
      }
      p.mass = r.positive("mass");
      p.material = r.text("material");
      p.fragile = r.boolean("fragile", false);
      p.pose = choose<Pose>(
          r, "pose",
          {{"upright", Pose::upright}, {"tipped", Pose::tipped}, {"broken", Pose::broken}},
          Pose::upright);
      const std::string slot_name = r.text("slot");
      p.slot = world.slot_index(slot_name);
      if (p.slot == no_index)
        r.at("slot").fail("product " + p.name + ": unknown slot " + in_quotes(slot_name));
      const Slot& slot = world.slots[p.slot];
      if (slot_taken[p.slot])
        r.at("slot").fail("product " + p.name + ": slot " + slot_name + " is already occupied");
      slot_taken[p.slot] = true;
      auto too_big = [&](const char* dim, double have, double room) {
        if (have > room)
          r.src().fail("product " + p.name + " is larger than its slot " + slot_name + ": " + dim +
                       " " + fmt(have) + " m > " + fmt(room) + " m");
      };
      too_big("width", p.width, slot.width);
      too_big("height", p.height, slot.height);
      too_big("depth", p.depth, slot.depth);
      r.done();
      world.products.push_back(p);
    }
  }

  static std::string fmt(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  }

  std::vector<Index> read_components(MapReader& parent, Index robot, PartKind part, Index arm) {
    std::vector<Index> out;
    if (!parent.has("components")) return out;
    for (const Src& item : items(parent.sequence("components"))) {
      MapReader r(item, "component");
      Component c;
      c.name = r.text("name");
      declare(r, c.name);
      c.kind = r.text("kind");
      c.health = choose<Health>(
          r, "health", {{"healthy", Health::healthy}, {"failed", Health::failed}}, Health::healthy);
      c.robot = robot;
      c.part = part;
      c.arm = arm;
      r.done();
      out.push_back(static_cast<Index>(world.components.size()));
      world.components.push_back(c);
    }
    return out;
  }

  void read_robots(const std::vector<Src>& list) {
    for (const Src& item : list) {
      MapReader r(item, "robot");
      Robot robot;
      robot.name = r.text("name");
      declare(r, robot.name);
      const Index ri = static_cast<Index>(world.robots.size());
      robot.start = location_ref(r, "start");
      {
        MapReader b(r.at("mobile_base"), "mobile_base of " + robot.name);
        robot.base.name = b.text("name");
        declare(b, robot.base.name);
        robot.base.speed = b.positive("speed");
        robot.base.components = read_components(b, ri, PartKind::base, no_index);
        b.done();
      }
      {
        MapReader t(r.at("torso"), "torso of " + robot.name);
        robot.torso.name = t.text("name");
        declare(t, robot.torso.name);
        robot.torso.reach_min = t.non_negative("reach_min", 0);
        robot.torso.reach_max = t.positive("reach_max");
        if (robot.torso.reach_min > robot.torso.reach_max)
          t.at("reach_min").fail("torso of " + robot.name + ": reach_min > reach_max");
        t.done();
      }
      for (const Src& arm_item : items(r.sequence("arms"))) {
        MapReader a(arm_item, "arm of " + robot.name);
        Arm arm;
        arm.name = a.text("name");
        declare(a, arm.name);
        arm.side = a.text("side");
        if (from_string<Side>(arm.side).value_or(Side::none) == Side::none)
          a.at("side").fail("arm " + arm.name + ": 'side' must be left or right");
        for (const Arm& other : robot.arms)
          if (other.side == arm.side)
            a.at("side").fail("robot " + robot.name + " has two " + arm.side + " arms");
        arm.payload = a.positive("payload");
        const Index ai = static_cast<Index>(robot.arms.size());
        arm.components = read_components(a, ri, PartKind::arm, ai);
        arm.gripper = read_gripper(a.at("gripper"), ri, ai);
        a.done();
        robot.arms.push_back(std::move(arm));
      }
      if (robot.arms.empty()) r.at("arms").fail("robot " + robot.name + " has no arms");
      r.done();
      world.robots.push_back(std::move(robot));
    }
    if (world.robots.empty()) fail_top("the world has no robots");
  }

  Gripper read_gripper(const Src& s, Index robot, Index arm) {
    MapReader g(s, "gripper");
    Gripper gr;
    gr.name = g.text("name");
    declare(g, gr.name);
    gr.type = choose<GripperType>(
        g, "type",
        {{"servo_electric", GripperType::servo_electric}, {"vacuum", GripperType::vacuum}});
    if (gr.type == GripperType::servo_electric) {
      gr.max_opening = g.positive("max_opening");
    } else {
      gr.min_contact_width = g.positive("min_contact_width");
      for (const Src& m : items(g.sequence("holds_surfaces"))) {
        if (!m.node.IsScalar())
          m.fail("gripper " + gr.name + ": holds_surfaces must list materials");
        gr.holds_surfaces.push_back(m.node.Scalar());
      }
    }
    gr.payload = g.positive("payload");
    gr.success_probability = g.probability("success_probability", 1.0);
    if (g.has("overheat")) {
      MapReader o(g.at("overheat"), "overheat of " + gr.name);
      gr.overheat.enabled = true;
      gr.overheat.heat_per_grip = o.positive("heat_per_grip");
      gr.overheat.cooling_per_second = o.non_negative("cooling_per_second", 0);
      gr.overheat.shutdown_at = o.positive("shutdown_at");
      gr.overheat.cooldown = o.positive("cooldown");
      o.done();
    }
    gr.components = read_components(g, robot, PartKind::gripper, arm);
    g.done();
    return gr;
  }

  Detection read_detection(const Src& s, const std::string& what, const Detection& base) {
    MapReader r(s, what);
    Detection d = base;
    if (r.has("delay")) d.delay = r.non_negative("delay", 0);
    if (r.has("failed_attempts")) {
      const double n = r.number("failed_attempts");
      if (n < 0 || n != std::floor(n))
        r.at("failed_attempts").fail(what + ": 'failed_attempts' must be a whole number >= 0");
      d.failed_attempts = static_cast<int>(n);
    }
    d.confidence = r.probability("confidence", base.confidence);
    r.done();
    return d;
  }

  void read_faults(const std::vector<Src>& list) {
    for (const Src& item : list) {
      MapReader r(item, "fault");
      Fault f;
      const std::string name = r.text("component");
      f.component = world.component_index(name);
      if (f.component == no_index)
        r.at("component").fail("fault: unknown component " + in_quotes(name));
      if (from_string<FaultKind>(r.text("kind", "failed")) != FaultKind::failed)
        r.at("kind").fail("fault: 'kind' must be failed");
      int triggers = 0;
      if (r.has("at_time")) {
        f.trigger = FaultTrigger::at_time;
        f.value = r.non_negative("at_time", 0);
        ++triggers;
      }
      if (r.has("at_use")) {
        f.trigger = FaultTrigger::at_use;
        f.value = r.number("at_use");
        if (f.value < 1 || f.value != std::floor(f.value))
          r.at("at_use").fail("fault: 'at_use' must be a whole number >= 1");
        ++triggers;
      }
      if (r.has("rate")) {
        f.trigger = FaultTrigger::rate;
        f.value = r.positive("rate");
        ++triggers;
      }
      if (r.has("per_use_probability")) {
        f.trigger = FaultTrigger::per_use;
        f.value = r.probability("per_use_probability", 0);
        ++triggers;
      }
      if (triggers != 1)
        r.src().fail("fault on " + name +
                     ": give exactly one of at_time, at_use, rate, per_use_probability");
      f.detection = r.has("detection")
                        ? read_detection(r.at("detection"), "fault detection", world.detection)
                        : world.detection;
      r.done();
      world.faults.push_back(f);
    }
  }

  void read_rules(const Src& s) {
    MapReader r(s, "rules");
    Rules& x = world.rules;
    x.servo_too_wide_tip_probability =
        r.probability("servo_too_wide_tip_probability", x.servo_too_wide_tip_probability);
    x.payload_slip_probability =
        r.probability("payload_slip_probability", x.payload_slip_probability);
    x.vacuum_narrow_factor = r.probability("vacuum_narrow_factor", x.vacuum_narrow_factor);
    x.vacuum_cylinder_factor = r.probability("vacuum_cylinder_factor", x.vacuum_cylinder_factor);
    x.vacuum_porous_factor = r.probability("vacuum_porous_factor", x.vacuum_porous_factor);
    x.place_success_probability =
        r.probability("place_success_probability", x.place_success_probability);
    x.push_tip_probability = r.probability("push_tip_probability", x.push_tip_probability);
    r.done();
  }

  void read_durations(const Src& s) {
    MapReader r(s, "durations");
    Durations& d = world.durations;
    d.pick = r.non_negative("pick", d.pick);
    d.place = r.non_negative("place", d.place);
    d.push = r.non_negative("push", d.push);
    d.align = r.non_negative("align", d.align);
    d.idle = r.non_negative("idle", d.idle);
    d.arm_stall = r.non_negative("arm_stall", d.arm_stall);
    d.base_settle = r.non_negative("base_settle", d.base_settle);
    r.done();
  }

  void read_perception(const Src& s) {
    MapReader r(s, "perception");
    const double noise = r.probability("noise", 0);
    for (double& f : world.perception.flip) f = noise;
    if (r.has("predicates")) {
      MapReader p(r.at("predicates"), "perception predicates");
      for (int i = 0; i < skills::predicate_count; ++i) {
        const std::string key(skills::to_string(static_cast<skills::Predicate>(i)));
        world.perception.flip[i] = p.probability(key, noise);
      }
      p.done();
    }
    r.done();
  }
};

const std::set<std::string> top_level_keys = {
    "airet_world", "name",   "seed",      "extends", "locations", "places",    "travel",
    "products",    "robots", "detection", "faults",  "rules",     "durations", "perception"};

// The sections whose items an extending file can add, replace or remove one by one, and the key
// that names an item (a fault is named by its component).
const std::map<std::string, std::string> named_lists = {{"locations", "name"},
                                                        {"places", "name"},
                                                        {"products", "name"},
                                                        {"robots", "name"},
                                                        {"faults", "component"}};

std::string item_name(const Src& item, const std::string& name_key) {
  if (!item.node.IsMap()) return {};
  const YAML::Node& map = item.node;
  const YAML::Node name = map[name_key];
  return name && name.IsScalar() ? name.Scalar() : std::string();
}

// A named list given in a file: a list replaces the base's list whole; a mapping
// {merge: [...], remove: [names]} adds or replaces single items by name and removes others.
void merge_list(const std::string& section, const Src& given, std::vector<Src>& items_so_far) {
  const std::string& name_key = named_lists.at(section);
  if (given.node.IsSequence()) {
    items_so_far = items(given);
    return;
  }
  if (!given.node.IsMap())
    given.fail("'" + section + "' must be a list, or a mapping with 'merge' and 'remove'");
  MapReader r(given, "'" + section + "'");
  auto find = [&](const std::string& name) {
    return std::find_if(items_so_far.begin(), items_so_far.end(),
                        [&](const Src& s) { return item_name(s, name_key) == name; });
  };
  if (r.has("remove"))
    for (const Src& n : items(r.sequence("remove"))) {
      if (!n.node.IsScalar()) n.fail("'" + section + "': 'remove' must list " + name_key + "s");
      const auto at = find(n.node.Scalar());
      if (at == items_so_far.end())
        n.fail("'" + section + "': cannot remove " + in_quotes(n.node.Scalar()) +
               ": the extended world has none by that " + name_key);
      items_so_far.erase(at);
    }
  if (r.has("merge"))
    for (const Src& item : items(r.sequence("merge"))) {
      const std::string name = item_name(item, name_key);
      const auto at = name.empty() ? items_so_far.end() : find(name);
      if (at == items_so_far.end())
        items_so_far.push_back(item);
      else
        *at = item;
    }
  r.done();
}

std::string read_world_text(const std::string& file, const Src* referrer) {
  const airet::BoundedRead read = airet::read_bounded(file, kMaxWorldBytes);
  if (!read.opened) {
    if (referrer != nullptr) referrer->fail("cannot read the extended world file " + file);
    throw WorldError(file, 0, "cannot read the world file");
  }
  if (read.too_big)
    throw WorldError(file, 0,
                     "the file is larger than a world file may be (" +
                         airet::byte_count(kMaxWorldBytes) + "); refused before reading it");
  return read.text;
}

// Collects the top-level sections of a file and, through `extends`, of the files it builds on.
// `chain` holds the files being read, outermost first, to name an `extends` cycle.
void collect(const std::string& text, const std::string& file, std::vector<std::string>& chain,
             Sections& sections) {
  if (text.size() > kMaxWorldBytes)
    throw WorldError(
        file, 0,
        "the text is larger than a world file may be (" + airet::byte_count(kMaxWorldBytes) + ")");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw WorldError(file, e.mark.is_null() ? 0 : e.mark.line + 1, "YAML syntax: " + e.msg);
  }
  if (!root.IsMap()) throw WorldError(file, line_of(root), "a world file must be a YAML mapping");
  MapReader top(Src{root, file}, "world file");
  const Src version = top.at("airet_world");
  if (!version.node.IsScalar() || version.node.Scalar() != "1")
    version.fail("unsupported 'airet_world' version (this reader knows 1)");
  std::vector<std::pair<std::string, Src>> mine;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const auto key = key_text({it->first, file}, "the world file");
    if (!top_level_keys.count(key)) {
      std::string allowed;
      for (const auto& k : top_level_keys) allowed += (allowed.empty() ? "" : ", ") + k;
      Src{it->first, file}.fail("unknown key " + in_quotes(key) +
                                " in world file (known: " + allowed + ")");
    }
    mine.emplace_back(key, Src{it->second, file});
  }
  for (const auto& [key, e] : mine) {
    if (key != "extends") continue;
    if (!e.node.IsScalar() || e.node.Scalar().empty()) e.fail("'extends' must be a file name");
    if (e.node.Scalar().size() > 4096) e.fail("'extends' names an over-long path");
    const auto base = (std::filesystem::path(file).parent_path() / e.node.Scalar()).string();
    std::error_code ec;
    const auto canonical = std::filesystem::weakly_canonical(base, ec).string();
    chain.push_back(std::filesystem::weakly_canonical(file, ec).string());
    if (const auto at = std::find(chain.begin(), chain.end(), canonical); at != chain.end()) {
      std::string cycle;
      for (auto f = at; f != chain.end(); ++f)
        cycle += std::filesystem::path(*f).filename().string() + " → ";
      e.fail("'extends' cycle: " + cycle + std::filesystem::path(canonical).filename().string());
    }
    if (static_cast<int>(chain.size()) > kMaxExtendsDepth)
      e.fail("'extends' nests more than " + std::to_string(kMaxExtendsDepth) + " files deep");
    collect(read_world_text(base, &e), base, chain, sections);
    chain.pop_back();
  }
  for (const auto& [key, src] : mine) {
    if (named_lists.count(key))
      merge_list(key, src, sections.lists[key]);
    else
      sections.single.insert_or_assign(key, src);
  }
}

}  // namespace

Index World::location_index(std::string_view wanted) const {
  return find_by_name(locations, wanted);
}
Index World::place_index(std::string_view wanted) const {
  return find_by_name(places, wanted);
}
Index World::slot_index(std::string_view wanted) const {
  return find_by_name(slots, wanted);
}
Index World::product_index(std::string_view wanted) const {
  return find_by_name(products, wanted);
}
Index World::robot_index(std::string_view wanted) const {
  return find_by_name(robots, wanted);
}
Index World::component_index(std::string_view wanted) const {
  return find_by_name(components, wanted);
}

double World::travel_time(Index from, Index to, double speed) const {
  if (from == to) return 0;
  for (const TravelTime& t : travel)
    if ((t.from == from && t.to == to) || (t.from == to && t.to == from)) return t.time;
  const double dx = locations[from].x - locations[to].x;
  const double dy = locations[from].y - locations[to].y;
  return std::sqrt(dx * dx + dy * dy) / speed;
}

World parse_world(const std::string& text, const std::string& source_name) {
  Sections sections;
  std::vector<std::string> chain;
  try {
    collect(text, source_name, chain, sections);
  } catch (const YAML::Exception& e) {  // a safety net: the readers above check before converting
    throw WorldError(source_name, e.mark.is_null() ? 0 : e.mark.line + 1, "YAML: " + e.msg);
  }
  const auto seed = sections.single.find("seed");
  const auto name = sections.single.find("name");
  Loader loader(sections);
  loader.top_file = source_name;
  loader.load();
  if (seed != sections.single.end()) {
    const YAML::Node& n = seed->second.node;
    unsigned long long value = 0;
    std::istringstream in(n.IsScalar() ? n.Scalar() : std::string("x"));
    in >> value;
    if (!in || !(in >> std::ws).eof()) seed->second.fail("'seed' must be a whole number >= 0");
    loader.world.seed = value;
  }
  if (name != sections.single.end() && !name->second.node.IsScalar())
    name->second.fail("'name' must be a single value");
  loader.world.source = source_name;
  return std::move(loader.world);
}

World load_world(const std::filesystem::path& path) {
  return parse_world(read_world_text(path.string(), nullptr), path.string());
}

}  // namespace airet::sim
