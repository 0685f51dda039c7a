"""Learning (update_A/B/D) against pymdp 0.0.7.1's update rules written out in numpy, and the
agent's attributes as the truth (assignments between calls are seen by the engine)."""
import json

import numpy as np
import pytest

import airet
from airet import utils
from conftest import run_cli


def two_factor_model():
    rng = np.random.default_rng(7)
    A = utils.obj_array(2)
    A[0] = utils.norm_dist(rng.random((3, 2, 3)) + 0.1)
    A[1] = utils.norm_dist(rng.random((2, 2, 3)) + 0.1)
    B = utils.obj_array(2)
    B[0] = utils.norm_dist(rng.random((2, 2, 2)) + 0.1)
    B[1] = utils.norm_dist(rng.random((3, 3, 1)) + 0.1)
    pA = utils.obj_array_from_list([a * 4.0 for a in A])
    pB = utils.obj_array_from_list([b * 2.0 for b in B])
    pD = utils.obj_array_from_list([np.array([1.0, 2.0]), np.array([1.0, 1.0, 3.0])])
    return A, B, pA, pB, pD


def joint(qs):
    out = qs[0]
    for q in qs[1:]:
        out = np.multiply.outer(out, q)
    return out


def test_update_A_is_pymdp_s_dirichlet_rule():
    A, B, pA, pB, pD = two_factor_model()
    agent = airet.Agent(A=A, B=B, pA=pA, lr_pA=0.5)
    obs = [2, 1]
    qs = agent.infer_states(obs)
    expected = []
    for m, o in enumerate(obs):
        onehot = utils.onehot(o, agent.num_obs[m])
        expected.append(pA[m] + 0.5 * np.multiply.outer(onehot, joint(qs)) * (A[m] > 0))
    qA = agent.update_A(obs)
    for m in range(2):
        np.testing.assert_allclose(qA[m], expected[m], rtol=0, atol=1e-12)
        np.testing.assert_allclose(agent.pA[m], expected[m], rtol=0, atol=1e-12)
        np.testing.assert_allclose(agent.A[m], utils.norm_dist(expected[m]), rtol=0, atol=1e-12)


def test_modalities_to_learn_leaves_the_others_alone():
    A, B, pA, pB, pD = two_factor_model()
    agent = airet.Agent(A=A, B=B, pA=pA, modalities_to_learn=[1])
    agent.infer_states([0, 0])
    agent.update_A([0, 0])
    np.testing.assert_array_equal(agent.pA[0], pA[0])
    assert not np.allclose(agent.pA[1], pA[1])


def test_update_B_credits_the_last_action():
    A, B, pA, pB, pD = two_factor_model()
    agent = airet.Agent(A=A, B=B, pB=pB, lr_pB=1.0)
    agent.infer_states([0, 1])
    agent.infer_policies()
    agent.sample_action()
    qs_prev = agent.qs
    qs = agent.infer_states([1, 0])
    a = agent.action.astype(int)
    qB = agent.update_B(qs_prev)
    for f in range(2):
        expected = pB[f].copy()
        expected[:, :, a[f]] += np.outer(qs[f], qs_prev[f]) * (B[f][:, :, a[f]] > 0)
        np.testing.assert_allclose(qB[f], expected, rtol=0, atol=1e-12)
        np.testing.assert_allclose(agent.B[f], utils.norm_dist(expected), rtol=0, atol=1e-12)


def test_update_D_from_the_first_posterior():
    A, B, pA, pB, pD = two_factor_model()
    agent = airet.Agent(A=A, B=B, pD=pD, save_belief_hist=True)
    np.testing.assert_allclose(agent.D[1], pD[1] / pD[1].sum())
    qs0 = agent.infer_states([1, 1])
    qD = agent.update_D()
    for f in range(2):
        np.testing.assert_allclose(qD[f], pD[f] + qs0[f], rtol=0, atol=1e-12)


def test_learning_loop_matches_the_cpp_engine(tmp_path):
    A, B, pA, pB, pD = two_factor_model()
    agent = airet.Agent(A=A, B=B, pA=pA, pB=pB, policy_len=2)
    observations = [[0, 1], [2, 0], [1, 1], [0, 0]]
    q_pis, qs_prev = [], None
    for obs in observations:
        agent.infer_states(obs)
        agent.update_A(obs)
        if qs_prev is not None:
            agent.update_B(qs_prev)
        q_pi, _ = agent.infer_policies()
        q_pis.append(q_pi.copy())
        qs_prev = agent.qs
        agent.sample_action()
    doc = {"A": [a.tolist() for a in A], "B": [b.tolist() for b in B],
           "pA": [a.tolist() for a in pA], "pB": [b.tolist() for b in pB],
           "params": {"policy_len": 2}, "obs": observations, "learn": ["A", "B"]}
    model = tmp_path / "learn.json"
    model.write_text(json.dumps(doc))
    report = run_cli("aif", "--model", str(model), "--json")
    for ours, cpp in zip(q_pis, report["steps"]):
        np.testing.assert_allclose(ours, cpp["q_pi"], rtol=0, atol=1e-9)


def test_attributes_assigned_between_calls_are_used():
    A, B, pA, pB, pD = two_factor_model()
    agent = airet.Agent(A=A, B=B, gamma=16.0)
    agent.infer_states([0, 0])
    sharp, G = agent.infer_policies()
    agent.gamma = 1.0
    soft, G2 = agent.infer_policies()
    np.testing.assert_allclose(G, G2)
    np.testing.assert_allclose(soft, airet.softmax(1.0 * G + np.log(agent.E + 1e-16)), atol=1e-12)
    assert soft.max() < sharp.max()
    agent.C[0][2] = 4.0            # in place
    _, G3 = agent.infer_policies()
    assert not np.allclose(G3, G2)
    fresh = airet.Agent(A=A, B=B, C=agent.C, gamma=1.0)
    fresh.infer_states([0, 0])
    np.testing.assert_allclose(fresh.infer_policies()[1], G3, atol=1e-12)


