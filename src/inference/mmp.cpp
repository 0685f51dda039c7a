#include "airet/inference/mmp.hpp"
// GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O3 (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <string>

namespace airet::inference {

std::vector<std::vector<Matrix>> mmp_backward_transitions(
    const std::vector<std::vector<Matrix>>& B) {
  std::vector<std::vector<Matrix>> out(B.size());
  for (std::size_t f = 0; f < B.size(); ++f)
    for (const Matrix& b : B[f]) {
      Matrix t = b.transpose().array() + kLogEpsilon;  // t(v, s) = B(s, v) + eps
      for (Eigen::Index c = 0; c < t.cols(); ++c) t.col(c) /= t.col(c).sum();
      out[f].push_back(std::move(t));
    }
  return out;
}

namespace {

// pymdp's spm_dot(X, qs, [f]): sum over the joint states of X(s) prod_{g != f} q_g(s_g), per s_f.
Vector contract_except(const Vector& X, const std::vector<int>& ns, const std::vector<Vector>& qs,
                       std::size_t f) {
  std::size_t inner = 1;
  for (std::size_t g = f + 1; g < ns.size(); ++g) inner *= static_cast<std::size_t>(ns[g]);
  const auto nf = static_cast<std::size_t>(ns[f]);
  Vector out = Vector::Zero(ns[f]);
  const auto S = static_cast<std::size_t>(X.size());
  // Weights of the other factors, C-order, computed per joint index from the digits.
  std::vector<std::size_t> stride(ns.size(), 1);
  for (std::size_t g = ns.size(); g-- > 1;)
    stride[g - 1] = stride[g] * static_cast<std::size_t>(ns[g]);
  for (std::size_t x = 0; x < S; ++x) {
    double w = X(static_cast<Eigen::Index>(x));
    if (w == 0.0) continue;
    for (std::size_t g = 0; g < ns.size(); ++g)
      if (g != f)
        w *= qs[g](static_cast<Eigen::Index>((x / stride[g]) % static_cast<std::size_t>(ns[g])));
    out(static_cast<Eigen::Index>((x / inner) % nf)) += w;
  }
  return out;
}

void check_actions(const std::vector<std::vector<int>>& actions, std::size_t rows,
                   const std::vector<std::vector<Matrix>>& B) {
  if (actions.size() < rows)
    throw ModelError("actions: " + std::to_string(actions.size()) +
                     " rows (previous actions + policy), the window needs " + std::to_string(rows) +
                     " (one per transition; was infer_states called twice without an action?)");
  for (std::size_t t = 0; t < rows; ++t) {
    if (actions[t].size() != B.size())
      throw ModelError("actions[" + std::to_string(t) + "]: has " +
                       std::to_string(actions[t].size()) + " entries, expected one per factor (" +
                       std::to_string(B.size()) + ")");
    for (std::size_t f = 0; f < B.size(); ++f)
      if (actions[t][f] < 0 || static_cast<std::size_t>(actions[t][f]) >= B[f].size())
        throw ModelError("actions[" + std::to_string(t) + "][" + std::to_string(f) + "]: control " +
                         std::to_string(actions[t][f]) + " out of range");
  }
}

}  // namespace

MmpResult run_mmp(const std::vector<Vector>& likelihood_seq,
                  const std::vector<std::vector<Matrix>>& B,
                  const std::vector<std::vector<Matrix>>& backward,
                  const std::vector<std::vector<int>>& actions, std::size_t policy_len,
                  const std::vector<Vector>& prior, const MmpParams& params) {
  const std::size_t past_len = likelihood_seq.size();
  if (past_len == 0) throw ModelError("likelihood_seq: no observations");
  if (policy_len == 0) throw ModelError("policy: no steps");
  const std::size_t F = B.size();
  if (prior.size() != F)
    throw ModelError("prior: has " + std::to_string(prior.size()) + " factors, expected " +
                     std::to_string(F));
  std::vector<int> ns(F);
  for (std::size_t f = 0; f < F; ++f) {
    ns[f] = static_cast<int>(B[f].front().rows());
    if (prior[f].size() != ns[f])
      throw ModelError("prior[" + std::to_string(f) + "]: has " + std::to_string(prior[f].size()) +
                       " entries, expected " + std::to_string(ns[f]));
  }
  const std::size_t S = joint_size(ns);
  for (std::size_t t = 0; t < past_len; ++t)
    if (static_cast<std::size_t>(likelihood_seq[t].size()) != S)
      throw ModelError("likelihood_seq[" + std::to_string(t) + "]: has " +
                       std::to_string(likelihood_seq[t].size()) + " entries, expected " +
                       std::to_string(S) + " (joint states)");
  const std::size_t infer_len = past_len + policy_len - (params.last_timestep ? 1 : 0);
  // future_cutoff = past_len + future_len - 2 >= 0: from there on there is no backward message.
  const std::size_t future_cutoff = past_len + policy_len - 2;
  check_actions(actions, infer_len - 1, B);

  MmpResult out;
  out.qs_seq.assign(infer_len, std::vector<Vector>(F));
  for (auto& step : out.qs_seq)
    for (std::size_t f = 0; f < F; ++f) step[f] = Vector::Constant(ns[f], 1.0 / ns[f]);
  std::vector<Vector> log_prior(F);
  for (std::size_t f = 0; f < F; ++f) log_prior[f] = spm_log(prior[f]);
  const double Fd = static_cast<double>(F);

  for (int itr = 0; itr < params.num_iter; ++itr) {
    double free_energy = 0;
    for (std::size_t t = 0; t < infer_len; ++t) {
      std::vector<Vector>& qs_t = out.qs_seq[t];
      for (std::size_t f = 0; f < F; ++f) {
        const Vector lnA = t < past_len ? spm_log(contract_except(likelihood_seq[t], ns, qs_t, f))
                                        : Vector(Vector::Zero(ns[f]));
        const Vector lnB_past =
            t == 0
                ? log_prior[f]
                : spm_log(B[f][static_cast<std::size_t>(actions[t - 1][f])] * out.qs_seq[t - 1][f]);
        const Vector lnB_future =
            t >= future_cutoff ? Vector(Vector::Zero(ns[f]))
                               : spm_log(backward[f][static_cast<std::size_t>(actions[t][f])] *
                                         out.qs_seq[t + 1][f]);
        const Vector sx = qs_t[f];
        Vector lnqs = spm_log(sx);
        const double coeff = t >= future_cutoff ? 1.0 : 2.0;
        const Vector err = coeff * lnA + lnB_past + lnB_future - coeff * lnqs;
        lnqs += params.tau * (err.array() - err.mean()).matrix();
        qs_t[f] = softmax(lnqs);
        if (t == 0 || t == infer_len - 1)
          free_energy += sx.dot(0.5 * err);
        else
          free_energy += sx.dot(0.5 * (err - (Fd - 1.0) * lnA / Fd));
      }
    }
    out.F = free_energy;
  }
  return out;
}

MmpPosterior update_posterior_states_full(const std::vector<Vector>& likelihood_seq,
                                          const std::vector<std::vector<Matrix>>& B,
                                          const std::vector<std::vector<Matrix>>& backward,
                                          const std::vector<Policy>& policies,
                                          const std::vector<std::vector<int>>& prev_actions,
                                          const std::vector<std::vector<Vector>>& priors,
                                          const MmpParams& params) {
  if (priors.size() != 1 && priors.size() != policies.size())
    throw ModelError("prior: " + std::to_string(priors.size()) +
                     " priors, expected one or one per policy (" + std::to_string(policies.size()) +
                     ")");
  MmpPosterior out;
  out.qs_seq_pi.reserve(policies.size());
  out.F = Vector::Zero(static_cast<Eigen::Index>(policies.size()));
  std::vector<std::vector<int>> actions = prev_actions;
  for (std::size_t p = 0; p < policies.size(); ++p) {
    actions.resize(prev_actions.size());
    actions.insert(actions.end(), policies[p].begin(), policies[p].end());
    MmpResult r = run_mmp(likelihood_seq, B, backward, actions, policies[p].size(),
                          priors.size() == 1 ? priors[0] : priors[p], params);
    out.F(static_cast<Eigen::Index>(p)) = r.F;
    out.qs_seq_pi.push_back(std::move(r.qs_seq));
  }
  return out;
}

std::vector<Vector> average_states_over_policies(const std::vector<std::vector<Vector>>& qs_pi,
                                                 const Vector& q_pi) {
  if (qs_pi.empty() || static_cast<Eigen::Index>(qs_pi.size()) != q_pi.size())
    throw ModelError("q_pi: has " + std::to_string(q_pi.size()) + " entries, expected " +
                     std::to_string(qs_pi.size()) + " (one per policy)");
  std::vector<Vector> out(qs_pi.front().size());
  for (std::size_t f = 0; f < out.size(); ++f) out[f] = Vector::Zero(qs_pi.front()[f].size());
  for (std::size_t p = 0; p < qs_pi.size(); ++p)
    for (std::size_t f = 0; f < out.size(); ++f)
      out[f] += qs_pi[p][f] * q_pi(static_cast<Eigen::Index>(p));
  return out;
}

}  // namespace airet::inference
