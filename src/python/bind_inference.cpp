// The engine under airet.Agent (python/airet/agent.py): `_AgentCore` runs pymdp 0.0.7.1's
// VANILLA loop on the C++ engine (src/inference) while the Agent's numpy attributes stay the
// truth, as in pymdp: users assign agent.D[0] = ..., agent.C[1][1] = 3.0 or agent.gamma = 4 between
// calls. Each call compares the model arrays it reads with the copy the engine holds (a memcmp of
// float64 buffers; infer_states only the rows of A of the observed outcomes, and B after an action
// or D before one; infer_policies A, B, C, E) and rebuilds the engine's model from all arrays when
// something changed. An edit is so seen by the first call that reads the edited part, as in pymdp.
// Also: the thesis's textbook EFE terms (risk, ambiguity) and the `airet aif` runner.
#include <algorithm>
#include <atomic>
#include <cstring>
#include <ctime>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "airet/inference/agent.hpp"
#include "airet/inference/benchmarks.hpp"
#include "airet/inference/control.hpp"
#include "airet/inference/inference.hpp"
#include "airet/inference/io.hpp"
#include "airet/inference/learning.hpp"
#include "airet/inference/mmp.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "numpy_view.hpp"

namespace py = pybind11;
namespace inf = airet::inference;

namespace airet::python {
namespace {

using inf::GenerativeModel;
using inf::Params;
using inf::Policy;

// Policies at least this many are evaluated with the GIL released (below it, releasing costs
// more than it frees).
constexpr std::size_t kReleaseGilPolicies = 64;

// The model attributes of an Agent, in the order the engine reads them.
constexpr const char* kArrays[] = {"A", "B", "C", "D", "E", "pA", "pB", "pD"};
constexpr std::size_t kNumArrays = sizeof(kArrays) / sizeof(kArrays[0]);
// Bits of AgentCore::sync's `reads`, in kArrays' order.
constexpr unsigned kReadsA = 1u << 0, kReadsB = 1u << 1, kReadsC = 1u << 2, kReadsD = 1u << 3,
                   kReadsE = 1u << 4, kReadsPA = 1u << 5, kReadsPB = 1u << 6,
                   kReadsAll = (1u << kNumArrays) - 1;

// Attribute names as interned Python strings, made once: agent.attr("gamma") would build a new
// str on every call, and the per-step cost of the Python layer is mostly such lookups.
#define AIRET_NAME(text)                                          \
  ([]() -> py::handle {                                           \
    static PyObject* interned = PyUnicode_InternFromString(text); \
    return interned;                                              \
  }())

py::handle array_name(std::size_t i) {
  static const std::vector<PyObject*> names = [] {
    std::vector<PyObject*> out;
    for (const char* n : kArrays) out.push_back(PyUnicode_InternFromString(n));
    return out;
  }();
  return names[i];
}

// The float64 contents of one model attribute (A, B, ...) as last seen, to notice changes.
struct Snapshot {
  bool present = false;
  std::vector<std::vector<py::ssize_t>> shapes;
  std::vector<std::vector<double>> data;

  // True when `obj` still holds exactly these arrays. Object arrays of C-contiguous float64
  // arrays (what airet.Agent stores) are read through numpy's layout; other containers take the
  // general path.
  bool same_as(const py::handle& obj) const {
    if (obj.is_none()) return !present;
    if (!present) return false;
    if (const numpy_view::View a(obj.ptr()); a) {
      if (a.is_object_vector()) {
        const auto n = static_cast<std::size_t>(a.shape()[0]);
        if (n != shapes.size()) return false;
        PyObject* const* items = static_cast<PyObject* const*>(a.data());
        for (std::size_t i = 0; i < n; ++i)
          if (!same_item(items[i], i)) return false;
        return true;
      }
      return shapes.size() == 1 && same_item(obj.ptr(), 0);
    }
    const auto n = PyObject_Length(obj.ptr());
    if (n < 0) {
      PyErr_Clear();
      return false;
    }
    if (static_cast<std::size_t>(n) != shapes.size()) return false;
    std::size_t i = 0;
    for (py::handle item : obj)
      if (!same_item(item.ptr(), i++)) return false;
    return true;
  }

  // True when `obj` (A) is an object array of arrays of the same shapes whose rows rows[m]
  // (A[m][rows[m], ...], the outcome infer_states reads) have the same contents: the other
  // rows are compared by the next call that reads them (infer_policies). Any other container,
  // or an index out of range, takes the full comparison.
  bool same_rows(const py::handle& obj, const std::vector<int>& rows) const {
    if (!present || rows.size() != shapes.size()) return same_as(obj);
    const numpy_view::View a(obj.ptr());
    if (!a || !a.is_object_vector() || static_cast<std::size_t>(a.shape()[0]) != shapes.size())
      return same_as(obj);
    PyObject* const* items = static_cast<PyObject* const*>(a.data());
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const auto rows_i = shapes[i].empty() ? 0 : shapes[i][0];
      if (rows[i] < 0 || rows[i] >= rows_i) return same_as(obj);
      const auto row_size = data[i].size() / static_cast<std::size_t>(rows_i);
      if (!same_item(items[i], i, static_cast<std::size_t>(rows[i]) * row_size, row_size))
        return false;
    }
    return true;
  }

