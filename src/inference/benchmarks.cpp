#include "airet/inference/benchmarks.hpp"

#include <memory>
#include <random>

#include "airet/inference/action_selection.hpp"
#include "airet/inference/agent.hpp"

namespace airet::inference {
namespace {

Matrix random_columns(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.05, 1.0);
  Matrix m(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = u(rng);
    m.col(c) /= m.col(c).sum();
  }
  return m;
}

}  // namespace

GenerativeModel factorial_benchmark_model(int modalities, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  GenerativeModel m;
  m.num_states = {5, 6, 8};
  m.num_controls = {2, 3, 1};
  m.num_obs = modalities == 2 ? std::vector<int>{5, 6} : std::vector<int>{5, 6, 8};
  const auto S = static_cast<Eigen::Index>(m.num_joint_states());
  for (int o : m.num_obs) m.A.push_back(random_columns(o, S, rng));
  for (std::size_t f = 0; f < 3; ++f) {
    std::vector<Matrix> b;
    for (int u = 0; u < m.num_controls[f]; ++u)
      b.push_back(random_columns(m.num_states[f], m.num_states[f], rng));
    m.B.push_back(std::move(b));
  }
  for (int o : m.num_obs) {
    Matrix c = Matrix::Zero(o, 1);
    c(0, 0) = 2.0;
    c(o - 1, 0) = -1.0;
    m.C.push_back(c);
  }
  return m;
}

GenerativeModel retail_benchmark_model() {
  // Situations: 0 home, 1 at shelf, 2 at cart, 3 holding left, 4 holding right, 5 placed,
  // 6 scanned, 7 blocked. Actions: idle, moveShelf, moveCart, pickLeft, pickRight, place, scan,
  // moveHome. Each action reaches its target with 0.85, else stays.
  GenerativeModel m;
  m.num_states = {8, 3};
  m.num_controls = {8, 1};
  m.num_obs = {8, 3};
  const int target[8] = {-1, 1, 2, 3, 4, 5, 6, 0};
  std::vector<Matrix> b;
  for (int u = 0; u < 8; ++u) {
    Matrix t = Matrix::Identity(8, 8);
    if (target[u] >= 0)
      for (int s = 0; s < 8; ++s) {
        t.col(s).setZero();
        t(s, s) += 0.15;
        t(target[u], s) += 0.85;
      }
    b.push_back(t);
  }
  m.B.push_back(b);
  Matrix object(3, 3);
  object << 0.9, 0.05, 0.0, 0.1, 0.9, 0.05, 0.0, 0.05, 0.95;
  m.B.push_back({object});
  const Eigen::Index S = 24;
  Matrix a0 = Matrix::Zero(8, S), a1 = Matrix::Zero(3, S);
  for (Eigen::Index x = 0; x < S; ++x) {
    const Eigen::Index s = x / 3, o = x % 3;
    for (Eigen::Index k = 0; k < 8; ++k) a0(k, x) = k == s ? 0.86 : 0.02;
    for (Eigen::Index k = 0; k < 3; ++k) a1(k, x) = k == o ? 0.9 : 0.05;
  }
  m.A = {a0, a1};
  Matrix c0 = Matrix::Zero(8, 1), c1 = Matrix::Zero(3, 1);
  c0(5, 0) = 3.0;
  c0(7, 0) = -2.0;
  c1(2, 0) = 1.0;
  m.C = {c0, c1};
  return m;
}

std::vector<BenchmarkCase> benchmark_cases() {
  std::vector<BenchmarkCase> out;
  for (int modalities : {2, 3})
    for (int len : {1, 2, 3}) {
      Params p;
      p.policy_len = len;
      auto agent = std::make_shared<Agent>(factorial_benchmark_model(modalities), p);
      auto t = std::make_shared<std::size_t>(0);
      out.push_back({"factors 5,6,8 / " + std::to_string(modalities) + " modalities / policy_len " +
                         std::to_string(len),
                     [agent, t, modalities] {
                       const std::size_t k = (*t)++;
                       std::vector<int> obs{static_cast<int>(k % 5), static_cast<int>(k % 6)};
                       if (modalities == 3) obs.push_back(static_cast<int>(k % 8));
                       agent->step(obs);
                     },
                     len == 3 ? std::size_t{30} : std::size_t{300}});
    }
  for (int len : {1, 2, 3}) {
    Params p;
    p.policy_len = len;
    auto agent = std::make_shared<Agent>(retail_benchmark_model(), p);
    auto t = std::make_shared<std::size_t>(0);
    out.push_back({"retail 8 actions / policy_len " + std::to_string(len),
                   [agent, t] {
                     const std::size_t k = (*t)++;
                     agent->step({static_cast<int>(k % 8), static_cast<int>(k % 3)});
                   },
                   len == 3 ? std::size_t{100} : std::size_t{1000}});
  }
  for (Flavour flavour : {Flavour::Airet, Flavour::Baseline}) {
    SelectorOptions o;
    o.flavour = flavour;
    auto selector =
        std::make_shared<ActionSelector>(baseline_tiago_domain(flavour == Flavour::Airet), o);
    const Goal goal{{{"isHolding", true, {}}}};
    const Observations obs{{"isHolding", false},
                           {"isReachable", false},
                           {"isAt", false},
                           {"isSpotEmpty", true},
                           {"isPlacedAt", false}};
    out.push_back({std::string("adaptive action selection, pick task (") +
                       (flavour == Flavour::Airet ? "airet" : "baseline") + ")",
                   [selector, goal, obs] {
                     selector->reset();
                     selector->decide(goal, obs);
                   },
                   2000});
  }
  return out;
}

}  // namespace airet::inference
