#include <gtest/gtest.h>

#include "airet/bt/script.hpp"

using namespace airet::bt;

namespace {
struct ScriptFixture : ::testing::Test {
  ScriptEnvironment env{Blackboard::create(),
                        std::make_shared<ScriptingEnums>(ScriptingEnums{{"RED", 1}, {"GREEN", 2}})};
  Any run(const std::string& code) { return runScript(code, env); }
};
}  // namespace

TEST_F(ScriptFixture, IntegerLiteralsStayIntegersButArithmeticGivesDoubles) {
  run("a := 5");
  EXPECT_TRUE(env.vars->getAny("a").isIntegral());
  EXPECT_EQ(env.vars->getAny("a").toString(), "5");
  run("b := 1 + 2");
  EXPECT_FALSE(env.vars->getAny("b").isIntegral());
  EXPECT_EQ(env.vars->getAny("b").toString(), "3.000000");
  // += keeps the integer type of the entry
  run("a += 2");
  EXPECT_EQ(env.vars->getAny("a").toString(), "7");
}

TEST_F(ScriptFixture, PrecedenceAndParentheses) {
  EXPECT_DOUBLE_EQ(run("2 + 3 * 4").cast<double>(), 14);
  EXPECT_DOUBLE_EQ(run("(2 + 3) * 4").cast<double>(), 20);
  EXPECT_DOUBLE_EQ(run("10 - 4 - 3").cast<double>(), 3);
  EXPECT_DOUBLE_EQ(run("-2 * 3").cast<double>(), -6);
  EXPECT_DOUBLE_EQ(run("6 & 3").cast<double>(), 2);
  EXPECT_DOUBLE_EQ(run("6 | 1 ^ 2").cast<double>(), 5);
}

TEST_F(ScriptFixture, ComparisonChainsAndLogic) {
  EXPECT_TRUE(scriptResultIsTrue(run("1 < 2 < 3")));
  EXPECT_FALSE(scriptResultIsTrue(run("1 < 3 < 2")));
  EXPECT_TRUE(scriptResultIsTrue(run("1 == 1 && 2 != 3")));
  EXPECT_TRUE(scriptResultIsTrue(run("false || true")));
  EXPECT_FALSE(scriptResultIsTrue(run("!true")));
  EXPECT_TRUE(scriptResultIsTrue(run("0.1 + 0.2 == 0.3")));  // float-epsilon equality
}

TEST_F(ScriptFixture, StringsConcatenationAndTernary) {
  run("s := 'ab'; t := \"cd\"");
  EXPECT_EQ(run("s .. t").cast<std::string>(), "abcd");
  EXPECT_EQ(run("s + t").cast<std::string>(), "abcd");
  EXPECT_EQ(run("'n=' .. 3").cast<std::string>(), "n=3");
  EXPECT_EQ(run("x := 2 > 1 ? 'yes' : 'no'").cast<std::string>(), "yes");
  EXPECT_TRUE(scriptResultIsTrue(run("s == 'ab'")));
  run("s += 'x'");
  EXPECT_EQ(env.vars->get<std::string>("s").value(), "abx");
}

TEST_F(ScriptFixture, EnumsAndRootBlackboard) {
  run("color := GREEN");
  EXPECT_DOUBLE_EQ(env.vars->get<double>("color").value(), 2);
  EXPECT_TRUE(scriptResultIsTrue(run("color == GREEN")));
  auto child = Blackboard::create(env.vars);
  ScriptEnvironment child_env{child, env.enums};
  runScript("@top := 42", child_env);
  EXPECT_EQ(env.vars->get<int>("top").value(), 42);
  EXPECT_FALSE(child->getEntry("missing"));
}

TEST_F(ScriptFixture, RuntimeErrors) {
  EXPECT_THROW(run("undefined_var + 1"), RuntimeError);
  EXPECT_THROW(run("nope = 3"), RuntimeError);  // '=' needs an existing entry
  run("s := 'a'");
  EXPECT_THROW(run("s - 1"), RuntimeError);
  EXPECT_THROW(run("s -= 1"), RuntimeError);
}

TEST(ScriptParse, SyntaxErrorsAreReportedWithColumn) {
  for (const char* bad : {"a := ", "1 +", "(1 + 2", "a := 'unterminated", "3 = 4", "5abc",
                          "a := 1 ? 2", "-1 & 2", "a := b := 1", "#"}) {
    auto r = parseScript(bad);
    EXPECT_FALSE(r) << bad;
    if (!r) {
      EXPECT_NE(r.error().find("column"), std::string::npos) << r.error();
    }
  }
  EXPECT_TRUE(parseScript("a := 1; b := 2;"));
  EXPECT_TRUE(parseScript("x := (a & 1) + 2"));
  EXPECT_TRUE(parseScript("0x1F + 2.5e1"));
}