  // Item i is a C-contiguous float64 array of the same shape and contents (of the `count`
  // doubles from `offset`, by default all of them).
  bool same_item(PyObject* item, std::size_t i, std::size_t offset = 0,
                 std::size_t count = static_cast<std::size_t>(-1)) const {
    const numpy_view::View a(item);
    if (!a || !a.is_float64()) return false;
    const auto& shape = shapes[i];
    if (static_cast<std::size_t>(a.ndim()) != shape.size()) return false;
    for (py::ssize_t d = 0; d < a.ndim(); ++d)
      if (a.shape()[d] != shape[static_cast<std::size_t>(d)]) return false;
    count = std::min(count, data[i].size() - std::min(offset, data[i].size()));
    return std::memcmp(static_cast<const double*>(a.data()) + offset, data[i].data() + offset,
                       count * sizeof(double)) == 0;
  }

  void take(const std::vector<py::array_t<double>>* arrays) {
    present = arrays != nullptr;
    shapes.clear();
    data.clear();
    if (!arrays) return;
    for (const auto& a : *arrays) {
      shapes.emplace_back(a.shape(), a.shape() + a.ndim());
      data.emplace_back(a.data(), a.data() + a.size());
    }
  }
};

inf::ActionSelection parse_selection(const std::string& s) {
  if (s == "deterministic") return inf::ActionSelection::Deterministic;
  if (s == "stochastic") return inf::ActionSelection::Stochastic;
  throw py::value_error("action_selection must be 'deterministic' or 'stochastic', not '" + s +
                        "'");
}
inf::SamplingMode parse_sampling(const std::string& s) {
  if (s == "marginal") return inf::SamplingMode::Marginal;
  if (s == "full") return inf::SamplingMode::Full;
  throw py::value_error("sampling_mode must be 'marginal' or 'full', not '" + s + "'");
}
inf::InfoGain parse_info_gain(const std::string& s) {
  if (s == "joint") return inf::InfoGain::Joint;
  if (s == "per_modality") return inf::InfoGain::PerModality;
  throw py::value_error("info_gain must be 'joint' or 'per_modality', not '" + s + "'");
}

// "all" or a list of indices -> the set of indices kept for learning.
std::vector<bool> selection(const py::handle& which, std::size_t n, const char* name) {
  std::vector<bool> out(n, true);
  if (py::isinstance<py::str>(which)) {
    if (which.cast<std::string>() != "all")
      throw py::value_error(std::string(name) + " must be 'all' or a list of indices");
    return out;
  }
  std::fill(out.begin(), out.end(), false);
  for (py::handle i : which) {
    const auto k = i.cast<long long>();
    if (k < 0 || static_cast<std::size_t>(k) >= n)
      throw py::value_error(std::string(name) + ": index " + std::to_string(k) + " out of range");
    out[static_cast<std::size_t>(k)] = true;
  }
  return out;
}

// One agent attribute's parsed value, parsed again only when the attribute is another object.
// Only immutable Python scalars (float, int, bool, str) are kept: a 0-d numpy array could change
// in place under the same identity.
template <class T>
class ParsedAttr {
 public:
  template <class Parse>
  const T& get(const py::handle& agent, py::handle name, Parse parse) {
    py::object obj = agent.attr(name);
    if (!last_ || !obj.is(last_)) {
      value_ = parse(obj);
      PyObject* o = obj.ptr();
      const bool immutable = PyFloat_CheckExact(o) || PyLong_CheckExact(o) || PyBool_Check(o) ||
                             PyUnicode_CheckExact(o);
      last_ = immutable ? std::move(obj) : py::object();
    }
    return value_;
  }

 private:
  py::object last_;
  T value_{};
};

class AgentCore {
 public:
  explicit AgentCore(const py::handle& agent)
      : rng_(agent.attr(AIRET_NAME("seed")).cast<std::uint64_t>()) {
    read_params(agent);
    read_policies(agent);
    rebuild_model(agent);
  }

  // One call at a time per agent: infer_policies releases the GIL, and without this another
  // Python thread could rebuild the model or the evaluator it is reading. The lock is waited for
  // with the GIL released, because its owner may need the GIL to finish; a call made from inside a
  // call on the same thread (an attribute hook of a subclass) is an error instead of a deadlock.
  class Call {
   public:
    explicit Call(AgentCore& core) : core_(core), lock_(core.mutex_, std::try_to_lock) {
      if (!lock_.owns_lock()) {
        if (core_.owner_.load() == std::this_thread::get_id())
          throw py::value_error(
              "airet.Agent: a method was called from inside another method of the same agent");
        py::gil_scoped_release release;
        lock_.lock();
      }
      core_.owner_ = std::this_thread::get_id();
    }
    ~Call() { core_.owner_ = std::thread::id(); }
    Call(const Call&) = delete;
    Call& operator=(const Call&) = delete;

   private:
    AgentCore& core_;
    std::unique_lock<std::mutex> lock_;
  };

  py::object infer_states(const py::handle& agent, const py::handle& observation) {
    const Call call(*this);
    const std::vector<int> obs = ints_from_python(observation, "observation");
    {
      // Only what this call reads: the observed rows of A, and B (after an action) or D.
      const bool acted = !agent.attr(AIRET_NAME("action")).is_none();
      sync(agent, acted ? kReadsB : kReadsD, &obs);
    }
    read_inference_params(agent);
    const auto& prev = current_qs(agent);
    const auto action = current_action(agent);
    const std::vector<inf::Vector> prior =
        action ? inf::predict_states(model_.B, prev, *action) : model_.D;
    inf::StateBelief belief =
        inf::infer_states(inf::log_likelihood(model_, obs), model_.num_states, prior, params_);
    qs_ = std::move(belief.qs);
    qs_obj_ = qs_pool_.vectors(qs_);
    agent.attr(AIRET_NAME("qs")) = qs_obj_;
    return qs_obj_;
  }

