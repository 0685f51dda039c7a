"""airet.Agent(inference_algo="MMP") against pymdp 0.0.7.1's marginal message passing written out
below in numpy. pymdp cannot be installed here (no PyPI), so the reference follows pymdp's own
code of that release, step by step: algos/mmp.py::run_mmp (the gradient-descent update, the
free energy it accumulates), inference.py::update_posterior_states_full, control.py::
update_posterior_policies_full (utility, spm_MDP_G, pA novelty, softmax(G*gamma - F + lnE)) and
the Agent's window bookkeeping (prev_obs / prev_actions slices, latest_belief, the Bayesian model
average, get_future_qs, q_pi_hist trimming). It is independent of the C++ engine: nothing here
calls airet except to build the agent being checked. Every qs[p][t][f], F, q_pi, G and action
must agree to 1e-9 at every step."""
import copy

import numpy as np
import pytest

import airet
from airet import utils
from tmaze import TMazeEnv

TOL = 1e-9
EPS = 1e-16


# ---- pymdp 0.0.7.1, numpy ----------------------------------------------------------------------
def ref_softmax(x):
    e = np.exp(x - x.max(axis=0))
    return e / e.sum(axis=0)


def ref_spm_dot_omit(X, qs, f):
    """maths.spm_dot(X, qs, [f]) for a likelihood over the factors (X.ndim == len(qs))."""
    args = [X, list(range(X.ndim))]
    for g, q in enumerate(qs):
        if g != f:
            args += [q, [g]]
    return np.einsum(*args, [f])


def ref_joint_likelihood(A, obs, num_states):
    """maths.get_joint_likelihood with one-hot observations (dot_likelihood)."""
    ll = np.ones(tuple(num_states))
    for m, A_m in enumerate(A):
        ll = ll * A_m[int(obs[m])]
    return ll


def ref_run_mmp(lh_seq, B, policy, prev_actions=None, prior=None, num_iter=10, tau=0.25,
                last_timestep=False):
    """algos/mmp.py::run_mmp with grad_descent=True."""
    past_len = len(lh_seq)
    future_len = policy.shape[0]
    infer_len = past_len + future_len - 1 if last_timestep else past_len + future_len
    future_cutoff = past_len + future_len - 2
    num_states = [b.shape[0] for b in B]
    num_factors = len(B)
    qs_seq = [[np.ones(n) / n for n in num_states] for _ in range(infer_len)]
    qs_T = [np.zeros(n) for n in num_states]
    trans_B = []
    for b in B:
        sw = np.swapaxes(b, 0, 1) + EPS
        trans_B.append(sw / sw.sum(axis=0))  # spm_norm
    if prev_actions is not None:
        policy = np.vstack((prev_actions, policy))
    for _ in range(num_iter):
        F = 0.0
        for t in range(infer_len):
            for f in range(num_factors):
                if t < past_len:
                    lnA = np.log(ref_spm_dot_omit(lh_seq[t], qs_seq[t], f) + EPS)
                else:
                    lnA = np.zeros(num_states[f])
                if t == 0:
                    lnB_past = np.log(prior[f] + EPS)
                else:
                    lnB_past = np.log(B[f][:, :, int(policy[t - 1, f])].dot(qs_seq[t - 1][f]) + EPS)
                if t >= future_cutoff:
                    lnB_future = qs_T[f]
                else:
                    lnB_future = np.log(
                        trans_B[f][:, :, int(policy[t, f])].dot(qs_seq[t + 1][f]) + EPS)
                sx = qs_seq[t][f]
                lnqs = np.log(sx + EPS)
                coeff = 1 if t >= future_cutoff else 2
                err = (coeff * lnA + lnB_past + lnB_future) - coeff * lnqs
                lnqs = lnqs + tau * (err - err.mean())
                qs_seq[t][f] = ref_softmax(lnqs)
                if t == 0 or t == infer_len - 1:
                    F += sx.dot(0.5 * err)
                else:
                    F += sx.dot(0.5 * (err - (num_factors - 1) * lnA / num_factors))
    return qs_seq, F


def ref_spm_MDP_G(A, x):
    qx = x[0]
    for q in x[1:]:
        qx = np.multiply.outer(qx, q)
    G, qo = 0.0, 0.0
    for i in np.array(np.where(qx > np.exp(-16))).T:
        po = np.ones(1)
        for A_m in A:
            po = np.multiply.outer(po, A_m[(slice(None),) + tuple(i)]).ravel()
        qo = qo + qx[tuple(i)] * po
        G += qx[tuple(i)] * po.dot(np.log(po + np.exp(-16)))
    return G - qo.dot(np.log(qo + EPS))


