#include "airet/inference/model.hpp"
// GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O3 (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace airet::inference {
namespace {

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// Built by appending: GCC 12 warns (-Wrestrict, a false positive) on "literal" + std::string&&.
std::string idx(std::size_t i) {
  std::string s(1, '[');
  s += std::to_string(i);
  s += ']';
  return s;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw ModelError(path + ": " + what);
}

void check_entries(const Matrix& m, const std::string& name, const std::vector<int>& shape,
                   bool column_major_state_layout) {
  // Element paths follow the JSON nesting, so the flat index is rebuilt in the file's order.
  for (Eigen::Index c = 0; c < m.cols(); ++c)
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      const double v = m(r, c);
      if (std::isfinite(v) && v >= 0) continue;
      const std::size_t flat = column_major_state_layout
                                   ? static_cast<std::size_t>(r * m.cols() + c)
                                   : static_cast<std::size_t>(c * m.rows() + r);
      const std::string path = name + index_path(flat, shape);
      if (!std::isfinite(v)) fail(path, "entry is not finite");
      fail(path, "negative entry " + number(v));
    }
}

void check_vector(const Vector& v, const std::string& name, bool must_sum_to_one) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) fail(name + idx(static_cast<std::size_t>(i)), "entry is not finite");
    if (v(i) < 0) fail(name + idx(static_cast<std::size_t>(i)), "negative entry " + number(v(i)));
  }
  if (must_sum_to_one && std::abs(v.sum() - 1.0) > kNormalisationTolerance)
    fail(name, "sums to " + number(v.sum()) + ", not 1");
}

std::string state_path(std::size_t joint_index, const std::vector<int>& num_states) {
  return index_path(joint_index, num_states);
}

void check_A_like(const std::vector<Matrix>& A, const GenerativeModel& model, const char* name,
                  bool normalised) {
  if (A.size() != model.num_modalities())
    fail(name, "has " + std::to_string(A.size()) + " modalities, expected " +
                   std::to_string(model.num_modalities()));
  const std::size_t S = model.num_joint_states();
  for (std::size_t m = 0; m < A.size(); ++m) {
    const std::string base = std::string(name) + idx(m);
    if (static_cast<std::size_t>(A[m].cols()) != S || A[m].rows() != model.num_obs[m])
      fail(base, "shape does not match num_obs and the state factors of B");
    std::vector<int> shape{model.num_obs[m]};
    shape.insert(shape.end(), model.num_states.begin(), model.num_states.end());
    check_entries(A[m], base, shape, true);
    for (std::size_t s = 0; s < S; ++s) {
      const double sum = A[m].col(static_cast<Eigen::Index>(s)).sum();
      if (normalised && std::abs(sum - 1.0) > kNormalisationTolerance)
        fail(base + "[:]" + state_path(s, model.num_states),
             "column sums to " + number(sum) + ", not 1");
      if (!normalised && sum <= 0)
        fail(base + "[:]" + state_path(s, model.num_states), "column has no positive entry");
    }
  }
}

void check_B_like(const std::vector<std::vector<Matrix>>& B, const GenerativeModel& model,
                  const char* name, bool normalised) {
  if (B.size() != model.num_factors())
    fail(name, "has " + std::to_string(B.size()) + " factors, expected " +
                   std::to_string(model.num_factors()));
  for (std::size_t f = 0; f < B.size(); ++f) {
    const std::string base = std::string(name) + idx(f);
    const int ns = model.num_states[f];
    if (static_cast<int>(B[f].size()) != model.num_controls[f])
      fail(base, "has " + std::to_string(B[f].size()) + " controls, expected " +
                     std::to_string(model.num_controls[f]));
    for (std::size_t u = 0; u < B[f].size(); ++u) {
      const Matrix& b = B[f][u];
      if (b.rows() != ns || b.cols() != ns) fail(base, "shape does not match B");
      for (int sp = 0; sp < ns; ++sp)
        for (int s = 0; s < ns; ++s) {
          const double v = b(sp, s);
          const std::string path =
              base + idx(static_cast<std::size_t>(sp)) + idx(static_cast<std::size_t>(s)) + idx(u);
          if (!std::isfinite(v)) fail(path, "entry is not finite");
          if (v < 0) fail(path, "negative entry " + number(v));
        }
      for (int s = 0; s < ns; ++s) {
        const double sum = b.col(s).sum();
        const std::string path = base + "[:]" + idx(static_cast<std::size_t>(s)) + idx(u);
        if (normalised && std::abs(sum - 1.0) > kNormalisationTolerance)
          fail(path, "column sums to " + number(sum) + ", not 1");
        if (!normalised && sum <= 0) fail(path, "column has no positive entry");
      }
    }
  }
}

}  // namespace

