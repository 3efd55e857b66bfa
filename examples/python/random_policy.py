"""The Gymnasium environment `gangway/Hover-v0` under a random residual policy, beside the
twin's own control system (the zero residual): return and hover error per episode.

    python examples/python/random_policy.py [--quick]
"""

import argparse

import gymnasium as gym
import numpy as np

import gangway.envs  # registers gangway/Hover-v0


def episode(env, policy, seed):
    obs, _ = env.reset(seed=seed)
    ret, errors = 0.0, []
    while True:
        obs, r, term, trunc, info = env.step(policy(obs))
        ret += r
        errors.append(info["hover_error_m"])
        if term or trunc:
            return ret, 1e3 * max(errors), 1e3 * float(np.sqrt(np.mean(np.square(errors))))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="2 s episodes")
    a = p.parse_args()
    env = gym.make("gangway/Hover-v0", episode_s=2.0 if a.quick else 20.0, step_cycles=10)
    rng = np.random.default_rng(0)
    policies = {
        "zero residual (the twin's PLC)": lambda obs: np.zeros(3, dtype=np.float32),
        "random residual": lambda obs: rng.uniform(-1, 1, 3).astype(np.float32),
    }
    for name, policy in policies.items():
        ret, peak, rms = episode(env, policy, seed=1)
        print(f"{name:32s} return {ret:10.1f}  hover error max {peak:6.1f} mm  rms {rms:6.1f} mm")


if __name__ == "__main__":
    main()
