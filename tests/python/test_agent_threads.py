"""Several Python threads on one airet.Agent. infer_policies releases the GIL when there are many
policies (64 here), so without the agent's lock one thread would evaluate policies while another
rebuilds the evaluator it reads (a gamma change) or replaces the beliefs. With the lock every
result equals a single-threaded one, and the threads finish (no deadlock between the lock and the
GIL)."""
import threading

import numpy as np

import airet

THREADS = 4
ROUNDS = 40


def model():
    """One factor of 4 states and 4 controls (policy_len 3: 64 policies), one modality."""
    rng = np.random.default_rng(7)
    A = rng.random((4, 4)) + 0.1
    A /= A.sum(axis=0)
    B = np.zeros((4, 4, 4))
    for u in range(4):
        B[:, :, u] = np.roll(np.eye(4), u, axis=0) * 0.9 + 0.025
    C = np.array([0.0, 1.0, -1.0, 2.0])
    return A, B, C


def new_agent():
    A, B, C = model()
    agent = airet.Agent(A=A, B=B, C=C, policy_len=3)
    assert len(agent.policies) >= 64  # the GIL-released path
    return agent


def reference(gamma, obs):
    agent = new_agent()
    agent.gamma = gamma
    agent.infer_states(obs)
    q_pi, G = agent.infer_policies()
    return agent.qs[0].copy(), q_pi.copy(), G.copy()


def run_threads(targets):
    errors = []

    def guarded(fn):
        def body():
            try:
                fn()
            except BaseException as e:  # reported below, in the main thread
                errors.append(e)
        return body

    threads = [threading.Thread(target=guarded(fn)) for fn in targets]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=60)
    assert not any(t.is_alive() for t in threads), "a thread is stuck (deadlock)"
    assert not errors, errors


def test_threads_evaluating_and_changing_gamma_on_one_agent():
    obs = [1]
    refs = {g: reference(g, obs) for g in (16.0, 4.0)}
    assert not np.allclose(refs[16.0][1], refs[4.0][1])  # the two gammas are told apart
    agent = new_agent()
    agent.infer_states(obs)
    seen = {16.0: 0, 4.0: 0}

    def evaluate():
        for _ in range(ROUNDS):
            q_pi, G = agent.infer_policies()
            matches = [g for g, (_, rq, rG) in refs.items()
                       if np.allclose(q_pi, rq, atol=1e-12) and np.allclose(G, rG, atol=1e-12)]
            assert matches, "q_pi is neither the gamma=16 nor the gamma=4 result"
            seen[matches[0]] += 1

    def toggle_gamma():
        for k in range(ROUNDS):
            agent.gamma = 4.0 if k % 2 == 0 else 16.0  # rebuilds the evaluator on the next call
            agent.infer_policies()

    run_threads([evaluate] * THREADS + [toggle_gamma])
    assert seen[16.0] + seen[4.0] == THREADS * ROUNDS


def test_threads_inferring_states_while_others_evaluate():
    obs = [2]
    qs_ref, q_pi_ref, _ = reference(16.0, obs)
    agent = new_agent()
    agent.infer_states(obs)

    def infer():  # without an action the prior is D: the same posterior every time
        for _ in range(ROUNDS):
            qs = agent.infer_states(obs)
            np.testing.assert_allclose(qs[0], qs_ref, atol=1e-12)

    def evaluate():
        for _ in range(ROUNDS):
            q_pi, _ = agent.infer_policies()
            np.testing.assert_allclose(q_pi, q_pi_ref, atol=1e-12)

    run_threads([infer, evaluate, infer, evaluate])


def test_a_call_from_inside_a_call_is_an_error_not_a_deadlock():
    class Reentrant(airet.Agent):
        armed = False

        def __getattribute__(self, name):
            if name == "gamma" and object.__getattribute__(self, "armed"):
                object.__setattr__(self, "armed", False)
                object.__getattribute__(self, "infer_policies")()  # re-enters the engine
            return object.__getattribute__(self, name)

    A, B, C = model()
    agent = Reentrant(A=A, B=B, C=C, policy_len=1)
    agent.infer_states([0])
    agent.armed = True
    try:
        agent.infer_policies()
    except ValueError as e:
        assert "inside another method" in str(e)
    else:
        raise AssertionError("the re-entrant call was not refused")


def test_a_model_change_waits_for_an_evaluation_in_progress():
    # 4096 policies (policy_len 6): each evaluation runs for milliseconds with the GIL released.
    # A thread that assigns another A and calls the engine meanwhile would, without the agent's
    # lock, rebuild the model (and the evaluator) under the running evaluation: its G would mix
    # the two models (or read freed memory). With the lock every G is one model's. (With the lock
    # removed this test failed 5 runs in 5, by a mixed G or a segfault; the two tests above
    # passed.)
    A1, B, C = model()
    A2 = np.ascontiguousarray(A1[[1, 0, 3, 2]])  # outcomes swapped: another normalised model
    agent = airet.Agent(A=A1, B=B, C=C, policy_len=6)
    assert len(agent.policies) == 4096
    agent.infer_states([1])
    refs = []
    for a in (A1, A2):
        ref = airet.Agent(A=A1, B=B, C=C, policy_len=6)
        ref.infer_states([1])
        ref.A = a
        refs.append(ref.infer_policies()[1].copy())
    assert not np.allclose(refs[0], refs[1])

    def check(G):
        assert any(np.allclose(G, r, atol=1e-12) for r in refs), "G mixes the two models"

    def evaluate():
        for _ in range(8):
            check(agent.infer_policies()[1])

    def swap_models():
        for k in range(8):
            agent.A = A2 if k % 2 == 0 else A1  # seen by the next engine call: a rebuild
            check(agent.infer_policies()[1])

    run_threads([evaluate, evaluate, swap_models])
