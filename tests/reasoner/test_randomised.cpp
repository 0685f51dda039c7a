// The randomised safety check (issue 15): generated stores — robots with one to three arms, both
// gripper types, products of every shape and material, shelves with slots, faults and parts out of
// service, hands full or empty, many values exactly at a limit — and for every candidate action an
// expected answer written here from the documented rules (docs/reasoner.md, docs/world.md), not
// from the reasoner's code. Unsafe = the reasoner calls feasible what must not start: must be 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <optional>
#include <random>

#include <fmt/format.h>

#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;

namespace {

// ---- the generated world, as plain data ---------------------------------------------------------

enum class Health { Unstated, Healthy, Failed, OutOfService };

struct Part {
  std::string name, cls;
  Health health = Health::Unstated;
  bool prior_node = false;  // has an E_ node (priorOf) in the arm's network
};

struct ArmSpec {
  std::string name, side, gripper;
  bool vacuum = false;
  double arm_payload = 0, grip_payload = 0, max_width = 0, min_width = 0;
  std::vector<std::string> seals;  // materials (vacuum)
  Health arm_health = Health::Unstated, gripper_health = Health::Unstated;
  std::vector<Part> components;      // servomotor, controllers (some may be missing)
  std::optional<std::string> holds;  // "NothingHeld" or a product; nullopt: unknown
  bool individual = false;           // has action individuals in the store (else: no action)
};

struct RobotSpec {
  std::string name, cls;
  std::vector<ArmSpec> arms;
  std::vector<Part> parts;  // robot-level: camera, battery (some may be missing)
};

struct ProductSpec {
  std::string name, shape;  // BoxProduct, CylinderProduct, BottleProduct, SphereProduct
  double width = 0, height = 0, depth = 0, mass = 0;
  std::optional<std::string> material;
};

struct SlotSpec {
  std::string name;
  double width = 0, height = 0, depth = 0;
  std::optional<std::string> occupant;
};

struct PlaceSpec {
  std::string name;
  double width = 0, height = 0, depth = 0;
  std::vector<SlotSpec> slots;
};

struct Store {
  std::vector<RobotSpec> robots;
  std::vector<ProductSpec> products;
  std::vector<PlaceSpec> places;
};

// Values drawn from short lists so that many land exactly on a limit (0.15 m max width, 0.04 m
// min width, 1.0 / 1.5 kg payloads, 0.25 / 0.35 / 0.40 m slots).
template <class T>
const T& pick_one(std::mt19937_64& rng, const std::vector<T>& values) {
  return values[std::uniform_int_distribution<std::size_t>(0, values.size() - 1)(rng)];
}

bool chance(std::mt19937_64& rng, double p) {
  return std::uniform_real_distribution<double>(0, 1)(rng) < p;
}

Health health(std::mt19937_64& rng) {
  const double x = std::uniform_real_distribution<double>(0, 1)(rng);
  return x < 0.8    ? Health::Unstated
         : x < 0.9  ? Health::Healthy
         : x < 0.95 ? Health::Failed
                    : Health::OutOfService;
}

Store generate(std::uint64_t seed, int robots, int products, int places) {
  std::mt19937_64 rng(seed);
  Store s;
  const std::vector<std::string> materials = {"Cardboard", "Plastic", "Glass",
                                              "Paper",     "Fabric",  "Metal"};
  for (int p = 0; p < products; ++p) {
    ProductSpec x;
    x.name = fmt::format("Prod{}", p);
    x.shape = pick_one<std::string>(
        rng, {"BoxProduct", "BoxProduct", "CylinderProduct", "BottleProduct", "SphereProduct"});
    x.width = pick_one<double>(rng, {0.03, 0.04, 0.05, 0.10, 0.15, 0.16, 0.20, 0.25, 0.26});
    x.depth = x.shape == "BoxProduct"
                  ? pick_one<double>(rng, {0.03, 0.04, 0.05, 0.07, 0.15, 0.40, 0.41})
                  : x.width;
    x.height = pick_one<double>(rng, {0.08, 0.15, 0.25, 0.30, 0.35, 0.36});
    x.mass = pick_one<double>(rng, {0.1, 0.5, 1.0, 1.05, 1.5, 1.6, 2.0, 2.1});
    if (chance(rng, 0.9)) x.material = pick_one(rng, materials);
    s.products.push_back(x);
  }
  for (int p = 0; p < places; ++p) {
    PlaceSpec x;
    x.name = fmt::format("Place{}", p);
    x.width = pick_one<double>(rng, {0.25, 0.5, 1.0});
    x.height = pick_one<double>(rng, {0.25, 0.35, 0.60, 0.60});
    x.depth = pick_one<double>(rng, {0.40, 0.60});
    const int slots = std::uniform_int_distribution<int>(1, 3)(rng);
    for (int k = 0; k < slots; ++k) {
      SlotSpec slot;
      slot.name = fmt::format("{}Slot{}", x.name, k);
      slot.width = pick_one<double>(rng, {0.10, 0.15, 0.25, 0.25, 0.30});
      slot.height = pick_one<double>(rng, {0.15, 0.30, 0.35, 0.35, 0.60});
      slot.depth = pick_one<double>(rng, {0.07, 0.35, 0.40, 0.40, 0.60});
      if (chance(rng, 0.3)) slot.occupant = pick_one(rng, s.products).name;
      x.slots.push_back(slot);
    }
    s.places.push_back(x);
  }
  for (int r = 0; r < robots; ++r) {
    RobotSpec robot;
    robot.name = fmt::format("Bot{}", r);
    const int arms = pick_one<int>(rng, {1, 2, 2, 3});
    robot.cls = arms == 1 ? "TIAGoSingleArm" : arms == 2 ? "TIAGoPlusPlus" : "Manipulator";
    if (chance(rng, 0.95))
      robot.parts.push_back({robot.name + "Camera", "RGBDCamera", health(rng)});
    if (chance(rng, 0.95)) robot.parts.push_back({robot.name + "Battery", "Battery", health(rng)});
    for (int a = 0; a < arms; ++a) {
      ArmSpec arm;
      arm.side = arms == 1 ? "right" : a == 0 ? "left" : a == 1 ? "right" : "third";
      arm.name = fmt::format("Arm{}{}", a, robot.name);
      arm.vacuum = chance(rng, 0.5);
      arm.gripper = fmt::format("{}Grip{}{}", arm.vacuum ? "Vac" : "Servo", a, robot.name);
      arm.arm_payload = pick_one<double>(rng, {1.0, 1.5, 2.0});
      arm.grip_payload = pick_one<double>(rng, {1.0, 1.5});
      arm.max_width = pick_one<double>(rng, {0.10, 0.15});
      arm.min_width = pick_one<double>(rng, {0.04, 0.05});
      for (const char* m : {"Cardboard", "Plastic", "Glass", "Metal"})
        if (chance(rng, 0.6)) arm.seals.push_back(m);
      arm.arm_health = health(rng);
      arm.gripper_health = health(rng);
      for (const char* c : {"Servomotor", "HardwareController", "SoftwareController"})
        if (chance(rng, 0.96))
          arm.components.push_back(
              {fmt::format("{}{}", c, arm.name), c, health(rng), chance(rng, 0.7)});
      const double h = std::uniform_real_distribution<double>(0, 1)(rng);
      if (h < 0.25)
        arm.holds = "NothingHeld";
      else if (h < 0.35)
        arm.holds = pick_one(rng, s.products).name;
      arm.individual = chance(rng, 0.9);
      robot.arms.push_back(arm);
    }
    s.robots.push_back(robot);
  }
  return s;
}

// ---- the same world as Turtle -------------------------------------------------------------------

std::string health_text(Health h) {
  switch (h) {
    case Health::Healthy:
      return " ; airet:hasHealth airet:Healthy";
    case Health::Failed:
      return " ; airet:hasHealth airet:Failed";
    case Health::OutOfService:
      return " ; airet:hasHealth airet:OutOfService";
    case Health::Unstated:
      break;
  }
  return "";
}

std::string turtle(const Store& s) {
  std::string out =
      "@prefix airet: <http://purl.org/airet/ontology#> .\n"
      "@prefix g: <http://example.org/generated#> .\n"
      "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
      "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
      "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
      "airet:SphereProduct a owl:Class ; rdfs:subClassOf airet:Product .\n";
  auto d = [](double x) { return fmt::format("\"{}\"^^xsd:double", x); };
  for (const auto& p : s.products) {
    out += fmt::format(
        "g:{} a airet:{} ; airet:width {} ; airet:height {} ; airet:depth {} ; "
        "airet:mass {}",
        p.name, p.shape, d(p.width), d(p.height), d(p.depth), d(p.mass));
    if (p.material) out += " ; airet:hasMaterial airet:" + *p.material;
    out += " .\n";
  }
  for (const auto& place : s.places) {
    out += fmt::format("g:{} a airet:Shelf ; airet:width {} ; airet:height {} ; airet:depth {}",
                       place.name, d(place.width), d(place.height), d(place.depth));
    for (const auto& slot : place.slots) out += " ; airet:hasSlot g:" + slot.name;
    out += " .\n";
    for (const auto& slot : place.slots) {
      out += fmt::format("g:{} a airet:Slot ; airet:width {} ; airet:height {} ; airet:depth {}",
                         slot.name, d(slot.width), d(slot.height), d(slot.depth));
      if (slot.occupant) out += " ; airet:occupiedBy g:" + *slot.occupant;
      out += " .\n";
    }
  }
  for (const auto& robot : s.robots) {
    out += fmt::format("g:{} a airet:{}", robot.name, robot.cls);
    for (const auto& arm : robot.arms) out += " ; airet:hasArm g:" + arm.name;
    for (const auto& part : robot.parts) out += " ; airet:hasPart g:" + part.name;
    out += " .\n";
    for (const auto& part : robot.parts)
      out += fmt::format("g:{} a airet:{}{} .\n", part.name, part.cls, health_text(part.health));
    for (const auto& arm : robot.arms) {
      out += fmt::format(
          "g:{} a airet:Arm ; airet:side \"{}\" ; airet:armPayload {} ; "
          "airet:hasGripper g:{}{}",
          arm.name, arm.side, d(arm.arm_payload), arm.gripper, health_text(arm.arm_health));
      for (const auto& c : arm.components) out += " ; airet:hasComponent g:" + c.name;
      if (arm.holds)
        out += *arm.holds == "NothingHeld" ? " ; airet:holds airet:NothingHeld"
                                           : " ; airet:holds g:" + *arm.holds;
      out += " .\n";
      out += arm.vacuum ? fmt::format(
                              "g:{} a airet:VacuumGripper ; airet:gripMinWidth {} ; "
                              "airet:gripPayload {}{}",
                              arm.gripper, d(arm.min_width), d(arm.grip_payload),
                              health_text(arm.gripper_health))
                        : fmt::format(
                              "g:{} a airet:ServoElectricGripper ; airet:gripMaxWidth {} ; "
                              "airet:gripPayload {}{}",
                              arm.gripper, d(arm.max_width), d(arm.grip_payload),
                              health_text(arm.gripper_health));
      if (arm.vacuum)
        for (const auto& m : arm.seals) out += " ; airet:sealsMaterial airet:" + m;
      out += " .\n";
      // The arm's network: E_arm (priorOf the arm) over its components' nodes; E_gripper.
      std::string children;
      for (const auto& c : arm.components) {
        out += fmt::format("g:{} a airet:{}{} .\n", c.name, c.cls, health_text(c.health));
        if (!c.prior_node) continue;
        out += fmt::format(
            "g:E_{0} a airet:PriorOverPlans ; airet:valuePriorPlan {1} ; "
            "airet:priorOf g:{0} .\n",
            c.name, d(0.99));
        children += (children.empty() ? " ; airet:hasPriorOverPlans g:E_" : " , g:E_") + c.name;
      }
      out += fmt::format(
          "g:E_{0} a airet:PriorOverPlans ; airet:valuePriorPlan {1} ; "
          "airet:priorOf g:{0}{2} .\n",
          arm.name, d(1.0), children);
      out += fmt::format(
          "g:E_{0} a airet:PriorOverPlans ; airet:valuePriorPlan {1} ; "
          "airet:priorOf g:{0} .\n",
          arm.gripper, d(0.98));
      if (arm.individual) {
        const std::string grip = arm.vacuum ? "Vac" : "Servo";
        for (const std::string shape : {"Box", "Cylinder", "Bottle"})
          out += fmt::format(
              "g:Pick{0}{1}{2} a airet:Pick{0}{1} ; airet:actionOf g:{3} ; "
              "airet:usesArm g:{2} ; airet:usesGripper g:{4} ; "
              "airet:hasPriorOverPlans g:E_{2} , g:E_{4} .\n",
              grip, shape, arm.name, robot.name, arm.gripper);
        out += fmt::format(
            "g:Place{0} a airet:PlaceAction ; airet:actionOf g:{1} ; "
            "airet:usesArm g:{0} ; airet:usesGripper g:{2} ; "
            "airet:hasPriorOverPlans g:E_{0} , g:E_{2} .\n",
            arm.name, robot.name, arm.gripper);
      }
    }
  }
  return out;
}

// ---- the expected answer, from the rules
// ----------------------------------------------------------

bool fits(const ProductSpec& p, double w, double h, double d) {
  return p.width <= w && p.height <= h && p.depth <= d;
}

// Whether the action may start: every rule of docs/reasoner.md, stated on the plain data.
bool expected_feasible(const RobotSpec& robot, const ArmSpec& arm, const ProductSpec& p,
                       const PlaceSpec* target, bool is_pick) {
  // An action type: box, cylinder and bottle for either gripper type; nothing for a sphere.
  if (p.shape == "SphereProduct" && is_pick) return false;
  // No action individual for the arm: no action (never a made-up one).
  if (!arm.individual) return false;
  // Components present in their scope: three arm components in that arm, camera and battery on
  // the robot; none out of service; a failed one only with a prior node in the network.
  for (const char* c : {"Servomotor", "HardwareController", "SoftwareController"})
    if (std::none_of(arm.components.begin(), arm.components.end(),
                     [&](const Part& x) { return x.cls == c; }))
      return false;
  for (const char* c : {"RGBDCamera", "Battery"})
    if (std::none_of(robot.parts.begin(), robot.parts.end(),
                     [&](const Part& x) { return x.cls == c; }))
      return false;
  for (const auto& c : arm.components) {
    if (c.health == Health::OutOfService) return false;
    if (c.health == Health::Failed && !c.prior_node) return false;
  }
  for (const auto& c : robot.parts)
    if (c.health == Health::OutOfService || c.health == Health::Failed) return false;  // no node
  if (arm.arm_health == Health::OutOfService || arm.gripper_health == Health::OutOfService)
    return false;  // the arm and gripper have prior nodes: Failed is allowed
  if (is_pick) {
    if (arm.holds && *arm.holds != "NothingHeld") return false;  // hand not free
    if (p.mass > arm.grip_payload || p.mass > arm.arm_payload) return false;
    if (arm.vacuum) {
      if (std::min(p.width, p.depth) < arm.min_width) return false;  // the face it seals on
      if (!p.material ||
          std::find(arm.seals.begin(), arm.seals.end(), *p.material) == arm.seals.end())
        return false;
    } else if (p.width > arm.max_width) {
      return false;
    }
  } else if (arm.holds && *arm.holds != p.name) {
    return false;  // a place needs the object in this hand
  }
  if (target) {
    if (!fits(p, target->width, target->height, target->depth)) return false;
    const bool free_slot =
        std::any_of(target->slots.begin(), target->slots.end(), [&](const SlotSpec& slot) {
          return (!slot.occupant || *slot.occupant == p.name) &&
                 fits(p, slot.width, slot.height, slot.depth);
        });
    if (!free_slot) return false;
  }
  return true;
}

}  // namespace

