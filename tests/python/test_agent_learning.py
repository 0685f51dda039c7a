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
