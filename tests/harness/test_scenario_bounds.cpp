// Bad scenario files are named and bounded: YAML shapes yaml-cpp cannot convert, duplicate keys,
// an unknown robot, empty or over-long file names and files too large to read, each with the
// scenario's file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "airet/harness/scenario.hpp"
#include "support/run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using airet::testing::source_path;

fs::path scratch_file() {
  return fs::temp_directory_path() /
         ("airet-scenario-bounds-" + std::to_string(::getpid()) + ".yaml");
}

// The error load_scenario gives for `yaml` ("" when it loads), and the line it names.
std::string error_of(const std::string& yaml, int* line = nullptr) {
  std::string text = yaml;
  for (std::size_t at; (at = text.find("@DIR@")) != std::string::npos;)
    text.replace(at, 5, source_path("scenarios").string());
  const fs::path file = scratch_file();
  std::ofstream(file) << text;
  std::string what;
  try {
    (void)airet::harness::load_scenario(file);
  } catch (const airet::Error& e) {
    what = e.what();
    if (line != nullptr) *line = e.location() ? e.location()->line : -1;
    EXPECT_EQ(what.rfind(file.string() + ":", 0), 0u) << what;
  }
  fs::remove(file);
  return what;
}

const std::string kValid =
    "id: X\nframework: airet\nrobot: Tiago1\ntask: pick CerealBox1\n"
    "tree: @DIR@/../trees/pick.xml\nworld: @DIR@/../worlds/airlab/world.yaml\n"
    "knowledge: [@DIR@/../ontology, @DIR@/../worlds/airlab]\n";

std::string with(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(ScenarioBounds, TheValidFileLoads) {
  EXPECT_EQ(error_of(kValid), "");
}

TEST(ScenarioBounds, ADuplicateKeyIsRefusedWithItsLine) {
  int line = 0;
  const auto e = error_of(kValid + "robot: Tiago2\n", &line);
  EXPECT_NE(e.find("duplicate key 'robot' in a scenario"), std::string::npos) << e;
  EXPECT_EQ(line, 8);
  const auto nested = error_of(kValid + "expect: {result: success, result: fail}\n");
  EXPECT_NE(nested.find("duplicate key 'result' in expect"), std::string::npos) << nested;
}

TEST(ScenarioBounds, AComplexKeyIsNamedWithItsLine) {
  int line = 0;
  const auto e = error_of(kValid + "? [a, b]\n: 1\n", &line);
  EXPECT_NE(e.find("a key in a scenario must be a single word"), std::string::npos) << e;
  EXPECT_EQ(line, 8);
}

TEST(ScenarioBounds, AListWhereAValueBelongsIsNamedWithItsLine) {
  int line = 0;
  auto e = error_of(kValid + "baseline_order: [[left], right]\n", &line);
  EXPECT_NE(e.find("a side must be a single value"), std::string::npos) << e;
  EXPECT_EQ(line, 8);
  e = error_of(kValid + "blackboard: {object: [a, b]}\n", &line);
  EXPECT_NE(e.find("blackboard value of 'object' must be a single value"), std::string::npos) << e;
  e = error_of(with(kValid, "knowledge: [@DIR@/../ontology,", "knowledge: [[x],"), &line);
  EXPECT_NE(e.find("a 'knowledge' entry must be a single value"), std::string::npos) << e;
  EXPECT_EQ(line, 7);
  e = error_of(kValid + "seed: [1]\n", &line);
  EXPECT_NE(e.find("'seed' must be a single value"), std::string::npos) << e;
}

TEST(ScenarioBounds, AnUnknownRobotNamesTheScenarioLine) {
  int line = 0;
  const auto e = error_of(with(kValid, "robot: Tiago1", "robot: Tiago9"), &line);
  EXPECT_NE(e.find("no robot 'Tiago9' in the world"), std::string::npos) << e;
  EXPECT_NE(e.find("Tiago1, Tiago2"), std::string::npos) << e;
  EXPECT_EQ(line, 3);
}

TEST(ScenarioBounds, AnEmptyOrOverLongTreeIsRefusedCleanly) {
  int line = 0;
  auto e = error_of(with(kValid, "tree: @DIR@/../trees/pick.xml", "tree: \"\""), &line);
  EXPECT_NE(e.find("'tree' must name a file, not be empty"), std::string::npos) << e;
  EXPECT_EQ(line, 5);
  e = error_of(with(kValid, "tree: @DIR@/../trees/pick.xml", "tree: " + std::string(300, 'a')),
               &line);
  EXPECT_NE(e.find("'tree' has a file name of 300 characters, more than 255"), std::string::npos)
      << e;
  EXPECT_LT(e.size(), 400u);
  e = error_of(with(kValid, "tree: @DIR@/../trees/pick.xml", "tree: " + std::string(5000, 'a')));
  EXPECT_NE(e.find("'tree' names a path of 5000 characters, more than 4096"), std::string::npos)
      << e.substr(0, 300);
  e = error_of(with(kValid, "tree: @DIR@/../trees/pick.xml", "tree: @DIR@"));
  EXPECT_NE(e.find("'tree': not a file"), std::string::npos) << e;
}

TEST(ScenarioBounds, AnOverLongValueIsQuotedShortened) {
  const auto e =
      error_of(with(kValid, "framework: airet", "framework: " + std::string(1 << 19, 'z')));
  EXPECT_NE(e.find("framework must be 'airet' or 'baseline'"), std::string::npos)
      << e.substr(0, 300);
  EXPECT_NE(e.find("(524288 bytes)"), std::string::npos) << e.substr(0, 300);
  EXPECT_LT(e.size(), 400u);
}

TEST(ScenarioBounds, AFileTooLargeIsRefusedBeforeReading) {
  const fs::path file = scratch_file();
  {
    std::ofstream out(file);
    out << "# " << std::string(std::size_t{2} << 20, 'x') << '\n';
  }
  try {
    (void)airet::harness::load_scenario(file);
    ADD_FAILURE() << "accepted";
  } catch (const airet::Error& e) {
    EXPECT_NE(std::string(e.what()).find("larger than a scenario file may be (1 MiB)"),
              std::string::npos)
        << e.what();
  }
  fs::remove(file);
  EXPECT_THROW((void)airet::harness::load_scenario("/dev/zero"), airet::Error);
}

}  // namespace
