// The reasoner's cache stays right under any knowledge update: random updates (health, faults and
// repairs, dimensions and limits, slot occupancy, hand contents, prior values, types, parts and
// prior links added or removed, facts removed and put back) on the AIR-lab store and on a
// generated one, each followed by cached answers compared with those of a fresh Reasoner on a copy
// of the same knowledge: the same actions, feasibility, violations (messages included), factors
// and E, every double compared bit for bit.
//
// AIRET_RANDOM_UPDATES sets the number of updates per store (default 10,000; 1,000 under a
// sanitizer, where every step is ~20 times slower).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "airet/testkit/synthetic.hpp"
#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;
using knowledge::kNoTerm;
using knowledge::TermId;
using knowledge::Value;

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr std::size_t kDefaultUpdates = 1000;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(undefined_behavior_sanitizer)
constexpr std::size_t kDefaultUpdates = 1000;
#else
constexpr std::size_t kDefaultUpdates = 10000;
#endif
#else
constexpr std::size_t kDefaultUpdates = 10000;
#endif

std::size_t update_count() {
  if (const char* env = std::getenv("AIRET_RANDOM_UPDATES")) {
    const long n = std::strtol(env, nullptr, 10);
    if (n > 0) return static_cast<std::size_t>(n);
  }
  return kDefaultUpdates;
}

// An answer, or the error it raised.
struct Outcome {
  std::optional<reasoner::Answer> answer;
  std::string error;
};

Outcome outcome(reasoner::Reasoner& r, const reasoner::Query& q) {
  try {
    return {r.reason(q), {}};
  } catch (const std::exception& e) {
    return {std::nullopt, e.what()};
  }
}

bool same_bits(double x, double y) {
  return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
}
bool same_bits(const std::optional<double>& x, const std::optional<double>& y) {
  return x.has_value() == y.has_value() && (!x || same_bits(*x, *y));
}

// Every field of every action, doubles bit for bit (what to_json writes, without printing 17
// digits per number: printing was three quarters of the test's time).
bool same(const Outcome& x, const Outcome& y) {
  if (x.answer.has_value() != y.answer.has_value()) return false;
  if (!x.answer) return x.error == y.error;
  const auto& a = x.answer->actions;
  const auto& b = y.answer->actions;
  if (a.size() != b.size() || !same_bits(x.answer->idle_prior, y.answer->idle_prior)) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto& p = a[i];
    const auto& q = b[i];
    if (p.id != q.id || p.action_type != q.action_type || p.arm != q.arm || p.side != q.side ||
        p.gripper != q.gripper || p.gripper_type != q.gripper_type || p.feasible != q.feasible ||
        p.decidable != q.decidable || !same_bits(p.prior, q.prior) ||
        !same_bits(p.reliability, q.reliability) || p.violations.size() != q.violations.size() ||
        p.factors.size() != q.factors.size())
      return false;
    for (std::size_t j = 0; j < p.violations.size(); ++j) {
      const auto& v = p.violations[j];
      const auto& w = q.violations[j];
      if (v.constraint != w.constraint || v.kind != w.kind || v.subject != w.subject ||
          !same_bits(v.value, w.value) || !same_bits(v.limit, w.limit) || v.message != w.message ||
          v.missing != w.missing)
        return false;
    }
    for (std::size_t j = 0; j < p.factors.size(); ++j)
      if (p.factors[j].node != q.factors[j].node || p.factors[j].parent != q.factors[j].parent ||
          !same_bits(p.factors[j].value, q.factors[j].value))
        return false;
  }
  return true;
}

std::string text(const Outcome& o) {
  return o.answer ? reasoner::to_json(*o.answer, false).dump() : "error: " + o.error;
}

template <class T>
const T& pick_one(std::mt19937_64& rng, const std::vector<T>& values) {
  return values[std::uniform_int_distribution<std::size_t>(0, values.size() - 1)(rng)];
}

struct Triple3 {
  TermId s = kNoTerm, p = kNoTerm;
};

