"""pymdp's T-maze tutorial (examples/tmaze_demo) step by step with airet.Agent, compared with the
C++ engine run on the same model and observations through `airet aif --json`: qs, q_pi, G and
the actions agree to 1e-9."""
import copy
import json

import numpy as np
import pytest

import airet
from airet import utils
from conftest import run_cli
from tmaze import TMazeEnv

TOL = 1e-9


def tutorial_run(policy_len, reward_condition, seed, T=5):
    env = TMazeEnv(reward_probs=[0.98, 0.02], rng=np.random.default_rng(seed))
    A_gm = copy.deepcopy(env.get_likelihood_dist())
    B_gm = copy.deepcopy(env.get_transition_dist())
    agent = airet.Agent(A=A_gm, B=B_gm, control_fac_idx=[0], policy_len=policy_len)
    # The tutorial edits the agent's priors in place after construction.
    agent.D[0] = utils.onehot(0, agent.num_states[0])
    agent.C[1][1] = 3.0
    agent.C[1][2] = -3.0
    obs = env.reset(reward_condition)
    steps = []
    for _ in range(T):
        qs = agent.infer_states(obs)
        q_pi, G = agent.infer_policies()
        action = agent.sample_action()
        steps.append({"obs": list(map(int, obs)), "qs": [q.copy() for q in qs],
                      "q_pi": q_pi.copy(), "G": G.copy(), "action": action.copy()})
        obs = env.step(action)
    return agent, steps


def model_document(agent, steps):
    return {
        "A": [a.tolist() for a in agent.A], "B": [b.tolist() for b in agent.B],
        "C": [c.tolist() for c in agent.C], "D": [d.tolist() for d in agent.D],
        "E": agent.E.tolist(),
        "policies": [np.asarray(p).tolist() for p in agent.policies],
        "params": {"policy_len": agent.policy_len, "gamma": agent.gamma, "alpha": agent.alpha},
        "obs": [s["obs"] for s in steps],
    }


@pytest.mark.parametrize("policy_len", [1, 2])
@pytest.mark.parametrize("reward_condition,seed", [(0, 1), (1, 2)])
def test_tmaze_tutorial_matches_the_cpp_engine(tmp_path, policy_len, reward_condition, seed):
    agent, steps = tutorial_run(policy_len, reward_condition, seed)
    assert len(agent.policies) == 4 ** policy_len
    model = tmp_path / "tmaze.json"
    model.write_text(json.dumps(model_document(agent, steps)))
    report = run_cli("aif", "--model", str(model), "--json")
    assert len(report["steps"]) == len(steps)
    for ours, cpp in zip(steps, report["steps"]):
        for f in range(2):
            np.testing.assert_allclose(ours["qs"][f], cpp["qs"][f], rtol=0, atol=TOL)
        np.testing.assert_allclose(ours["q_pi"], cpp["q_pi"], rtol=0, atol=TOL)
        np.testing.assert_allclose(ours["G"], cpp["neg_efe"], rtol=0, atol=TOL)
        assert list(ours["action"]) == [float(a) for a in cpp["action"]]
    # The in-process runner gives the same report.
    in_process = json.loads(airet.run_model_json(model.read_text()))
    assert in_process["steps"][-1]["q_pi"] == pytest.approx(report["steps"][-1]["q_pi"], abs=TOL)


def test_tmaze_agent_visits_the_cue_then_the_rewarding_arm():
    for reward_condition in (0, 1):
        agent, steps = tutorial_run(2, reward_condition, seed=3)
        actions = [int(s["action"][0]) for s in steps]
        assert actions[0] == 3, actions                       # the cue arm first (epistemic)
        assert actions[1] == reward_condition + 1, actions    # then the arm the cue showed
        assert agent.curr_timestep == 5 and len(agent.prev_actions) == 5


def test_shapes_and_types_are_pymdp_s():
    agent, steps = tutorial_run(1, 0, seed=4, T=1)
    assert agent.qs.dtype == object and agent.qs.shape == (2,)
    assert [q.shape for q in agent.qs] == [(4,), (2,)]
    assert agent.q_pi.shape == (4,) and agent.G.shape == (4,)
    assert agent.action.dtype == np.float64 and agent.action.shape == (2,)
    assert agent.num_obs == [4, 3, 2] and agent.num_controls == [4, 1]
    assert agent.control_fac_idx == [0]
    assert agent.q_pi.sum() == pytest.approx(1.0)
