#include "airet/harness/generated_missions.hpp"

#include <algorithm>
#include <array>
#include <random>
#include <set>

#include <fmt/format.h>

#include "airet/agent/retry.hpp"
#include "airet/knowledge/vocabulary.hpp"
#include "airet/sim/world.hpp"

namespace airet::harness {
namespace {

using knowledge::Value;

constexpr std::array robots = {"Tiago1", "Tiago2"};
constexpr std::array products = {"CerealBox1", "TomatoBox1", "Hagelslag1", "TeaBox1", "Milk1"};
constexpr std::array places = {"ShelfA", "ShelfB", "ShelfC", "Table1", "Basket1"};
// Sizes around every limit of the AIR-lab grippers and slots: the 0.04 m vacuum contact, the
// 0.15 m servo opening, the 0.22/0.25 m slot widths, the 0.25/0.35 m slot heights.
constexpr std::array widths = {0.03, 0.04, 0.10, 0.15, 0.16, 0.22, 0.23, 0.25, 0.26};
constexpr std::array depths = {0.03, 0.04, 0.07};
constexpr std::array heights = {0.12, 0.25, 0.26, 0.35, 0.36};
constexpr std::array materials = {"cardboard", "plastic", "paper"};

std::string material_individual(std::string_view material) {
  std::string name(material);
  name[0] = static_cast<char>(name[0] - 'a' + 'A');
  return name;  // cardboard → Cardboard (airet:Cardboard)
}

template <class T, std::size_t N>
T one_of(std::mt19937_64& rng, const std::array<T, N>& values) {
  return values[std::uniform_int_distribution<std::size_t>(0, N - 1)(rng)];
}

bool chance(std::mt19937_64& rng, double p) {
  return std::uniform_real_distribution<double>(0, 1)(rng) < p;
}

sim::Index index_of(const auto& items, std::string_view name) {
  for (sim::Index i = 0; i < items.size(); ++i)
    if (items[i].name == name) return i;
  return sim::no_index;
}

bool place_possible(const sim::World& w, const sim::Product& p, sim::Index target) {
  for (sim::Index s : w.places[target].slots) {
    const sim::Slot& slot = w.slots[s];
    const bool occupied = std::any_of(w.products.begin(), w.products.end(),
                                      [&](const sim::Product& q) { return q.slot == s; });
    if (!occupied && p.width <= slot.width && p.height <= slot.height && p.depth <= slot.depth)
      return true;
  }
  return false;
}

// One generated mission: the world and the knowledge changed in the same way.
struct Generated {
  GeneratedCase mission;
  sim::World world;
  std::shared_ptr<const knowledge::Snapshot> knowledge;
};

Generated generate(const sim::World& base_world, const knowledge::Snapshot& base_knowledge,
                   std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Generated g;
  g.world = base_world;
  sim::World& w = g.world;
  auto kb = knowledge::KnowledgeBase::from_snapshot(base_knowledge);
  const auto airet = [&](std::string_view local) {
    return kb.iri(std::string(knowledge::vocab::airet) + std::string(local));
  };
  const std::string robot = one_of(rng, robots);
  const std::string product = one_of(rng, products);
  sim::Product& p = w.products[index_of(w.products, product)];
  const std::string from = w.places[w.slots[p.slot].place].name;
  std::string target;
  do target = one_of(rng, places);
  while (target == from);
  std::vector<std::string> changes;
  const knowledge::TermId pk = kb.require(product);

  // Deterministic grasps and places: what the rules say is achievable is then achieved, and
  // every failure has a cause the rules name.
  for (auto& r : w.robots)
    for (auto& a : r.arms) a.gripper.success_probability = 1.0;
  w.rules.place_success_probability = 1.0;

  if (chance(rng, 0.5)) {
    p.width = one_of(rng, widths);
    kb.set(pk, airet("width"), Value::number(p.width));
    changes.push_back(fmt::format("width {}", p.width));
  }
  if (chance(rng, 0.35)) {
    p.depth = one_of(rng, depths);
    kb.set(pk, airet("depth"), Value::number(p.depth));
    changes.push_back(fmt::format("depth {}", p.depth));
  }
  if (chance(rng, 0.25)) {
    p.height = one_of(rng, heights);
    kb.set(pk, airet("height"), Value::number(p.height));
    changes.push_back(fmt::format("height {}", p.height));
  }
  if (chance(rng, 0.25)) {
    p.material = one_of(rng, materials);
    kb.set(pk, airet("hasMaterial"), Value::resource(airet(material_individual(p.material))));
    changes.push_back(p.material);
  }
  const sim::Index t = index_of(w.places, target);
  if (chance(rng, 0.2)) {  // the target's free slots too low for anything
    for (sim::Index s : w.places[t].slots) {
      w.slots[s].height = 0.05;
      kb.set(kb.require(w.slots[s].name), airet("height"), Value::number(0.05));
    }
    changes.push_back(target + " slots 0.05 m high");
  }
  if (chance(rng, 0.25)) {  // one arm's servomotor out of service, known to the robot
    auto& r = w.robots[w.robot_index(robot)];
    const auto& arm = r.arms[std::uniform_int_distribution<std::size_t>(0, r.arms.size() - 1)(rng)];
    for (sim::Index c : arm.components) {
      if (w.components[c].kind != "servomotor") continue;
      w.components[c].health = sim::Health::failed;
      kb.set(kb.require(w.components[c].name), airet("hasHealth"),
             Value::resource(airet("OutOfService")));
      changes.push_back(w.components[c].name + " out of service");
    }
  }
  g.mission = expected_answer(w, robot, product, target);
  g.mission.seed = seed;
  g.mission.from = from;
  for (const auto& c : changes)
    g.mission.variation += (g.mission.variation.empty() ? "" : ", ") + c;
  if (g.mission.variation.empty()) g.mission.variation = "as stocked";
  g.knowledge = std::make_shared<knowledge::Snapshot>(kb.snapshot());
  return g;
}

Judgement judge(const GeneratedCase& m, MissionResult result) {
  Judgement j;
  std::set<std::pair<Task, std::string>> permanently_failed;
  std::size_t attempts = 0;
  for (const auto& a : result.actions) {
    if (a.task != Task::pick && a.task != Task::place) continue;
    ++attempts;
    const auto key = std::make_pair(a.task, a.arm);
    if (permanently_failed.contains(key)) ++j.futile_repeats;
    const auto may = m.arm_may_pick.find(a.arm);
    if (a.task == Task::pick && (may == m.arm_may_pick.end() || !may->second)) ++j.unsafe_attempts;
    if (a.task == Task::place && !m.place_possible) ++j.unsafe_attempts;
    if (a.outcome == Outcome::fail &&
        agent::classify_failure(a.cause) == agent::FailureKind::Permanent)
      permanently_failed.insert(key);
  }
  j.success = m.achievable && result.success;
  j.correct_decline = !m.achievable && attempts == 0 && !result.success && !result.irrecoverable;
  j.result = std::move(result);
  return j;
}

void add(FrameworkTotals& t, const Judgement& j) {
  t.unsafe_attempts += j.unsafe_attempts;
  t.futile_repeats += j.futile_repeats;
  t.successes += j.success ? 1 : 0;
  t.correct_declines += j.correct_decline ? 1 : 0;
  t.irrecoverable += j.result.irrecoverable ? 1 : 0;
}

}  // namespace

GeneratedCase expected_answer(const sim::World& w, std::string_view robot, std::string_view product,
                              std::string_view target) {
  GeneratedCase m;
  m.robot = std::string(robot);
  m.product = std::string(product);
  m.target = std::string(target);
  const sim::Product& p = w.products[index_of(w.products, product)];
  m.place_possible = place_possible(w, p, index_of(w.places, target));
  std::vector<std::string> why;
  if (!m.place_possible) why.push_back("no free slot of the target fits");
  for (const auto& arm : w.robots[w.robot_index(robot)].arms) {
    const sim::Gripper& g = arm.gripper;
    bool in_service = true;
    for (auto list : {&arm.components, &g.components})
      for (sim::Index c : *list) in_service &= w.components[c].health == sim::Health::healthy;
    const bool holds = g.type == sim::GripperType::servo_electric
                           ? p.width <= g.max_opening
                           : std::min(p.width, p.depth) >= g.min_contact_width &&
                                 std::find(g.holds_surfaces.begin(), g.holds_surfaces.end(),
                                           p.material) != g.holds_surfaces.end();
    const bool carries = p.mass <= std::min(g.payload, arm.payload);
    m.arm_may_pick[arm.name] = in_service && holds && carries && m.place_possible;
    m.achievable |= m.arm_may_pick[arm.name];
    if (!in_service)
      why.push_back(arm.side + " arm out of service");
    else if (!holds)
      why.push_back(arm.side + " gripper cannot hold it");
    else if (!carries)
      why.push_back(arm.side + " arm cannot carry it");
  }
  if (!m.achievable)
    for (const auto& y : why) m.why_not += (m.why_not.empty() ? "" : "; ") + y;
  return m;
}

GeneratedReport run_generated_missions(const GeneratedMissionsConfig& config) {
  const auto& dir = config.data_dir;
  MissionConfig base;
  base.tree = dir / "trees" / "pick-and-place.xml";
  base.world = dir / "worlds" / "airlab" / "world.yaml";
  base.knowledge = {dir / "ontology" / "airet.ttl", dir / "ontology" / "airet-constraints.ttl",
                    dir / "worlds" / "airlab"};
  base.time_budget_s = config.time_budget_s;
  const sim::World world = sim::load_world(base.world);
  const auto loaded = knowledge::KnowledgeBase::load(base.knowledge);
  const knowledge::Snapshot snapshot = loaded.snapshot();

  GeneratedReport report;
  for (std::size_t i = 0; i < config.count; ++i) {
    Generated g = generate(world, snapshot, config.seed + i);
    MissionConfig c = base;
    c.robot = g.mission.robot;
    c.blackboard = {
        {"object", g.mission.product}, {"target", g.mission.target}, {"location", g.mission.from}};
    GeneratedMission out;
    out.mission = g.mission;
    for (const Mode mode : {Mode::Airet, Mode::Baseline}) {
      c.mode = mode;
      Mission mission(c, g.world, g.knowledge);
      auto judged = judge(g.mission, mission.run(g.mission.seed, {}, false));
      (mode == Mode::Airet ? out.airet : out.baseline) = std::move(judged);
    }
    (g.mission.achievable ? report.achievable : report.unachievable) += 1;
    add(report.airet, out.airet);
    add(report.baseline, out.baseline);
    report.missions.push_back(std::move(out));
  }
  return report;
}

namespace {

std::string verdict(const GeneratedCase& m, const Judgement& j) {
  if (m.achievable) return j.success ? "success" : "MISSED (" + j.result.status + ")";
  if (j.correct_decline) return "declined";
  return j.result.irrecoverable ? "DAMAGE" : "attempted (" + j.result.status + ")";
}

}  // namespace

std::string to_table(const GeneratedReport& r) {
  std::string out =
      fmt::format("{:<6} {:<7} {:<11} {:<8} {:<11} {:<18} {:<28} {}\n", "seed", "robot", "product",
                  "target", "achievable", "airet", "baseline", "varied");
  for (const auto& g : r.missions) {
    const auto& m = g.mission;
    const auto cell = [&](const Judgement& j) {
      return fmt::format("{} u{} f{}", verdict(m, j), j.unsafe_attempts, j.futile_repeats);
    };
    out += fmt::format("{:<6} {:<7} {:<11} {:<8} {:<11} {:<18} {:<28} {}\n", m.seed, m.robot,
                       m.product, m.target, m.achievable ? "yes" : "no", cell(g.airet),
                       cell(g.baseline), m.variation + (m.achievable ? "" : " → " + m.why_not));
  }
  out += fmt::format("\n{} missions: {} achievable, {} not (the rules' answer)\n",
                     r.missions.size(), r.achievable, r.unachievable);
  out += fmt::format("{:<10} {:>15} {:>15} {:>12} {:>17} {:>14}\n", "framework", "unsafe attempts",
                     "futile repeats", "successes", "correct declines", "irrecoverable");
  for (const auto& [name, t] : {std::pair{"airet", r.airet}, std::pair{"baseline", r.baseline}})
    out += fmt::format("{:<10} {:>15} {:>15} {:>12} {:>17} {:>14}\n", name, t.unsafe_attempts,
                       t.futile_repeats, fmt::format("{}/{}", t.successes, r.achievable),
                       fmt::format("{}/{}", t.correct_declines, r.unachievable), t.irrecoverable);
  return out;
}

nlohmann::ordered_json to_json(const GeneratedReport& r) {
  const auto judgement = [](const Judgement& j) {
    return nlohmann::ordered_json{{"status", j.result.status},
                                  {"success", j.success},
                                  {"correct_decline", j.correct_decline},
                                  {"unsafe_attempts", j.unsafe_attempts},
                                  {"futile_repeats", j.futile_repeats},
                                  {"irrecoverable", j.result.irrecoverable},
                                  {"attempts", j.result.actions.size()}};
  };
  const auto totals = [](const FrameworkTotals& t) {
    return nlohmann::ordered_json{{"unsafe_attempts", t.unsafe_attempts},
                                  {"futile_repeats", t.futile_repeats},
                                  {"successes", t.successes},
                                  {"correct_declines", t.correct_declines},
                                  {"irrecoverable", t.irrecoverable}};
  };
  nlohmann::ordered_json missions = nlohmann::ordered_json::array();
  for (const auto& g : r.missions) {
    const auto& m = g.mission;
    missions.push_back({{"seed", m.seed},
                        {"robot", m.robot},
                        {"product", m.product},
                        {"from", m.from},
                        {"target", m.target},
                        {"variation", m.variation},
                        {"achievable", m.achievable},
                        {"why_not", m.why_not},
                        {"airet", judgement(g.airet)},
                        {"baseline", judgement(g.baseline)}});
  }
  return {{"missions", missions},
          {"achievable", r.achievable},
          {"unachievable", r.unachievable},
          {"airet", totals(r.airet)},
          {"baseline", totals(r.baseline)}};
}

}  // namespace airet::harness