struct Vocabulary {
  TermId has_health, healthy, failed, out_of_service, holds, nothing_held, occupied_by, has_part,
      has_prior, value_prior, failed_prior, has_material, seals_material, rdf_type;
  std::vector<TermId> product_dimensions, slot_dimensions, gripper_limits, shapes, materials;
  explicit Vocabulary(knowledge::KnowledgeBase& kb) {
    auto a = [&](const char* local) { return kb.iri(airet_iri(local)); };
    has_health = a("hasHealth");
    healthy = a("Healthy");
    failed = a("Failed");
    out_of_service = a("OutOfService");
    holds = a("holds");
    nothing_held = a("NothingHeld");
    occupied_by = a("occupiedBy");
    has_part = a("hasPart");
    has_prior = a("hasPriorOverPlans");
    value_prior = a("valuePriorPlan");
    failed_prior = a("failedPriorPlan");
    has_material = a("hasMaterial");
    seals_material = a("sealsMaterial");
    rdf_type = kb.iri(std::string(knowledge::vocab::rdf) + "type");
    product_dimensions = {a("width"), a("height"), a("depth"), a("mass")};
    slot_dimensions = {a("width"), a("height"), a("depth")};
    gripper_limits = {a("gripMaxWidth"), a("gripMinWidth"), a("gripPayload"), a("armPayload")};
    shapes = {a("BoxProduct"), a("CylinderProduct"), a("BottleProduct")};
    materials = {a("Cardboard"), a("Plastic"), a("Glass"), a("PaperCarton"), a("Metal")};
  }
};

std::vector<TermId> instances(const knowledge::KnowledgeBase& kb, const std::string& cls) {
  const TermId c = kb.find_iri(cls);
  if (c == kNoTerm) return {};
  const auto span = kb.instances_of(c);
  return {span.begin(), span.end()};
}

struct Store {
  std::vector<TermId> robots, arms, grippers, components, nodes, products, places, slots;
  std::vector<std::string> robot_names, product_names, place_names, component_names;
};

Store survey(const knowledge::KnowledgeBase& kb) {
  Store s;
  const TermId has_arm = kb.find_iri(airet_iri("hasArm"));
  const TermId has_gripper = kb.find_iri(airet_iri("hasGripper"));
  const TermId has_base = kb.find_iri(airet_iri("hasMobileBase"));
  const TermId has_part = kb.find_iri(airet_iri("hasPart"));
  auto add = [](std::vector<TermId>& v, TermId id) {
    if (std::find(v.begin(), v.end(), id) == v.end()) v.push_back(id);
  };
  for (TermId robot : instances(kb, airet_iri("TIAGoPlusPlus"))) {
    add(s.robots, robot);
    for (TermId p : kb.objects(robot, has_part)) add(s.components, p);
    for (TermId base : kb.objects(robot, has_base)) {
      add(s.components, base);
      for (TermId p : kb.objects(base, has_part)) add(s.components, p);
    }
    for (TermId arm : kb.objects(robot, has_arm)) {
      add(s.arms, arm);
      add(s.components, arm);
      for (TermId p : kb.objects(arm, has_part)) add(s.components, p);
      for (TermId g : kb.objects(arm, has_gripper)) {
        add(s.grippers, g);
        add(s.components, g);
        for (TermId p : kb.objects(g, has_part)) add(s.components, p);
      }
    }
  }
  s.nodes = instances(kb, airet_iri("PriorOverPlans"));
  s.products = instances(kb, airet_iri("Product"));
  s.places = instances(kb, airet_iri("Place"));
  s.slots = instances(kb, airet_iri("Slot"));
  for (TermId r : s.robots) s.robot_names.emplace_back(kb.display(r));
  for (TermId p : s.products) s.product_names.emplace_back(kb.display(p));
  for (TermId p : s.places)
    if (std::find(s.slots.begin(), s.slots.end(), p) == s.slots.end())
      s.place_names.emplace_back(kb.display(p));
  for (TermId c : s.components) s.component_names.emplace_back(kb.display(c));
  return s;
}

std::vector<reasoner::Query> query_pool(const Store& s, std::mt19937_64& rng, std::size_t n) {
  std::vector<reasoner::Query> out;
  for (std::size_t i = 0; i < n; ++i) {
    reasoner::Query q;
    q.robot = pick_one(rng, s.robot_names);
    const int kind = static_cast<int>(rng() % 8);
    if (kind < 3) {
      q.task = reasoner::Task::pick;
      q.object = pick_one(rng, s.product_names);
    } else if (kind < 5) {
      q.task = reasoner::Task::pick;
      q.object = pick_one(rng, s.product_names);
      q.target = pick_one(rng, s.place_names);
    } else if (kind < 7) {
      q.task = reasoner::Task::place;
      q.object = pick_one(rng, s.product_names);
      q.target = pick_one(rng, s.place_names);
    } else {
      q.task = reasoner::Task::move;
      q.object = pick_one(rng, s.place_names);
    }
    if (rng() % 6 == 0) q.evidence.push_back({pick_one(rng, s.component_names), rng() % 3 != 0});
    out.push_back(std::move(q));
  }
  return out;
}