def ref_expected_obs(A, qs):
    out = []
    for A_m in A:
        args = [A_m, list(range(A_m.ndim))]
        for f, q in enumerate(qs):
            args += [q, [f + 1]]
        out.append(np.einsum(*args, [0]))
    return out


def ref_update_posterior_policies_full(qs_seq_pi, A, C, pA, F, E, gamma, use_utility,
                                       use_states_info_gain, use_param_info_gain):
    G = np.zeros(len(qs_seq_pi))
    for p, seq in enumerate(qs_seq_pi):
        qo = [ref_expected_obs(A, qs) for qs in seq]
        n_steps = len(seq)
        if use_utility:
            util = 0.0
            for m, c in enumerate(C):
                c_t = np.tile(c[:, None], (1, n_steps)) if c.ndim == 1 else c
                c_prob = ref_softmax(c_t)
                for t in range(n_steps):
                    util += qo[t][m].dot(np.log(c_prob[:, t] + EPS))
            G[p] += util
        if use_states_info_gain:
            G[p] += sum(ref_spm_MDP_G(A, qs) for qs in seq)
        if use_param_info_gain and pA is not None:
            gain = 0.0
            for m, pA_m in enumerate(pA):
                w = pA_m + EPS
                wA = (1.0 / w.sum(axis=0) - 1.0 / w) * (pA_m > 0)
                for t in range(n_steps):
                    args = [wA, list(range(wA.ndim))]
                    for f, q in enumerate(seq[t]):
                        args += [q, [f + 1]]
                    gain -= qo[t][m].dot(np.einsum(*args, [0]))
            G[p] += gain
    return ref_softmax(G * gamma - F + np.log(E + EPS)), G


class RefMmpAgent:
    """The MMP branch of pymdp 0.0.7.1's Agent (deterministic marginal action selection)."""

    def __init__(self, A, B, C, D, policies, policy_len, H, use_BMA=True, policy_sep_prior=False,
                 save_belief_hist=False, gamma=16.0, pA=None, use_param_info_gain=False,
                 use_utility=True, use_states_info_gain=True, inference_params=None):
        self.A, self.B, self.C, self.D = A, B, C, D
        self.pA = pA
        self.policies, self.policy_len, self.H = policies, policy_len, H
        self.use_BMA = use_BMA and not policy_sep_prior
        self.policy_sep_prior = policy_sep_prior
        self.gamma = gamma
        self.use_utility, self.use_states_info_gain = use_utility, use_states_info_gain
        self.use_param_info_gain = use_param_info_gain
        self.E = np.ones(len(policies)) / len(policies)
        self.num_states = [b.shape[0] for b in B]
        self.num_controls = [b.shape[2] for b in B]
        self.params = dict({"num_iter": 10, "tau": 0.25}, **(inference_params or {}))
        if save_belief_hist:
            self.q_pi_hist = []
        self.prev_obs, self.prev_actions, self.action, self.q_pi = [], None, None, None
        self.curr_timestep = 0
        self.qs = [[[np.ones(n) / n for n in self.num_states]] for _ in policies]
        first = [copy.deepcopy(D) for _ in policies] if policy_sep_prior else D
        self.set_latest_beliefs(first)

    def set_latest_beliefs(self, last_belief=None):
        if last_belief is None:
            last_belief = [copy.deepcopy(self.qs[p][0]) for p in range(len(self.policies))]
        begin = self.curr_timestep - self.H
        if self.use_BMA and begin >= 0:
            q_pi = self.q_pi_hist[begin] if hasattr(self, "q_pi_hist") else self.q_pi
            self.latest_belief = [sum(q_pi[p] * last_belief[p][f] for p in range(len(q_pi)))
                                  for f in range(len(self.num_states))]
        else:
            self.latest_belief = last_belief

    def infer_states(self, obs):
        self.prev_obs.append(tuple(obs))
        if len(self.prev_obs) > self.H:
            latest_obs = self.prev_obs[-self.H:]
            latest_actions = self.prev_actions[-(self.H - 1):]
        else:
            latest_obs, latest_actions = self.prev_obs, self.prev_actions
        lh_seq = [ref_joint_likelihood(self.A, o, self.num_states) for o in latest_obs]
        prev = np.stack(latest_actions, 0) if latest_actions is not None else None
        self.qs, self.F = [], np.zeros(len(self.policies))
        for p, policy in enumerate(self.policies):
            prior = self.latest_belief[p] if self.policy_sep_prior else self.latest_belief
            seq, self.F[p] = ref_run_mmp(lh_seq, self.B, policy, prev, prior, **self.params)
            self.qs.append(seq)
        return self.qs

    def infer_policies(self):
        future = [seq[-(self.policy_len + 1):] for seq in self.qs]
        self.q_pi, self.G = ref_update_posterior_policies_full(
            future, self.A, self.C, self.pA, self.F, self.E, self.gamma, self.use_utility,
            self.use_states_info_gain, self.use_param_info_gain)
        if hasattr(self, "q_pi_hist"):
            self.q_pi_hist.append(self.q_pi)
            if len(self.q_pi_hist) > self.H:
                self.q_pi_hist = self.q_pi_hist[-(self.H - 1):]
        return self.q_pi, self.G

    def sample_action(self):
        marg = [np.zeros(n) for n in self.num_controls]
        for q, policy in zip(self.q_pi, self.policies):
            for f, a in enumerate(policy[0, :]):
                marg[f][int(a)] += q
        self.action = np.array([float(np.argmax(m / m.sum())) for m in marg])
        self.prev_actions = [self.action] if self.prev_actions is None \
            else self.prev_actions + [self.action]
        self.curr_timestep += 1
        if self.curr_timestep - self.H >= 0:
            self.set_latest_beliefs()
        return self.action


