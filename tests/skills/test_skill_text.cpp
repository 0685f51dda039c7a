// The skills room's text and JSON forms: a skill request as the command line writes it, a fault
// signal as JSON.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "airet/skills/fault_signal.hpp"
#include "airet/skills/skill.hpp"

using namespace airet::skills;

TEST(SkillRequest, ParsedFromTheCommandLineForm) {
  const auto r = parse_skill_request("pick:arm=RightArmTiago1,object=CerealBox1");
  EXPECT_EQ(r.skill, "pick");
  ASSERT_EQ(r.parameters.size(), 2U);
  EXPECT_EQ(*r.parameter("arm"), "RightArmTiago1");
  EXPECT_EQ(*r.parameter("object"), "CerealBox1");
  EXPECT_EQ(parse_skill_request("idle").skill, "idle");
  EXPECT_TRUE(parse_skill_request("idle").parameters.empty());
  EXPECT_EQ(*parse_skill_request("x:k=a=b").parameter("k"), "a=b");  // the first '=' splits
  for (const char* bad : {"pick:arm", "pick:", "pick:arm=A,", "pick:arm=A,,object=B"}) {
    try {
      (void)parse_skill_request(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "expected key=value in '" + std::string(bad) + "'");
    }
  }
}

TEST(FaultSignal, WrittenAsJsonWithItsKindSpelledOnce) {
  const FaultSignal signal{"ServomotorLeftTiago1", airet::FaultKind::overheated, 0.75, 12.5};
  const nlohmann::json j = signal;
  EXPECT_EQ(j.dump(),
            R"({"component":"ServomotorLeftTiago1","confidence":0.75,"kind":"overheated",)"
            R"("time":12.5})");
  const nlohmann::ordered_json ordered = signal;  // the order it is written in
  EXPECT_EQ(ordered.dump(),
            R"({"component":"ServomotorLeftTiago1","kind":"overheated","confidence":0.75,)"
            R"("time":12.5})");
}
