#pragma once
// Pure numerical building blocks in pymdp v0.0.7.1's conventions: every log is guarded with
// +1e-16 (spm_log_single), softmax subtracts the maximum, joint beliefs are C-order outer products
// (the first factor varies slowest, as numpy's spm_cross).
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

namespace airet::inference {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

inline constexpr double kLogEpsilon = 1e-16;  // pymdp's guard inside every log

// ln(x + 1e-16), element-wise.
double spm_log(double x);
Vector spm_log(const Vector& x);

// exp(x - max x) / sum; the max-subtraction is pymdp's.
Vector softmax(const Vector& x);

// Column-wise softmax (pymdp's softmax of a 2-D array along axis 0).
Matrix softmax_columns(const Matrix& x);

// Divides by the sum (no epsilon, as pymdp's norm_dist); a zero vector stays zero.
Vector normalise(const Vector& x);

// -sum q ln(q + 1e-16).
double entropy(const Vector& q);

// C-order outer product of the factor marginals: entry of (s0, s1, ...) is prod_f q_f(s_f),
// index = ((s0 * n1 + s1) * n2 + s2) ...
Vector joint(const std::vector<Vector>& marginals);

// Number of joint states (product of the sizes).
std::size_t joint_size(const std::vector<int>& sizes);

// First index of the maximum (numpy argmax tie-breaking).
std::size_t argmax(const Vector& x);

// SPM's spm_wnorm: 1/sum_col(p + 1e-16) - 1/(p + 1e-16), masked where p > 0.
Matrix wnorm_masked(const Matrix& concentrations);

}  // namespace airet::inference