def twin(agent):
    """A new agent built from copies of agent's current A, B, D, at agent's beliefs and action:
    what pymdp would compute from the arrays as they are now."""
    t = airet.Agent(A=[a.copy() for a in agent.A], B=[b.copy() for b in agent.B],
                    C=[c.copy() for c in agent.C], D=[d.copy() for d in agent.D])
    t.qs = utils.obj_array_from_list([q.copy() for q in agent.qs])
    t.action = None if agent.action is None else agent.action.copy()
    return t


def assert_same_qs(qs, ref):
    for q, r in zip(qs, ref):
        np.testing.assert_allclose(q, r, atol=1e-12)


def test_in_place_edits_take_effect_at_the_next_call_that_reads_them():
    # The engine compares only what a call reads (infer_states: the observed rows of A, and B or
    # D; infer_policies: all of A, B, C, E): every in-place edit must still be seen there.
    A, B, _, _, _ = two_factor_model()
    C = [np.array([0.0, 0.0, 2.0]), np.array([0.0, 1.0])]  # outcomes not interchangeable
    agent = airet.Agent(A=[a.copy() for a in A], B=[b.copy() for b in B], C=C)
    agent.infer_states([0, 0])
    agent.infer_policies()
    agent.sample_action()
    kept = agent.qs
    kept_values = [q.copy() for q in kept]

    # A row that infer_states([0, 0]) does not read (outcome 2 of modality 0): the next
    # infer_states is unchanged by it, infer_policies must see it.
    before = twin(agent)
    agent.A[0][[1, 2]] = agent.A[0][[2, 1]]  # swaps two outcomes: still normalised
    after = twin(agent)
    qs = agent.infer_states([0, 0])
    assert_same_qs(qs, after.infer_states([0, 0]))
    _, G = agent.infer_policies()
    before.infer_states([0, 0])
    _, G_before = before.infer_policies()
    after_G = after.infer_policies()[1]
    assert not np.allclose(after_G, G_before)
    np.testing.assert_allclose(G, after_G, atol=1e-12)
    agent.sample_action()

    # The observed row itself (outcome 0 of modality 1), edited between steps.
    before = twin(agent)
    agent.A[1][[0, 1]] = agent.A[1][[1, 0]]
    after = twin(agent)
    qs = agent.infer_states([0, 0])
    stale = before.infer_states([0, 0])
    assert not np.allclose(qs[0], stale[0])
    assert_same_qs(qs, after.infer_states([0, 0]))

    # Between infer_states and infer_policies of one step.
    agent.A[0][[0, 2]] = agent.A[0][[2, 0]]
    np.testing.assert_allclose(agent.infer_policies()[1], twin(agent).infer_policies()[1],
                               atol=1e-12)
    agent.sample_action()

    # B in place after an action: the next infer_states predicts with the edited B.
    agent.B[0][:, :, :] = agent.B[0][::-1, :, :]
    after = twin(agent)
    assert_same_qs(agent.infer_states([1, 1]), after.infer_states([1, 1]))

    # The qs returned at the first step were not touched by any of this.
    assert agent.qs is not kept
    for q, v in zip(kept, kept_values):
        np.testing.assert_array_equal(q, v)


def test_results_the_caller_keeps_never_change():
    # The engine makes a step's result arrays (qs and its items, q_pi, G, action) again in place
    # once nobody else holds them: any that the caller keeps, by a variable, an item, a view or
    # a weak reference, must keep its values while the agent goes on.
    import weakref

    A, B, _, _, _ = two_factor_model()
    agent = airet.Agent(A=A, B=B, C=[np.array([0.0, 0.0, 2.0]), np.array([0.0, 1.0])])
    observations = [[0, 0], [2, 1], [1, 0], [2, 0], [0, 1], [1, 1], [2, 1], [0, 0]]
    kept, weak, firsts = [], [], []
    for k, obs in enumerate(observations):
        qs = agent.infer_states(obs)
        q_pi, G = agent.infer_policies()
        action = agent.sample_action()
        firsts.append(qs[0].copy())
        if k == 1:  # the arrays themselves
            kept += [(x, x.copy()) for x in (q_pi, G, action)]
            kept.append((qs, [q.copy() for q in qs]))
        elif k == 2:  # only an item of qs, and a view of q_pi
            kept += [(qs[1], qs[1].copy()), (q_pi[:], q_pi.copy())]
        elif k == 3:  # weak references only
            weak += [(weakref.ref(x), x.copy()) for x in (qs[0], q_pi, G, action)]
            weak.append((weakref.ref(qs), [q.copy() for q in qs]))
        del qs, q_pi, G, action
    # The beliefs differ from step to step: an array made again in place would show it.
    assert not all(np.allclose(firsts[0], f) for f in firsts[1:])
    for x, values in kept:
        if isinstance(values, list):
            for q, v in zip(x, values):
                np.testing.assert_array_equal(q, v)
        else:
            np.testing.assert_array_equal(x, values)
    for ref, values in weak:
        x = ref()
        if x is None:
            continue  # dropped by the engine: never reused
        if isinstance(values, list):
            for q, v in zip(x, values):
                np.testing.assert_array_equal(q, v)
        else:
            np.testing.assert_array_equal(x, values)
