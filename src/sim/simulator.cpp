#include "airet/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_map>

namespace airet::sim {

using skills::Predicate;
using skills::SkillId;
using skills::SkillState;
using skills::SkillStatus;
namespace cause = skills::cause;

struct Simulator::State {
  State(World world, std::string_view robot, std::optional<std::uint64_t> seed);
  void reset(std::optional<std::uint64_t> seed);
  void advance(double seconds);
  void advance_to(double time);
  skills::SkillStatus run(skills::SkillId id);
  skills::SkillId start(const skills::SkillRequest& request);
  skills::SkillStatus status(skills::SkillId id) const;
  bool cancel(skills::SkillId id);
  std::string describe(skills::SkillId id) const;
  PreparedSkill prepare(const skills::SkillRequest& request) const;
  skills::SkillId start(const PreparedSkill& skill);
  skills::Observation observe(const skills::PerceptionQuery& query);
  skills::Observation observe(const PreparedQuery& query);
  bool truth(const PreparedQuery& query) const;
  PreparedQuery resolve(const skills::PerceptionQuery& query) const;
  std::vector<skills::FaultSignal> poll_fault_signals();
  Pose pose_of(std::string_view product) const;
  Health health_of(std::string_view component) const;
  std::string robot_location() const;
  std::string held_by(std::string_view arm) const;
  std::string slot_of(std::string_view product) const;
  bool gripper_shut_down(std::string_view arm) const;
  int uses_of(std::string_view component) const;
  const Robot& robot() const { return world_.robots[robot_]; }
  void fail_component(std::string_view component);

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

Simulator::State::State(World world, std::string_view robot, std::optional<std::uint64_t> seed)
    : world_(std::move(world)), robot_(world_.robot_index(robot)) {
  if (robot_ == no_index)
    throw std::invalid_argument("the world " + world_.source + " has no robot '" +
                                std::string(robot) + "'");
  const Robot& r = world_.robots[robot_];
  auto add = [&](const std::string& name, Entity::Type type, Index index) {
    names_.emplace(name, Entity{type, index});
  };
  for (Index i = 0; i < world_.locations.size(); ++i)
    add(world_.locations[i].name, Entity::location, i);
  for (Index i = 0; i < world_.places.size(); ++i)
    names_.insert_or_assign(world_.places[i].name, Entity{Entity::place, i});
  for (Index i = 0; i < world_.slots.size(); ++i) add(world_.slots[i].name, Entity::slot, i);
  for (Index i = 0; i < world_.products.size(); ++i)
    add(world_.products[i].name, Entity::product, i);
  for (Index i = 0; i < world_.components.size(); ++i)
    add(world_.components[i].name, Entity::component, i);
  for (Index a = 0; a < r.arms.size(); ++a) {
    add(r.arms[a].name, Entity::arm, a);
    add(r.arms[a].side, Entity::arm, a);
    add(r.arms[a].gripper.name, Entity::gripper, a);
  }
  for (const Product& p : world_.products) initial_products_.push_back({p.pose, p.slot});
  for (const Component& c : world_.components) initial_health_.push_back(c.health);
  records_.resize(record_capacity);
  errors_.resize(record_capacity);
  reset(seed);
}

void Simulator::State::reset(std::optional<std::uint64_t> seed) {
  const std::uint64_t s = seed.value_or(world_.seed);
  // Separate streams: asking perception more or less often does not change skill outcomes.
  // splitmix64 spreads one seed into three unrelated ones (cheaper than std::seed_seq).
  std::uint64_t mix = s;
  auto next_seed = [&mix] {
    std::uint64_t z = (mix += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  outcome_rng_.seed(next_seed());
  perception_rng_.seed(next_seed());
  fault_rng_.seed(next_seed());

  const Robot& r = world_.robots[robot_];
  now_ = 0;
  at_ = last_location_ = r.start;
  base_busy_ = false;
  arms_.assign(r.arms.size(), ArmState{});
  comp_.assign(world_.components.size(), ComponentState{});
  for (Index i = 0; i < world_.products.size(); ++i) {
    world_.products[i].pose = initial_products_[i].first;
    world_.products[i].slot = initial_products_[i].second;
  }
  slot_occupant_.assign(world_.slots.size(), no_index);
  for (Index p = 0; p < world_.products.size(); ++p)
    if (world_.products[p].slot != no_index) slot_occupant_[world_.products[p].slot] = p;
  for (std::size_t slot : active_) records_[slot].state = SkillState::cancelled;
  active_.clear();
  signals_.clear();

  for (Index fi = 0; fi < world_.faults.size(); ++fi) {
    const Fault& f = world_.faults[fi];
    if (world_.components[f.component].robot != robot_) continue;
    ComponentState& c = comp_[f.component];
    c.fault = fi;
    if (f.trigger == FaultTrigger::at_time) {
      c.failed_at = f.value;
    } else if (f.trigger == FaultTrigger::rate) {
      std::exponential_distribution<double> lifetime(f.value);
      c.failed_at = lifetime(fault_rng_);
    }
  }
  for (Index c = 0; c < world_.components.size(); ++c) {
    world_.components[c].health = Health::healthy;
    if (initial_health_[c] == Health::failed && world_.components[c].robot == robot_)
      fail_component(c, 0);  // declared failed in the world file: broken from the start
    else
      world_.components[c].health = initial_health_[c];
  }
  refresh_component_event();
  // Faults due at time zero are in place before any skill starts.
  process_events_at(0);
}

void Simulator::State::refresh_component_event() {
  component_event_ = never;
  for (Index c = 0; c < comp_.size(); ++c) {
    const ComponentState& st = comp_[c];
    if (st.failed_at < component_event_ && world_.components[c].health == Health::healthy)
      component_event_ = st.failed_at;
    if (st.report_at < component_event_ && !st.reported) component_event_ = st.report_at;
  }
}

Simulator Simulator::from_file(const std::filesystem::path& world_file, std::string_view robot,
                               std::optional<std::uint64_t> seed) {
  return Simulator(load_world(world_file), robot, seed);
}

// ---------------------------------------------------------------------------------------------
// Names

const Simulator::State::Entity* Simulator::State::find(std::string_view name) const {
  auto it = names_.find(name);
  return it == names_.end() ? nullptr : &it->second;
}

Index Simulator::State::arm_of(std::string_view name) const {
  const Entity* e = find(name);
  return e && (e->type == Entity::arm || e->type == Entity::gripper) ? e->index : no_index;
}

PreparedSkill Simulator::State::prepare(const skills::SkillRequest& request) const {
  PreparedSkill p;
  const auto kind = skill_kind_from_name(request.skill);
  if (!kind) {
    p.error = "unknown skill '" + request.skill +
              "' (known: move_base, move_to_reach, pick, place, push, idle)";
    return p;
  }
  p.kind = *kind;
  std::string_view gripper;
  for (const auto& [key, value] : request.parameters) {
    const Entity* e = find(value);
    auto want = [&](std::initializer_list<Entity::Type> types) -> const Entity* {
      if (e)
        for (auto t : types)
          if (e->type == t) return e;
      p.error = std::string(to_string(p.kind)) + ": '" + key +
                "' names an unknown or unsuitable '" + value + "'";
      return nullptr;
    };
    if (key == "robot") {
      if (value != robot().name)
        p.error = "this simulator drives " + robot().name + ", not " + value;
    } else if (key == "arm" && p.kind != SkillKind::move_base && p.kind != SkillKind::idle &&
               p.kind != SkillKind::move_to_reach) {
      if (const Entity* x = want({Entity::arm, Entity::gripper})) p.arm = x->index;
    } else if (key == "gripper" && p.kind == SkillKind::pick) {
      if (want({Entity::gripper})) gripper = value;
    } else if (key == "object" &&
               (p.kind == SkillKind::pick || p.kind == SkillKind::move_to_reach)) {
      if (const Entity* x = want({Entity::product})) p.product = x->index;
    } else if ((key == "location" || key == "target") && p.kind == SkillKind::move_base) {
      if (const Entity* x = want({Entity::location, Entity::place}))
        p.location = x->type == Entity::place ? world_.places[x->index].location : x->index;
    } else if (key == "target" && (p.kind == SkillKind::place || p.kind == SkillKind::push)) {
      if (const Entity* x = want({Entity::place, Entity::slot, Entity::product})) {
        if (x->type == Entity::place) p.place = x->index;
        if (x->type == Entity::slot) p.slot = x->index;
        if (x->type == Entity::product) p.slot = world_.products[x->index].slot;
        if (x->type == Entity::product && p.slot == no_index)
          p.error = std::string(to_string(p.kind)) + ": " + value + " is not in a slot";
      }
    } else if (key == "duration" && p.kind == SkillKind::idle) {
      try {
        std::size_t used = 0;
        p.duration = std::stod(value, &used);
        if (used != value.size() || !(p.duration >= 0)) throw std::invalid_argument(value);
      } catch (const std::exception&) {
        p.error = "idle: 'duration' must be a number of seconds >= 0, not '" + value + "'";
      }
    } else {
      p.error = std::string(to_string(p.kind)) + ": unknown parameter '" + key + "'";
    }
    if (!p.error.empty()) return p;
  }
  auto need = [&](bool ok, const char* what) {
    if (!ok && p.error.empty()) p.error = std::string(to_string(p.kind)) + ": missing " + what;
  };
  switch (p.kind) {
    case SkillKind::move_base:
      need(p.location != no_index, "'location'");
      break;
    case SkillKind::move_to_reach:
      need(p.product != no_index, "'object'");
      break;
    case SkillKind::pick:
      need(p.arm != no_index, "'arm'");
      need(p.product != no_index, "'object'");
      if (p.error.empty() && !gripper.empty() && robot().arms[p.arm].gripper.name != gripper)
        p.error =
            "pick: gripper " + std::string(gripper) + " is not on arm " + robot().arms[p.arm].name;
      break;
    case SkillKind::place:
    case SkillKind::push:
      need(p.arm != no_index, "'arm'");
      need(p.place != no_index || p.slot != no_index, "'target'");
      break;
    case SkillKind::idle:
      break;
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// Skill records

Simulator::State::Record& Simulator::State::new_record() {
  const SkillId id = next_id_++;
  Record& r = records_[id % record_capacity];
  if (r.state == SkillState::running) {
    // The ring is full of running skills: a caller leaked thousands of idles. Refuse loudly.
    throw std::length_error("airet::sim: more than 1024 skills running at once");
  }
  r = Record{};
  r.id = id;
  r.start = r.end = now_;
  return r;
}

const Simulator::State::Record* Simulator::State::record(SkillId id) const {
  const Record& r = records_[id % record_capacity];
  return r.id == id && id != 0 ? &r : nullptr;
}

SkillId Simulator::State::fail_now(Record& r, std::string_view why) {
  r.state = SkillState::failed;
  r.cause = why;
  r.end = now_;
  return r.id;
}

SkillId Simulator::State::start(const skills::SkillRequest& request) {
  return start(prepare(request));
}

const Detection& Simulator::State::detection_of(Index component) const {
  const Index f = comp_[component].fault;
  return f == no_index ? world_.detection : world_.faults[f].detection;
}

bool Simulator::State::parts_work(const std::vector<Index>& components) const {
  for (Index c : components)
    if (world_.components[c].health == Health::failed) return false;
  return true;
}

void Simulator::State::use(Index component) {
  ComponentState& c = comp_[component];
  ++c.uses;
  if (c.fault == no_index || world_.components[component].health == Health::failed) return;
  const Fault& f = world_.faults[c.fault];
  if ((f.trigger == FaultTrigger::at_use && c.uses == static_cast<int>(f.value)) ||
      (f.trigger == FaultTrigger::per_use && uniform(fault_rng_) < f.value))
    fail_component(component, now_);
}

void Simulator::State::use_components(const std::vector<Index>& components) {
  for (Index c : components) use(c);
}

SkillId Simulator::State::start(const PreparedSkill& p) {
  Record& r = new_record();
  r.kind = p.kind;
  r.arm = p.arm;
  r.product = p.product;
  if (!p.error.empty()) {
    errors_[r.id % record_capacity] = p.error;
    return fail_now(r, cause::invalid_request);
  }
  const Robot& robot = world_.robots[robot_];
  const Durations& d = world_.durations;
  const bool arm_skill =
      p.kind == SkillKind::pick || p.kind == SkillKind::place || p.kind == SkillKind::push;
  const bool base_skill = p.kind == SkillKind::move_base || p.kind == SkillKind::move_to_reach;
  if (base_skill) {
    bool any_arm_busy = false;
    for (const ArmState& a : arms_) any_arm_busy |= a.busy;
    if (base_busy_ || any_arm_busy) return fail_now(r, cause::busy);
  } else if (arm_skill) {
    if (base_busy_ || arms_[p.arm].busy) return fail_now(r, cause::busy);
  }

  double duration = 0;
  switch (p.kind) {
    case SkillKind::idle:
      duration = p.duration >= 0 ? p.duration : d.idle;
      break;
    case SkillKind::move_base:
    case SkillKind::move_to_reach: {
      Index target = p.location;
      if (p.kind == SkillKind::move_to_reach) {
        const Product& prod = world_.products[p.product];
        if (prod.slot == no_index) {  // held: already within reach of itself
          if (prod.pose == Pose::held) {
            r.state = SkillState::succeeded;
            return r.id;
          }
          return fail_now(r, cause::not_reachable);
        }
        target = world_.places[world_.slots[prod.slot].place].location;
      }
      r.location = target;
      use_components(robot.base.components);
      if (!parts_work(robot.base.components)) {
        r.stalled = true;
        duration = d.arm_stall;
      } else {
        duration =
            world_.travel_time(at_ == no_index ? last_location_ : at_, target, robot.base.speed) +
            d.base_settle + (p.kind == SkillKind::move_to_reach ? d.align : 0);
        if (at_ != no_index) last_location_ = at_;
        at_ = no_index;  // on the way
      }
      base_busy_ = true;
      break;
    }
    case SkillKind::pick:
    case SkillKind::place:
    case SkillKind::push: {
      r.slot = p.slot;
      if (p.kind == SkillKind::place && p.slot == no_index) {
        // A place as target: the first free slot there that the held object fits.
        const Index held = arms_[p.arm].holding;
        for (Index s : world_.places[p.place].slots)
          if (slot_occupant_[s] == no_index && (held == no_index || fits(held, s))) {
            r.slot = s;
            break;
          }
        if (r.slot == no_index) r.slot = world_.places[p.place].slots.front();
      }
      if (p.kind == SkillKind::push && p.slot == no_index) {
        r.slot = world_.places[p.place].slots.front();
        for (Index s : world_.places[p.place].slots)
          if (slot_occupant_[s] != no_index) {
            r.slot = s;
            break;
          }
      }
      const Arm& arm = robot.arms[p.arm];
      use_components(arm.components);
      if (p.kind != SkillKind::push) use_components(arm.gripper.components);
      if (!parts_work(arm.components)) {
        r.stalled = true;
        duration = d.arm_stall;
      } else {
        duration = p.kind == SkillKind::pick    ? d.pick
                   : p.kind == SkillKind::place ? d.place
                                                : d.push;
      }
      arms_[p.arm].busy = true;
      break;
    }
  }
  r.state = SkillState::running;
  r.end = now_ + duration;
  active_.push_back(r.id % record_capacity);
  return r.id;
}

SkillStatus Simulator::State::status(SkillId id) const {
  const Record* r = record(id);
  if (!r) throw std::out_of_range("airet::sim: unknown skill id " + std::to_string(id));
  return SkillStatus{r->state, r->cause, r->start, r->end};
}

void Simulator::State::release(const Record& r) {
  if (r.kind == SkillKind::move_base || r.kind == SkillKind::move_to_reach) base_busy_ = false;
  if (r.arm != no_index &&
      (r.kind == SkillKind::pick || r.kind == SkillKind::place || r.kind == SkillKind::push))
    arms_[r.arm].busy = false;
  const std::size_t slot = r.id % record_capacity;
  active_.erase(std::find(active_.begin(), active_.end(), slot));
}

bool Simulator::State::cancel(SkillId id) {
  const Record* found = record(id);
  if (!found || found->state != SkillState::running) return false;
  Record& r = records_[id % record_capacity];
  r.state = SkillState::cancelled;
  r.cause = cause::cancelled;
  r.end = now_;
  // A base stopped on the way stays in between (at_ remains no_index); nothing else changes.
  release(r);
  return true;
}

SkillStatus Simulator::State::run(SkillId id) {
  const Record* r = record(id);
  if (!r) throw std::out_of_range("airet::sim: unknown skill id " + std::to_string(id));
  if (r->state == SkillState::running) advance_to(r->end);
  return status(id);
}

std::string Simulator::State::describe(SkillId id) const {
  const Record* r = record(id);
  if (!r) return "unknown skill";
  std::string s(to_string(r->kind));
  if (r->product != no_index) s += " of " + world_.products[r->product].name;
  if (r->arm != no_index) s += " with " + robot().arms[r->arm].name;
  if (r->slot != no_index) s += " at " + world_.slots[r->slot].name;
  if (r->location != no_index) s += " to " + world_.locations[r->location].name;
  s += ": " + std::string(skills::to_string(r->state));
  if (!r->cause.empty()) s += " (" + std::string(r->cause) + ")";
  if (r->cause == cause::invalid_request) s += ": " + errors_[id % record_capacity];
  return s;
}

// ---------------------------------------------------------------------------------------------
// Time and events

double Simulator::State::next_event_time() const {
  double t = never;
  for (std::size_t slot : active_) t = std::min(t, records_[slot].end);
  t = std::min(t, component_event_);
  for (const ArmState& a : arms_)
    if (a.shutdown_until >= 0 && a.shutdown_until < t) t = a.shutdown_until;
  return t;
}

void Simulator::State::process_events_at(double time) {
  // Faults first: a skill ending at the same instant sees the broken part.
  if (component_event_ <= time) {
    for (Index c = 0; c < comp_.size(); ++c)
      if (world_.components[c].health == Health::healthy && comp_[c].failed_at <= time)
        fail_component(c, comp_[c].failed_at);
  }
  for (std::size_t i = 0; i < active_.size();) {
    Record& r = records_[active_[i]];
    if (r.end <= time) {
      complete(r);  // erases active_[i]
    } else {
      ++i;
    }
  }
  if (component_event_ <= time) {
    for (Index c = 0; c < comp_.size(); ++c) {
      ComponentState& st = comp_[c];
      if (!st.reported && st.report_at <= time) {
        st.reported = true;
        signals_.push_back({world_.components[c].name, FaultKind::failed,
                            detection_of(c).confidence, st.report_at});
      }
    }
    refresh_component_event();
  }
  const Robot& robot = world_.robots[robot_];
  for (Index a = 0; a < arms_.size(); ++a) {
    ArmState& arm = arms_[a];
    if (arm.shutdown_until >= 0 && arm.shutdown_until <= time) {
      signals_.push_back(
          {robot.arms[a].gripper.name, FaultKind::recovered, 1.0, arm.shutdown_until});
      arm.heat = 0;
      arm.heat_time = arm.shutdown_until;
      arm.shutdown_until = -1;
    }
  }
}

void Simulator::State::advance_to(double time) {
  if (!(time >= now_)) return;  // time never runs backwards
  for (;;) {
    const double t = next_event_time();
    if (t > time) break;
    now_ = std::max(now_, t);
    process_events_at(now_);
  }
  now_ = time;
}

void Simulator::State::advance(double seconds) {
  if (seconds > 0) advance_to(now_ + seconds);
}

void Simulator::State::fail_component(Index component, double time) {
  Component& c = world_.components[component];
  ComponentState& s = comp_[component];
  c.health = Health::failed;
  s.failed_at = time;
  const Detection& d = detection_of(component);
  if (d.delay != never) s.report_at = std::min(s.report_at, time + d.delay);
  refresh_component_event();
}

void Simulator::State::fail_component(std::string_view component) {
  const Entity* e = find(component);
  if (!e || e->type != Entity::component)
    throw std::invalid_argument("unknown component '" + std::string(component) + "'");
  if (world_.components[e->index].health == Health::healthy) fail_component(e->index, now_);
}

void Simulator::State::count_failed_attempt(const Record& r) {
  const Robot& robot = world_.robots[robot_];
  auto count = [&](const std::vector<Index>& components) {
    for (Index c : components) {
      if (world_.components[c].health != Health::failed) continue;
      ComponentState& s = comp_[c];
      ++s.failed_attempts;
      const Detection& d = detection_of(c);
      if (d.failed_attempts > 0 && s.failed_attempts >= d.failed_attempts) {
        s.report_at = std::min(s.report_at, now_);
        component_event_ = std::min(component_event_, s.report_at);
      }
    }
  };
  if (r.kind == SkillKind::move_base || r.kind == SkillKind::move_to_reach) {
    count(robot.base.components);
  } else if (r.arm != no_index) {
    count(robot.arms[r.arm].components);
    if (r.kind != SkillKind::push) count(robot.arms[r.arm].gripper.components);
  }
}

void Simulator::State::finish(Record& r) {
  r.end = now_;
  release(r);
  if (r.state == SkillState::failed) count_failed_attempt(r);
}

void Simulator::State::complete(Record& r) {
  r.state = SkillState::succeeded;
  r.cause = cause::none;
  const Robot& robot = world_.robots[robot_];
  switch (r.kind) {
    case SkillKind::idle:
      break;
    case SkillKind::move_base:
    case SkillKind::move_to_reach:
      if (r.stalled || !parts_work(robot.base.components)) {
        r.state = SkillState::failed;
        r.cause = cause::base_does_not_move;
      } else {
        at_ = last_location_ = r.location;
      }
      break;
    case SkillKind::pick:
      complete_pick(r);
      break;
    case SkillKind::place:
      complete_place(r);
      break;
    case SkillKind::push:
      complete_push(r);
      break;
  }
  finish(r);
}

bool Simulator::State::within_reach(Index product, Index slot) const {
  const Slot& s = world_.slots[slot];
  if (at_ != world_.places[s.place].location) return false;
  const Torso& torso = robot().torso;
  const double centre = s.elevation + world_.products[product].height / 2;
  return centre >= torso.reach_min && centre <= torso.reach_max;
}

bool Simulator::State::fits(Index product, Index slot) const {
  const Product& p = world_.products[product];
  const Slot& s = world_.slots[slot];
  return p.width <= s.width && p.height <= s.height && p.depth <= s.depth;
}

void Simulator::State::drop(Index product, Index slot, std::string_view& why) {
  Product& p = world_.products[product];
  p.slot = slot;
  if (slot != no_index) slot_occupant_[slot] = product;
  p.pose = p.fragile ? Pose::broken : Pose::tipped;
  why = p.fragile ? cause::object_broken : cause::object_dropped;
}

void Simulator::State::complete_pick(Record& r) {
  const Robot& robot = world_.robots[robot_];
  const Arm& arm = robot.arms[r.arm];
  const Gripper& g = arm.gripper;
  ArmState& state = arms_[r.arm];
  Product& p = world_.products[r.product];
  const Rules& rules = world_.rules;
  auto fail = [&](std::string_view why) {
    r.state = SkillState::failed;
    r.cause = why;
  };
  if (r.stalled || !parts_work(arm.components)) return fail(cause::arm_does_not_move);
  if (state.holding != no_index) return fail(cause::hand_not_free);
  if (p.pose == Pose::held) return fail(cause::object_not_graspable);
  if (p.slot == no_index || !within_reach(r.product, p.slot)) return fail(cause::not_reachable);
  if (p.pose != Pose::upright) return fail(cause::object_not_graspable);
  if (state.shutdown_until >= 0) return fail(cause::gripper_overheated);
  if (!parts_work(g.components)) return fail(cause::gripper_failed);

  // The grasp attempt heats the gripper; past the threshold it shuts down mid-grasp.
  if (g.overheat.enabled) {
    state.heat =
        std::max(0.0, state.heat - g.overheat.cooling_per_second * (now_ - state.heat_time));
    state.heat_time = now_;
    state.heat += g.overheat.heat_per_grip;
    if (state.heat >= g.overheat.shutdown_at) {
      state.shutdown_until = now_ + g.overheat.cooldown;
      signals_.push_back({g.name, FaultKind::overheated, 1.0, now_});
      return fail(cause::gripper_overheated);
    }
  }

  double success = g.success_probability;
  if (g.type == GripperType::servo_electric) {
    // Fingers closing on an object wider than their opening push it over instead.
    if (gripped_face(p, g.type) > g.max_opening) {
      if (chance(rules.servo_too_wide_tip_probability)) {
        p.pose = Pose::tipped;
        return fail(cause::object_tipped);
      }
      return fail(cause::grip_failed);
    }
  } else {
    const double contact = gripped_face(p, g.type);
    if (contact < g.min_contact_width) success *= rules.vacuum_narrow_factor;
    if (p.shape == Shape::cylinder) success *= rules.vacuum_cylinder_factor;
    if (std::find(g.holds_surfaces.begin(), g.holds_surfaces.end(), p.material) ==
        g.holds_surfaces.end())
      success *= rules.vacuum_porous_factor;
  }
  if (!chance(success)) return fail(cause::grip_failed);
  const Index from = p.slot;
  slot_occupant_[from] = no_index;
  if (p.mass > std::min(g.payload, arm.payload) && chance(rules.payload_slip_probability)) {
    std::string_view why;
    drop(r.product, from, why);  // slips out while lifting and falls back onto the shelf
    return fail(why);
  }
  p.slot = no_index;
  p.pose = Pose::held;
  state.holding = r.product;
}

void Simulator::State::complete_place(Record& r) {
  const Arm& arm = world_.robots[robot_].arms[r.arm];
  ArmState& state = arms_[r.arm];
  auto fail = [&](std::string_view why) {
    r.state = SkillState::failed;
    r.cause = why;
  };
  if (r.stalled || !parts_work(arm.components)) return fail(cause::arm_does_not_move);
  const Index held = state.holding;
  r.product = held;
  if (held == no_index) return fail(cause::not_holding);
  if (!within_reach(held, r.slot)) return fail(cause::not_reachable);
  if (slot_occupant_[r.slot] != no_index) return fail(cause::target_occupied);
  if (!fits(held, r.slot)) return fail(cause::does_not_fit);
  state.holding = no_index;
  if (!chance(world_.rules.place_success_probability)) {
    std::string_view why;
    drop(held, r.slot, why);
    return fail(why);
  }
  Product& p = world_.products[held];
  p.slot = r.slot;
  p.pose = Pose::upright;
  slot_occupant_[r.slot] = held;
}

void Simulator::State::complete_push(Record& r) {
  const Arm& arm = world_.robots[robot_].arms[r.arm];
  auto fail = [&](std::string_view why) {
    r.state = SkillState::failed;
    r.cause = why;
  };
  if (r.stalled || !parts_work(arm.components)) return fail(cause::arm_does_not_move);
  const Index occupant = slot_occupant_[r.slot];
  if (at_ != world_.places[world_.slots[r.slot].place].location) return fail(cause::not_reachable);
  if (occupant == no_index) return;  // the spot is already empty
  // Pushed aside into the next free slot of the same place that it fits.
  for (Index s : world_.places[world_.slots[r.slot].place].slots) {
    if (s == r.slot || slot_occupant_[s] != no_index || !fits(occupant, s)) continue;
    slot_occupant_[r.slot] = no_index;
    slot_occupant_[s] = occupant;
    Product& p = world_.products[occupant];
    p.slot = s;
    if (p.pose == Pose::upright && chance(world_.rules.push_tip_probability)) p.pose = Pose::tipped;
    return;
  }
  fail(cause::no_room_to_push);
}

// ---------------------------------------------------------------------------------------------
// Perception

PreparedQuery Simulator::State::resolve(const skills::PerceptionQuery& q) const {
  PreparedQuery p;
  p.predicate = q.predicate;
  auto lookup = [&](std::string_view name, std::initializer_list<Entity::Type> types,
                    const char* role) -> const Entity* {
    const Entity* e = find(name);
    if (e)
      for (auto t : types)
        if (e->type == t) return e;
    throw std::invalid_argument(std::string(skills::to_string(q.predicate)) + ": unknown " + role +
                                " '" + std::string(name) + "'");
  };
  switch (q.predicate) {
    case Predicate::is_holding:
    case Predicate::is_reachable:
      if (!q.subject.empty()) p.subject = lookup(q.subject, {Entity::product}, "object")->index;
      if (!q.argument.empty())
        p.argument = lookup(q.argument, {Entity::arm, Entity::gripper}, "arm")->index;
      if (q.predicate == Predicate::is_reachable && p.subject == no_index)
        throw std::invalid_argument("isReachable: an object is required");
      break;
    case Predicate::is_at: {
      const Entity* e = lookup(q.subject, {Entity::location, Entity::place}, "location");
      p.subject = e->type == Entity::place ? world_.places[e->index].location : e->index;
      break;
    }
    case Predicate::is_spot_empty: {
      const Entity* e = lookup(q.subject, {Entity::slot, Entity::place}, "spot");
      p.subject = e->index;
      p.subject_is_place = e->type == Entity::place;
      break;
    }
    case Predicate::is_placed_at: {
      p.subject = lookup(q.subject, {Entity::product}, "object")->index;
      const Entity* e = lookup(q.argument, {Entity::slot, Entity::place}, "place");
      p.argument = e->index;
      p.argument_is_place = e->type == Entity::place;
      break;
    }
    case Predicate::is_upright:
    case Predicate::is_tipped:
      p.subject = lookup(q.subject, {Entity::product}, "object")->index;
      break;
  }
  return p;
}

bool Simulator::State::truth(const PreparedQuery& q) const {
  switch (q.predicate) {
    case Predicate::is_holding:
      for (Index a = 0; a < arms_.size(); ++a) {
        if (q.argument != no_index && a != q.argument) continue;
        if (arms_[a].holding != no_index &&
            (q.subject == no_index || arms_[a].holding == q.subject))
          return true;
      }
      return false;
    case Predicate::is_reachable: {
      const Product& p = world_.products[q.subject];
      if (p.pose == Pose::held)
        return q.argument == no_index || arms_[q.argument].holding == q.subject;
      return p.slot != no_index && within_reach(q.subject, p.slot);
    }
    case Predicate::is_at:
      return at_ == q.subject;
    case Predicate::is_spot_empty:
      if (!q.subject_is_place) return slot_occupant_[q.subject] == no_index;
      for (Index s : world_.places[q.subject].slots)
        if (slot_occupant_[s] == no_index) return true;
      return false;
    case Predicate::is_placed_at: {
      const Product& p = world_.products[q.subject];
      if (p.pose != Pose::upright || p.slot == no_index) return false;
      return q.argument_is_place ? world_.slots[p.slot].place == q.argument : p.slot == q.argument;
    }
    case Predicate::is_upright:
      return world_.products[q.subject].pose == Pose::upright;
    case Predicate::is_tipped:
      return world_.products[q.subject].pose == Pose::tipped;
  }
  return false;
}

skills::Observation Simulator::State::observe(const PreparedQuery& q) {
  const double flip = world_.perception.flip[static_cast<std::size_t>(q.predicate)];
  bool value = truth(q);
  if (flip > 0 && uniform(perception_rng_) < flip) value = !value;
  return {value, 1.0 - flip};
}

skills::Observation Simulator::State::observe(const skills::PerceptionQuery& query) {
  return observe(resolve(query));
}

std::vector<skills::FaultSignal> Simulator::State::poll_fault_signals() {
  std::vector<skills::FaultSignal> out;
  out.swap(signals_);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Truth inspection

Pose Simulator::State::pose_of(std::string_view product) const {
  const Entity* e = find(product);
  if (!e || e->type != Entity::product)
    throw std::invalid_argument("unknown product '" + std::string(product) + "'");
  return world_.products[e->index].pose;
}

Health Simulator::State::health_of(std::string_view component) const {
  const Entity* e = find(component);
  if (!e || e->type != Entity::component)
    throw std::invalid_argument("unknown component '" + std::string(component) + "'");
  return world_.components[e->index].health;
}

int Simulator::State::uses_of(std::string_view component) const {
  const Entity* e = find(component);
  if (!e || e->type != Entity::component)
    throw std::invalid_argument("unknown component '" + std::string(component) + "'");
  return comp_[e->index].uses;
}

std::string Simulator::State::robot_location() const {
  return at_ == no_index ? std::string() : world_.locations[at_].name;
}

std::string Simulator::State::held_by(std::string_view arm) const {
  const Index a = arm_of(arm);
  if (a == no_index) throw std::invalid_argument("unknown arm '" + std::string(arm) + "'");
  return arms_[a].holding == no_index ? std::string() : world_.products[arms_[a].holding].name;
}

std::string Simulator::State::slot_of(std::string_view product) const {
  const Entity* e = find(product);
  if (!e || e->type != Entity::product)
    throw std::invalid_argument("unknown product '" + std::string(product) + "'");
  const Index s = world_.products[e->index].slot;
  return s == no_index ? std::string() : world_.slots[s].name;
}

bool Simulator::State::gripper_shut_down(std::string_view arm) const {
  const Index a = arm_of(arm);
  if (a == no_index) throw std::invalid_argument("unknown arm '" + std::string(arm) + "'");
  return arms_[a].shutdown_until >= 0;
}

// ---------------------------------------------------------------------------------------------
// Simulator: the public face, forwarding to its State

Simulator::Simulator(World world, std::string_view robot, std::optional<std::uint64_t> seed)
    : s_(std::make_unique<State>(std::move(world), robot, seed)) {}
Simulator::Simulator(const Simulator& other) : s_(std::make_unique<State>(*other.s_)) {}
Simulator& Simulator::operator=(const Simulator& other) {
  if (this != &other) s_ = std::make_unique<State>(*other.s_);
  return *this;
}
Simulator::Simulator(Simulator&& other) noexcept = default;
Simulator& Simulator::operator=(Simulator&& other) noexcept = default;
Simulator::~Simulator() = default;

void Simulator::reset(std::optional<std::uint64_t> seed) {
  s_->reset(seed);
}
double Simulator::now() const {
  return s_->now_;
}
void Simulator::advance(double seconds) {
  s_->advance(seconds);
}
void Simulator::advance_to(double time) {
  s_->advance_to(time);
}
SkillStatus Simulator::run(SkillId id) {
  return s_->run(id);
}
SkillId Simulator::start(const skills::SkillRequest& request) {
  return s_->start(request);
}
SkillStatus Simulator::status(SkillId id) const {
  return s_->status(id);
}
bool Simulator::cancel(SkillId id) {
  return s_->cancel(id);
}
std::string Simulator::describe(SkillId id) const {
  return s_->describe(id);
}
PreparedSkill Simulator::prepare(const skills::SkillRequest& request) const {
  return s_->prepare(request);
}
SkillId Simulator::start(const PreparedSkill& skill) {
  return s_->start(skill);
}
skills::Observation Simulator::observe(const skills::PerceptionQuery& query) {
  return s_->observe(query);
}
skills::Observation Simulator::observe(const PreparedQuery& query) {
  return s_->observe(query);
}
bool Simulator::truth(const PreparedQuery& query) const {
  return s_->truth(query);
}
PreparedQuery Simulator::resolve(const skills::PerceptionQuery& query) const {
  return s_->resolve(query);
}
std::vector<skills::FaultSignal> Simulator::poll_fault_signals() {
  return s_->poll_fault_signals();
}
const World& Simulator::world() const {
  return s_->world_;
}
const Robot& Simulator::robot() const {
  return s_->world_.robots[s_->robot_];
}
Pose Simulator::pose_of(std::string_view product) const {
  return s_->pose_of(product);
}
Health Simulator::health_of(std::string_view component) const {
  return s_->health_of(component);
}
std::string Simulator::robot_location() const {
  return s_->robot_location();
}
std::string Simulator::held_by(std::string_view arm) const {
  return s_->held_by(arm);
}
std::string Simulator::slot_of(std::string_view product) const {
  return s_->slot_of(product);
}
bool Simulator::gripper_shut_down(std::string_view arm) const {
  return s_->gripper_shut_down(arm);
}
int Simulator::uses_of(std::string_view component) const {
  return s_->uses_of(component);
}
void Simulator::fail_component(std::string_view component) {
  s_->fail_component(component);
}

}  // namespace airet::sim
