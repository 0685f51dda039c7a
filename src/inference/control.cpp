#include "airet/inference/control.hpp"

#include <cmath>
#include <map>
#include <string>

#include "airet/inference/inference.hpp"

namespace airet::inference {

double risk(const Vector& qo, const Vector& preference_probabilities, double eps) {
  return qo.dot(
      ((qo.array() + eps).log() - (preference_probabilities.array() + eps).log()).matrix());
}

double ambiguity(const Matrix& A, const Vector& qs, double eps) {
  const Vector H = -(A.array() * (A.array() + eps).log()).colwise().sum().transpose();
  return H.dot(qs);
}

std::vector<Policy> construct_policies(const std::vector<int>& num_controls, int policy_len) {
  const std::size_t F = num_controls.size();
  const std::size_t digits = F * static_cast<std::size_t>(policy_len);
  std::vector<int> radix(digits);
  for (std::size_t d = 0; d < digits; ++d) radix[d] = num_controls[d % F];
  std::vector<Policy> out;
  std::vector<int> counter(digits, 0);
  while (true) {
    Policy p(static_cast<std::size_t>(policy_len), std::vector<int>(F));
    for (std::size_t d = 0; d < digits; ++d) p[d / F][d % F] = counter[d];
    out.push_back(std::move(p));
    std::size_t d = digits;
    while (d > 0) {
      --d;
      if (++counter[d] < radix[d]) break;
      counter[d] = 0;
      if (d == 0) return out;
    }
    if (digits == 0) return out;
  }
}

namespace {
constexpr std::size_t kMaxJointA = std::size_t{1} << 22;  // entries of the cached joint likelihood

// Column of the joint outcome likelihood for joint state x: kron over modalities of A[m][:, x].
Vector joint_outcome_column(const GenerativeModel& model, Eigen::Index x) {
  Vector po = Vector::Ones(1);
  for (const Matrix& a : model.A) {
    Vector next(po.size() * a.rows());
    for (Eigen::Index i = 0; i < po.size(); ++i)
      next.segment(i * a.rows(), a.rows()) = po(i) * a.col(x);
    po = std::move(next);
  }
  return po;
}

const double kStatePrune = std::exp(-16.0);  // spm_MDP_G's threshold and likelihood guard
}  // namespace

PolicyEvaluator::PolicyEvaluator(const GenerativeModel& model, std::vector<Policy> policies,
                                 const Params& params)
    : params_(params), policies_(std::move(policies)) {
  // Prefix tree: one node per distinct (prefix, step).
  std::map<std::pair<int, std::vector<int>>, int> index;
  for (const Policy& p : policies_) {
    int parent = -1;
    for (std::size_t t = 0; t < p.size(); ++t) {
      auto key = std::make_pair(parent, p[t]);
      auto it = index.find(key);
      if (it == index.end()) {
        nodes_.push_back(Node{parent, t, p[t]});
        it = index.emplace(key, static_cast<int>(nodes_.size() - 1)).first;
      }
      parent = it->second;
    }
    leaf_.push_back(parent);
  }
  refresh(model);
}

void PolicyEvaluator::refresh(const GenerativeModel& model) {
  model_ = &model;
  const auto S = static_cast<Eigen::Index>(model.num_joint_states());
  log_C_.clear();
  for (const Matrix& c : model.C) {
    Matrix p = softmax_columns(c);
    log_C_.push_back((p.array() + kLogEpsilon).log().matrix());
  }
  const bool joint_form = params_.info_gain == InfoGain::Joint;
  have_joint_A_ = false;
  state_neg_entropy_.resize(0);
  modality_neg_entropy_.clear();
  if (params_.use_states_info_gain) {
    if (joint_form) {
      const std::size_t O = joint_size(model.num_obs);
      have_joint_A_ = O * static_cast<std::size_t>(S) <= kMaxJointA;
      if (have_joint_A_) joint_A_.resize(static_cast<Eigen::Index>(O), S);
      state_neg_entropy_.resize(S);
      for (Eigen::Index x = 0; x < S; ++x) {
        const Vector po = joint_outcome_column(model, x);
        state_neg_entropy_(x) = po.dot((po.array() + kStatePrune).log().matrix());
        if (have_joint_A_) joint_A_.col(x) = po;
      }
    } else {
      for (const Matrix& a : model.A)
        modality_neg_entropy_.push_back(
            (a.array() * (a.array() + kStatePrune).log()).colwise().sum().transpose());
    }
  }
  wA_.clear();
  wB_.clear();
  if (params_.use_param_info_gain) {
    if (model.pA)
      for (const Matrix& p : *model.pA) wA_.push_back(wnorm_masked(p));
    if (model.pB)
      for (const auto& pf : *model.pB) {
        std::vector<Matrix> w;
        for (const Matrix& p : pf) w.push_back(wnorm_masked(p));
        wB_.push_back(std::move(w));
      }
  }
}

double PolicyEvaluator::states_info_gain(const Vector& qx, const std::vector<Vector>& qo) const {
  (void)qo;
  const GenerativeModel& model = *model_;
  Vector masked = Vector::Zero(qx.size());
  for (Eigen::Index x = 0; x < qx.size(); ++x)
    if (qx(x) > kStatePrune) masked(x) = qx(x);
  if (params_.info_gain == InfoGain::Joint) {
    double G = 0;
    for (Eigen::Index x = 0; x < qx.size(); ++x)
      if (masked(x) != 0.0) G += masked(x) * state_neg_entropy_(x);
    Vector qo_joint;
    if (have_joint_A_) {
      qo_joint.noalias() = joint_A_ * masked;
    } else {
      qo_joint = Vector::Zero(static_cast<Eigen::Index>(joint_size(model.num_obs)));
      for (Eigen::Index x = 0; x < qx.size(); ++x)
        if (masked(x) != 0.0) qo_joint += masked(x) * joint_outcome_column(model, x);
    }
    return G - qo_joint.dot(spm_log(qo_joint));
  }
  double total = 0;
  for (std::size_t m = 0; m < model.A.size(); ++m) {
    double G = 0;
    for (Eigen::Index x = 0; x < qx.size(); ++x)
      if (masked(x) != 0.0) G += masked(x) * modality_neg_entropy_[m](x);
    const Vector qo_m = model.A[m] * masked;
    total += G - qo_m.dot(spm_log(qo_m));
  }
  return total;
}

PolicyPosterior PolicyEvaluator::evaluate(const std::vector<Vector>& qs, const Vector* E) const {
  const GenerativeModel& model = *model_;
  struct Rollout {
    std::vector<Vector> qs;
    double utility = 0, info_gain = 0, pA_gain = 0, pB_gain = 0;
  };
  std::vector<Rollout> roll(nodes_.size());
  const bool use_pA = params_.use_param_info_gain && !wA_.empty();
  const bool use_pB = params_.use_param_info_gain && !wB_.empty();
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    const Node& node = nodes_[n];
    const Rollout* parent =
        node.parent >= 0 ? &roll[static_cast<std::size_t>(node.parent)] : nullptr;
    const std::vector<Vector>& prev = parent ? parent->qs : qs;
    Rollout& r = roll[n];
    if (parent) {
      r.utility = parent->utility;
      r.info_gain = parent->info_gain;
      r.pA_gain = parent->pA_gain;
      r.pB_gain = parent->pB_gain;
    }
    r.qs = predict_states(model.B, prev, node.action);
    const Vector qx = joint(r.qs);
    std::vector<Vector> qo(model.A.size());
    for (std::size_t m = 0; m < model.A.size(); ++m) qo[m].noalias() = model.A[m] * qx;
    if (params_.use_utility)
      for (std::size_t m = 0; m < qo.size(); ++m) {
        const Eigen::Index col = log_C_[m].cols() == 1 ? 0 : static_cast<Eigen::Index>(node.step);
        r.utility += qo[m].dot(log_C_[m].col(col));
      }
    if (params_.use_states_info_gain) r.info_gain += states_info_gain(qx, qo);
    if (use_pA)
      for (std::size_t m = 0; m < qo.size(); ++m) r.pA_gain -= qo[m].dot(wA_[m] * qx);
    if (use_pB)
      for (std::size_t f = 0; f < r.qs.size(); ++f)
        r.pB_gain -= r.qs[f].dot(wB_[f][static_cast<std::size_t>(node.action[f])] * prev[f]);
  }
  PolicyPosterior out;
  const auto P = static_cast<Eigen::Index>(policies_.size());
  out.neg_efe = Vector::Zero(P);
  for (Eigen::Index p = 0; p < P; ++p) {
    const Rollout& r = roll[static_cast<std::size_t>(leaf_[static_cast<std::size_t>(p)])];
    double G = 0;
    if (params_.use_utility) G += r.utility;
    if (params_.use_states_info_gain) G += r.info_gain;
    if (use_pA) G += r.pA_gain;
    if (use_pB) G += r.pB_gain;
    out.neg_efe(p) = G;
  }
  const Vector* prior = E ? E : (model.E ? &*model.E : nullptr);
  const Vector lnE =
      prior ? spm_log(*prior) : spm_log(Vector::Constant(P, 1.0 / static_cast<double>(P)));
  out.q_pi = softmax(out.neg_efe * params_.gamma + lnE);
  return out;
}

