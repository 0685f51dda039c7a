#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "airet/bayes/inference.hpp"

using namespace airet::bayes;

namespace {

// A random DAG over n variables with 2-3 states each: variable i may have parents among 0..i-1.
Network random_network(std::mt19937& rng, std::size_t n, std::size_t max_parents) {
  Network net;
  std::uniform_int_distribution<int> card_dist(2, 3);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::string> states;
    const int card = card_dist(rng);
    for (int s = 0; s < card; ++s) states.push_back("s" + std::to_string(s));
    net.add_variable("v" + std::to_string(i), states);
  }
  std::uniform_real_distribution<double> unit(0.05, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<VariableId> parents;
    for (std::size_t j = 0; j < i; ++j)
      if (parents.size() < max_parents && std::bernoulli_distribution(0.4)(rng))
        parents.push_back(static_cast<VariableId>(j));
    std::shuffle(parents.begin(), parents.end(), rng);  // CPT layout must not assume order
    std::size_t rows = 1;
    for (VariableId p : parents) rows *= net.cardinality(p);
    const std::size_t k = net.cardinality(static_cast<VariableId>(i));
    std::vector<double> table;
    for (std::size_t r = 0; r < rows; ++r) {
      std::vector<double> row(k);
      double sum = 0;
      for (double& x : row) sum += (x = unit(rng));
      for (double x : row) table.push_back(x / sum);
    }
    net.set_cpt(static_cast<VariableId>(i), parents, table);
  }
  return net;
}

}  // namespace

TEST(BayesInference, MatchesEnumerationOnRandomNetworks) {
  std::mt19937 rng(20261214);
  int checked = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const std::size_t n = 2 + static_cast<std::size_t>(trial % 8);
    const Network net = random_network(rng, n, 3);
    std::uniform_int_distribution<std::size_t> pick_var(0, n - 1);
    std::vector<Observation> query, evidence;
    const std::size_t q_count = 1 + static_cast<std::size_t>(trial % 2);
    const std::size_t e_count = static_cast<std::size_t>(trial % 3);
    auto random_observation = [&] {
      const auto v = static_cast<VariableId>(pick_var(rng));
      std::uniform_int_distribution<std::size_t> pick_state(0, net.cardinality(v) - 1);
      return Observation{v, pick_state(rng)};
    };
    for (std::size_t i = 0; i < q_count; ++i) query.push_back(random_observation());
    for (std::size_t i = 0; i < e_count; ++i) evidence.push_back(random_observation());
    double expected = 0;
    try {
      expected = enumerate_probability(net, query, evidence);
    } catch (const ImpossibleEvidence&) {
      EXPECT_THROW(probability(net, query, evidence), ImpossibleEvidence);
      continue;
    }
    EXPECT_NEAR(probability(net, query, evidence), expected, 1e-12) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(BayesInference, MarginalsSumToOneAndMatchEnumeration) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const Network net = random_network(rng, 6, 2);
    const Observation e{0, 1};
    for (VariableId v = 0; v < net.size(); ++v) {
      const auto m = marginal(net, v, {&e, 1});
      double sum = 0;
      for (std::size_t s = 0; s < m.size(); ++s) {
        sum += m[s];
        const Observation q{v, s};
        EXPECT_NEAR(m[s], enumerate_probability(net, {&q, 1}, {&e, 1}), 1e-12);
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);
    }
  }
}

TEST(BayesInference, TextbookSprinklerPosterior) {
  // P(rain | grass wet) in the classic sprinkler network is 0.3577 (Russell & Norvig style
  // numbers).
  Network net;
  const auto rain = net.add_boolean("rain");
  const auto sprinkler = net.add_boolean("sprinkler");
  const auto wet = net.add_boolean("wet");
  net.set_cpt(rain, {}, {0.8, 0.2});
  net.set_cpt(sprinkler, {rain}, {0.6, 0.4, 0.99, 0.01});
  // rows: (sprinkler, rain) = FF, FT, TF, TT
  net.set_cpt(wet, {sprinkler, rain}, {1.0, 0.0, 0.2, 0.8, 0.1, 0.9, 0.01, 0.99});
  const Observation q{rain, 1}, e{wet, 1};
  EXPECT_NEAR(probability(net, {&q, 1}, {&e, 1}), 0.3577, 1e-4);
  EXPECT_NEAR(joint_probability(net, {&e, 1}), 0.44838, 1e-5);
}

TEST(BayesInference, SharedCauseCountedOnceUnlikeNaiveProduct) {
  // battery -> left arm, battery -> right arm (AND reliability: an arm works only if its battery
  // works). P(both arms work) counts the battery once; the product of marginals counts it twice.
  Network net;
  const auto battery = net.add_boolean("battery");
  const auto left = net.add_boolean("left");
  const auto right = net.add_boolean("right");
  net.set_cpt(battery, {}, {0.1, 0.9});
  net.set_cpt(left, {battery}, {1.0, 0.0, 0.2, 0.8});
  net.set_cpt(right, {battery}, {1.0, 0.0, 0.3, 0.7});
  const std::vector<Observation> both{{left, 1}, {right, 1}};
  const double exact = probability(net, both);
  EXPECT_NEAR(exact, 0.9 * 0.8 * 0.7, 1e-12);
  const double naive = marginal(net, left)[1] * marginal(net, right)[1];
  EXPECT_NEAR(naive, (0.9 * 0.8) * (0.9 * 0.7), 1e-12);
  EXPECT_GT(exact - naive, 0.05);
  // Observing the right arm failed makes the shared battery suspect, lowering the left arm.
  const Observation left_works{left, 1}, right_failed{right, 0};
  EXPECT_LT(probability(net, {&left_works, 1}, {&right_failed, 1}), 0.72);
  EXPECT_NEAR(probability(net, {&left_works, 1}, {&right_failed, 1}),
              enumerate_probability(net, {&left_works, 1}, {&right_failed, 1}), 1e-12);
}

TEST(BayesInference, ContradictionsAndImpossibleEvidence) {
  Network net;
  const auto a = net.add_boolean("a");
  const auto b = net.add_boolean("b");
  net.set_cpt(a, {}, {0.0, 1.0});
  net.set_cpt(b, {a}, {0.5, 0.5, 0.25, 0.75});
  const std::vector<Observation> contradictory{{b, 0}, {b, 1}};
  EXPECT_EQ(probability(net, contradictory), 0.0);
  const Observation impossible{a, 0}, q{b, 1};
  EXPECT_THROW(probability(net, {&q, 1}, {&impossible, 1}), ImpossibleEvidence);
  const Observation bad_state{a, 5};
  EXPECT_THROW(probability(net, {&bad_state, 1}), ValidationError);
}

TEST(BayesInference, RefusesInvalidNetwork) {
  Network net;
  const auto a = net.add_boolean("a");
  net.set_cpt(a, {}, {0.6, 0.6});
  const Observation q{a, 1};
  EXPECT_THROW(probability(net, {&q, 1}), ValidationError);
}