  // The policy posterior as pymdp leaves it: q_pi and G on the agent, and returned as a pair.
  py::tuple publish_policies(const py::handle& agent, const inf::PolicyPosterior& post) {
    q_pi_ = post.q_pi;
    q_pi_obj_ = q_pi_pool_.vector(post.q_pi);
    py::object G = G_pool_.vector(post.neg_efe);
    agent.attr(AIRET_NAME("q_pi")) = q_pi_obj_;
    agent.attr(AIRET_NAME("G")) = G;
    return py::make_tuple(q_pi_obj_, G);
  }

  py::tuple infer_policies(const py::handle& agent) {
    const Call call(*this);
    read_policy_params(agent);
    // What the policy evaluation reads: A, B, C, E, and pA, pB for their information gain.
    sync(agent, kReadsA | kReadsB | kReadsC | kReadsE |
                    (params_.use_param_info_gain ? kReadsPA | kReadsPB : 0u));
    const auto& qs = current_qs(agent);
    inf::PolicyPosterior post;
    if (policies_.size() >= kReleaseGilPolicies) {
      py::gil_scoped_release release;
      post = evaluator_->evaluate(qs);
    } else {
      post = evaluator_->evaluate(qs);
    }
    return publish_policies(agent, post);
  }

  py::object sample_action(const py::handle& agent) {
    const Call call(*this);
    read_selection_params(agent);
    py::object q_pi_attr = agent.attr(AIRET_NAME("q_pi"));
    if (q_pi_attr.is_none())
      throw py::value_error("sample_action: call infer_policies() first (q_pi is None)");
    if (!q_pi_attr.is(q_pi_obj_)) {
      q_pi_ = vector_from_numpy(float_array(q_pi_attr, "q_pi"), "q_pi");
      q_pi_obj_ = q_pi_attr;
    }
    if (static_cast<std::size_t>(q_pi_.size()) != policies_.size())
      throw inf::ModelError("q_pi: has " + std::to_string(q_pi_.size()) + " entries, expected " +
                            std::to_string(policies_.size()) + " (one per policy)");
    const inf::ActionChoice choice =
        inf::select_action(q_pi_, policies_, model_.num_controls, params_, rng_);
    action_ = choice.action;
    const std::vector<double> action(choice.action.begin(), choice.action.end());
    action_obj_ = action_pool_.vector(action.data(), static_cast<py::ssize_t>(action.size()));
    agent.attr(AIRET_NAME("action")) = action_obj_;
    return action_obj_;
  }

  // MMP state inference (pymdp 0.0.7.1's update_posterior_states_full): obs_seq is the window's
  // observations, prev_actions its actions (None or a list of per-factor arrays), prior the
  // belief about the window's first step (an object array of factors, or one per policy when
  // policy_sep). Returns (qs, F): qs[policy][step][factor] as nested object arrays, F per policy.
  py::tuple infer_states_mmp(const py::handle& agent, const py::handle& obs_seq,
                             const py::handle& prev_actions, const py::handle& prior,
                             bool policy_sep, int num_iter, double tau, bool last_timestep) {
    const Call call(*this);
    sync(agent);
    std::vector<inf::Vector> lik_seq;
    std::size_t t = 0;
    for (py::handle o : obs_seq)
      lik_seq.push_back(inf::joint_likelihood(
          model_, ints_from_python(o, ("prev_obs[" + std::to_string(t++) + "]").c_str())));
    std::vector<std::vector<int>> actions;
    if (!prev_actions.is_none()) {
      t = 0;
      for (py::handle a : prev_actions)
        actions.push_back(
            ints_from_python(a, ("prev_actions[" + std::to_string(t++) + "]").c_str()));
    }
    std::vector<std::vector<inf::Vector>> priors;
    if (policy_sep) {
      t = 0;
      for (py::handle p : prior)
        priors.push_back(
            vectors_from_python(p, ("latest_belief[" + std::to_string(t++) + "]").c_str()));
    } else {
      priors.push_back(vectors_from_python(prior, "latest_belief"));
    }
    inf::MmpParams mp;
    mp.num_iter = num_iter;
    mp.tau = tau;
    mp.last_timestep = last_timestep;
    inf::MmpPosterior post;
    {
      const auto backward = inf::mmp_backward_transitions(model_.B);
      py::gil_scoped_release release;
      post = inf::update_posterior_states_full(lik_seq, model_.B, backward, policies_, actions,
                                               priors, mp);
    }
    std::vector<py::object> per_policy;
    per_policy.reserve(post.qs_seq_pi.size());
    for (const auto& seq : post.qs_seq_pi) {
      std::vector<py::object> steps;
      for (const auto& qs : seq) steps.push_back(object_array_of(qs));
      per_policy.push_back(object_array(steps));
    }
    return py::make_tuple(object_array(per_policy), to_numpy(post.F));
  }

  // MMP policy posterior (update_posterior_policies_full) from future_qs[policy][step][factor]
  // (Agent.get_future_qs) and F; sets agent.q_pi and agent.G.
  py::tuple infer_policies_mmp(const py::handle& agent, const py::handle& future_qs,
                               const py::handle& F) {
    const Call call(*this);
    sync(agent);
    read_policy_params(agent);
    std::vector<std::vector<std::vector<inf::Vector>>> seqs;
    std::size_t p = 0;
    for (py::handle seq : future_qs) {
      std::vector<std::vector<inf::Vector>> steps;
      std::size_t t = 0;
      for (py::handle qs : seq) {
        if (qs.is_none())
          throw inf::ModelError("qs[" + std::to_string(p) + "][" + std::to_string(t) +
                                "]: no belief (call infer_states first)");
        steps.push_back(vectors_from_python(
            qs, ("qs[" + std::to_string(p) + "][" + std::to_string(t) + "]").c_str()));
        ++t;
      }
      seqs.push_back(std::move(steps));
      ++p;
    }
    const inf::Vector Fv = vector_from_numpy(float_array(F, "F"), "F");
    inf::PolicyPosterior post;
    {
      py::gil_scoped_release release;
      post = evaluator_->evaluate_sequences(seqs, Fv);
    }
    return publish_policies(agent, post);
  }