// A value near a limit: the exact value of another quantity (exact-limit cases) or a random one.
double some_number(std::mt19937_64& rng) {
  static const double exact[] = {0.04, 0.07, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 1.0, 1.5, 2.0};
  if (rng() % 2) return exact[rng() % std::size(exact)];
  return std::uniform_real_distribution<double>(0.0, 2.5)(rng);
}

// One update, described so that it can be applied to the knowledge base and to its mirror alike.
struct Op {
  enum class Kind : std::uint8_t { Set, Add, Remove, Clear, Fault, OutOfService, Repair, Restore };
  Kind kind = Kind::Set;
  TermId subject = kNoTerm, predicate = kNoTerm;
  std::optional<Value> value;
  std::string component;  // Fault, OutOfService, Repair: by name, through the Reasoner's API
};

Value value_of(const knowledge::KnowledgeBase& kb, TermId object) {
  const auto& term = kb.term(object);
  if (term.kind != knowledge::TermKind::Literal) return Value::resource(object);
  return Value::literal(term.text, kb.term(term.datatype).text);
}

struct Counts {
  std::size_t updates = 0, refused = 0, answers = 0, errors = 0, feasible = 0, actions = 0,
              copies = 0, differences = 0;
};

// Facts taken out by earlier steps, and links added by them: put back or taken out again later,
// so that the store keeps working actions to compare.
struct History {
  std::vector<std::pair<Triple3, Value>> removed, added;
};

Op set(TermId s, TermId p, Value v) {
  return {Op::Kind::Set, s, p, std::move(v), {}};
}

