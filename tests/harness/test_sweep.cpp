// Thesis §4-3, Figures 4-6 and 4-7, recomputed with the engine.
#include <gtest/gtest.h>

#include "airet/harness/sweep.hpp"

namespace {

using airet::harness::compute_sweep;
using airet::harness::Figure;

std::size_t index_of(const airet::harness::Sweep& s, const std::string& name) {
  for (std::size_t i = 0; i < s.actions.size(); ++i)
    if (s.actions[i] == name) return i;
  ADD_FAILURE() << "no action " << name;
  return 0;
}

TEST(Sweep, IdleAndPickingCrossNearTheThesisThreshold_4_7) {
  const auto s = compute_sweep(Figure::Together4_7);
  ASSERT_TRUE(s.crossing.has_value());
  EXPECT_NEAR(*s.crossing, 0.37, 0.01);  // the thesis's purple asterisk
  const auto idle = index_of(s, "idle");
  EXPECT_EQ(s.chosen[10], idle);  // E = 0.10: stay idle
  EXPECT_NE(s.chosen[90], idle);  // E = 0.90: pick
}

TEST(Sweep, PlaceIsNeverPreferredToIdle) {
  for (auto figure : {Figure::Together4_7, Figure::Opposite4_6}) {
    const auto s = compute_sweep(figure);
    const auto idle = index_of(s, "idle"), place = index_of(s, "place");
    for (const auto& q : s.q_pi) EXPECT_LT(q[place], q[idle]);
  }
}

TEST(Sweep, PicksSwapHalfWay_4_6) {
  const auto s = compute_sweep(Figure::Opposite4_6);
  ASSERT_TRUE(s.crossing.has_value());
  EXPECT_NEAR(*s.crossing, 0.5, 1e-6);
  EXPECT_EQ(s.chosen.front(), index_of(s, "pickRight"));
  EXPECT_EQ(s.chosen.back(), index_of(s, "pickLeft"));
  for (const auto& q : s.q_pi) {
    double sum = 0;
    for (double v : q) sum += v;
    EXPECT_NEAR(sum, 1.0, 1e-9);
  }
}

TEST(Sweep, SvgHasAxesLegendAndTheCrossing) {
  const auto svg = airet::harness::sweep_svg(compute_sweep(Figure::Together4_7));
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  for (const char* text :
       {"q(π)", "iteration", "idle", "pickLeft", "pickRight", "place", "✱ E = 0.37"})
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  const auto csv = airet::harness::sweep_csv(compute_sweep(Figure::Together4_7));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 102);  // header + 101 points
}

}  // namespace
