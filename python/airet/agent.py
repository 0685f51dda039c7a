"""airet.Agent: pymdp 0.0.7.1's `Agent` (numpy API, VANILLA inference) on Airet's C++ engine.

Same constructor arguments, methods and attributes; the numpy attributes (A, B, C, D, E, pA, pB,
pD, policies, gamma, ...) stay the truth as in pymdp: assign or modify them between calls and the
engine notices (each call compares the arrays it reads with the engine's copy). Differences from
pymdp are listed in docs/python.md; options the engine does not implement raise
NotImplementedError naming the option, invalid models raise ValueError (airet.ModelError) naming
the array and index.
"""
import copy
import itertools
import warnings

import numpy as np

from ._core import _AgentCore

_VANILLA_DEFAULTS = {"num_iter": 10, "dF": 1.0, "dF_tol": 0.001}
_MMP_DEFAULTS = {"num_iter": 10, "grad_descent": True, "tau": 0.25}


def _model_array(value, name, required=False):
    """pymdp's to_obj_array, keeping the caller's object when it is already float64."""
    if value is None:
        if required:
            raise TypeError(f"{name} is required")
        return None
    if isinstance(value, np.ndarray) and value.dtype != object:
        out = np.empty(1, dtype=object)
        out[0] = np.ascontiguousarray(value, dtype=float)
        return out
    if not isinstance(value, (np.ndarray, list, tuple)):
        raise TypeError(f"{name} must be a numpy object array (or a list) of arrays")
    items = [np.ascontiguousarray(v, dtype=float) for v in value]
    if isinstance(value, np.ndarray) and all(a is v for a, v in zip(items, value)):
        return value
    out = np.empty(len(items), dtype=object)
    for i, a in enumerate(items):
        out[i] = a
    return out


def _pymdp_softmax(x):
    """pymdp's maths.softmax on a vector."""
    e = np.exp(x - x.max())
    return e / e.sum()


def _pymdp_sample(p):
    """pymdp's utils.sample: one draw of numpy's global np.random.multinomial(1, p)."""
    p = p.squeeze() if len(p) > 1 else p
    return int(np.where(np.random.multinomial(1, p) == 1)[0][0])


def _pymdp_sample_action(q_pi, policies, num_controls, action_selection, sampling_mode, alpha):
    """pymdp 0.0.7.1's control.sample_action (marginal) and control.sample_policy (full): the
    deterministic choice is np.argmax (no draw), the stochastic one one multinomial draw from
    numpy's global RNG per factor (or per policy choice), as there. (Later pymdp releases break
    deterministic ties with a random draw; 0.0.7.1 does not.)"""
    if sampling_mode == "full":
        if action_selection == "deterministic":
            index = int(np.argmax(q_pi))
        else:
            index = _pymdp_sample(_pymdp_softmax(np.log(q_pi + 1e-16) * alpha))
        return np.asarray(policies[index][0, :], dtype=float)
    marginals = [np.zeros(n) for n in num_controls]
    for q, policy in zip(q_pi, policies):
        for f, a in enumerate(policy[0, :]):
            marginals[f][int(a)] += q
    action = np.zeros(len(num_controls))
    for f, m in enumerate(marginals):
        m = m / m.sum()
        if action_selection == "deterministic":
            action[f] = int(np.argmax(m))
        else:
            action[f] = _pymdp_sample(_pymdp_softmax(np.log(m + 1e-16) * alpha))
    return action


def _obj_array(items):
    out = np.empty(len(items), dtype=object)
    for i, a in enumerate(items):
        out[i] = a
    return out


def construct_policies(num_controls, policy_len=1):
    """Every control sequence, in pymdp's itertools.product order."""
    x = list(num_controls) * policy_len
    return [np.array(p).reshape(policy_len, len(num_controls))
            for p in itertools.product(*[range(n) for n in x])]


