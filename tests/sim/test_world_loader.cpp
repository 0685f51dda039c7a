#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim_support.hpp"

using namespace airet::sim;
using namespace airet::sim::testing;

TEST(WorldLoader, ReadsTheAirlabStoreWithTheSharedNames) {
  const World w = load_world(airlab());
  EXPECT_EQ(w.name, "airlab");
  ASSERT_EQ(w.robots.size(), 2u);
  for (const char* p :
       {"CerealBox1", "TomatoBox1", "YoghurtBottle1", "Hagelslag1", "TeaBox1", "Milk1"})
    EXPECT_NE(w.product_index(p), no_index) << p;
  for (const char* p : {"ShelfA", "ShelfB", "ShelfC", "Table1", "Basket1"})
    EXPECT_NE(w.place_index(p), no_index) << p;
  for (const char* c :
       {"ServomotorLeftTiago1", "HardwareControllerLeftTiago1", "SoftwareControllerLeftTiago1",
        "MechanicalPartsLeftTiago1", "ServomotorRightTiago2"})
    EXPECT_NE(w.component_index(c), no_index) << c;
  // Dimensions agree with the shared vocabulary (vocab.md).
  EXPECT_DOUBLE_EQ(w.products[w.product_index("CerealBox1")].width, 0.20);
  EXPECT_EQ(w.products[w.product_index("YoghurtBottle1")].shape, Shape::cylinder);
  const Robot& t1 = w.robots[w.robot_index("Tiago1")];
  EXPECT_EQ(t1.arms[0].name, "LeftArmTiago1");
  EXPECT_EQ(t1.arms[0].gripper.name, "ServoGripLeftTiago1");
  EXPECT_DOUBLE_EQ(t1.arms[0].gripper.max_opening, 0.15);
  EXPECT_LT(t1.arms[0].gripper.success_probability, t1.arms[1].gripper.success_probability);
  const Robot& t2 = w.robots[w.robot_index("Tiago2")];
  EXPECT_EQ(t2.arms[0].gripper.name, "VacuumGripTiago2");
  EXPECT_EQ(t2.arms[0].gripper.type, GripperType::vacuum);
  EXPECT_DOUBLE_EQ(t2.arms[0].gripper.min_contact_width, 0.04);
  EXPECT_EQ(t2.arms[1].gripper.name, "ServoGripRightTiago2");
  EXPECT_TRUE(w.faults.empty());
}

TEST(WorldLoader, VariantExtendsTheBaseAndReplacesSections) {
  const World w = load_world(airlab("world-left-servomotor-fault.yaml"));
  ASSERT_EQ(w.faults.size(), 1u);
  EXPECT_EQ(w.components[w.faults[0].component].name, "ServomotorLeftTiago1");
  EXPECT_EQ(w.faults[0].trigger, FaultTrigger::at_time);
  EXPECT_EQ(w.faults[0].detection.failed_attempts, 2);
  EXPECT_EQ(w.products.size(), 6u);  // taken from the base file
  const World noisy = load_world(airlab("world-noisy.yaml"));
  EXPECT_DOUBLE_EQ(noisy.perception.flip[0], 0.05);
  EXPECT_DOUBLE_EQ(noisy.perception.flip[1], 0.10);
}

TEST(WorldLoader, TravelTimeIsStraightLineOverSpeedUnlessOverridden) {
  World w = parse_world(tiny_world, "tiny.yaml");
  EXPECT_DOUBLE_EQ(w.travel_time(w.location_index("Home"), w.location_index("Shelf"), 0.5), 10.0);
  w = parse_world(tiny_with("travel:\n  - {from: Shelf, to: Home, time: 3}\n"), "tiny.yaml");
  EXPECT_DOUBLE_EQ(w.travel_time(w.location_index("Home"), w.location_index("Shelf"), 0.5), 3.0);
}

namespace {
// Expects parse_world to reject `text` with "tiny.yaml:LINE:" and `fragment` in the message.
void expect_rejected(const std::string& text, int line, const std::string& fragment) {
  try {
    parse_world(text, "tiny.yaml");
    ADD_FAILURE() << "accepted; expected: " << fragment;
  } catch (const WorldError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
    EXPECT_EQ(e.file(), "tiny.yaml");
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << what;
      EXPECT_EQ(what.rfind("tiny.yaml:" + std::to_string(line) + ": ", 0), 0u) << what;
    }
  }
}
int line_containing(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}
}  // namespace

TEST(WorldLoader, RejectsUnknownKeysWithFileAndLine) {
  std::string t = replace_in(tiny_world, "mass: 0.4, material: cardboard, slot: S2}",
                             "mass: 0.4, material: cardboard, slot: S2, colour: red}");
  expect_rejected(t, line_containing(t, "colour"), "unknown key 'colour' in product");
  expect_rejected(tiny_with("weather: sunny\n"),
                  line_containing(tiny_with("weather: sunny\n"), "weather"),
                  "unknown key 'weather' in world file");
  t = replace_in(tiny_world, "rules: {", "rules: {tip_chance: 0.5, ");
  expect_rejected(t, line_containing(t, "tip_chance"), "unknown key 'tip_chance' in rules");
}

