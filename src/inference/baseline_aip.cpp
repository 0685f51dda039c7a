#include "airet/inference/baseline_aip.hpp"

namespace airet::inference::baseline {

Matrix norm_columns(const Matrix& m) {
  Matrix out = m;
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    const double s = m.col(c).sum();
    out.col(c) = s == 0 ? Vector::Constant(m.rows(), 1.0 / static_cast<double>(m.rows()))
                        : Vector(m.col(c) / s);
  }
  return out;
}

namespace {
Matrix log_matrix(const Matrix& m) {
  return (m.array() + kLogEpsilon).log().matrix();
}
Vector onehot(Eigen::Index n, Eigen::Index i) {
  Vector v = Vector::Zero(n);
  v(i) = 1;
  return v;
}
constexpr int kSweeps = 4;
}  // namespace

AipResult aip_select_action(const FactorMdp& mdp) {
  const Matrix A = norm_columns(mdp.A);
  const Eigen::Index n = A.rows();
  const Vector D = norm_columns(mdp.D);
  const Vector E = norm_columns(mdp.E);
  const std::size_t P = mdp.B.size();
  const Matrix lnA = log_matrix(A);
  const Vector lnC = spm_log(softmax(mdp.C));
  const Vector lnE = spm_log(E);
  const Vector lnD = spm_log(D);
  std::vector<Matrix> Bf(P), lnBf(P), lnBb(P);
  for (std::size_t p = 0; p < P; ++p) {
    Bf[p] = norm_columns(mdp.B[p]);
    lnBf[p] = log_matrix(Bf[p]);
    lnBb[p] = log_matrix(Bf[p].transpose());  // normalise first, then transpose
  }
  const auto s0 = static_cast<Eigen::Index>(argmax(D));
  // Action-selection copies hallucinate that they observe the MAP state.
  const Eigen::Index o0 = mdp.o ? *mdp.o : static_cast<Eigen::Index>(argmax(A.col(s0)));
  std::vector<std::array<Vector, 2>> x(P);
  for (auto& xp : x) xp = {D, Vector::Constant(n, 1.0 / static_cast<double>(n))};
  AipResult out;
  Vector O[2] = {onehot(n, o0), Vector::Zero(n)};
  for (int t = 0; t < 2; ++t) {
    if (t == 1) {
      const auto s1 = static_cast<Eigen::Index>(argmax(Bf[out.action].col(s0)));
      O[1] = onehot(n, static_cast<Eigen::Index>(argmax(A.col(s1))));
    }
    Vector G = Vector::Zero(static_cast<Eigen::Index>(P));
    Vector F = Vector::Zero(static_cast<Eigen::Index>(P));
    for (std::size_t p = 0; p < P; ++p) {
      for (int sweep = 0; sweep < kSweeps; ++sweep) {
        double Fp = 0;
        for (int tau = 0; tau < 2; ++tau) {
          const Vector qL = tau <= t ? Vector(lnA * O[tau]) : Vector::Zero(n);
          Vector px, ptilde;
          if (tau == 0) {
            px = lnD + lnBb[p] * x[p][1];
            ptilde = lnD;  // the backward message is left out of F on purpose (aip.m)
          } else {
            px = lnBf[p] * x[p][0];
            ptilde = px;
          }
          const Vector& old = x[p][static_cast<std::size_t>(tau)];
          Fp += old.dot(-spm_log(old) + ptilde - qL);
          x[p][static_cast<std::size_t>(tau)] = softmax(px + qL);
        }
        F(static_cast<Eigen::Index>(p)) = Fp;
      }
      for (int tau = t; tau < 2; ++tau) {
        const Vector qo = A * x[p][static_cast<std::size_t>(tau)];
        G(static_cast<Eigen::Index>(p)) += qo.dot(lnC - spm_log(qo));
      }
    }
    const Vector q = softmax(lnE + G + F);
    if (t == 0) {
      out.action = argmax(q);
      out.q = q;
      out.G = G;
      out.F = F;
    }
    out.X = Matrix::Zero(n, 2);
    for (std::size_t p = 0; p < P; ++p)
      for (int tau = 0; tau < 2; ++tau)
        out.X.col(tau) += q(static_cast<Eigen::Index>(p)) * x[p][static_cast<std::size_t>(tau)];
  }
  return out;
}

Vector perceive(const FactorMdp& template_mdp, const Vector& d, int observation, double kappa) {
  FactorMdp copy = template_mdp;
  copy.C = Vector::Zero(template_mdp.A.rows());
  copy.D = d;
  copy.o = observation;
  const AipResult r = aip_select_action(copy);
  return norm_columns(Vector(d + kappa * r.X.col(0)));
}

}  // namespace airet::inference::baseline