// One random update, drawn from the state of `kb`.
Op random_op(const knowledge::KnowledgeBase& kb, const Store& s, const Vocabulary& v,
             std::mt19937_64& rng, History& h) {
  switch (rng() % 15) {
    case 0:
    case 1: {  // health of a component, as fault detection or maintenance states it
      const TermId health[] = {v.healthy, v.healthy, v.failed, v.out_of_service};
      return set(pick_one(rng, s.components), v.has_health, Value::resource(health[rng() % 4]));
    }
    case 2: {  // through the reasoner's API
      Op op;
      op.component = pick_one(rng, s.component_names);
      const auto k = rng() % 4;
      op.kind = k == 0 ? Op::Kind::Fault : k == 1 ? Op::Kind::OutOfService : Op::Kind::Repair;
      return op;
    }
    case 3:  // health forgotten
      return {Op::Kind::Clear, pick_one(rng, s.components), v.has_health, {}, {}};
    case 4:  // a product's dimension or mass
      return set(pick_one(rng, s.products), pick_one(rng, v.product_dimensions),
                 Value::number(some_number(rng)));
    case 5:  // a gripper's or arm's limit
      return set(rng() % 2 ? pick_one(rng, s.grippers) : pick_one(rng, s.arms),
                 pick_one(rng, v.gripper_limits), Value::number(some_number(rng)));
    case 6:  // a slot's free space
      if (s.slots.empty()) break;
      return set(pick_one(rng, s.slots), pick_one(rng, v.slot_dimensions),
                 Value::number(some_number(rng)));
    case 7:  // slot occupancy
      if (s.slots.empty()) break;
      if (rng() % 2)
        return set(pick_one(rng, s.slots), v.occupied_by,
                   Value::resource(pick_one(rng, s.products)));
      return {Op::Kind::Clear, pick_one(rng, s.slots), v.occupied_by, {}, {}};
    case 8:  // hand contents
      switch (rng() % 3) {
        case 0:
          return set(pick_one(rng, s.arms), v.holds, Value::resource(pick_one(rng, s.products)));
        case 1:
          return set(pick_one(rng, s.arms), v.holds, Value::resource(v.nothing_held));
        default:
          return {Op::Kind::Clear, pick_one(rng, s.arms), v.holds, {}, {}};
      }
    case 9: {  // a prior node's value or failed value (sometimes out of [0, 1]: an error)
      const double x = rng() % 40 == 0 ? 1.5 : std::uniform_real_distribution<double>(0, 1)(rng);
      return set(pick_one(rng, s.nodes), rng() % 2 ? v.value_prior : v.failed_prior,
                 Value::number(x));
    }
    case 10:  // materials
      if (rng() % 2)
        return set(pick_one(rng, s.products), v.has_material,
                   Value::resource(pick_one(rng, v.materials)));
      return {Op::Kind::Add,
              pick_one(rng, s.grippers),
              v.seals_material,
              Value::resource(pick_one(rng, v.materials)),
              {}};
    case 11: {  // a product's shape class (changes the action type)
      const TermId product = pick_one(rng, s.products);
      const TermId shape = pick_one(rng, v.shapes);
      if (kb.is_instance_of(product, shape)) {
        for (TermId other : v.shapes)
          if (other != shape && kb.is_asserted({product, v.rdf_type, other}))
            return {Op::Kind::Remove, product, v.rdf_type, Value::resource(other), {}};
        return {Op::Kind::Remove, product, v.rdf_type, Value::resource(shape), {}};
      }
      return {Op::Kind::Add, product, v.rdf_type, Value::resource(shape), {}};
    }
    case 12: {  // a part or a prior link added (a link may close a cycle), or taken out again
      if (!h.added.empty() && rng() % 3) {
        const std::size_t i = rng() % h.added.size();
        auto [t, value] = h.added[i];
        h.added.erase(h.added.begin() + static_cast<std::ptrdiff_t>(i));
        return {Op::Kind::Remove, t.s, t.p, value, {}};
      }
      const bool part = rng() % 2;
      const TermId from = part ? pick_one(rng, s.robots) : pick_one(rng, s.nodes);
      const TermId to = part ? pick_one(rng, s.components) : pick_one(rng, s.nodes);
      const TermId p = part ? v.has_part : v.has_prior;
      h.added.push_back({{from, p}, Value::resource(to)});
      return {Op::Kind::Add, from, p, Value::resource(to), {}};
    }
    case 13: {  // an asserted fact about a participant taken out, or one taken out put back
      if (!h.removed.empty() && rng() % 3) {
        const std::size_t i = rng() % h.removed.size();
        auto [t, value] = h.removed[i];
        h.removed.erase(h.removed.begin() + static_cast<std::ptrdiff_t>(i));
        return {Op::Kind::Add, t.s, t.p, value, {}};
      }
      // The robots too: their arms, base, parts or a comment (kept candidates, kept phases).
      const std::vector<TermId>* pools[] = {&s.components, &s.products, &s.slots, &s.nodes,
                                            &s.arms,       &s.grippers, &s.robots};
      const auto& pool = *pools[rng() % std::size(pools)];
      if (pool.empty()) break;
      std::vector<knowledge::Fact> facts;
      for (const auto& f : kb.facts_about(pick_one(rng, pool)))
        if (f.origin == knowledge::Origin::Asserted && kb.term(f.triple.object).language.empty())
          facts.push_back(f);
      if (facts.empty()) break;
      const auto& f = pick_one(rng, facts);
      Value value = value_of(kb, f.triple.object);
      h.removed.push_back({{f.triple.subject, f.triple.predicate}, value});
      return {Op::Kind::Remove, f.triple.subject, f.triple.predicate, value, {}};
    }
    default:  // rarely: back to the state loaded (restore() notifies what differs)
      if (rng() % 40 == 0) {
        h = {};
        return {Op::Kind::Restore, kNoTerm, kNoTerm, {}, {}};
      }
      break;
  }
  return set(pick_one(rng, s.products), v.product_dimensions[0], Value::number(some_number(rng)));
}

void apply(knowledge::KnowledgeBase& kb, reasoner::Reasoner& writer,
           const knowledge::Snapshot& loaded, const Op& op) {
  switch (op.kind) {
    case Op::Kind::Set:
      return kb.set(op.subject, op.predicate, *op.value);
    case Op::Kind::Add:
      return kb.add(op.subject, op.predicate, *op.value);
    case Op::Kind::Remove:
      (void)kb.remove(op.subject, op.predicate, *op.value);
      return;
    case Op::Kind::Clear:
      (void)kb.clear(op.subject, op.predicate);
      return;
    case Op::Kind::Fault:
      return writer.report_fault(op.component);
    case Op::Kind::OutOfService:
      return writer.report_out_of_service(op.component);
    case Op::Kind::Repair:
      return writer.report_repair(op.component);
    case Op::Kind::Restore:
      return kb.restore(loaded);
  }
}