  // Bayesian model average of per-policy beliefs (inference.average_states_over_policies).
  static py::object average_states(const py::handle& qs_pi, const py::handle& q_pi) {
    std::vector<std::vector<inf::Vector>> per_policy;
    std::size_t p = 0;
    for (py::handle qs : qs_pi)
      per_policy.push_back(vectors_from_python(qs, ("qs_pi[" + std::to_string(p++) + "]").c_str()));
    return object_array_of(inf::average_states_over_policies(
        per_policy, vector_from_numpy(float_array(q_pi, "q_pi"), "q_pi")));
  }

  void reset(const py::handle& agent, const py::handle& init_qs) {
    const Call call(*this);
    if (init_qs.is_none()) {
      qs_.clear();
      for (int n : model_.num_states) qs_.push_back(inf::Vector::Constant(n, 1.0 / n));
    } else {
      qs_ = vectors_from_python(init_qs, "init_qs");
    }
    qs_obj_ = init_qs.is_none() ? py::object(object_array_of(qs_))
                                : py::reinterpret_borrow<py::object>(init_qs);
    agent.attr(AIRET_NAME("qs")) = qs_obj_;
  }

  py::object update_A(const py::handle& agent, const py::handle& observation) {
    const Call call(*this);
    sync(agent);
    if (!model_.pA) throw py::value_error("update_A: the agent has no pA (Dirichlet prior over A)");
    const std::vector<int> obs = ints_from_python(observation, "obs");
    if (obs.size() != model_.num_modalities())
      throw inf::ModelError("obs: has " + std::to_string(obs.size()) + " entries, expected " +
                            std::to_string(model_.num_modalities()));
    const auto learn = selection(agent.attr(AIRET_NAME("modalities_to_learn")),
                                 model_.num_modalities(), "modalities_to_learn");
    const auto A0 = model_.A;
    const auto pA0 = *model_.pA;
    inf::learn_A(model_, obs, current_qs(agent), agent.attr(AIRET_NAME("lr_pA")).cast<double>());
    for (std::size_t m = 0; m < learn.size(); ++m)
      if (!learn[m]) {
        model_.A[m] = A0[m];
        (*model_.pA)[m] = pA0[m];
      }
    std::vector<py::object> A, pA;
    for (std::size_t m = 0; m < model_.num_modalities(); ++m) {
      A.push_back(A_to_numpy(model_.A[m], model_.num_obs[m], model_.num_states));
      pA.push_back(A_to_numpy((*model_.pA)[m], model_.num_obs[m], model_.num_states));
    }
    return publish_learnt(agent, "A", object_array(A), "pA", object_array(pA));
  }

  py::object update_B(const py::handle& agent, const py::handle& qs_prev) {
    const Call call(*this);
    sync(agent);
    if (!model_.pB) throw py::value_error("update_B: the agent has no pB (Dirichlet prior over B)");
    const auto action = current_action(agent);
    if (!action) throw py::value_error("update_B: no action yet (agent.action is None)");
    const auto learn = selection(agent.attr(AIRET_NAME("factors_to_learn")), model_.num_factors(),
                                 "factors_to_learn");
    const auto B0 = model_.B;
    const auto pB0 = *model_.pB;
    inf::learn_B(model_, *action, current_qs(agent), vectors_from_python(qs_prev, "qs_prev"),
                 agent.attr(AIRET_NAME("lr_pB")).cast<double>());
    for (std::size_t f = 0; f < learn.size(); ++f)
      if (!learn[f]) {
        model_.B[f] = B0[f];
        (*model_.pB)[f] = pB0[f];
      }
    std::vector<py::object> B, pB;
    for (std::size_t f = 0; f < model_.num_factors(); ++f) {
      B.push_back(B_to_numpy(model_.B[f]));
      pB.push_back(B_to_numpy((*model_.pB)[f]));
    }
    return publish_learnt(agent, "B", object_array(B), "pB", object_array(pB));
  }

  py::object update_D(const py::handle& agent, const py::handle& qs_t0) {
    const Call call(*this);
    sync(agent);
    if (!model_.pD) throw py::value_error("update_D: the agent has no pD (Dirichlet prior over D)");
    const auto learn = selection(agent.attr(AIRET_NAME("factors_to_learn")), model_.num_factors(),
                                 "factors_to_learn");
    const auto D0 = model_.D;
    const auto pD0 = *model_.pD;
    inf::learn_D(model_, vectors_from_python(qs_t0, "qs_t0"),
                 agent.attr(AIRET_NAME("lr_pD")).cast<double>());
    for (std::size_t f = 0; f < learn.size(); ++f)
      if (!learn[f]) {
        model_.D[f] = D0[f];
        (*model_.pD)[f] = pD0[f];
      }
    return publish_learnt(agent, "D", object_array_of(model_.D), "pD", object_array_of(*model_.pD));
  }

  std::size_t rebuilds() const { return rebuilds_; }

