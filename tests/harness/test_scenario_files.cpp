// Malformed scenario files are rejected with the file, the line and what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "airet/harness/scenario.hpp"
#include "support/run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using airet::testing::source_path;

std::string error_of(const std::string& yaml) {
  const fs::path dir = source_path("scenarios");
  const fs::path file =
      fs::temp_directory_path() / ("airet-scenario-" + std::to_string(::getpid()) + ".yaml");
  // Paths in the scenario are relative to its file: point them at the repository.
  std::string text = yaml;
  for (std::size_t at; (at = text.find("@DIR@")) != std::string::npos;)
    text.replace(at, 5, dir.string());
  std::ofstream(file) << text;
  try {
    (void)airet::harness::load_scenario(file);
  } catch (const std::exception& e) {
    fs::remove(file);
    return e.what();
  }
  fs::remove(file);
  return "";
}

const std::string kValid =
    "id: X\nframework: airet\nrobot: Tiago1\ntask: pick CerealBox1\n"
    "tree: @DIR@/../trees/pick.xml\nworld: @DIR@/../worlds/airlab/world.yaml\n"
    "knowledge: [@DIR@/../ontology, @DIR@/../worlds/airlab]\n";

TEST(ScenarioFiles, AValidFileLoads) {
  EXPECT_EQ(error_of(kValid), "");
}

TEST(ScenarioFiles, UnknownKeyIsNamedWithItsLine) {
  const auto e = error_of(kValid + "colour: blue\n");
  EXPECT_NE(e.find(":8: unknown key 'colour'"), std::string::npos) << e;
}

TEST(ScenarioFiles, UnknownFrameworkIsRejected) {
  auto yaml = kValid;
  yaml.replace(yaml.find("airet\n"), 5, "magic");
  const auto e = error_of(yaml);
  EXPECT_NE(e.find(":2: framework must be 'airet' or 'baseline'"), std::string::npos) << e;
}

TEST(ScenarioFiles, MissingTreeFileIsNamed) {
  auto yaml = kValid;
  yaml.replace(yaml.find("pick.xml"), 8, "nope.xml");
  const auto e = error_of(yaml);
  EXPECT_NE(e.find(":5: file not found"), std::string::npos) << e;
  EXPECT_NE(e.find("nope.xml"), std::string::npos) << e;
}

TEST(ScenarioFiles, MissingRequiredKeyIsNamed) {
  auto yaml = kValid;
  yaml.erase(yaml.find("robot: Tiago1\n"), 14);
  EXPECT_NE(error_of(yaml).find("missing required key 'robot'"), std::string::npos);
}

TEST(ScenarioFiles, MalformedTaskAndBudgetAreRejected) {
  auto yaml = kValid;
  yaml.replace(yaml.find("pick CerealBox1"), 15, "juggle");
  EXPECT_NE(error_of(yaml).find(":4: task must be"), std::string::npos);
  EXPECT_NE(error_of(kValid + "time_budget: -3\n").find("time_budget must be positive"),
            std::string::npos);
  EXPECT_NE(error_of(kValid + "seed: many\n").find("'seed' has the wrong type"), std::string::npos);
}

TEST(ScenarioFiles, AnExpectedActionSpeaksTheSharedVocabulary) {
  const auto ok =
      kValid + "expect:\n  first_action: {task: idle}\n  last_action: {outcome: declined}\n";
  EXPECT_EQ(error_of(ok), "");
  const auto task = error_of(kValid + "expect:\n  first_action: {task: juggle, side: left}\n");
  EXPECT_NE(task.find(":9: task is pick, place, move or idle, not 'juggle'"), std::string::npos)
      << task;
  const auto outcome = error_of(kValid + "expect:\n  last_action: {outcome: succeeded}\n");
  EXPECT_NE(outcome.find(":9: outcome is success, fail or declined, not 'succeeded'"),
            std::string::npos)
      << outcome;
}

TEST(ScenarioFiles, YamlSyntaxErrorHasALine) {
  const auto e = error_of(kValid + "expect: {result: [\n");
  EXPECT_NE(e.find("airet-scenario-"), std::string::npos) << e;
  EXPECT_NE(e.find(":9:"), std::string::npos) << e;
}

TEST(ScenarioFiles, EveryBundledScenarioLoads) {
  const auto all = airet::harness::load_scenarios(source_path("scenarios"));
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(all.front().id, "1-A");
  EXPECT_EQ(all.back().id, "4-B");
}

}  // namespace