class Agent:
    """Active-inference agent with pymdp 0.0.7.1's interface (see the module docstring)."""

    def __init__(self, A, B, C=None, D=None, E=None, pA=None, pB=None, pD=None,
                 num_controls=None, policy_len=1, inference_horizon=1, control_fac_idx=None,
                 policies=None, gamma=16.0, alpha=16.0, use_utility=True,
                 use_states_info_gain=True, use_param_info_gain=False,
                 action_selection="deterministic", sampling_mode="marginal",
                 inference_algo="VANILLA", inference_params=None, modalities_to_learn="all",
                 lr_pA=1.0, factors_to_learn="all", lr_pB=1.0, lr_pD=1.0, use_BMA=True,
                 policy_sep_prior=False, save_belief_hist=False, *, info_gain="joint", seed=0, rng="airet"):
        if inference_algo is None:
            inference_algo = "VANILLA"
        if inference_algo not in ("VANILLA", "MMP"):
            raise NotImplementedError(
                f"inference_algo={inference_algo!r}: airet.Agent implements 'VANILLA' "
                "(fixed-point iteration) and 'MMP' (marginal message passing)")
        if action_selection not in ("deterministic", "stochastic"):
            raise ValueError(f"action_selection must be 'deterministic' or 'stochastic', "
                             f"not {action_selection!r}")
        if sampling_mode not in ("marginal", "full"):
            raise ValueError(f"sampling_mode must be 'marginal' or 'full', not {sampling_mode!r}")
        if rng not in ("airet", "numpy"):
            raise ValueError(f"rng must be 'airet' (the engine's seeded generator) or 'numpy' "
                             f"(numpy's global np.random, as pymdp), not {rng!r}")

        self.A = _model_array(A, "A", required=True)
        self.B = _model_array(B, "B", required=True)
        self.num_obs = [a.shape[0] for a in self.A]
        self.num_modalities = len(self.num_obs)
        for f, b in enumerate(self.B):
            if b.ndim != 3:
                raise ValueError(f"B[{f}]: has {b.ndim} dimensions, expected 3 "
                                 "(next state, state, control)")
        self.num_states = [b.shape[0] for b in self.B]
        self.num_factors = len(self.num_states)
        inferred_controls = [b.shape[2] for b in self.B]
        if num_controls is not None and list(num_controls) != inferred_controls:
            raise ValueError(f"num_controls {list(num_controls)} does not match the shapes of "
                             f"B {inferred_controls}")
        self.num_controls = inferred_controls
        if control_fac_idx is None:
            control_fac_idx = [f for f in range(self.num_factors) if self.num_controls[f] > 1]
        for f in control_fac_idx:
            if not 0 <= f < self.num_factors:
                raise ValueError(f"control_fac_idx: factor {f} out of range")
            if self.num_controls[f] <= 1:
                raise ValueError(f"control_fac_idx: factor {f} has a single control "
                                 "(B[{f}].shape[2] == 1)")
        self.control_fac_idx = list(control_fac_idx)

        self.policy_len = policy_len
        self.policies = construct_policies(self.num_controls, policy_len) \
            if policies is None else list(policies)
        if policies is not None:
            self.policy_len = np.asarray(self.policies[0]).shape[0]

        self.pA = _model_array(pA, "pA")
        self.pB = _model_array(pB, "pB")
        self.pD = _model_array(pD, "pD")
        if C is None:
            C = [np.zeros(n) for n in self.num_obs]
        self.C = _model_array(C, "C")
        if D is None:
            D = [p / p.sum() for p in self.pD] if self.pD is not None \
                else [np.ones(n) / n for n in self.num_states]
        self.D = _model_array(D, "D")
        self.E = np.ones(len(self.policies)) / len(self.policies) if E is None \
            else np.ascontiguousarray(E, dtype=float)

        self.gamma = gamma
        self.alpha = alpha
        self.use_utility = use_utility
        self.use_states_info_gain = use_states_info_gain
        self.use_param_info_gain = use_param_info_gain
        self.info_gain = info_gain
        self.action_selection = action_selection
        self.sampling_mode = sampling_mode
        self.inference_algo = inference_algo
        # pymdp 0.0.7.1 ignores the inference_params argument (its __init__ always installs the
        # defaults); assign agent.inference_params afterwards to change them, as there.
        self.inference_params = dict(_VANILLA_DEFAULTS if inference_algo == "VANILLA"
                                     else _MMP_DEFAULTS)
        if inference_algo == "VANILLA" and inference_horizon > 1:
            warnings.warn("If `inference_algo` is VANILLA, then inference_horizon must be 1. "
                          "Setting inference_horizon to default value of 1...")
        self.inference_horizon = inference_horizon if inference_algo == "MMP" else 1
        self.edge_handling_params = {"use_BMA": use_BMA, "policy_sep_prior": policy_sep_prior}
        if policy_sep_prior and use_BMA:  # as pymdp: the two are exclusive, policy_sep_prior wins
            warnings.warn("Inconsistent choice of `policy_sep_prior` and `use_BMA`. You have set "
                          "`policy_sep_prior` to True, so we are setting `use_BMA` to False")
            self.edge_handling_params["use_BMA"] = False
        if inference_algo == "MMP":
            if not isinstance(self.inference_horizon, int) or self.inference_horizon < 1:
                raise ValueError(f"inference_horizon must be a positive int, not "
                                 f"{inference_horizon!r}")
            if not use_BMA and not policy_sep_prior:
                raise NotImplementedError(
                    "use_BMA=False with policy_sep_prior=False (inference_algo='MMP'): pymdp "
                    "0.0.7.1 then passes the per-policy beliefs where one prior is expected and "
                    "fails once the inference horizon is full; set one of the two")
        self.modalities_to_learn = modalities_to_learn
        self.factors_to_learn = factors_to_learn
        self.lr_pA = lr_pA
        self.lr_pB = lr_pB
        self.lr_pD = lr_pD
        self.save_belief_hist = save_belief_hist
        self.seed = seed
        self.rng = rng

        self.qs = None
        self.q_pi = None
        self.G = None
        self.action = None
        self.prev_actions = None
        self.prev_obs = []
        self.curr_timestep = 0
        self.F = None
        self.latest_belief = None
        self._core = _AgentCore(self)  # validates the model: ValueError naming the array
        # The step's three engine calls without pybind11's per-call dispatch (same behaviour).
        self._core_infer_states, self._core_infer_policies, self._core_sample_action = \
            self._core._fast_methods()
        if save_belief_hist:
            self.qs_hist = []
            self.q_pi_hist = []
        self.reset()

    # -- the loop ------------------------------------------------------------------------------
    def reset(self, init_qs=None):
        """Back to uniform beliefs (or init_qs) at time 0; the last action is kept, as in pymdp.
        With MMP, qs is per policy and per step (qs[p][t][f]), only qs[p][0] filled, and the
        window's prior (latest_belief) is D (one copy per policy with policy_sep_prior)."""
        self.curr_timestep = 0
        if self.inference_algo != "MMP":
            self._core.reset(self, init_qs)
            return self.qs
        if init_qs is not None:
            self.qs = init_qs
            return self.qs
        self.qs = np.empty(len(self.policies), dtype=object)
        for p in range(len(self.policies)):
            self.qs[p] = np.empty(self.inference_horizon + self.policy_len + 1, dtype=object)
            self.qs[p][0] = _obj_array([np.ones(n) / n for n in self.num_states])
        if self.edge_handling_params["policy_sep_prior"]:
            first = np.empty(len(self.policies), dtype=object)
            for p in range(len(self.policies)):
                first[p] = copy.deepcopy(self.D)
            self.set_latest_beliefs(last_belief=first)
        else:
            self.set_latest_beliefs(last_belief=self.D)
        return self.qs

    def step_time(self):
        if self.prev_actions is None:
            self.prev_actions = [self.action]
        else:
            self.prev_actions.append(self.action)
        self.curr_timestep += 1
        if self.inference_algo == "MMP" and self.curr_timestep - self.inference_horizon >= 0:
            self.set_latest_beliefs()
        return self.curr_timestep

    def infer_states(self, observation, distr_obs=False):
        """Posterior over hidden states given one observation index per modality."""
        if distr_obs:
            raise NotImplementedError("distr_obs=True: airet.Agent takes observation indices")
        if self.inference_algo == "MMP":
            qs = self._infer_states_mmp(observation)
        else:
            qs = self._core_infer_states(self, observation)
        if self.save_belief_hist:
            self.qs_hist.append(qs)
        return qs

    def _mmp_params(self):
        params = dict(self.inference_params or {})
        unknown = set(params) - {"num_iter", "grad_descent", "tau", "last_timestep"}
        if unknown:
            raise TypeError(f"inference_params: {sorted(unknown)} are not MMP parameters "
                            "(num_iter, grad_descent, tau, last_timestep)")
        if not params.get("grad_descent", True):
            raise NotImplementedError(
                "inference_params['grad_descent']=False: airet.Agent's MMP implements pymdp's "
                "gradient-descent update (grad_descent=True) only")
        return (int(params.get("num_iter", 10)), float(params.get("tau", 0.25)),
                bool(params.get("last_timestep", False)))

    def _infer_states_mmp(self, observation):
        """pymdp 0.0.7.1's MMP branch of infer_states: the last inference_horizon observations
        and their actions (pymdp's slices, kept as they are), from latest_belief."""
        num_iter, tau, last_timestep = self._mmp_params()
        self.prev_obs.append(tuple(observation))
        if len(self.prev_obs) > self.inference_horizon:
            latest_obs = self.prev_obs[-self.inference_horizon:]
            # pymdp's slice: with inference_horizon == 1 this is [-0:], i.e. every action so far.
            latest_actions = self.prev_actions[-(self.inference_horizon - 1):]
        else:
            latest_obs = self.prev_obs
            latest_actions = self.prev_actions
        qs, F = self._core.infer_states_mmp(
            self, latest_obs, latest_actions, self.latest_belief,
            bool(self.edge_handling_params["policy_sep_prior"]), num_iter, tau, last_timestep)
        self.F = F
        self.qs = qs
        return qs

    def infer_policies(self):
        """(q_pi, G): the policy posterior and pymdp's G (negative expected free energy)."""
        if self.inference_algo == "MMP":
            if self.use_param_info_gain and self.pB is not None:
                raise NotImplementedError(
                    "use_param_info_gain=True with pB and inference_algo='MMP': pymdp 0.0.7.1's "
                    "pB information gain indexes the policy past its last step there")
            if self.F is None:
                raise ValueError("infer_policies: call infer_states() first (MMP needs F)")
            result = self._core.infer_policies_mmp(self, self.get_future_qs(), self.F)
        else:
            result = self._core_infer_policies(self)  # (q_pi, G)
        if self.save_belief_hist:
            self.q_pi_hist.append(result[0])
            if self.inference_algo == "MMP" and len(self.q_pi_hist) > self.inference_horizon:
                # pymdp's trimming, kept as it is ([-0:] keeps everything when the horizon is 1).
                self.q_pi_hist = self.q_pi_hist[-(self.inference_horizon - 1):]
        return result

    def sample_action(self):
        """The next action (float array, one entry per factor); advances time. With
        rng="numpy" it is drawn as pymdp draws it, from numpy's global np.random (seed it with
        np.random.seed for pymdp's sequence); otherwise from the engine's generator (seed=)."""
        if self.rng == "numpy":
            if self.q_pi is None:
                raise ValueError("sample_action: call infer_policies() first (q_pi is None)")
            action = _pymdp_sample_action(np.asarray(self.q_pi, dtype=float), self.policies,
                                          self.num_controls, self.action_selection,
                                          self.sampling_mode, self.alpha)
            self.action = action
        else:
            action = self._core_sample_action(self)
        self.step_time()
        return action

    # -- learning ----------------------------------------------------------------------------
    def _refuse_mmp_learning(self, method):
        if self.inference_algo == "MMP":
            raise NotImplementedError(
                f"{method} with inference_algo='MMP': pymdp 0.0.7.1 passes the policy- and "
                "time-conditioned qs (qs[p][t][f]) where the update expects one posterior per "
                "factor")

    def update_A(self, obs):
        """Dirichlet update of pA from obs and the current qs; A = E[pA]. Returns qA."""
        self._refuse_mmp_learning("update_A")
        return self._core.update_A(self, obs)

    def update_B(self, qs_prev):
        """Dirichlet update of pB for the last action (call after infer_states, before
        sample_action, as pymdp's docs say). Returns qB."""
        self._refuse_mmp_learning("update_B")
        return self._core.update_B(self, qs_prev)

    def update_D(self, qs_t0=None):
        """Dirichlet update of pD from the first posterior. Returns qD. With MMP, as pymdp:
        the belief about the window's first step (latest_belief, averaged over policies)."""
        if self.inference_algo == "MMP":
            if self.edge_handling_params["use_BMA"]:
                qs_t0 = self.latest_belief
            elif self.edge_handling_params["policy_sep_prior"]:
                if self.save_belief_hist:
                    begin = max(0, self.curr_timestep - self.inference_horizon)
                    q_pi_t0 = np.copy(self.q_pi_hist[begin])
                else:
                    q_pi_t0 = np.copy(self.q_pi)
                qs_t0 = _AgentCore.average_states(self.latest_belief, q_pi_t0)
        if qs_t0 is None:
            if not self.save_belief_hist or not self.qs_hist:
                raise ValueError("update_D: pass qs_t0 or construct the agent with "
                                 "save_belief_hist=True")
            qs_t0 = self.qs_hist[0]
        return self._core.update_D(self, qs_t0)

    # -- MMP's moving window -----------------------------------------------------------------------
    def get_future_qs(self):
        """The last policy_len + 1 beliefs under each policy (the current step and the future)."""
        future = np.empty(len(self.qs), dtype=object)
        for p in range(len(self.qs)):
            future[p] = self.qs[p][-(self.policy_len + 1):]
        return future

    def set_latest_beliefs(self, last_belief=None):
        """Sets (and returns) latest_belief, the prior of the window's first step: last_belief, or
        qs[p][0] per policy, averaged over policies with use_BMA once the horizon is full (by the
        q_pi of that time with save_belief_hist, else the current q_pi), as pymdp 0.0.7.1."""
        if last_belief is None:
            last_belief = np.empty(len(self.policies), dtype=object)
            for p in range(len(self.policies)):
                last_belief[p] = copy.deepcopy(self.qs[p][0])
        begin = self.curr_timestep - self.inference_horizon
        if self.edge_handling_params["use_BMA"] and begin >= 0:
            if self.save_belief_hist:
                if begin >= len(self.q_pi_hist):
                    raise NotImplementedError(
                        f"save_belief_hist=True with inference_algo='MMP', use_BMA and "
                        f"inference_horizon={self.inference_horizon}: pymdp 0.0.7.1 trims "
                        f"q_pi_hist to {len(self.q_pi_hist)} entries and then reads entry "
                        f"{begin} (an IndexError there)")
                q_pi = self.q_pi_hist[begin]
            else:
                q_pi = self.q_pi
            self.latest_belief = _AgentCore.average_states(last_belief, q_pi)
        else:
            self.latest_belief = last_belief
        return self.latest_belief

    def __repr__(self):
        return (f"airet.Agent(num_states={self.num_states}, num_obs={self.num_obs}, "
                f"num_controls={self.num_controls}, policies={len(self.policies)})")