# ---- models -----------------------------------------------------------------------------------
def one_factor_model():
    A = utils.obj_array_from_list([np.array([[0.9, 0.2], [0.1, 0.8]])])
    B = utils.obj_array_from_list([np.stack([np.eye(2), np.eye(2)[::-1]], axis=2)])
    C = utils.obj_array_from_list([np.array([1.5, 0.0])])
    D = utils.obj_array_from_list([np.array([0.7, 0.3])])
    return A, B, C, D


def two_factor_model(seed=3):
    """Two factors (3 states, 3 controls; 2 states, uncontrolled, noisy), two modalities that
    depend on both factors, a 2-D C over policy_len + 1 steps."""
    rng = np.random.default_rng(seed)
    ns, no = [3, 2], [3, 4]
    A = utils.obj_array(2)
    for m in range(2):
        a = rng.gamma(1.0, size=(no[m], *ns))
        A[m] = a / a.sum(axis=0)
    B = utils.obj_array(2)
    b0 = np.zeros((3, 3, 3))
    for u in range(3):  # move to u with 0.7, stay with 0.2, slip to the next state with 0.1
        for v in range(3):
            b0[u, v, u] += 0.7
            b0[v, v, u] += 0.2
            b0[(v + 1) % 3, v, u] += 0.1
    B[0] = b0
    B[1] = np.array([[0.85, 0.2], [0.15, 0.8]])[:, :, None]
    C = utils.obj_array_from_list([np.array([[0.0, 1.0, 2.0], [0.5, 0.0, 0.0], [0.0, -1.0, 0.0]]),
                                   np.array([0.0, 0.3, -0.3, 1.0])])
    D = utils.obj_array_from_list([np.ones(3) / 3, np.array([0.6, 0.4])])
    return A, B, C, D


def run_both(A, B, C, D, observations, policy_len, H, **kwargs):
    """Steps airet.Agent and the reference through the same observations; returns the number of
    steps compared."""
    agent_kwargs = {k: v for k, v in kwargs.items() if k != "inference_params"}
    agent = airet.Agent(A=A, B=B, C=C, D=D, policy_len=policy_len, inference_algo="MMP",
                        inference_horizon=H, **agent_kwargs)
    if "inference_params" in kwargs:
        agent.inference_params = dict(agent.inference_params, **kwargs["inference_params"])
    ref_kwargs = {k: v for k, v in kwargs.items() if k in (
        "use_BMA", "policy_sep_prior", "save_belief_hist", "gamma", "pA", "use_param_info_gain",
        "use_utility", "use_states_info_gain", "inference_params")}
    ref = RefMmpAgent(A, B, C, D, [np.asarray(p) for p in agent.policies], policy_len, H,
                      **ref_kwargs)
    compare_steps(agent, ref, observations)
    return agent, ref


def compare_steps(agent, ref, observations):
    for step, obs in enumerate(observations):
        compare_step(agent, ref, obs, step)