 private:
  // Compares the model arrays in `reads` (bits in kArrays' order; A's rows `A_rows` only when
  // given, A itself always) with the engine's copy and rebuilds the model from all of them when one
  // changed. An array a call does not read is compared by the next call that reads it: an edit
  // takes effect where pymdp would first read it.
  void sync(const py::handle& agent, unsigned reads = kReadsAll,
            const std::vector<int>* A_rows = nullptr) {
    py::object policies = agent.attr(AIRET_NAME("policies"));
    if (!policies.is(policies_obj_)) {
      read_policies(agent);
      rebuild_model(agent);
      return;
    }
    reads |= kReadsA;
    for (std::size_t i = 0; i < kNumArrays; ++i) {
      if (!(reads & (1u << i))) continue;
      py::object obj = agent.attr(array_name(i));
      const bool same =
          i == 0 && A_rows ? snapshots_[0].same_rows(obj, *A_rows) : snapshots_[i].same_as(obj);
      if (!same) {
        rebuild_model(agent);
        return;
      }
    }
  }

  void read_params(const py::handle& agent) {
    params_.policy_len = agent.attr(AIRET_NAME("policy_len")).cast<int>();
    read_selection_params(agent);
    read_policy_params_into(agent, params_);
    // MMP's parameters (num_iter, grad_descent, tau) are read by airet.Agent per call.
    if (agent.attr(AIRET_NAME("inference_algo")).cast<std::string>() == "VANILLA")
      read_inference_params(agent);
  }

  void read_selection_params(const py::handle& agent) {
    params_.alpha = alpha_.get(agent, AIRET_NAME("alpha"), as<double>);
    params_.action_selection = selection_.get(agent, AIRET_NAME("action_selection"), [](auto& o) {
      return parse_selection(o.template cast<std::string>());
    });
    params_.sampling_mode = sampling_.get(agent, AIRET_NAME("sampling_mode"), [](auto& o) {
      return parse_sampling(o.template cast<std::string>());
    });
  }

  template <class T>
  static T as(const py::object& o) {
    return o.cast<T>();
  }

  void read_policy_params_into(const py::handle& agent, Params& p) {
    p.gamma = gamma_.get(agent, AIRET_NAME("gamma"), as<double>);
    p.use_utility = use_utility_.get(agent, AIRET_NAME("use_utility"), as<bool>);
    p.use_states_info_gain =
        use_states_info_gain_.get(agent, AIRET_NAME("use_states_info_gain"), as<bool>);
    p.use_param_info_gain =
        use_param_info_gain_.get(agent, AIRET_NAME("use_param_info_gain"), as<bool>);
    p.info_gain = info_gain_.get(agent, AIRET_NAME("info_gain"), [](auto& o) {
      return parse_info_gain(o.template cast<std::string>());
    });
  }

  // The evaluator holds its parameters: a change of gamma or of an EFE switch rebuilds it.
  void read_policy_params(const py::handle& agent) {
    Params p = params_;
    read_policy_params_into(agent, p);
    if (p.gamma != params_.gamma || p.use_utility != params_.use_utility ||
        p.use_states_info_gain != params_.use_states_info_gain ||
        p.use_param_info_gain != params_.use_param_info_gain || p.info_gain != params_.info_gain) {
      params_ = p;
      evaluator_ = std::make_unique<inf::PolicyEvaluator>(model_, policies_, params_);
    }
  }

  void read_inference_params(const py::handle& agent) {
    py::object ip = agent.attr(AIRET_NAME("inference_params"));
    if (ip.is_none()) return;
    if (!PyDict_Check(ip.ptr())) throw py::type_error("inference_params must be a dict");
    Py_ssize_t known = 0;
    if (PyObject* v = PyDict_GetItemWithError(ip.ptr(), AIRET_NAME("num_iter").ptr())) {
      params_.num_iter = py::handle(v).cast<int>();
      ++known;
    }
    if (PyObject* v = PyDict_GetItemWithError(ip.ptr(), AIRET_NAME("dF").ptr())) {
      params_.dF = py::handle(v).cast<double>();
      ++known;
    }
    if (PyObject* v = PyDict_GetItemWithError(ip.ptr(), AIRET_NAME("dF_tol").ptr())) {
      params_.dF_tol = py::handle(v).cast<double>();
      ++known;
    }
    if (PyErr_Occurred()) throw py::error_already_set();
    if (PyDict_Size(ip.ptr()) == known) return;
    for (auto [key, value] : ip.cast<py::dict>()) {
      const std::string k = py::str(key).cast<std::string>();
      if (k != "num_iter" && k != "dF" && k != "dF_tol")
        throw py::type_error("inference_params: '" + k +
                             "' is not a VANILLA parameter (num_iter, dF, dF_tol)");
    }
  }

  void read_policies(const py::handle& agent) {
    policies_obj_ = agent.attr(AIRET_NAME("policies"));
    policies_.clear();
    std::size_t i = 0;
    for (py::handle p : policies_obj_) {
      auto a = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(p);
      const std::string name = "policies[" + std::to_string(i++) + "]";
      if (!a) throw inf::ModelError(name + ": is not an integer array");
      if (a.ndim() != 2)
        throw inf::ModelError(name + ": must be a 2-D array (policy_len, num_factors)");
      Policy policy(static_cast<std::size_t>(a.shape(0)),
                    std::vector<int>(static_cast<std::size_t>(a.shape(1))));
      auto r = a.unchecked<2>();
      for (py::ssize_t t = 0; t < a.shape(0); ++t)
        for (py::ssize_t f = 0; f < a.shape(1); ++f)
          policy[static_cast<std::size_t>(t)][static_cast<std::size_t>(f)] =
              static_cast<int>(r(t, f));
      policies_.push_back(std::move(policy));
    }
    if (policies_.empty()) throw inf::ModelError("policies: empty");
  }

