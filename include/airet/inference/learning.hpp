#pragma once
// Dirichlet learning of A, B and D in pymdp v0.0.7.1's form (learning.py). Structural zeros of A
// and B are never learned (the mask is A > 0 / B > 0); there is no forgetting.
#include <vector>

#include "airet/inference/model.hpp"

namespace airet::inference {

// pA[m] += lr * onehot(o_m) (x) joint(qs), where A[m] > 0; then A = normalise(pA).
void learn_A(GenerativeModel& model, const std::vector<int>& obs, const std::vector<Vector>& qs,
             double lr);

// pB[f][:, :, a_f] += lr * qs[f] (x) qs_prev[f], where B > 0; then B = normalise(pB).
void learn_B(GenerativeModel& model, const std::vector<int>& action, const std::vector<Vector>& qs,
             const std::vector<Vector>& qs_prev, double lr);

// pD[f] += lr * qs_t0[f] where pD > 0; then D = normalise(pD).
void learn_D(GenerativeModel& model, const std::vector<Vector>& qs_t0, double lr);

}  // namespace airet::inference
