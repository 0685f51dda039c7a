#pragma once
// The generative model in pymdp v0.0.7.1's layout, and its validation.
//
// A[m] is stored as a (num_obs[m] x prod(num_states)) matrix whose column index is the C-order
// joint state (s0 slowest), i.e. numpy's A[m][o, s0, s1, ...] flattened over the state axes.
// B[f][u] is the (ns_f x ns_f) matrix B[f][s', s, u]. C[m] is (num_obs[m] x T); a 1-D C has
// T = 1 and is tiled over the planning horizon.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "airet/error.hpp"
#include "airet/inference/maths.hpp"

namespace airet::inference {

// A policy: [step][factor] control indices.
using Policy = std::vector<std::vector<int>>;

enum class InfoGain {
  Joint,
  PerModality
};  // joint = SPM / pymdp 0.0.7.1; per-modality = later pymdp
enum class ActionSelection { Deterministic, Stochastic };
enum class SamplingMode { Marginal, Full };

struct Params {
  int policy_len = 1;
  double gamma = 16.0;
  double alpha = 16.0;
  bool use_utility = true;
  bool use_states_info_gain = true;
  bool use_param_info_gain = false;
  InfoGain info_gain = InfoGain::Joint;
  ActionSelection action_selection = ActionSelection::Deterministic;
  SamplingMode sampling_mode = SamplingMode::Marginal;
  int num_iter = 10;
  double dF = 1.0;  // initial free-energy change (pymdp's default; only the first test uses it)
  double dF_tol = 0.001;
  double lr_pA = 1.0;
  double lr_pB = 1.0;
  double lr_pD = 1.0;
  std::uint64_t seed = 0;  // for stochastic selection (pymdp's numpy RNG is not reproduced)
};

struct GenerativeModel {
  std::vector<int> num_states;    // per factor
  std::vector<int> num_controls;  // per factor
  std::vector<int> num_obs;       // per modality
  std::vector<Matrix> A;
  std::vector<std::vector<Matrix>> B;
  std::vector<Matrix> C;
  std::vector<Vector> D;
  std::optional<Vector> E;  // over policies; nullopt = uniform
  std::optional<std::vector<Matrix>> pA;
  std::optional<std::vector<std::vector<Matrix>>> pB;
  std::optional<std::vector<Vector>> pD;

  std::size_t num_factors() const { return num_states.size(); }
  std::size_t num_modalities() const { return num_obs.size(); }
  std::size_t num_joint_states() const { return joint_size(num_states); }
};

// Thrown for an invalid model; what() is "<path>: <problem>", e.g. "A[1][:][0][2]: column sums to
// 0.93, not 1". The loader prefixes the file name.
class ModelError : public airet::Error {
 public:
  explicit ModelError(const std::string& message,
                      std::optional<airet::SourceLocation> where = std::nullopt)
      : airet::Error(message, "model", std::move(where)) {}
};

// The largest spaces a model may span; beyond them the engine would exhaust memory or run for
// hours, so the model is refused before anything is allocated for them.
inline constexpr std::size_t kMaxJointStates = std::size_t{1} << 22;
inline constexpr std::size_t kMaxJointOutcomes = std::size_t{1} << 22;  // joint info gain only
inline constexpr std::size_t kMaxPolicies = std::size_t{1} << 20;

// Refuses (ModelError naming the size) a model whose joint state space, joint outcome space (when
// the joint form of the state information gain needs it) or policy space (when the policies are
// to be enumerated from policy_len) is larger than the limits above. Needs num_states,
// num_controls and num_obs only.
void check_model_size(const GenerativeModel& model, const Params& params, bool enumerate_policies);

// pymdp's np.allclose(sum, 1): |sum - 1| <= 1e-8 + 1e-5.
inline constexpr double kNormalisationTolerance = 1e-8 + 1e-5;

// Fills in defaults (C zeros, D uniform or normalised pD) and checks every array: shapes,
// normalisation, negative entries, NaN/Inf, E length against `num_policies`. Throws ModelError.
void complete_and_validate(GenerativeModel& model, const Params& params, std::size_t num_policies);

// Checks a policy set against the model (steps, factors, control ranges). Throws ModelError.
void validate_policies(const GenerativeModel& model, const std::vector<Policy>& policies);

// "[i][j]..." for a C-order flat index into a tensor of the given shape.
std::string index_path(std::size_t flat, const std::vector<int>& shape);

}  // namespace airet::inference