  // Reads every model array, validates it (ModelError names the array and the index) and
  // rebuilds the evaluator.
  void rebuild_model(const py::handle& agent) {
    std::vector<std::vector<py::array_t<double>>> arrays(kNumArrays);
    std::vector<bool> present(kNumArrays);
    for (std::size_t i = 0; i < kNumArrays; ++i) {
      py::object obj = agent.attr(array_name(i));
      present[i] = !obj.is_none();
      if (!present[i]) continue;
      if (std::string(kArrays[i]) == "E")
        arrays[i].push_back(float_array(obj, "E"));
      else
        arrays[i] = sub_arrays(obj, kArrays[i]);
    }
    GenerativeModel m;
    const auto name = [](const char* base, std::size_t i) {
      return std::string(base) + "[" + std::to_string(i) + "]";
    };
    if (!present[0] || !present[1]) throw inf::ModelError("A and B are required");
    for (std::size_t f = 0; f < arrays[1].size(); ++f) {
      m.B.push_back(B_from_numpy(arrays[1][f], name("B", f)));
      m.num_states.push_back(static_cast<int>(m.B.back().front().rows()));
      m.num_controls.push_back(static_cast<int>(m.B.back().size()));
    }
    for (std::size_t k = 0; k < arrays[0].size(); ++k) {
      const auto& a = arrays[0][k];
      std::vector<int> state_shape(a.shape() + (a.ndim() ? 1 : 0), a.shape() + a.ndim());
      if (state_shape != m.num_states)
        throw inf::ModelError(name("A", k) +
                              ": state dimensions do not match the factors of B (num_states)");
      m.A.push_back(A_from_numpy(a, name("A", k)));
      m.num_obs.push_back(static_cast<int>(a.shape(0)));
    }
    if (present[2])
      for (std::size_t k = 0; k < arrays[2].size(); ++k)
        m.C.push_back(C_from_numpy(arrays[2][k], name("C", k)));
    if (present[3])
      for (std::size_t f = 0; f < arrays[3].size(); ++f)
        m.D.push_back(vector_from_numpy(arrays[3][f], name("D", f)));
    if (present[4]) m.E = vector_from_numpy(arrays[4][0], "E");
    if (present[5]) {
      m.pA.emplace();
      for (std::size_t k = 0; k < arrays[5].size(); ++k)
        m.pA->push_back(A_from_numpy(arrays[5][k], name("pA", k)));
    }
    if (present[6]) {
      m.pB.emplace();
      for (std::size_t f = 0; f < arrays[6].size(); ++f)
        m.pB->push_back(B_from_numpy(arrays[6][f], name("pB", f)));
    }
    if (present[7]) {
      m.pD.emplace();
      for (std::size_t f = 0; f < arrays[7].size(); ++f)
        m.pD->push_back(vector_from_numpy(arrays[7][f], name("pD", f)));
    }
    inf::validate_policies(m, policies_);
    inf::complete_and_validate(m, params_, policies_.size());
    model_ = std::move(m);
    for (std::size_t i = 0; i < kNumArrays; ++i)
      snapshots_[i].take(present[i] ? &arrays[i] : nullptr);
    evaluator_ = std::make_unique<inf::PolicyEvaluator>(model_, policies_, params_);
    if (qs_.empty() || qs_.size() != model_.num_factors()) {
      qs_.clear();
      for (int n : model_.num_states) qs_.push_back(inf::Vector::Constant(n, 1.0 / n));
    }
    ++rebuilds_;
  }

  // Writes learnt arrays back to the agent and takes them as the engine's model.
  py::object publish_learnt(const py::handle& agent, const char* name, py::object value,
                            const char* prior_name, py::object prior) {
    agent.attr(name) = value;
    agent.attr(prior_name) = prior;
    for (std::size_t i = 0; i < kNumArrays; ++i) {
      const std::string n = kArrays[i];
      if (n == name || n == prior_name) {
        auto arrays = sub_arrays(n == name ? value : prior, kArrays[i]);
        snapshots_[i].take(&arrays);
      }
    }
    evaluator_->refresh(model_);
    return prior;
  }

  // agent.qs as the engine's vectors: ours unless the user assigned another object.
  const std::vector<inf::Vector>& current_qs(const py::handle& agent) {
    py::object qs = agent.attr(AIRET_NAME("qs"));
    if (!qs.is(qs_obj_)) {
      qs_ = vectors_from_python(qs, "qs");
      if (qs_.size() != model_.num_factors())
        throw inf::ModelError("qs: has " + std::to_string(qs_.size()) + " factors, expected " +
                              std::to_string(model_.num_factors()));
      for (std::size_t f = 0; f < qs_.size(); ++f)
        if (qs_[f].size() != model_.num_states[f])
          throw inf::ModelError("qs[" + std::to_string(f) + "]: has " +
                                std::to_string(qs_[f].size()) + " entries, expected " +
                                std::to_string(model_.num_states[f]));
      qs_obj_ = qs;
    }
    return qs_;
  }