def compare_step(agent, ref, obs, step):
    qs, want_qs = agent.infer_states(obs), ref.infer_states(obs)
    assert len(qs) == len(want_qs)
    for p, (seq, want_seq) in enumerate(zip(qs, want_qs)):
        assert len(seq) == len(want_seq), f"step {step} policy {p}: window length"
        for t, (q_t, want_t) in enumerate(zip(seq, want_seq)):
            for f, (q, w) in enumerate(zip(q_t, want_t)):
                np.testing.assert_allclose(q, w, rtol=0, atol=TOL,
                                           err_msg=f"step {step} qs[{p}][{t}][{f}]")
    np.testing.assert_allclose(agent.F, ref.F, rtol=0, atol=TOL, err_msg=f"step {step} F")
    q_pi, G = agent.infer_policies()
    want_q_pi, want_G = ref.infer_policies()
    np.testing.assert_allclose(G, want_G, rtol=0, atol=TOL, err_msg=f"step {step} G")
    np.testing.assert_allclose(q_pi, want_q_pi, rtol=0, atol=TOL, err_msg=f"step {step} q_pi")
    action, want_action = agent.sample_action(), ref.sample_action()
    np.testing.assert_array_equal(action, want_action, err_msg=f"step {step} action")
    for f in range(len(agent.num_states)):
        latest = agent.latest_belief if not agent.edge_handling_params["policy_sep_prior"] \
            else agent.latest_belief[0]
        want = ref.latest_belief if not ref.policy_sep_prior else ref.latest_belief[0]
        np.testing.assert_allclose(latest[f], want[f], rtol=0, atol=TOL,
                                   err_msg=f"step {step} latest_belief[{f}]")


# ---- tests ------------------------------------------------------------------------------------
@pytest.mark.parametrize("H", [1, 2, 3])
@pytest.mark.parametrize("policy_len", [1, 2])
def test_one_factor_matches_pymdp_mmp(H, policy_len):
    A, B, C, D = one_factor_model()
    observations = [[0], [1], [1], [0], [0], [1]]
    agent, _ = run_both(A, B, C, D, observations, policy_len, H)
    assert agent.curr_timestep == len(observations)


@pytest.mark.parametrize("H,policy_sep_prior", [(2, False), (3, False), (2, True), (3, True)])
def test_two_factors_two_modalities_match_pymdp_mmp(H, policy_sep_prior):
    A, B, C, D = two_factor_model()
    observations = [[0, 1], [2, 3], [1, 0], [1, 1], [0, 2], [2, 2], [1, 3]]
    run_both(A, B, C, D, observations, 2, H, policy_sep_prior=policy_sep_prior,
             use_BMA=not policy_sep_prior)


def test_options_match_pymdp_mmp():
    """Fewer iterations, another step size, last_timestep, gamma, the history-weighted model
    average (save_belief_hist with horizon 1, where pymdp's q_pi_hist slice keeps everything),
    the pA novelty term and the EFE switches."""
    A, B, C, D = two_factor_model(seed=11)
    observations = [[1, 0], [0, 3], [2, 1], [2, 2], [0, 0]]
    C1 = utils.obj_array_from_list([c if c.ndim == 1 else c[:, 0] for c in C])
    run_both(A, B, C1, D, observations, 1, 2, inference_params={"num_iter": 4, "tau": 0.5})
    run_both(A, B, C1, D, observations, 2, 2, inference_params={"last_timestep": True})
    run_both(A, B, C, D, observations, 2, 1, save_belief_hist=True, gamma=4.0)
    pA = utils.obj_array_from_list([a * 5.0 + 0.5 for a in A])
    run_both(A, B, C, D, observations, 2, 2, pA=pA, use_param_info_gain=True)
    run_both(A, B, C, D, observations, 2, 2, use_utility=False)
    run_both(A, B, C, D, observations, 2, 3, use_states_info_gain=False)


def test_a_nontrivial_window_changes_the_beliefs():
    """The check above is not vacuous: the window's first belief is revised by later evidence
    (smoothing), and the policies' free energies differ once past actions are known."""
    A, B, C, D = two_factor_model()
    agent = airet.Agent(A=A, B=B, C=C, D=D, policy_len=2, inference_algo="MMP",
                        inference_horizon=3)
    agent.infer_states([0, 1])
    first = agent.qs[0][0][0].copy()
    agent.infer_policies()
    agent.sample_action()
    agent.infer_states([2, 3])
    assert np.abs(agent.qs[0][0][0] - first).max() > 1e-3
    assert len(agent.qs[0]) == 2 + 2
    assert np.ptp(agent.F) > 1e-6