PolicyPosterior PolicyEvaluator::evaluate_sequences(
    const std::vector<std::vector<std::vector<Vector>>>& qs_seq, const Vector& F,
    const Vector* E) const {
  const GenerativeModel& model = *model_;
  const auto P = static_cast<Eigen::Index>(policies_.size());
  if (static_cast<Eigen::Index>(qs_seq.size()) != P || F.size() != P)
    throw ModelError("qs: has " + std::to_string(qs_seq.size()) + " policies and F " +
                     std::to_string(F.size()) + ", expected " + std::to_string(P) +
                     " (one per policy)");
  const bool use_pA = params_.use_param_info_gain && !wA_.empty();
  if (params_.use_param_info_gain && !wB_.empty())
    throw ModelError(
        "use_param_info_gain: the pB information gain is not defined for MMP's belief "
        "sequences (pymdp 0.0.7.1 indexes the policy past its last step)");
  PolicyPosterior out;
  out.neg_efe = Vector::Zero(P);
  for (Eigen::Index p = 0; p < P; ++p) {
    const auto& seq = qs_seq[static_cast<std::size_t>(p)];
    // Summed per term, then the terms in pymdp's order (utility, states, pA).
    double utility = 0, info_gain = 0, pA_gain = 0;
    for (std::size_t t = 0; t < seq.size(); ++t) {
      if (seq[t].size() != model.num_factors())
        throw ModelError("qs[" + std::to_string(p) + "][" + std::to_string(t) +
                         "]: wrong number of factors");
      const Vector qx = joint(seq[t]);
      std::vector<Vector> qo(model.A.size());
      for (std::size_t m = 0; m < model.A.size(); ++m) qo[m].noalias() = model.A[m] * qx;
      if (params_.use_utility)
        for (std::size_t m = 0; m < qo.size(); ++m) {
          if (log_C_[m].cols() != 1 && static_cast<std::size_t>(log_C_[m].cols()) <= t)
            throw ModelError("C[" + std::to_string(m) + "]: has preferences for " +
                             std::to_string(log_C_[m].cols()) + " steps, MMP needs " +
                             std::to_string(seq.size()) + " (the current step and policy_len)");
          const Eigen::Index col = log_C_[m].cols() == 1 ? 0 : static_cast<Eigen::Index>(t);
          utility += qo[m].dot(log_C_[m].col(col));
        }
      if (params_.use_states_info_gain) info_gain += states_info_gain(qx, qo);
      if (use_pA)
        for (std::size_t m = 0; m < qo.size(); ++m) pA_gain -= qo[m].dot(wA_[m] * qx);
    }
    double G = 0;
    if (params_.use_utility) G += utility;
    if (params_.use_states_info_gain) G += info_gain;
    if (use_pA) G += pA_gain;
    out.neg_efe(p) = G;
  }
  const Vector* prior = E ? E : (model.E ? &*model.E : nullptr);
  const Vector lnE =
      prior ? spm_log(*prior) : spm_log(Vector::Constant(P, 1.0 / static_cast<double>(P)));
  out.q_pi = softmax(out.neg_efe * params_.gamma - F + lnE);
  return out;
}

