// The Airet flavour's planning model for one desire, and the habit sweeps of thesis §4-3.
#include <cmath>
#include <stdexcept>

#include "airet/inference/action_selection.hpp"
#include "airet/inference/control.hpp"

namespace airet::inference {

SnapshotEvaluation evaluate_snapshot(const Domain& domain, const std::vector<Literal>& desired,
                                     const std::vector<double>& p_true,
                                     const std::vector<double>& E_per_action,
                                     const SelectorOptions& options) {
  const std::size_t F = domain.predicates.size();
  const std::size_t P = domain.actions.size();
  if (p_true.size() != F)
    throw std::invalid_argument("evaluate_snapshot: one belief per predicate");
  if (E_per_action.size() != P) throw std::invalid_argument("evaluate_snapshot: one E per action");
  // Predicates are binary factors (0 = true); each is observed by its own modality, and every
  // action is one control shared by all factors, so a policy is one action template.
  GenerativeModel m;
  m.num_states.assign(F, 2);
  m.num_obs.assign(F, 2);
  m.num_controls.assign(F, static_cast<int>(P));
  const auto S = static_cast<Eigen::Index>(std::size_t{1} << F);
  for (std::size_t f = 0; f < F; ++f) {
    Matrix a = Matrix::Zero(2, S);
    for (Eigen::Index x = 0; x < S; ++x) a((x >> (F - 1 - f)) & 1, x) = 1.0;
    m.A.push_back(std::move(a));
  }
  const Matrix identity = Matrix::Identity(2, 2);
  Matrix make_true(2, 2), make_false(2, 2);
  make_true << 1, 1, 0, 0;
  make_false << 0, 0, 1, 1;
  m.B.assign(F, std::vector<Matrix>(P, identity));
  for (std::size_t a = 0; a < P; ++a)
    for (const Literal& e : domain.actions[a].effects)
      m.B[domain.predicate_index(e.predicate)][a] = e.value ? make_true : make_false;
  m.C.assign(F, Matrix::Zero(2, 1));
  for (const Literal& l : desired)
    m.C[domain.predicate_index(l.predicate)](l.value ? 0 : 1, 0) = options.preference;
  m.E = Eigen::Map<const Vector>(E_per_action.data(), static_cast<Eigen::Index>(P));
  std::vector<Policy> policies;
  for (std::size_t a = 0; a < P; ++a)
    policies.push_back({std::vector<int>(F, static_cast<int>(a))});
  Params params;
  params.gamma = options.gamma;
  params.use_states_info_gain = false;  // observations of predicates are taken as informative
  PolicyEvaluator evaluator(m, policies, params);
  std::vector<Vector> qs;
  for (double p : p_true) {
    Vector q(2);
    q << p, 1.0 - p;
    qs.push_back(q);
  }
  const PolicyPosterior post = evaluator.evaluate(qs);
  SnapshotEvaluation out;
  out.q_pi.assign(post.q_pi.data(), post.q_pi.data() + post.q_pi.size());
  out.neg_efe.assign(post.neg_efe.data(), post.neg_efe.data() + post.neg_efe.size());
  out.chosen = argmax(post.q_pi);
  return out;
}

std::vector<HabitSweepPoint> sweep_habit(const Domain& domain, const std::vector<Literal>& desired,
                                         const std::vector<double>& p_true,
                                         const std::vector<double>& E_base,
                                         const std::vector<std::size_t>& varied,
                                         const std::vector<double>& priors,
                                         const SelectorOptions& options) {
  std::vector<HabitSweepPoint> out;
  for (double prior : priors) {
    std::vector<double> E = E_base;
    for (std::size_t a : varied) E.at(a) = prior;
    const SnapshotEvaluation s = evaluate_snapshot(domain, desired, p_true, E, options);
    out.push_back({prior, s.q_pi, s.chosen});
  }
  return out;
}

std::optional<double> habit_crossing(const Domain& domain, const std::vector<Literal>& desired,
                                     const std::vector<double>& p_true,
                                     const std::vector<double>& E_base,
                                     const std::vector<std::size_t>& varied, std::size_t reference,
                                     const SelectorOptions& options) {
  auto gap = [&](double prior) {
    const auto point =
        sweep_habit(domain, desired, p_true, E_base, varied, {prior}, options).front();
    double best = 0;
    for (std::size_t a : varied) best = std::max(best, point.q_pi.at(a));
    return best - point.q_pi.at(reference);
  };
  double lo = 0.0, hi = 1.0;
  if (gap(lo) > 0 || gap(hi) < 0) return std::nullopt;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace airet::inference
