#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "sim_support.hpp"

using airet::sim::testing::airlab;
using airet::testing::run_cli;

TEST(SimCli, CheckAcceptsTheAirlabWorlds) {
  for (const char* f : {"world.yaml", "world-left-servomotor-fault.yaml", "world-noisy.yaml"}) {
    const auto r = run_cli({"sim", "check", airlab(f)});
    EXPECT_EQ(r.status, 0) << f << r.err;
    EXPECT_NE(r.out.find("valid world 'airlab'"), std::string::npos) << r.out;
  }
  const auto r = run_cli({"sim", "check", airlab("world-left-servomotor-fault.yaml"), "--json"});
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_EQ(j["products"], 6);
  EXPECT_EQ(j["faults"][0], "ServomotorLeftTiago1");
  EXPECT_EQ(j["robots"][1]["arms"][0]["gripper_type"], "vacuum");
}

TEST(SimCli, CheckRejectsABadWorldWithFileAndLine) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("airet-bad-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << airet::sim::testing::replace_in(airet::sim::testing::tiny_world,
                                                         "seed: 7\n", "seed: 7\nsmell: fresh\n");
  const auto r = run_cli({"sim", "check", path.string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(path.string() + ":4: unknown key 'smell'"), std::string::npos) << r.err;
  const auto j = run_cli({"sim", "check", path.string(), "--json"});
  EXPECT_EQ(j.status, 1);
  const auto doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc["error"]["kind"], "world");  // the one --json error shape
  EXPECT_EQ(doc["error"]["file"], path.string());
  EXPECT_EQ(doc["error"]["line"], 4);
  std::filesystem::remove(path);
  EXPECT_EQ(run_cli({"sim", "check"}).status, 2);
}

TEST(SimCli, RunExecutesSkillsAndReportsTheTruth) {
  const auto r = run_cli({"sim", "run", airlab(), "--robot", "Tiago1", "--json", "--skill",
                          "move_to_reach:object=CerealBox1", "--skill",
                          "pick:arm=RightArmTiago1,object=CerealBox1"});
  EXPECT_EQ(r.status, 1);  // the pick failed
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["steps"][0]["state"], "succeeded");
  EXPECT_EQ(j["steps"][1]["cause"], "object_tipped");
  EXPECT_EQ(j["products"]["CerealBox1"]["pose"], "tipped");
  const auto ok =
      run_cli({"sim", "run", airlab(), "--robot", "Tiago2", "--seed", "3", "--skill",
               "move_to_reach:object=TeaBox1", "--skill", "pick:arm=left,object=TeaBox1"});
  EXPECT_EQ(ok.status, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("pick of TeaBox1 with LeftArmTiago2: succeeded"), std::string::npos)
      << ok.out;
}
