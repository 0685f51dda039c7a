"""airet.Agent(rng="numpy"): actions drawn from numpy's global np.random exactly where pymdp
0.0.7.1 draws them. pymdp itself cannot be installed here (no PyPI), so the expected values come
from its algorithm definition, written out below from pymdp's control.py of the 0.0.7 line
(sample_action, sample_policy; infer-actively/pymdp on GitHub) and utils.sample:

  marginal mode: action_marginals[f][policy[0, f]] += q_pi[p], normalised per factor; then
    deterministic: np.argmax(marginal)  (no random draw);
    stochastic:    utils.sample(softmax(alpha * log(marginal + 1e-16))), where utils.sample is
                   the index of the 1 in np.random.multinomial(1, p);
  full mode: the same on q_pi itself, then the first action of the chosen policy.

The checks: the same actions as that definition for the same seed, and numpy's global generator
left in the same state (the same number and kind of draws), so a pymdp script's later draws are
unchanged too."""
import numpy as np
import pytest

import airet


def reference_sample(p):
    return int(np.where(np.random.multinomial(1, p.squeeze() if len(p) > 1 else p) == 1)[0][0])


def reference_softmax(x):
    e = np.exp(x - x.max(axis=0))
    return e / np.sum(e, axis=0)


def reference_action(q_pi, policies, num_controls, selection, mode, alpha):
    if mode == "full":
        idx = int(np.argmax(q_pi)) if selection == "deterministic" else \
            reference_sample(reference_softmax(np.log(q_pi + 1e-16) * alpha))
        return [float(a) for a in policies[idx][0, :]]
    marginals = [np.zeros(n) for n in num_controls]
    for p, policy in enumerate(policies):
        for f, a in enumerate(policy[0, :]):
            marginals[f][a] += q_pi[p]
    out = []
    for m in marginals:
        m = m / m.sum()
        out.append(float(np.argmax(m) if selection == "deterministic" else
                         reference_sample(reference_softmax(np.log(m + 1e-16) * alpha))))
    return out


def two_factor_agent(**kwargs):
    """Two factors (3 and 2 controls), flat observations: q_pi is close to uniform, so stochastic
    draws vary and deterministic selection meets ties."""
    A = np.empty(1, dtype=object)
    A[0] = np.ones((2, 3, 2)) / 2
    B = np.empty(2, dtype=object)
    B[0] = np.stack([np.eye(3)] * 3, axis=2)
    B[1] = np.stack([np.eye(2)] * 2, axis=2)
    return airet.Agent(A=A, B=B, **kwargs)


def same_generator_state(a, b):
    return a[0] == b[0] and np.array_equal(a[1], b[1]) and a[2:] == b[2:]


@pytest.mark.parametrize("selection", ["deterministic", "stochastic"])
@pytest.mark.parametrize("mode", ["marginal", "full"])
def test_actions_and_generator_state_follow_pymdps_definition(selection, mode):
    agent = two_factor_agent(action_selection=selection, sampling_mode=mode, alpha=2.0,
                             rng="numpy")
    for seed in range(12):
        agent.infer_states([0])
        q_pi, _ = agent.infer_policies()
        np.random.seed(seed)
        expected = reference_action(q_pi, agent.policies, agent.num_controls, selection, mode,
                                    2.0)
        state_after_reference = np.random.get_state()
        np.random.seed(seed)
        action = agent.sample_action()
        assert list(action) == expected, (seed, q_pi)
        assert same_generator_state(np.random.get_state(), state_after_reference)
        assert agent.action is action


def test_deterministic_draws_nothing_and_agrees_with_the_engine():
    numpy_agent = two_factor_agent(rng="numpy")
    engine_agent = two_factor_agent()
    for obs in ([0], [1], [0]):
        for agent in (numpy_agent, engine_agent):
            agent.infer_states(obs)
            agent.infer_policies()
        np.random.seed(5)
        before = np.random.get_state()
        assert list(numpy_agent.sample_action()) == list(engine_agent.sample_action())
        assert same_generator_state(np.random.get_state(), before)


def test_stochastic_frequencies_match_the_softmax_of_the_marginals():
    agent = two_factor_agent(action_selection="stochastic", alpha=1.0, rng="numpy")
    agent.infer_states([0])
    agent.infer_policies()
    np.random.seed(1)
    counts = np.zeros(3)
    n = 3000
    for _ in range(n):
        counts[int(agent.sample_action()[0])] += 1
    np.testing.assert_allclose(counts / n, np.ones(3) / 3, atol=0.04)  # flat: uniform marginals


def test_unknown_rng_is_refused():
    with pytest.raises(ValueError, match="rng must be"):
        two_factor_agent(rng="mt19937")
