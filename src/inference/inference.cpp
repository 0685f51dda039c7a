#include "airet/inference/inference.hpp"
// GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O3 (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <cmath>

namespace airet::inference {

Vector joint_likelihood(const GenerativeModel& model, const std::vector<int>& obs) {
  if (obs.size() != model.num_modalities())
    throw ModelError("obs: has " + std::to_string(obs.size()) + " observations, expected " +
                     std::to_string(model.num_modalities()) + " (one per modality)");
  Vector lik = Vector::Ones(static_cast<Eigen::Index>(model.num_joint_states()));
  for (std::size_t m = 0; m < obs.size(); ++m) {
    if (obs[m] < 0 || obs[m] >= model.num_obs[m])
      throw ModelError("obs[" + std::to_string(m) + "]: outcome " + std::to_string(obs[m]) +
                       " out of range (modality has " + std::to_string(model.num_obs[m]) +
                       " outcomes)");
    lik.array() *= model.A[m].row(obs[m]).transpose().array();
  }
  return lik;
}

Vector log_likelihood(const GenerativeModel& model, const std::vector<int>& obs) {
  return spm_log(joint_likelihood(model, obs));
}

double free_energy(const std::vector<Vector>& qs, const std::vector<Vector>& log_prior,
                   const Vector* log_lik) {
  double F = 0;
  for (std::size_t f = 0; f < qs.size(); ++f) {
    const double neg_entropy = qs[f].dot(spm_log(qs[f]));
    const double cross_entropy = -qs[f].dot(log_prior[f]);
    F += neg_entropy + cross_entropy;
  }
  if (log_lik) F -= log_lik->dot(joint(qs));
  return F;
}

namespace {

// sum over all factors except f of L(s) prod_{g != f} q_g(s_g): the message pymdp obtains as
// sum(L * outer(qs)) / q_f, computed without the division.
Vector marginal_message(const Vector& L, const std::vector<int>& ns, const std::vector<Vector>& qs,
                        std::size_t f) {
  // Strides of the C-order layout.
  std::size_t inner = 1;
  for (std::size_t g = f + 1; g < ns.size(); ++g) inner *= static_cast<std::size_t>(ns[g]);
  std::vector<Vector> others = qs;
  others[f] = Vector::Ones(ns[f]);
  const Vector w = joint(others);
  const auto nf = static_cast<std::size_t>(ns[f]);
  Vector out = Vector::Zero(ns[f]);
  const auto S = static_cast<std::size_t>(L.size());
  for (std::size_t x = 0; x < S; ++x) {
    const std::size_t sf = (x / inner) % nf;
    out(static_cast<Eigen::Index>(sf)) +=
        L(static_cast<Eigen::Index>(x)) * w(static_cast<Eigen::Index>(x));
  }
  return out;
}

}  // namespace

StateBelief infer_states(const Vector& log_lik, const std::vector<int>& num_states,
                         const std::vector<Vector>& prior, const Params& params) {
  const std::size_t F = num_states.size();
  std::vector<Vector> log_prior(F);
  for (std::size_t f = 0; f < F; ++f) log_prior[f] = spm_log(prior[f]);
  StateBelief out;
  if (F == 1) {
    out.qs = {softmax(log_lik + log_prior[0])};
    return out;
  }
  std::vector<Vector> qs(F);
  for (std::size_t f = 0; f < F; ++f) qs[f] = Vector::Constant(num_states[f], 1.0 / num_states[f]);
  double prev_F = free_energy(qs, log_prior, nullptr);
  double dF = params.dF;
  int it = 0;
  while (it < params.num_iter && dF >= params.dF_tol) {
    std::vector<Vector> next(F);
    for (std::size_t f = 0; f < F; ++f)
      next[f] = softmax(marginal_message(log_lik, num_states, qs, f) + log_prior[f]);
    qs = std::move(next);
    const double vfe = free_energy(qs, log_prior, &log_lik);
    dF = std::abs(prev_F - vfe);
    prev_F = vfe;
    ++it;
  }
  out.qs = std::move(qs);
  out.iterations = it;
  return out;
}

std::vector<Vector> predict_states(const std::vector<std::vector<Matrix>>& B,
                                   const std::vector<Vector>& qs, const std::vector<int>& action) {
  std::vector<Vector> out(qs.size());
  for (std::size_t f = 0; f < qs.size(); ++f)
    out[f] = B[f][static_cast<std::size_t>(action[f])] * qs[f];
  return out;
}

}  // namespace airet::inference
