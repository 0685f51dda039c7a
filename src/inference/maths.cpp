#include "airet/inference/maths.hpp"

#include <cmath>

namespace airet::inference {

double spm_log(double x) {
  return std::log(x + kLogEpsilon);
}

Vector spm_log(const Vector& x) {
  return (x.array() + kLogEpsilon).log().matrix();
}

Vector softmax(const Vector& x) {
  if (x.size() == 0) return x;
  Vector e = (x.array() - x.maxCoeff()).exp().matrix();
  return e / e.sum();
}

Matrix softmax_columns(const Matrix& x) {
  Matrix out(x.rows(), x.cols());
  for (Eigen::Index c = 0; c < x.cols(); ++c) out.col(c) = softmax(x.col(c));
  return out;
}

Vector normalise(const Vector& x) {
  const double sum = x.sum();
  if (sum == 0.0) return x;
  return x / sum;
}

double entropy(const Vector& q) {
  return -q.dot(spm_log(q));
}

std::size_t joint_size(const std::vector<int>& sizes) {
  std::size_t n = 1;
  for (int s : sizes) n *= static_cast<std::size_t>(s);
  return n;
}

Vector joint(const std::vector<Vector>& marginals) {
  Vector out = Vector::Ones(1);
  for (const Vector& q : marginals) {
    Vector next(out.size() * q.size());
    for (Eigen::Index i = 0; i < out.size(); ++i) next.segment(i * q.size(), q.size()) = out(i) * q;
    out = std::move(next);
  }
  return out;
}

std::size_t argmax(const Vector& x) {
  std::size_t best = 0;
  for (Eigen::Index i = 1; i < x.size(); ++i)
    if (x(i) > x(static_cast<Eigen::Index>(best))) best = static_cast<std::size_t>(i);
  return best;
}

Matrix wnorm_masked(const Matrix& p) {
  Matrix guarded = p.array() + kLogEpsilon;
  Matrix w(p.rows(), p.cols());
  for (Eigen::Index c = 0; c < p.cols(); ++c) {
    const double inv_sum = 1.0 / guarded.col(c).sum();
    for (Eigen::Index r = 0; r < p.rows(); ++r)
      w(r, c) = p(r, c) > 0 ? inv_sum - 1.0 / guarded(r, c) : 0.0;
  }
  return w;
}

}  // namespace airet::inference
