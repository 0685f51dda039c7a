#include "airet/bayes/learning.hpp"

#include <cmath>
#include <stdexcept>

namespace airet::bayes {

BetaReliability BetaReliability::from_mean(double mean, double strength) {
  if (!(mean >= 0.0 && mean <= 1.0))
    throw std::invalid_argument("Beta prior mean must lie in [0, 1]");
  if (!(strength > 0.0) || !std::isfinite(strength))
    throw std::invalid_argument("Beta prior strength must be a positive number");
  return {mean * strength, (1.0 - mean) * strength};
}

void BetaReliability::observe(double worked, double failed) {
  if (!(worked >= 0.0) || !(failed >= 0.0))
    throw std::invalid_argument("outcome counts must be non-negative");
  alpha += worked;
  beta += failed;
}

std::vector<double> failure_responsibilities(std::span<const double> reliabilities) {
  double all_work = 1.0;
  for (double r : reliabilities) all_work *= r;
  std::vector<double> result(reliabilities.size(), 0.0);
  const double any_fails = 1.0 - all_work;
  if (any_fails <= 0.0) return result;
  for (std::size_t i = 0; i < reliabilities.size(); ++i)
    result[i] = std::min(1.0, (1.0 - reliabilities[i]) / any_fails);
  return result;
}

}  // namespace airet::bayes
