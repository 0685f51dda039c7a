#include "airet/inference/learning.hpp"

namespace airet::inference {
namespace {
Matrix normalise_columns(const Matrix& m) {
  Matrix out = m;
  for (Eigen::Index c = 0; c < m.cols(); ++c) out.col(c) = m.col(c) / m.col(c).sum();
  return out;
}
}  // namespace

void learn_A(GenerativeModel& model, const std::vector<int>& obs, const std::vector<Vector>& qs,
             double lr) {
  if (!model.pA) throw ModelError("learn: A needs pA");
  const Vector qx = joint(qs);
  for (std::size_t m = 0; m < model.A.size(); ++m) {
    Matrix& pA = (*model.pA)[m];
    for (Eigen::Index x = 0; x < qx.size(); ++x)
      if (model.A[m](obs[m], x) > 0) pA(obs[m], x) += lr * qx(x);
    model.A[m] = normalise_columns(pA);
  }
}

void learn_B(GenerativeModel& model, const std::vector<int>& action, const std::vector<Vector>& qs,
             const std::vector<Vector>& qs_prev, double lr) {
  if (!model.pB) throw ModelError("learn: B needs pB");
  for (std::size_t f = 0; f < model.B.size(); ++f) {
    const auto a = static_cast<std::size_t>(action[f]);
    Matrix& pB = (*model.pB)[f][a];
    const Matrix dfdb = qs[f] * qs_prev[f].transpose();
    pB.array() += lr * dfdb.array() * (model.B[f][a].array() > 0).cast<double>();
    for (std::size_t u = 0; u < model.B[f].size(); ++u)
      model.B[f][u] = normalise_columns((*model.pB)[f][u]);
  }
}

void learn_D(GenerativeModel& model, const std::vector<Vector>& qs_t0, double lr) {
  if (!model.pD) throw ModelError("learn: D needs pD");
  model.D.resize(model.pD->size());
  for (std::size_t f = 0; f < model.pD->size(); ++f) {
    Vector& pD = (*model.pD)[f];
    for (Eigen::Index s = 0; s < pD.size(); ++s)
      if (pD(s) > 0) pD(s) += lr * qs_t0[f](s);
    model.D[f] = pD / pD.sum();
  }
}

}  // namespace airet::inference
