"""Measures what docs/python.md states of the package's speed and the environment's
baselines (measured, never tested): run it on a quiet machine.

    python python/bench/bench.py [--seeds 10] [--gangway target/release/gangway]

- `gangway.run` of the 165 s `operation-normal` against `gangway run --no-record` (best of 3);
- the cost of one `Simulation.step()` at one controller cycle (1 ms), external efforts, on the
  equivalent backend and the multibody, less the physics' own (the same run by `run`);
- the environment's steps per second, one process, and a gymnasium vector environment of two
  processes over the two cores;
- the baselines: per episode (60 s after the warm-up, one-cycle steps), the return and the
  hover error's max and RMS over the seeds, for the twin's own control system (the residual
  mode with a zero action), a random residual and zero efforts.
"""

import argparse
import json
import os
import subprocess
import tempfile
import time

import gymnasium as gym
import numpy as np

import gangway
import gangway.envs


def best(f, n=3):
    times = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def episode(env, policy, seed):
    obs, _ = env.reset(seed=seed)
    ret, errors = 0.0, []
    while True:
        obs, r, term, trunc, info = env.step(policy())
        ret += r
        errors.append(info["hover_error_m"])
        if term or trunc:
            e = np.asarray(errors)
            return ret, 1e3 * e.max(), 1e3 * np.sqrt(np.mean(e * e)), term


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--gangway", default="target/release/gangway")
    a = p.parse_args()
    a.gangway = os.path.abspath(a.gangway)
    out = {}

    # Alternated, best of five each: this machine's speed drifts by tens of per cent.
    py, cli = [], []
    with tempfile.TemporaryDirectory() as d:
        for _ in range(5):
            py.append(best(lambda: gangway.run("operation-normal", signals=False), 1))
            cli.append(best(lambda: subprocess.run(
                [a.gangway, "run", "--scenario", "operation-normal", "--no-record"],
                check=True, capture_output=True, cwd=d,
            ), 1))
    py, cli = min(py), min(cli)
    out["operation_normal_165s"] = {"python_run_s": py, "cli_s": cli}
    print(f"operation-normal, 165 s: gangway.run {py:.2f} s ({165 / py:.0f}x), CLI {cli:.2f} s ({165 / cli:.0f}x)")

    for backend in ("equivalent", "multibody"):
        n = 5000
        whole = best(lambda: gangway.run("luff-step", duration_s=n * 0.001, dynamics=backend, signals=False))

        def stepped():
            sim = gangway.Simulation("luff-step", "external", duration_s=n * 0.001, dynamics=backend)
            for _ in range(n):
                sim.step(efforts=[0.0, 0.5, 0.0])

        s = best(stepped)
        per = (s - whole) / n * 1e6
        out[f"step_{backend}"] = {"per_step_us": s / n * 1e6, "overhead_us": per}
        print(f"Simulation.step at 1 ms, {backend}: {s / n * 1e6:.1f} us a step, {per:.1f} us of it the call")

    out["env_steps_per_s"] = {}
    for cycles in (1, 10):
        make = lambda: gym.make("gangway/Hover-v0", episode_s=60.0, step_cycles=cycles)
        env = make()
        env.reset(seed=0)
        n = 20000 // cycles
        t = time.perf_counter()
        for _ in range(n):
            env.step(np.zeros(3, dtype=np.float32))
        single = n / (time.perf_counter() - t)
        venv = gym.vector.AsyncVectorEnv([make] * 2)
        venv.reset(seed=0)
        t = time.perf_counter()
        for _ in range(n // 2):
            venv.step(np.zeros((2, 3), dtype=np.float32))
        vector = n / (time.perf_counter() - t)
        venv.close()
        out["env_steps_per_s"][cycles] = {"one_process": single, "vector_two_processes": vector}
        print(f"environment, {cycles} cycle(s) a step: {single:.0f} steps/s in one process "
              f"({single * cycles / 1000:.1f}x real time), {vector:.0f} steps/s over two (vector env, "
              f"{vector * cycles / 1000:.1f}x)")

    rng = np.random.default_rng(0)
    policies = {
        "the twin's control system (residual, zero action)": ("residual", lambda: np.zeros(3, dtype=np.float32)),
        "random residual": ("residual", lambda: rng.uniform(-1, 1, 3).astype(np.float32)),
        "zero efforts": ("efforts", lambda: np.zeros(3, dtype=np.float32)),
    }
    out["baselines"] = {}
    for name, (mode, policy) in policies.items():
        env = gangway.envs.HoverEnv(mode=mode)
        rows = np.array([episode(env, policy, seed)[:4] for seed in range(a.seeds)])
        r, mx, rms, term = rows.T
        out["baselines"][name] = {
            "return": [r.mean(), r.std()], "max_mm": [mx.mean(), mx.max()],
            "rms_mm": [rms.mean(), rms.max()], "terminated": int(term.sum()),
        }
        print(f"{name}: return {r.mean():.1f} ± {r.std():.1f}; hover error max {mx.mean():.1f} mm "
              f"(worst {mx.max():.1f}), RMS {rms.mean():.1f} mm; terminated {int(term.sum())} of {a.seeds}")
    print(json.dumps(out))


if __name__ == "__main__":
    main()