  // agent.action as ints, or nullopt when None.
  std::optional<std::vector<int>> current_action(const py::handle& agent) {
    py::object a = agent.attr(AIRET_NAME("action"));
    if (a.is_none()) return std::nullopt;
    if (!a.is(action_obj_)) {
      std::vector<int> action = ints_from_python(a, "action");
      if (action.size() != model_.num_factors())
        throw inf::ModelError("action: has " + std::to_string(action.size()) +
                              " entries, expected one per factor (" +
                              std::to_string(model_.num_factors()) + ")");
      for (std::size_t f = 0; f < action.size(); ++f)
        if (action[f] < 0 || action[f] >= model_.num_controls[f])
          throw inf::ModelError("action[" + std::to_string(f) + "]: control " +
                                std::to_string(action[f]) + " out of range (factor has " +
                                std::to_string(model_.num_controls[f]) + ")");
      action_ = action;
      action_obj_ = a;
    }
    return action_;
  }

  GenerativeModel model_;
  Params params_;
  std::vector<Policy> policies_;
  py::object policies_obj_;
  std::unique_ptr<inf::PolicyEvaluator> evaluator_;
  std::mt19937_64 rng_;
  Snapshot snapshots_[kNumArrays];
  std::vector<inf::Vector> qs_;
  py::object qs_obj_;
  std::optional<std::vector<int>> action_;
  py::object action_obj_;
  inf::Vector q_pi_;
  py::object q_pi_obj_;
  // The per-step results, made again in place once the caller has dropped them.
  ResultPool qs_pool_, q_pi_pool_, G_pool_, action_pool_;
  std::size_t rebuilds_ = 0;
  ParsedAttr<double> alpha_, gamma_;
  ParsedAttr<bool> use_utility_, use_states_info_gain_, use_param_info_gain_;
  ParsedAttr<inf::ActionSelection> selection_;
  ParsedAttr<inf::SamplingMode> sampling_;
  ParsedAttr<inf::InfoGain> info_gain_;
  std::mutex mutex_;
  std::atomic<std::thread::id> owner_{};
};

// The three calls of a step (infer_states, infer_policies, sample_action) as METH_FASTCALL
// functions bound to one _AgentCore: pybind11's dispatcher (overload resolution, argument casters,
// a type lookup per call) costs about as much again as the rest of a call's binding. Each function
// is bound to a capsule that holds the _AgentCore object (a strong reference) and its pointer. The
// capsule is unnamed (PyCapsule_GetPointer then skips a strcmp per call): only these functions,
// created with it as their bound `self`, ever see it.
constexpr const char* kCoreCapsule = nullptr;

struct BoundCore {
  py::object owner;  // the _AgentCore Python object: keeps `core` alive
  AgentCore* core;
};

AgentCore& bound_core(PyObject* capsule) {
  return *static_cast<BoundCore*>(PyCapsule_GetPointer(capsule, kCoreCapsule))->core;
}

// Runs fn (which returns a new reference) and turns a C++ exception into the Python error pybind11
// would raise for it.
template <class F>
PyObject* guarded(F&& fn) noexcept {
  try {
    return std::forward<F>(fn)();
  } catch (...) {
    set_python_error(std::current_exception());
    return nullptr;
  }
}

void expect_args(Py_ssize_t nargs, Py_ssize_t n, const char* signature) {
  if (nargs != n) throw py::type_error(std::string("_AgentCore.") + signature);
}

PyObject* fast_infer_states(PyObject* capsule, PyObject* const* args, Py_ssize_t nargs) {
  return guarded([&] {
    expect_args(nargs, 2, "infer_states(agent, observation)");
    return bound_core(capsule).infer_states(args[0], args[1]).release().ptr();
  });
}

PyObject* fast_infer_policies(PyObject* capsule, PyObject* const* args, Py_ssize_t nargs) {
  return guarded([&] {
    expect_args(nargs, 1, "infer_policies(agent)");
    return bound_core(capsule).infer_policies(args[0]).release().ptr();
  });
}

PyObject* fast_sample_action(PyObject* capsule, PyObject* const* args, Py_ssize_t nargs) {
  return guarded([&] {
    expect_args(nargs, 1, "sample_action(agent)");
    return bound_core(capsule).sample_action(args[0]).release().ptr();
  });
}

// Static: a PyCFunction keeps a pointer to its PyMethodDef.
PyMethodDef kFastMethods[] = {
    {"infer_states", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(fast_infer_states)),
     METH_FASTCALL, "infer_states(agent, observation) -> qs"},
    {"infer_policies",
     reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(fast_infer_policies)),
     METH_FASTCALL, "infer_policies(agent) -> (q_pi, G)"},
    {"sample_action",
     reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(fast_sample_action)), METH_FASTCALL,
     "sample_action(agent) -> action"},
};

// (infer_states, infer_policies, sample_action) bound to `self`, an _AgentCore.
py::tuple fast_methods(const py::object& self) {
  auto bound = std::make_unique<BoundCore>(BoundCore{self, self.cast<AgentCore*>()});
  py::capsule capsule(bound.get(), kCoreCapsule, [](PyObject* c) {
    delete static_cast<BoundCore*>(PyCapsule_GetPointer(c, kCoreCapsule));
  });
  bound.release();  // owned by the capsule
  py::tuple out(std::size(kFastMethods));
  for (std::size_t i = 0; i < std::size(kFastMethods); ++i) {
    PyObject* f = PyCFunction_NewEx(&kFastMethods[i], capsule.ptr(), nullptr);
    if (!f) throw py::error_already_set();
    PyTuple_SET_ITEM(out.ptr(), static_cast<Py_ssize_t>(i), f);  // steals f
  }
  return out;
}

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

// The models of `airet bench aif`, by name, for bench/python.
GenerativeModel benchmark_model(const std::string& name) {
  if (name == "retail") return inf::retail_benchmark_model();
  if (name == "factorial2") return inf::factorial_benchmark_model(2);
  if (name == "factorial3") return inf::factorial_benchmark_model(3);
  throw py::value_error("benchmark model must be 'retail', 'factorial2' or 'factorial3'");
}