std::string index_path(std::size_t flat, const std::vector<int>& shape) {
  std::vector<std::size_t> parts(shape.size());
  for (std::size_t k = shape.size(); k-- > 0;) {
    const auto n = static_cast<std::size_t>(shape[k]);
    parts[k] = n ? flat % n : 0;
    flat = n ? flat / n : 0;
  }
  std::string out;
  for (std::size_t p : parts) out += idx(p);
  return out;
}

namespace {

// The product of `factors`, or nullopt once it passes `limit` (so that it cannot overflow).
std::optional<std::size_t> bounded_product(const std::vector<int>& factors, int repeat,
                                           std::size_t limit) {
  std::size_t n = 1;
  for (int r = 0; r < repeat; ++r)
    for (int f : factors) {
      const auto k = static_cast<std::size_t>(std::max(f, 0));
      if (k != 0 && n > limit / k) return std::nullopt;
      n *= k;
    }
  return n;
}

std::string product_text(const std::vector<int>& factors, int repeat = 1) {
  std::string s;
  for (int r = 0; r < repeat; ++r)
    for (int f : factors) s += (s.empty() ? "" : " x ") + std::to_string(f);
  return s;
}

std::string too_large(const std::string& space, const std::string& product, std::size_t limit) {
  return "the " + space + " space " + product + " is larger than " + std::to_string(limit) +
         " entries; refused before allocating it";
}

}  // namespace

void check_model_size(const GenerativeModel& model, const Params& params, bool enumerate_policies) {
  if (!bounded_product(model.num_states, 1, kMaxJointStates))
    fail("B", too_large("joint state", product_text(model.num_states), kMaxJointStates));
  if (params.use_states_info_gain && params.info_gain == InfoGain::Joint &&
      !bounded_product(model.num_obs, 1, kMaxJointOutcomes))
    fail("A", too_large("joint outcome", product_text(model.num_obs), kMaxJointOutcomes) +
                  " (params.info_gain \"per_modality\" does not need it)");
  if (enumerate_policies && params.policy_len >= 1 &&
      !bounded_product(model.num_controls, params.policy_len, kMaxPolicies))
    fail("params.policy_len", too_large("policy",
                                        "(" + product_text(model.num_controls) + ")^" +
                                            std::to_string(params.policy_len),
                                        kMaxPolicies) +
                                  " (give a shorter policy_len or an explicit 'policies' list)");
}