Counts run(knowledge::KnowledgeBase kb, std::uint64_t seed, std::size_t updates) {
  std::mt19937_64 rng(seed);
  const Vocabulary vocab(kb);  // interns the terms first, so that the copy below has them
  const Store store = survey(kb);
  EXPECT_FALSE(store.robots.empty());
  EXPECT_FALSE(store.products.empty());
  const auto queries = query_pool(store, rng, 24);
  // The mirror: a copy of the knowledge that every update is applied to as well, for a fresh
  // Reasoner at each step (a full copy is taken every 500 steps too).
  auto mirror = kb.copy();
  reasoner::Reasoner cached(kb);
  reasoner::Reasoner mirror_writer(mirror);  // applies the fault API's updates to the mirror
  // Taken after the reasoners interned their terms: restore() keeps the ids they hold.
  const auto loaded = kb.snapshot();
  const auto mirror_loaded = mirror.snapshot();
  History history;
  Counts counts;
  for (const auto& q : queries) {  // every query cached once before the first update
    (void)outcome(cached, q);
  }
  for (std::size_t step = 0; step < updates; ++step) {
    const Op op = random_op(kb, store, vocab, rng, history);
    bool refused = false, mirror_refused = false;
    try {
      apply(kb, cached, loaded, op);
    } catch (const std::exception&) {
      refused = true;  // an update the knowledge room refuses changes nothing
    }
    try {
      apply(mirror, mirror_writer, mirror_loaded, op);
    } catch (const std::exception&) {
      mirror_refused = true;
    }
    EXPECT_EQ(refused, mirror_refused) << "step " << step;
    counts.refused += refused ? 1 : 0;
    counts.updates += refused ? 0 : 1;
    std::optional<knowledge::KnowledgeBase> copy;
    if (step % 500 == 499) {
      copy = kb.copy();
      ++counts.copies;
    }
    knowledge::KnowledgeBase& fresh_kb = copy ? *copy : mirror;
    reasoner::Reasoner fresh(fresh_kb);
    for (int k = 0; k < 2; ++k) {
      const auto& q = pick_one(rng, queries);
      const Outcome a = outcome(cached, q);
      const Outcome b = outcome(fresh, q);
      ++counts.answers;
      if (!a.answer) {
        ++counts.errors;
      } else {
        counts.actions += a.answer->actions.size();
        for (const auto& act : a.answer->actions) counts.feasible += act.feasible ? 1 : 0;
      }
      if (!same(a, b)) {
        ADD_FAILURE() << "step " << step << " (seed " << seed << ", op "
                      << static_cast<int>(op.kind) << " "
                      << (op.subject ? kb.display(op.subject) : op.component) << " "
                      << (op.predicate ? kb.display(op.predicate) : "") << "): " << q.robot << " "
                      << reasoner::to_string(q.task) << " " << q.object << " "
                      << q.target.value_or("") << "\ncached: " << text(a)
                      << "\nfresh:  " << text(b);
        ++counts.differences;
        return counts;
      }
    }
  }
  return counts;
}

void print(const char* store, const Counts& c) {
  std::cout << fmt::format(
      "{}: {} updates ({} refused), {} answers compared ({} errors, {} against a full copy), {} "
      "actions, {} feasible, {} differences\n",
      store, c.updates, c.refused, c.answers, c.errors, c.copies * 2, c.actions, c.feasible,
      c.differences);
}

}  // namespace

TEST(ReasonerCacheRandomUpdates, AirlabStoreCachedEqualsFresh) {
  const std::size_t n = update_count();
  const Counts c = run(load_airlab(), 15, n);
  EXPECT_EQ(c.differences, 0u);
  EXPECT_EQ(c.updates + c.refused, n);
  EXPECT_GT(c.updates, n * 9 / 10);
  EXPECT_GT(c.feasible, c.actions / 20);  // the updates leave feasible actions to compare
  EXPECT_GT(c.actions - c.feasible, 0u);  // and infeasible ones
  print("AIR-lab", c);
}

TEST(ReasonerCacheRandomUpdates, GeneratedStoreCachedEqualsFresh) {
  const std::size_t n = update_count();
  auto kb = load_airlab();
  kb.load_text(testkit::synthetic_reasoner_store_turtle(30, 4, 7), knowledge::Syntax::Turtle,
               "generated.ttl");
  const Counts c = run(std::move(kb), 16, n);
  EXPECT_EQ(c.differences, 0u);
  EXPECT_EQ(c.updates + c.refused, n);
  EXPECT_GT(c.updates, n * 9 / 10);
  EXPECT_GT(c.feasible, c.actions / 20);
  EXPECT_GT(c.actions - c.feasible, 0u);
  print("generated", c);
}