namespace {
std::size_t sample(const Vector& p, std::mt19937_64& rng) {
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng) * p.sum();
  double acc = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    acc += p(i);
    if (u < acc) return static_cast<std::size_t>(i);
  }
  return static_cast<std::size_t>(p.size() - 1);
}
}  // namespace

ActionChoice select_action(const Vector& q_pi, const std::vector<Policy>& policies,
                           const std::vector<int>& num_controls, const Params& params,
                           std::mt19937_64& rng) {
  const std::size_t F = num_controls.size();
  ActionChoice out;
  out.action_marginals.resize(F);
  for (std::size_t f = 0; f < F; ++f) out.action_marginals[f] = Vector::Zero(num_controls[f]);
  for (std::size_t p = 0; p < policies.size(); ++p)
    for (std::size_t f = 0; f < F; ++f)
      out.action_marginals[f](policies[p][0][f]) += q_pi(static_cast<Eigen::Index>(p));
  for (auto& m : out.action_marginals) m = normalise(m);
  for (const auto& m : out.action_marginals)
    out.p_actions.push_back(softmax(params.alpha * spm_log(m)));
  out.p_policies = softmax(params.alpha * spm_log(q_pi));
  out.policy_index = argmax(q_pi);
  out.action.assign(F, 0);
  if (params.sampling_mode == SamplingMode::Marginal) {
    for (std::size_t f = 0; f < F; ++f)
      out.action[f] = static_cast<int>(params.action_selection == ActionSelection::Deterministic
                                           ? argmax(out.action_marginals[f])
                                           : sample(out.p_actions[f], rng));
  } else {
    if (params.action_selection == ActionSelection::Stochastic)
      out.policy_index = sample(out.p_policies, rng);
    out.action = policies[out.policy_index][0];
  }
  return out;
}

}  // namespace airet::inference
