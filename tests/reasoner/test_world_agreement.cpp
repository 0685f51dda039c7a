// The robot's knowledge (worlds/airlab/*.ttl), the reasoner's constraints and the simulator's
// rules (worlds/airlab/world.yaml, docs/world.md) say the same thing about the AIR-lab store: the
// face each gripper type takes, materials a vacuum cup seals on, slots and what stands in them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>

#include "airet/sim/world.hpp"
#include "airlab.hpp"

using namespace airet;
using namespace airet::testing;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

const reasoner::Violation* find(const reasoner::Action& a, const std::string& constraint) {
  for (const auto& v : a.violations)
    if (v.constraint == constraint) return &v;
  return nullptr;
}

}  // namespace

TEST(WorldAgreement, TheFaceEachGripperTakesIsTheSimulatorsRule) {
  const sim::World world = sim::load_world(source_path("worlds/airlab/world.yaml"));
  auto kb = load_airlab();
  // Limits no product meets, so that every pick reports the face its constraint compared.
  kb.set(kb.require("VacuumGripTiago2"), kb.require("airet:gripMinWidth"),
         knowledge::Value::number(10.0));
  kb.set(kb.require("ServoGripRightTiago2"), kb.require("airet:gripMaxWidth"),
         knowledge::Value::number(0.0));
  reasoner::Reasoner r(kb);
  int compared = 0;
  for (const sim::Product& p : world.products) {
    const auto answer = r.reason(pick("Tiago2", p.name));
    const auto left = action_on(answer, "left"), right = action_on(answer, "right");
    const auto* vacuum = find(left, "VacuumGripperMinWidth");
    const auto* servo = find(right, "ServoGripperMaxWidth");
    ASSERT_NE(vacuum, nullptr) << p.name;
    ASSERT_NE(servo, nullptr) << p.name;
    EXPECT_DOUBLE_EQ(*vacuum->value, sim::gripped_face(p, sim::GripperType::vacuum)) << p.name;
    EXPECT_DOUBLE_EQ(*servo->value, sim::gripped_face(p, sim::GripperType::servo_electric))
        << p.name;
    ++compared;
  }
  EXPECT_EQ(compared, 6);
  // The rule matters: a product whose depth is its smaller side.
  sim::Product flat;
  flat.width = 0.14;
  flat.depth = 0.03;
  EXPECT_DOUBLE_EQ(sim::gripped_face(flat, sim::GripperType::vacuum), 0.03);
  EXPECT_DOUBLE_EQ(sim::gripped_face(flat, sim::GripperType::servo_electric), 0.14);
}

TEST(WorldAgreement, ProductsMaterialsAndSealableMaterials) {
  const sim::World world = sim::load_world(source_path("worlds/airlab/world.yaml"));
  auto kb = load_airlab();
  for (const sim::Product& p : world.products) {
    const auto id = kb.require(p.name);
    EXPECT_DOUBLE_EQ(kb.number(id, kb.require("airet:width")).value(), p.width) << p.name;
    EXPECT_DOUBLE_EQ(kb.number(id, kb.require("airet:depth")).value(), p.depth) << p.name;
    EXPECT_DOUBLE_EQ(kb.number(id, kb.require("airet:height")).value(), p.height) << p.name;
    EXPECT_DOUBLE_EQ(kb.number(id, kb.require("airet:mass")).value(), p.mass) << p.name;
    const auto material = kb.object(id, kb.require("airet:hasMaterial"));
    EXPECT_EQ(lower(std::string(kb.local_name(material))), p.material) << p.name;
  }
  for (const auto& robot : world.robots)
    for (const auto& arm : robot.arms) {
      if (arm.gripper.type != sim::GripperType::vacuum) continue;
      std::vector<std::string> sealed;
      for (auto m : kb.objects(kb.require(arm.gripper.name), kb.require("airet:sealsMaterial")))
        sealed.push_back(lower(std::string(kb.local_name(m))));
      auto surfaces = arm.gripper.holds_surfaces;
      std::sort(sealed.begin(), sealed.end());
      std::sort(surfaces.begin(), surfaces.end());
      EXPECT_EQ(sealed, surfaces) << arm.gripper.name;
    }
}

TEST(WorldAgreement, SlotsTheirSizeAndWhatStandsInThem) {
  const sim::World world = sim::load_world(source_path("worlds/airlab/world.yaml"));
  auto kb = load_airlab();
  const auto has_slot = kb.require("airet:hasSlot");
  const auto occupied_by = kb.require("airet:occupiedBy");
  std::size_t slots = 0;
  for (const sim::Place& place : world.places) {
    const auto p = kb.require(place.name);
    EXPECT_EQ(kb.objects(p, has_slot).size(), place.slots.size()) << place.name;
    for (sim::Index i : place.slots) {
      const sim::Slot& s = world.slots[i];
      const auto id = kb.require(s.name);
      const auto in = kb.objects(p, has_slot);
      EXPECT_NE(std::find(in.begin(), in.end(), id), in.end()) << s.name;
      EXPECT_DOUBLE_EQ(kb.number(id, kb.require("airet:width")).value(), s.width) << s.name;
      EXPECT_DOUBLE_EQ(kb.number(id, kb.require("airet:height")).value(), s.height) << s.name;
      EXPECT_DOUBLE_EQ(kb.number(id, kb.require("airet:depth")).value(), s.depth) << s.name;
      std::string occupant;
      for (const sim::Product& product : world.products)
        if (product.slot == i) occupant = product.name;
      const auto known = kb.object(id, occupied_by);
      EXPECT_EQ(known == knowledge::kNoTerm ? std::string() : std::string(kb.local_name(known)),
                occupant)
          << s.name;
      ++slots;
    }
  }
  EXPECT_EQ(slots, world.slots.size());
}