void complete_and_validate(GenerativeModel& model, const Params& params, std::size_t num_policies) {
  if (model.num_factors() == 0) fail("B", "needs at least one state factor");
  if (model.num_modalities() == 0) fail("A", "needs at least one modality");
  for (std::size_t f = 0; f < model.num_factors(); ++f) {
    if (model.num_states[f] < 1) fail("B" + idx(f), "needs at least one state");
    if (model.num_controls[f] < 1) fail("B" + idx(f), "needs at least one control");
  }
  if (params.policy_len < 1) fail("params.policy_len", "must be at least 1");
  if (params.num_iter < 0) fail("params.num_iter", "must not be negative");
  for (auto [v, name] : {std::pair{params.gamma, "params.gamma"},
                         {params.alpha, "params.alpha"},
                         {params.dF_tol, "params.dF_tol"},
                         {params.lr_pA, "params.lr_pA"},
                         {params.lr_pB, "params.lr_pB"},
                         {params.lr_pD, "params.lr_pD"}})
    if (!std::isfinite(v)) fail(name, "is not finite");

  check_A_like(model.A, model, "A", true);
  check_B_like(model.B, model, "B", true);

  if (model.C.empty()) {
    for (int n : model.num_obs) model.C.push_back(Matrix::Zero(n, 1));
  }
  if (model.C.size() != model.num_modalities())
    fail("C", "has " + std::to_string(model.C.size()) + " modalities, expected " +
                  std::to_string(model.num_modalities()));
  for (std::size_t m = 0; m < model.C.size(); ++m) {
    const Matrix& c = model.C[m];
    if (c.rows() != model.num_obs[m])
      fail("C" + idx(m), "has " + std::to_string(c.rows()) + " outcomes, expected " +
                             std::to_string(model.num_obs[m]));
    if (c.cols() != 1 && c.cols() < params.policy_len)
      fail("C" + idx(m), "has preferences for " + std::to_string(c.cols()) +
                             " steps, fewer than policy_len " + std::to_string(params.policy_len));
    for (Eigen::Index r = 0; r < c.rows(); ++r)
      for (Eigen::Index t = 0; t < c.cols(); ++t)
        if (!std::isfinite(c(r, t)))
          fail("C" + idx(m) + idx(static_cast<std::size_t>(r)) +
                   (c.cols() > 1 ? idx(static_cast<std::size_t>(t)) : ""),
               "entry is not finite");
  }

  if (model.pA) check_A_like(*model.pA, model, "pA", false);
  if (model.pB) check_B_like(*model.pB, model, "pB", false);
  if (model.pD) {
    if (model.pD->size() != model.num_factors()) fail("pD", "has the wrong number of factors");
    for (std::size_t f = 0; f < model.num_factors(); ++f) {
      if ((*model.pD)[f].size() != model.num_states[f])
        fail("pD" + idx(f), "has the wrong number of states");
      check_vector((*model.pD)[f], "pD" + idx(f), false);
      if ((*model.pD)[f].sum() <= 0) fail("pD" + idx(f), "has no positive entry");
    }
  }

  if (model.D.empty()) {
    for (std::size_t f = 0; f < model.num_factors(); ++f)
      model.D.push_back(model.pD
                            ? normalise((*model.pD)[f])
                            : Vector::Constant(model.num_states[f], 1.0 / model.num_states[f]));
  }
  if (model.D.size() != model.num_factors())
    fail("D", "has " + std::to_string(model.D.size()) + " factors, expected " +
                  std::to_string(model.num_factors()));
  for (std::size_t f = 0; f < model.num_factors(); ++f) {
    if (model.D[f].size() != model.num_states[f])
      fail("D" + idx(f), "has " + std::to_string(model.D[f].size()) + " states, expected " +
                             std::to_string(model.num_states[f]));
    check_vector(model.D[f], "D" + idx(f), true);
  }

  if (model.E) {
    if (static_cast<std::size_t>(model.E->size()) != num_policies)
      fail("E", "has " + std::to_string(model.E->size()) + " entries, expected " +
                    std::to_string(num_policies) + " (one per policy)");
    check_vector(*model.E, "E", false);
  }
}

void validate_policies(const GenerativeModel& model, const std::vector<Policy>& policies) {
  if (policies.empty()) fail("policies", "is empty");
  const std::size_t steps = policies.front().size();
  if (steps == 0) fail("policies[0]", "has no steps");
  for (std::size_t p = 0; p < policies.size(); ++p) {
    if (policies[p].size() != steps)
      fail("policies" + idx(p), "has " + std::to_string(policies[p].size()) +
                                    " steps, the first policy has " + std::to_string(steps));
    for (std::size_t t = 0; t < steps; ++t) {
      const auto& row = policies[p][t];
      if (row.size() != model.num_factors())
        fail("policies" + idx(p) + idx(t), "has " + std::to_string(row.size()) +
                                               " actions, expected one per factor (" +
                                               std::to_string(model.num_factors()) + ")");
      for (std::size_t f = 0; f < row.size(); ++f)
        if (row[f] < 0 || row[f] >= model.num_controls[f])
          fail("policies" + idx(p) + idx(t) + idx(f),
               "action " + std::to_string(row[f]) + " out of range (factor has " +
                   std::to_string(model.num_controls[f]) + " controls)");
    }
  }
}

}  // namespace airet::inference