@pytest.mark.parametrize("reward_condition,seed", [(0, 1), (1, 2)])
def test_tmaze_with_mmp_matches_pymdp_mmp(reward_condition, seed):
    """pymdp's T-maze tutorial with inference_algo="MMP" (horizon 2, policy_len 2); the
    environment is driven by airet.Agent's actions, which must equal the reference's."""
    env = TMazeEnv(reward_probs=[0.98, 0.02], rng=np.random.default_rng(seed))
    A = copy.deepcopy(env.get_likelihood_dist())
    B = copy.deepcopy(env.get_transition_dist())
    C = utils.obj_array_zeros([a.shape[0] for a in A])
    C[1][1], C[1][2] = 3.0, -3.0
    D = utils.obj_array_from_list([utils.onehot(0, 4), np.ones(2) / 2])
    agent = airet.Agent(A=A, B=B, C=C, D=D, control_fac_idx=[0], policy_len=2,
                        inference_algo="MMP", inference_horizon=2)
    ref = RefMmpAgent(A, B, C, D, [np.asarray(p) for p in agent.policies], 2, 2)
    obs = env.reset(reward_condition)
    visited = []
    for step in range(5):
        compare_step(agent, ref, obs, step)
        visited.append(int(agent.action[0]))
        obs = env.step(agent.action)
    assert 3 in visited  # the agent visits the cue arm (epistemic value), as in the tutorial


def test_unsupported_mmp_options_name_themselves():
    A, B, C, D = one_factor_model()
    with pytest.raises(NotImplementedError, match="use_BMA=False"):
        airet.Agent(A=A, B=B, inference_algo="MMP", use_BMA=False)
    agent = airet.Agent(A=A, B=B, inference_algo="MMP", inference_horizon=2)
    agent.inference_params["grad_descent"] = False
    with pytest.raises(NotImplementedError, match="grad_descent"):
        agent.infer_states([0])
    agent.inference_params = {"num_iter": 3, "dF_tol": 0.1}
    with pytest.raises(TypeError, match="dF_tol"):
        agent.infer_states([0])
    agent = airet.Agent(A=A, B=B, inference_algo="MMP", inference_horizon=2)
    with pytest.raises(NotImplementedError, match="update_A"):
        agent.update_A([0])
    pB = utils.obj_array_from_list([b + 1.0 for b in B])
    agent = airet.Agent(A=A, B=B, pB=pB, inference_algo="MMP", use_param_info_gain=True)
    agent.infer_states([0])
    with pytest.raises(NotImplementedError, match="use_param_info_gain"):
        agent.infer_policies()
    A2, B2, C2, D2 = two_factor_model()
    agent = airet.Agent(A=A2, B=B2, D=D2, inference_algo="MMP", inference_horizon=2,
                        save_belief_hist=True)
    with pytest.raises(NotImplementedError, match="save_belief_hist"):
        for obs in [[0, 1], [2, 3], [1, 0], [1, 1]]:
            agent.infer_states(obs)
            agent.infer_policies()
            agent.sample_action()
    with pytest.raises(NotImplementedError, match="VMP"):
        airet.Agent(A=A, B=B, inference_algo="VMP")


def test_policy_sep_prior_wins_over_use_BMA_with_pymdps_warning():
    A, B, C, D = one_factor_model()
    with pytest.warns(UserWarning, match="policy_sep_prior"):
        agent = airet.Agent(A=A, B=B, inference_algo="MMP", policy_sep_prior=True)
    assert agent.edge_handling_params == {"use_BMA": False, "policy_sep_prior": True}
    assert len(agent.latest_belief) == len(agent.policies)


def test_update_D_with_mmp_uses_the_window_prior():
    A, B, C, D = one_factor_model()
    pD = utils.obj_array_from_list([np.array([2.0, 1.0])])
    agent = airet.Agent(A=A, B=B, C=C, pD=pD, inference_algo="MMP", inference_horizon=1)
    agent.infer_states([0])
    agent.infer_policies()
    agent.sample_action()  # horizon full: latest_belief = the model average of qs[p][0]
    belief = agent.latest_belief[0].copy()
    qD = agent.update_D()
    np.testing.assert_allclose(qD[0], pD[0] + belief, rtol=0, atol=1e-12)
    np.testing.assert_allclose(agent.D[0], qD[0] / qD[0].sum(), rtol=0, atol=1e-12)
