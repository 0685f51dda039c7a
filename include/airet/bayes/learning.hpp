#pragma once
// Learning reliabilities from outcomes: a Beta posterior per factor.
//
// A factor's prior belief is Beta(m·s, (1−m)·s): m is the prior mean (the value the ontology
// states) and s the strength, in pseudo-outcomes ("as sure as if we had seen s trials"). Observed
// outcomes add to the counts; the posterior mean is the learned reliability.
#include <span>
#include <vector>

namespace airet::bayes {

struct BetaReliability {
  double alpha = 1.0;
  double beta = 1.0;

  // Throws std::invalid_argument unless 0 <= mean <= 1 and strength > 0.
  static BetaReliability from_mean(double mean, double strength);
  double mean() const { return alpha / (alpha + beta); }
  // Adds (possibly fractional, expected) counts of outcomes where the factor worked / failed.
  void observe(double worked, double failed);
};

// An action succeeds only if every factor it depends on works, and the factors work independently
// with the given reliabilities r_i. After a FAILURE of the action, the probability that factor i
// failed is P(not W_i | not all W) = (1 − r_i) / (1 − ∏ r). These are the expected failure counts
// of one exact E-step; the expected "worked" count of factor i is 1 minus it. Returns all zeros
// when the product is 1 (a failure the factors cannot explain).
std::vector<double> failure_responsibilities(std::span<const double> reliabilities);

}  // namespace airet::bayes
