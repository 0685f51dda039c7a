#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "airet/bayes/network.hpp"

using namespace airet::bayes;

TEST(BayesNetwork, ValidNetworkPassesAndOrdersParentsFirst) {
  Network net;
  const auto rain = net.add_boolean("rain");
  const auto wet = net.add_boolean("wet");
  net.set_cpt(wet, {rain}, {0.9, 0.1, 0.2, 0.8});
  net.set_cpt(rain, {}, {0.7, 0.3});
  EXPECT_NO_THROW(net.validate());
  const auto order = net.topological_order();
  ASSERT_EQ(order.size(), 2u);
  EXPECT_EQ(order[0], rain);
  EXPECT_EQ(order[1], wet);
  EXPECT_EQ(net.find("wet"), wet);
  EXPECT_FALSE(net.find("snow").has_value());
}

TEST(BayesNetwork, RejectsProbabilityOutsideUnitInterval) {
  Network net;
  const auto a = net.add_boolean("a");
  net.set_cpt(a, {}, {-0.1, 1.1});
  try {
    net.validate();
    FAIL() << "expected ValidationError";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("'a'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0, 1]"), std::string::npos) << e.what();
  }
}

TEST(BayesNetwork, RejectsRowNotSummingToOneNamingTheRow) {
  Network net;
  const auto a = net.add_boolean("a");
  const auto b = net.add_boolean("b");
  net.set_cpt(a, {}, {0.5, 0.5});
  net.set_cpt(b, {a}, {0.5, 0.5, 0.3, 0.3});
  try {
    net.validate();
    FAIL() << "expected ValidationError";
  } catch (const ValidationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'b'"), std::string::npos) << what;
    EXPECT_NE(what.find("row 1"), std::string::npos) << what;
  }
}

TEST(BayesNetwork, RejectsWrongTableSizeAndMissingCpt) {
  Network net;
  const auto a = net.add_boolean("a");
  EXPECT_THROW(net.set_cpt(a, {}, {1.0}), ValidationError);
  EXPECT_THROW(net.validate(), ValidationError);  // a has no CPT yet
  EXPECT_THROW(net.add_boolean("a"), ValidationError);
  EXPECT_THROW(net.add_variable("empty", {}), ValidationError);
}

TEST(BayesNetwork, NamesTheCycle) {
  Network net;
  const auto a = net.add_boolean("battery");
  const auto b = net.add_boolean("arm");
  const auto c = net.add_boolean("servo");
  const auto d = net.add_boolean("outside");
  net.set_cpt(d, {}, {0.5, 0.5});
  net.set_cpt(a, {c}, {0.5, 0.5, 0.5, 0.5});
  net.set_cpt(b, {a, d}, {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5});
  net.set_cpt(c, {b}, {0.5, 0.5, 0.5, 0.5});
  try {
    net.validate();
    FAIL() << "expected CycleError";
  } catch (const CycleError& e) {
    const auto& cycle = e.cycle();
    ASSERT_EQ(cycle.size(), 4u);
    EXPECT_EQ(cycle.front(), cycle.back());
    for (const char* name : {"battery", "arm", "servo"})
      EXPECT_NE(std::find(cycle.begin(), cycle.end(), name), cycle.end()) << name;
    EXPECT_EQ(std::find(cycle.begin(), cycle.end(), "outside"), cycle.end());
    EXPECT_NE(std::string(e.what()).find("->"), std::string::npos);
  }
}

TEST(BayesNetwork, RejectsSelfLoopAndDuplicateParent) {
  Network net;
  const auto a = net.add_boolean("a");
  net.set_cpt(a, {a}, {0.5, 0.5, 0.5, 0.5});
  EXPECT_THROW(net.validate(), CycleError);
  Network other;
  const auto x = other.add_boolean("x");
  const auto y = other.add_boolean("y");
  other.set_cpt(x, {}, {0.5, 0.5});
  other.set_cpt(y, {x, x}, std::vector<double>(8, 0.5));
  EXPECT_THROW(other.validate(), ValidationError);
}