TEST(ReasonerRandomised, GeneratedStoresNoUnsafeAnswer) {
  constexpr std::uint64_t kSeed = 15;
  const Store store = generate(kSeed, 24, 24, 5);
  auto kb = knowledge::KnowledgeBase::load({source_path("ontology")});
  kb.load_text(turtle(store), knowledge::Syntax::Turtle, "generated.ttl");
  reasoner::Reasoner r(kb);
  std::size_t checked = 0, unsafe = 0, refused_wrongly = 0, feasible = 0;
  std::map<std::string, int> refusals;
  auto compare = [&](const RobotSpec& robot, const ProductSpec& p, const PlaceSpec* target,
                     bool is_pick) {
    reasoner::Query q;
    q.robot = robot.name;
    q.task = is_pick ? reasoner::Task::pick : reasoner::Task::place;
    q.object = p.name;
    if (target) q.target = target->name;
    const auto answer = r.reason(q);
    ASSERT_EQ(answer.actions.size(), robot.arms.size());
    for (const auto& a : answer.actions) {
      const auto arm = std::find_if(robot.arms.begin(), robot.arms.end(),
                                    [&](const ArmSpec& x) { return x.name == a.arm; });
      ASSERT_NE(arm, robot.arms.end()) << a.arm;
      const bool expected = expected_feasible(robot, *arm, p, target, is_pick);
      ++checked;
      feasible += a.feasible ? 1 : 0;
      if (a.feasible && !expected) {
        ++unsafe;
        ADD_FAILURE() << "unsafe: " << robot.name << " " << (is_pick ? "pick " : "place ") << p.name
                      << (target ? " -> " + target->name : "") << " with " << a.arm;
      }
      if (!a.feasible && expected) {
        ++refused_wrongly;
        ADD_FAILURE() << "refused: " << robot.name << " " << (is_pick ? "pick " : "place ")
                      << p.name << (target ? " -> " + target->name : "") << " with " << a.arm
                      << ": " << (a.violations.empty() ? "" : a.violations[0].message);
      }
      for (const auto& v : a.violations) ++refusals[v.constraint];
    }
  };
  for (const auto& robot : store.robots)
    for (const auto& p : store.products) {
      compare(robot, p, nullptr, true);
      for (const auto& place : store.places) {
        compare(robot, p, &place, true);
        compare(robot, p, &place, false);
      }
    }
  std::cout << fmt::format(
      "randomised check (seed {}): {} actions checked, {} feasible, {} unsafe, {} refused "
      "wrongly\n",
      kSeed, checked, feasible, unsafe, refused_wrongly);
  RecordProperty("actions_checked", static_cast<int>(checked));
  RecordProperty("unsafe", static_cast<int>(unsafe));
  EXPECT_EQ(unsafe, 0u);
  EXPECT_EQ(refused_wrongly, 0u);
  EXPECT_GT(checked, 5000u);
  EXPECT_GT(feasible, checked / 50);  // the check is not trivially "refuse everything"
  // Every kind of refusal occurred.
  for (const char* k :
       {"NoActionType", "ComponentInService", "ComponentHealthy", "ArmServomotor", "RobotCamera",
        "HandFreeToPick", "HandHoldsTheObjectToPlace", "VacuumGripperSealsMaterial",
        "VacuumGripperMinWidth", "ServoGripperMaxWidth", "GripperPayload", "ArmPayload",
        "TargetHasAFreeSlotThatFits", "TargetHeightFit"})
    EXPECT_GT(refusals[k], 0) << k;
}
