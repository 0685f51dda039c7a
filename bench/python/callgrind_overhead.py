#!/usr/bin/env python3
"""The instructions the Python bindings add to one airet.Agent step, free of machine load:
valgrind's callgrind on N1 and N2 steps of the loop of bench_agent.py (PYTHONHASHSEED=0),
(Ir(N2) - Ir(N1)) / (N2 - N1), minus the instructions of the engine's own functions in the same
runs (--toggle-collect on inference::infer_states, log_likelihood, select_action and
PolicyEvaluator::evaluate). docs/python.md gives the figures.

    PYTHONPATH=build/python python3 bench/python/callgrind_overhead.py MODEL POLICY_LEN [N1 N2]

MODEL is retail, factorial2, factorial3 or tiny (1 state, 1 outcome, 1 control).
"""
import os
import subprocess
import sys
import tempfile

TOGGLES = ["airet::inference::infer_states(*", "airet::inference::log_likelihood(*",
           "airet::inference::select_action(*", "airet::inference::PolicyEvaluator::evaluate(*"]


def loop(name, policy_len, steps):
    """The measured loop (run under valgrind by main)."""
    import numpy as np

    import airet
    from airet import _core
    if name == "tiny":
        model = {"A": np.ones((1, 1)), "B": np.ones((1, 1, 1)), "C": np.zeros(1), "D": np.ones(1)}
    else:
        model = _core._benchmark_model(name)
    num_obs = [a.shape[0] for a in airet.Agent(A=model["A"], B=model["B"]).A]
    observations = [[k % n for n in num_obs] for k in range(steps)]
    agent = airet.Agent(A=model["A"], B=model["B"], C=model["C"], D=model["D"],
                        policy_len=policy_len)
    for obs in observations:
        agent.infer_states(obs)
        agent.infer_policies()
        agent.sample_action()


def instructions(name, policy_len, steps, engine_only):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "callgrind.out")
        options = ["--collect-atstart=no"] + [f"--toggle-collect={t}" for t in TOGGLES] \
            if engine_only else []
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", *options,
                        sys.executable, __file__, "--loop", name, str(policy_len), str(steps)],
                       env=dict(os.environ, PYTHONHASHSEED="0"), check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(out) as f:
            for line in f:
                if line.startswith(("summary:", "totals:")):
                    return int(line.split()[1])
    raise RuntimeError("callgrind wrote no totals")


def main():
    if sys.argv[1] == "--loop":
        loop(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]))
        return
    name, policy_len = sys.argv[1], int(sys.argv[2])
    n1, n2 = (int(sys.argv[3]), int(sys.argv[4])) if len(sys.argv) > 4 else (40, 240)
    step = (instructions(name, policy_len, n2, False) -
            instructions(name, policy_len, n1, False)) / (n2 - n1)
    engine = (instructions(name, policy_len, n2, True) -
              instructions(name, policy_len, n1, True)) / (n2 - n1)
    print(f"{name} policy_len {policy_len}: step {step:,.0f}  engine {engine:,.0f}  "
          f"bindings {step - engine:,.0f} instructions per step")


if __name__ == "__main__":
    main()
