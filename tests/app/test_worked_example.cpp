// The worked example store of docs/ontology.md (worlds/airlab-tiago3: Tiago3 with a servo gripper
// left and a vacuum gripper right, a new product and shelf) loads, passes `kb check`, agrees with
// its world, and reasons like Tiago2 (vacuum left, servo right) with the sides swapped.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

using airet::testing::run_cli;
using airet::testing::source_path;

namespace {

std::vector<std::string> with_kb(std::vector<std::string> args) {
  for (const char* p : {"ontology", "worlds/airlab-tiago3"}) {
    args.push_back("--kb");
    args.push_back(source_path(p).string());
  }
  return args;
}

nlohmann::json reason(const std::string& robot, const std::string& object) {
  const auto r = run_cli(
      with_kb({"reason", "--robot", robot, "--task", "pick", "--object", object, "--json"}));
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

const nlohmann::json& on_side(const nlohmann::json& answer, const std::string& side) {
  for (const auto& a : answer["actions"])
    if (a["side"] == side) return a;
  throw std::runtime_error("no action on side " + side);
}

}  // namespace

TEST(WorkedExample, PassesKbCheck) {
  const auto r = run_cli(with_kb({"kb", "check", "--no-dl"}));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(": 0 error(s)"), std::string::npos) << r.out;
}

TEST(WorkedExample, BothArmsCanPickTheNewJar) {
  const auto answer = reason("Tiago3", "PeanutButter1");
  const auto& left = on_side(answer, "left");
  const auto& right = on_side(answer, "right");
  EXPECT_EQ(left["id"], "PickServoCylinderTiago3Left");
  EXPECT_EQ(left["gripper_type"], "ServoElectricGripper");
  EXPECT_EQ(right["id"], "PickVacCylinderTiago3Right");
  EXPECT_EQ(right["gripper_type"], "VacuumGripper");
  EXPECT_TRUE(left["feasible"].get<bool>()) << left.dump(2);
  EXPECT_TRUE(right["feasible"].get<bool>()) << right.dump(2);
}

TEST(WorkedExample, ReasonsLikeTiago2WithTheSidesSwapped) {
  for (const char* product : {"CerealBox1", "YoghurtBottle1", "TomatoBox1"}) {
    const auto three = reason("Tiago3", product);
    const auto two = reason("Tiago2", product);
    for (const auto& [mine, theirs] : {std::pair{"left", "right"}, std::pair{"right", "left"}}) {
      const auto& a = on_side(three, mine);
      const auto& b = on_side(two, theirs);
      EXPECT_EQ(a["action_type"], b["action_type"]) << product << " " << mine;
      EXPECT_EQ(a["feasible"], b["feasible"]) << product << " " << mine;
      EXPECT_DOUBLE_EQ(a["prior"].get<double>(), b["prior"].get<double>())
          << product << " " << mine;
    }
  }
}

TEST(WorkedExample, TheKnowledgeAgreesWithItsWorld) {
  const auto r =
      run_cli(with_kb({"sim", "check", source_path("worlds/airlab-tiago3/world.yaml").string()}));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("the knowledge agrees with the world"), std::string::npos) << r.out;
}

// A product wider in the world than in the knowledge is listed, at the line the knowledge
// states its width, and the check fails.
TEST(WorkedExample, SimCheckListsAProductWiderInTheWorld) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("airet-worked-example-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto world = dir / "world.yaml";
  std::ofstream(world) << "airet_world: 1\nextends: "
                       << source_path("worlds/airlab-tiago3/world.yaml").string() << "\n"
                       << "products:\n"
                          "  - {name: PeanutButter1, shape: cylinder, diameter: 0.09, height: "
                          "0.11, mass: 0.55, material: glass, slot: ShelfD1}\n";
  const auto r = run_cli(with_kb({"sim", "check", world.string()}));
  std::filesystem::remove_all(dir);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const std::string store = source_path("worlds/airlab-tiago3/store.ttl").string();
  EXPECT_NE(r.err.find(store + ":22: PeanutButter1 airet:width: knowledge 0.08, world 0.09"),
            std::string::npos)
      << r.err;
  // The products it no longer holds are named too.
  EXPECT_NE(r.err.find("CerealBox1 name: knowledge a product, world (none)"), std::string::npos)
      << r.err;
}

// A mass and a gripper limit that disagree are listed too, each at the line of the knowledge.
TEST(WorkedExample, SimCheckListsAMassAndAGripperLimitThatDisagree) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("airet-worked-example-limits-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto world = dir / "world.yaml";
  std::ofstream(world)
      << "airet_world: 1\nextends: " << source_path("worlds/airlab-tiago3/world.yaml").string()
      << "\nproducts:\n  merge:\n"
         "    - {name: PeanutButter1, shape: cylinder, diameter: 0.08, height: 0.11, mass: 0.65,\n"
         "       material: glass, slot: ShelfD1}\n"
         "robots:\n"
         "  - name: Tiago3\n"
         "    start: Home\n"
         "    mobile_base: {name: MobileBaseTiago3, speed: 0.5}\n"
         "    torso: {name: TorsoTiago3, reach_min: 0.40, reach_max: 1.50}\n"
         "    arms:\n"
         "      - name: RightArmTiago3\n"
         "        side: right\n"
         "        payload: 2.0\n"
         "        gripper: {name: VacuumGripTiago3, type: vacuum, min_contact_width: 0.04,\n"
         "                  payload: 1.0, holds_surfaces: [cardboard, plastic, glass]}\n"
         "      - name: LeftArmTiago3\n"
         "        side: left\n"
         "        payload: 2.0\n"
         "        gripper: {name: ServoGripLeftTiago3, type: servo_electric, max_opening: 0.20,\n"
         "                  payload: 1.5}\n";
  const auto r = run_cli(with_kb({"sim", "check", world.string()}));
  std::filesystem::remove_all(dir);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const std::string store = source_path("worlds/airlab-tiago3/store.ttl").string();
  const std::string robot = source_path("worlds/airlab-tiago3/robot.ttl").string();
  EXPECT_NE(r.err.find(store + ":25: PeanutButter1 airet:mass: knowledge 0.55, world 0.65"),
            std::string::npos)
      << r.err;
  EXPECT_NE(
      r.err.find(robot + ":95: ServoGripLeftTiago3 airet:gripMaxWidth: knowledge 0.15, world 0.2"),
      std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("disagrees with the world in 2 place(s)"), std::string::npos) << r.out;
}
