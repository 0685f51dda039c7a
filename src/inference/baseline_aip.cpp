#include "airet/inference/baseline_aip.hpp"

#include <cstring>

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

// ---- FactorPlanner ----------------------------------------------------------------------------
// The two-state path repeats aip_select_action's operations on Eigen's fixed-size types. Element-
// wise operations, logs and exponentials go through the same packet functions as the dynamic
// vectors of size 2 did (one SSE packet each), and every sum of two terms is one rounding in
// either order. The products follow Eigen's matrix-vector kernel, which starts from 0 and adds
// its result to the destination: (a0 x0 + a1 x1) + 0, so a product that is -0 comes out +0 as
// before. Vectors with one entry per action keep Eigen's dynamic types (their sums of three and
// more terms depend on the traversal) and are only reused, not re-allocated.

namespace {
using V2 = Eigen::Vector2d;
using M2 = Eigen::Matrix2d;

V2 log2(const V2& x) {
  return (x.array() + kLogEpsilon).log().matrix();
}
V2 softmax2(const V2& x) {
  const V2 e = (x.array() - x.maxCoeff()).exp().matrix();
  return e / e.sum();
}
V2 product2(const M2& m, const V2& x) {
  V2 r;
  for (Eigen::Index i = 0; i < 2; ++i) r(i) = (m(i, 0) * x(0) + m(i, 1) * x(1)) + 0.0;
  return r;
}
V2 norm2(const V2& x) {
  const double s = x.sum();
  return s == 0 ? V2::Constant(0.5) : V2(x / s);
}
// The entry of `recent` whose key has the bits of `key`, or nullptr.
template <class Entry>
Entry* find_recent(std::vector<Entry>& recent, const std::vector<double>& key) {
  for (Entry& e : recent)
    if (e.key.size() == key.size() &&
        std::memcmp(e.key.data(), key.data(), key.size() * sizeof(double)) == 0)
      return &e;
  return nullptr;
}
// Where a new result goes: a new entry while there are fewer than `limit`, else the oldest.
template <class Entry>
Entry& slot_for(std::vector<Entry>& recent, std::size_t& next, std::size_t limit) {
  if (recent.size() < limit) return recent.emplace_back();
  Entry& e = recent[next];
  next = (next + 1) % limit;
  return e;
}
void append(std::vector<double>& key, const Vector& v) {
  key.insert(key.end(), v.data(), v.data() + v.size());
}

Eigen::Index argmax2(const V2& x) {
  return x(1) > x(0) ? 1 : 0;
}
V2 onehot2(Eigen::Index i) {
  V2 v = V2::Zero();
  v(i) = 1;
  return v;
}
}  // namespace

FactorPlanner::FactorPlanner(const Matrix& A, const std::vector<Matrix>& B) : A_(A), B_(B) {
  two_ = A.rows() == 2 && A.cols() == 2 && !B.empty();
  for (const Matrix& b : B) two_ = two_ && b.rows() == 2 && b.cols() == 2;
  if (!two_) return;
  const Matrix An = norm_columns(A);
  A2_ = An;
  lnA2_ = log_matrix(An);
  for (const Matrix& b : B) {
    const Matrix bf = norm_columns(b);
    Bf2_.push_back(bf);
    lnBf2_.push_back(log_matrix(bf));
    lnBb2_.push_back(log_matrix(bf.transpose()));  // normalise first, then transpose
  }
  x2_.resize(B.size());
}

void FactorPlanner::select(const Vector& C, const Vector& D, const Vector& E, std::optional<int> o,
                           AipResult& out) {
  const bool fits = two_ && C.size() == 2 && D.size() == 2 &&
                    E.size() == static_cast<Eigen::Index>(B_.size()) && (!o || *o == 0 || *o == 1);
  if (!fits) {
    out = aip_select_action(FactorMdp{A_, B_, C, D, E, o});
    return;
  }
  key_.clear();
  append(key_, C);
  append(key_, D);
  append(key_, E);
  key_.push_back(o ? *o : -1);
  if (const Recent* r = find_recent(recent_select_, key_)) {
    out = r->result;
    return;
  }
  select2(log2(softmax2(V2(C))), V2(D), E, o, out);
  Recent& slot = slot_for(recent_select_, next_select_, kRecent);
  slot.key = key_;
  slot.result = out;
}

