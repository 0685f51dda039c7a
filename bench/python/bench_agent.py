#!/usr/bin/env python3
"""Side-by-side: the same models through airet.Agent and (where importable) pymdp 0.0.7.1 in one
process, and the Python call overhead of airet.Agent on top of the C++ engine's own cost.

    PYTHONPATH=build/python python3 bench/python/bench_agent.py [--steps N] [--json]

Per model and policy length it prints µs per step (infer_states + infer_policies +
sample_action) for: the C++ Agent alone (airet._core._time_cpp_steps, the loop of `airet bench
aif`), airet.Agent from Python, and pymdp. "overhead" = airet.Agent − C++ (the goal is ≤ 5 µs).
Times are the thread's CPU time (time.thread_time / CLOCK_THREAD_CPUTIME_ID), so that other
processes on a shared machine count less. Each repeat times the C++ loop and the Python loop back
to back (so both see the same load); the medians of --repeats are printed, and "overhead" is the
median of the per-repeat differences (paired), with "min-overhead" = min(Python) - min(C++), the
figure least affected by other processes.
"""
import argparse
import json
import statistics
import sys
import time

import airet
from airet import _core

MODELS = [("retail", 1), ("retail", 2), ("factorial2", 1), ("factorial3", 1)]


def python_loop(agent_cls, model, name, steps):
    agent = agent_cls(A=model["A"], B=model["B"], C=model["C"], D=model["D"],
                      policy_len=model["policy_len"])
    observations = [_core._benchmark_obs(name, k) for k in range(steps)]
    for obs in observations[: max(steps // 10, 1)]:  # warm-up
        agent.infer_states(obs)
        agent.infer_policies()
        agent.sample_action()
    agent = agent_cls(A=model["A"], B=model["B"], C=model["C"], D=model["D"],
                      policy_len=model["policy_len"])
    t0 = time.thread_time()
    for obs in observations:
        agent.infer_states(obs)
        agent.infer_policies()
        agent.sample_action()
    return (time.thread_time() - t0) / steps * 1e6


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    try:
        from pymdp.agent import Agent as PymdpAgent  # noqa: N813
    except ImportError:
        PymdpAgent = None

    rows = []
    for name, policy_len in MODELS:
        model = dict(_core._benchmark_model(name), policy_len=policy_len)
        steps = args.steps if policy_len == 1 else max(args.steps // 4, 50)
        cpp_runs, py_runs = [], []
        for _ in range(args.repeats):  # paired: C++ then Python under the same load
            cpp_runs.append(_core._time_cpp_steps(name, policy_len, steps))
            py_runs.append(python_loop(airet.Agent, model, name, steps))
        cpp = statistics.median(cpp_runs)
        ours = statistics.median(py_runs)
        row = {"model": name, "policy_len": policy_len, "steps": steps, "cpp_us": cpp,
               "airet_python_us": ours,
               "overhead_us": statistics.median(p - c for p, c in zip(py_runs, cpp_runs)),
               "min_overhead_us": min(py_runs) - min(cpp_runs), "pymdp_us": None,
               "pymdp_over_airet": None}
        if PymdpAgent is not None:
            pymdp_steps = max(steps // 20, 20)
            row["pymdp_us"] = statistics.median(python_loop(PymdpAgent, model, name, pymdp_steps)
                                                for _ in range(max(args.repeats // 2, 1)))
            row["pymdp_over_airet"] = row["pymdp_us"] / ours
        rows.append(row)

    if args.json:
        json.dump({"pymdp": PymdpAgent is not None, "rows": rows}, sys.stdout, indent=1)
        print()
        return
    print(f"{'model':<12} {'len':>3} {'C++ µs':>9} {'airet.Agent µs':>15} {'overhead µs':>12} "
          f"{'min-overhead':>12} {'pymdp µs':>10} {'pymdp/airet':>11}")
    for r in rows:
        pymdp = f"{r['pymdp_us']:10.1f}" if r["pymdp_us"] is not None else f"{'-':>10}"
        ratio = f"{r['pymdp_over_airet']:11.0f}" if r["pymdp_over_airet"] else f"{'-':>11}"
        print(f"{r['model']:<12} {r['policy_len']:>3} {r['cpp_us']:9.2f} "
              f"{r['airet_python_us']:15.2f} {r['overhead_us']:12.2f} "
              f"{r['min_overhead_us']:12.2f} {pymdp} {ratio}")
    if PymdpAgent is None:
        print("pymdp is not importable here: only airet was timed "
              "(pip install inferactively-pymdp==0.0.7.1 elsewhere to compare)")


if __name__ == "__main__":
    main()