// The observation of step k in `airet bench aif`: k mod num_obs per modality.
std::vector<int> benchmark_obs(const GenerativeModel& m, std::size_t k) {
  std::vector<int> obs;
  for (int n : m.num_obs) obs.push_back(static_cast<int>(k % static_cast<std::size_t>(n)));
  return obs;
}

}  // namespace

void bind_inference(py::module_& m) {
  py::class_<AgentCore>(m, "_AgentCore", "The C++ engine behind airet.Agent (internal)")
      .def(py::init<py::handle>(), py::arg("agent"))
      .def("infer_states", &AgentCore::infer_states)
      .def("infer_policies", &AgentCore::infer_policies)
      .def("infer_states_mmp", &AgentCore::infer_states_mmp, py::arg("agent"), py::arg("obs_seq"),
           py::arg("prev_actions"), py::arg("prior"), py::arg("policy_sep"), py::arg("num_iter"),
           py::arg("tau"), py::arg("last_timestep"))
      .def("infer_policies_mmp", &AgentCore::infer_policies_mmp, py::arg("agent"),
           py::arg("future_qs"), py::arg("F"))
      .def_static("average_states", &AgentCore::average_states, py::arg("qs_pi"), py::arg("q_pi"))
      .def("sample_action", &AgentCore::sample_action)
      .def("reset", &AgentCore::reset)
      .def("update_A", &AgentCore::update_A)
      .def("update_B", &AgentCore::update_B)
      .def("update_D", &AgentCore::update_D)
      .def("_fast_methods", &fast_methods,
           "(infer_states, infer_policies, sample_action) as METH_FASTCALL functions of this core "
           "(airet.Agent's per-step calls, without pybind11's dispatcher)")
      .def_property_readonly("rebuilds", &AgentCore::rebuilds,
                             "How often the model was (re)read from the agent's arrays");

  m.def("risk", &inf::risk, py::arg("qo"), py::arg("preferences"),
        py::arg("eps") = inf::kLogEpsilon,
        "Textbook risk qo . (ln(qo + eps) - ln(C + eps)), C as probabilities (thesis Eq. 2-32)");
  m.def("ambiguity", &inf::ambiguity, py::arg("A"), py::arg("qs"),
        py::arg("eps") = inf::kLogEpsilon,
        "Textbook ambiguity H . qs with H = -diag(A^T ln(A + eps))");
  m.def(
      "softmax", [](const inf::Vector& x) { return inf::softmax(x); }, py::arg("x"));
  m.def(
      "spm_log", [](const inf::Vector& x) { return inf::spm_log(x); }, py::arg("x"),
      "ln(x + 1e-16)");
  m.def(
      "run_model_json",
      [](const std::string& text) {
        inf::ModelFile file = inf::parse_model(nlohmann::json::parse(text));
        inf::RunResult result;
        {
          py::gil_scoped_release release;
          result = inf::run(file);
        }
        return inf::to_json(result).dump();
      },
      py::arg("model"),
      "Runs an `airet aif` model document (a JSON string) and returns the report (JSON string).");

  m.def(
      "_benchmark_model",
      [](const std::string& name) {
        const GenerativeModel g = benchmark_model(name);
        std::vector<py::object> A, B, C, D;
        for (std::size_t k = 0; k < g.num_modalities(); ++k) {
          A.push_back(A_to_numpy(g.A[k], g.num_obs[k], g.num_states));
          C.push_back(to_numpy(g.C.empty() ? inf::Vector(inf::Vector::Zero(g.num_obs[k]))
                                           : inf::Vector(g.C[k].col(0))));
        }
        for (std::size_t f = 0; f < g.num_factors(); ++f) {
          B.push_back(B_to_numpy(g.B[f]));
          D.push_back(to_numpy(g.D.empty() ? inf::Vector(inf::Vector::Constant(
                                                 g.num_states[f], 1.0 / g.num_states[f]))
                                           : g.D[f]));
        }
        py::dict d;
        d["A"] = object_array(A);
        d["B"] = object_array(B);
        d["C"] = object_array(C);
        d["D"] = object_array(D);
        return d;
      },
      py::arg("name"), "A model of `airet bench aif` as pymdp arrays (A, B, C, D).");
  m.def(
      "_benchmark_obs",
      [](const std::string& name, std::size_t k) {
        return benchmark_obs(benchmark_model(name), k);
      },
      py::arg("name"), py::arg("step"));
  m.def(
      "_time_cpp_steps",
      [](const std::string& name, int policy_len, std::size_t steps) {
        Params p;
        p.policy_len = policy_len;
        inf::Agent agent(benchmark_model(name), p);
        const GenerativeModel& g = agent.model();
        py::gil_scoped_release release;
        for (std::size_t k = 0; k < std::max<std::size_t>(steps / 10, 1); ++k)
          agent.step(benchmark_obs(g, k));  // warm-up
        agent.reset();
        // Thread CPU time, as bench/python measures Python (time.thread_time): on a shared machine
        // wall-clock time mostly measures the other processes.
        const double t0 = thread_cpu_us();
        for (std::size_t k = 0; k < steps; ++k) agent.step(benchmark_obs(g, k));
        return (thread_cpu_us() - t0) / static_cast<double>(steps);
      },
      py::arg("name"), py::arg("policy_len"), py::arg("steps"),
      "CPU microseconds per step of the C++ Agent alone on a benchmark model (bench/python).");
}

}  // namespace airet::python
