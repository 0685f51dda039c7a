// The shared vocabulary (include/airet/vocabulary.hpp): every value has one spelling, and the
// spelling reads back as the same value.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "airet/vocabulary.hpp"

namespace {

template <class E>
void expect_round_trip() {
  const auto& names = airet::Spelling<E>::names;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto value = static_cast<E>(i);
    EXPECT_EQ(airet::to_string(value), names[i]);
    const auto back = airet::from_string<E>(names[i]);
    ASSERT_TRUE(back.has_value()) << names[i];
    EXPECT_EQ(*back, value) << names[i];
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(names[i], names[j]) << "spelled twice";
  }
  EXPECT_FALSE(airet::from_string<E>("no such word").has_value());
  EXPECT_EQ(airet::to_string(static_cast<E>(names.size())), "");  // out of range: no spelling
}

TEST(Vocabulary, EveryValueReadsBackAsItself) {
  expect_round_trip<airet::Task>();
  expect_round_trip<airet::Side>();
  expect_round_trip<airet::Outcome>();
  expect_round_trip<airet::EventKind>();
  expect_round_trip<airet::FaultKind>();
  expect_round_trip<airet::SkillKind>();
}

TEST(Vocabulary, TheSpellingsTheJsonContractsUse) {
  EXPECT_EQ(airet::to_string(airet::Task::pick), "pick");
  EXPECT_EQ(airet::to_string(airet::Task::idle), "idle");
  EXPECT_EQ(airet::to_string(airet::Side::left), "left");
  EXPECT_EQ(airet::to_string(airet::Side::none), "");
  EXPECT_EQ(airet::to_string(airet::Outcome::fail), "fail");
  EXPECT_EQ(airet::to_string(airet::Outcome::declined), "declined");
  EXPECT_EQ(airet::to_string(airet::EventKind::knowledge), "knowledge");
  EXPECT_EQ(airet::to_string(airet::FaultKind::overheated), "overheated");
  EXPECT_EQ(airet::to_string(airet::SkillKind::move_to_reach), "move_to_reach");
  static_assert(airet::to_string(airet::Task::move) == "move", "usable at compile time");
}

TEST(Vocabulary, CaseMattersExceptForSkillNodeNames) {
  EXPECT_FALSE(airet::from_string<airet::Task>("Pick").has_value());
  EXPECT_FALSE(airet::from_string<airet::Side>("Left").has_value());
  EXPECT_EQ(airet::from_string<airet::Side>(""), airet::Side::none);
  EXPECT_EQ(airet::skill_kind_from_name("pick"), airet::SkillKind::pick);
  EXPECT_EQ(airet::skill_kind_from_name("MoveBase"), airet::SkillKind::move_base);
  EXPECT_EQ(airet::skill_kind_from_name("MoveToReach"), airet::SkillKind::move_to_reach);
  EXPECT_FALSE(airet::skill_kind_from_name("movebase").has_value());
  EXPECT_FALSE(airet::skill_kind_from_name("").has_value());
}

}  // namespace