TEST(WorldLoader, RejectsMissingRequiredValues) {
  std::string t = replace_in(tiny_world, " mass: 0.4, material: cardboard, slot: S2}",
                             " material: cardboard, slot: S2}");
  expect_rejected(t, line_containing(t, "name: Small"), "missing required key 'mass'");
  t = replace_in(tiny_world, "max_opening: 0.15, ", "");
  expect_rejected(t, line_containing(t, "name: Servo,"), "missing required key 'max_opening'");
  expect_rejected(replace_in(tiny_world, "airet_world: 1\n", ""), 1, "'airet_world'");
}

TEST(WorldLoader, RejectsImpossibleValues) {
  std::string t = replace_in(
      tiny_world,
      "width: 0.10, depth: 0.06, height: 0.15, mass: 0.4, material: cardboard, slot: S2",
      "width: -0.10, depth: 0.06, height: 0.15, mass: 0.4, material: cardboard, slot: S2");
  expect_rejected(t, line_containing(t, "-0.10"), "'width' must be > 0");
  t = replace_in(tiny_world, "place_success_probability: 1.0", "place_success_probability: 1.5");
  expect_rejected(t, line_containing(t, "place_success_probability: 1.5"), "probability in [0, 1]");
  t = replace_in(tiny_world, "success_probability: 1.0}", "success_probability: -0.1}");
  expect_rejected(t, line_containing(t, "-0.1}"), "probability in [0, 1]");
  t = replace_in(tiny_world, "mass: 0.5, material: plastic", "mass: heavy, material: plastic");
  expect_rejected(t, line_containing(t, "heavy"), "must be a finite number, not 'heavy'");
  t = replace_in(tiny_world, "side: left", "side: middle");
  expect_rejected(t, line_containing(t, "middle"), "'side' must be left or right");
  t = replace_in(tiny_world, "type: vacuum", "type: magnetic");
  expect_rejected(t, line_containing(t, "magnetic"), "expected one of servo_electric, vacuum");
}

TEST(WorldLoader, RejectsAProductLargerThanItsSlot) {
  const std::string t = replace_in(tiny_world, "width: 0.20, depth: 0.07, height: 0.30",
                                   "width: 0.20, depth: 0.07, height: 0.45");
  expect_rejected(t, line_containing(t, "name: Wide"),
                  "larger than its slot S1: height 0.45 m > 0.4 m");
}

TEST(WorldLoader, RejectsSlotsLargerThanTheirPlace) {
  std::string t = replace_in(tiny_world, "    type: basket\n    position: [0, 1]\n",
                             "    type: basket\n    position: [0, 1]\n    height: 0.3\n");
  expect_rejected(t, line_containing(t, "{name: T1"),
                  "slot T1 is larger than its place Tray: height");
  t = replace_in(tiny_world, "    type: shelf\n    position: [4, 3]\n",
                 "    type: shelf\n    position: [4, 3]\n    width: 0.8\n");
  expect_rejected(t, 0, "total width of the slots at one elevation 0.9 m > 0.8 m");
}

TEST(WorldLoader, RejectsBrokenReferencesAndDuplicates) {
  std::string t = replace_in(tiny_world, "slot: S3}", "slot: S9}");
  expect_rejected(t, line_containing(t, "S9"), "unknown slot 'S9'");
  t = replace_in(tiny_world, "slot: S3}", "slot: S2}");
  expect_rejected(t, line_containing(t, "name: Bottle"), "slot S2 is already occupied");
  t = replace_in(tiny_world, "name: Bottle", "name: Small");
  expect_rejected(t, line_containing(t, "name: Small, shape: cyl"), "declared twice");
  t = replace_in(tiny_world, "start: Home", "start: Mars");
  expect_rejected(t, line_containing(t, "Mars"), "unknown location or place 'Mars'");
  expect_rejected(tiny_with("faults:\n  - {component: Flux, at_time: 1}\n"), 0,
                  "unknown component 'Flux'");
  expect_rejected(tiny_with("faults:\n  - {component: Drive, at_time: 1, at_use: 2}\n"), 0,
                  "exactly one of");
  expect_rejected(tiny_with("faults:\n  - {component: Drive, at_use: 0}\n"), 0, "'at_use'");
}

TEST(WorldLoader, RejectsYamlSyntaxErrorsAndMissingFiles) {
  const std::string t = replace_in(tiny_world, "products:", "products: [\n");
  EXPECT_THROW(parse_world(t, "tiny.yaml"), WorldError);
  try {
    load_world("/nonexistent/world.yaml");
    FAIL();
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/world.yaml"), std::string::npos);
  }
}

TEST(WorldLoader, ErrorsInAnExtendedFileNameThatFile) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("airet-sim-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "base.yaml")
      << replace_in(tiny_world, "mass: 0.4, material: cardboard, slot: S2}",
                    "mass: -1, material: cardboard, slot: S2}");
  std::ofstream(dir / "variant.yaml") << "airet_world: 1\nextends: base.yaml\n";
  try {
    load_world(dir / "variant.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const WorldError& e) {
    EXPECT_EQ(e.file(), (dir / "base.yaml").string());
    EXPECT_GT(e.line(), 0);
  }
  std::filesystem::remove_all(dir);
}