// lnC is ln softmax(C); Draw and Eraw are D and E before they are normalised.
void FactorPlanner::select2(const V2& lnC, const V2& Draw, const Vector& Eraw, std::optional<int> o,
                            AipResult& out) {
  const V2 D = norm2(Draw);
  const Eigen::Index P = Eraw.size();
  // norm_columns(E) on a one-column matrix, as aip_select_action does.
  E_.resize(P);
  {
    const double s = Eraw.sum();
    if (s == 0)
      E_.setConstant(1.0 / static_cast<double>(P));
    else
      E_ = Eraw / s;
  }
  lnE_ = (E_.array() + kLogEpsilon).log().matrix();
  const V2 lnD = log2(D);
  const Eigen::Index s0 = argmax2(D);
  const Eigen::Index o0 = o ? *o : argmax2(A2_.col(s0));
  for (auto& xp : x2_) xp = {D, V2::Constant(0.5)};
  V2 O[2] = {onehot2(o0), V2::Zero()};
  G_.resize(P);
  F_.resize(P);
  for (int t = 0; t < 2; ++t) {
    if (t == 1) {
      const Eigen::Index s1 = argmax2(Bf2_[out.action].col(s0));
      O[1] = onehot2(argmax2(A2_.col(s1)));
    }
    G_.setZero();
    F_.setZero();
    for (Eigen::Index p = 0; p < P; ++p) {
      auto& x = x2_[static_cast<std::size_t>(p)];
      const M2& lnBf = lnBf2_[static_cast<std::size_t>(p)];
      const M2& lnBb = lnBb2_[static_cast<std::size_t>(p)];
      for (int sweep = 0; sweep < kSweeps; ++sweep) {
        double Fp = 0;
        for (int tau = 0; tau < 2; ++tau) {
          const V2 qL = tau <= t ? product2(lnA2_, O[tau]) : V2::Zero();
          V2 px, ptilde;
          if (tau == 0) {
            px = lnD + product2(lnBb, x[1]);
            ptilde = lnD;
          } else {
            px = product2(lnBf, x[0]);
            ptilde = px;
          }
          V2& old = x[static_cast<std::size_t>(tau)];
          const V2 ln_old = log2(old);
          Fp += old.dot(-ln_old + ptilde - qL);
          old = softmax2(px + qL);
        }
        F_(p) = Fp;
      }
      for (int tau = t; tau < 2; ++tau) {
        const V2 qo = product2(A2_, x[static_cast<std::size_t>(tau)]);
        const V2 ln_qo = log2(qo);
        G_(p) += qo.dot(lnC - ln_qo);
      }
    }
    sum_ = lnE_ + G_ + F_;
    q_ = (sum_.array() - sum_.maxCoeff()).exp().matrix();
    q_ /= q_.sum();
    if (t == 0) {
      out.action = argmax(q_);
      out.q = q_;
      out.G = G_;
      out.F = F_;
    }
  }
  // The model average after t = 1 (the one at t = 0 is overwritten there).
  M2 X = M2::Zero();
  for (Eigen::Index p = 0; p < P; ++p)
    for (int tau = 0; tau < 2; ++tau)
      X.col(tau) += q_(p) * x2_[static_cast<std::size_t>(p)][static_cast<std::size_t>(tau)];
  out.X = X;
}

void FactorPlanner::perceive(const Vector& E, Vector& d, int observation, double kappa) {
  const bool fits = two_ && d.size() == 2 && E.size() == static_cast<Eigen::Index>(B_.size()) &&
                    (observation == 0 || observation == 1);
  if (!fits) {
    d = baseline::perceive(FactorMdp{A_, B_, Vector::Zero(A_.rows()), d, E, std::nullopt}, d,
                           observation, kappa);
    return;
  }
  key_.clear();
  append(key_, d);
  append(key_, E);
  key_.push_back(observation);
  key_.push_back(kappa);
  if (const Recent* r = find_recent(recent_perceive_, key_)) {
    d = r->d;
    return;
  }
  select2(log2(softmax2(V2::Zero())), V2(d), E, observation, scratch_);
  const V2 dn = norm2(V2(d) + kappa * V2(scratch_.X.col(0)));
  d = dn;
  Recent& slot = slot_for(recent_perceive_, next_perceive_, kRecent);
  slot.key = key_;
  slot.d = d;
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
