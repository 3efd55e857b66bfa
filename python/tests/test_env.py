"""The Gymnasium environment: the checker, determinism, the reward's formula, termination."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import gangway
import gangway.envs
from gangway.envs import HOVER_CRITERION_M, HoverEnv


def short(**kw):
    kw.setdefault("episode_s", 0.5)
    return HoverEnv(**kw)


@pytest.mark.parametrize("mode", ["residual", "efforts"])
def test_check_env_passes(mode):
    env = short(mode=mode)
    check_env(env.unwrapped, skip_render_check=True)


def test_the_same_seed_gives_the_same_episode_bit_for_bit():
    def episode(seed):
        env = short()
        obs, info = env.reset(seed=seed)
        rng = np.random.default_rng(7)
        trace = [obs]
        while True:
            obs, r, term, trunc, info = env.step(rng.uniform(-0.1, 0.1, 3))
            trace += [obs, np.array([r])]
            if term or trunc:
                return np.concatenate(trace), info

    a, ia = episode(5)
    b, ib = episode(5)
    c, _ = episode(6)
    assert np.array_equal(a, b) and ia["time_s"] == ib["time_s"]
    assert not np.array_equal(a, c)


def test_reset_draws_the_sea_from_its_ranges_and_steps_are_one_cycle():
    env = short(hs_m=(2.0, 2.5), tp_s=(8.0, 8.0), heading_deg=(90.0, 180.0))
    _, info = env.reset(seed=1)
    sea = info["sea"]
    assert 2.0 <= sea["hs_m"] <= 2.5 and sea["tp_s"] == 8.0 and 90.0 <= sea["heading_deg"] <= 180.0
    assert info["time_s"] == pytest.approx(30.0)
    _, _, _, _, step = env.step(np.zeros(3))
    assert step["time_s"] == pytest.approx(30.001)
    assert step["mode"] == "amc"


def test_the_reward_is_one_less_the_squared_hover_error_in_criteria_and_the_effort_penalty():
    env = short(effort_weight=0.5)
    env.reset(seed=2)
    a = np.array([0.1, -0.2, 0.0])
    _, r, _, _, info = env.step(a)
    expected = 1.0 - (info["hover_error_m"] / HOVER_CRITERION_M) ** 2 - 0.5 * float(np.sum(a * a))
    assert r == pytest.approx(expected, rel=1e-12)
    # The hover error is the control system's own, against the plant's true tip.
    out = env.sim.outputs()
    assert info["hover_error_m"] == out["hover_error_m"]


def test_an_episode_truncates_at_its_length_and_terminates_in_the_safe_state():
    env = short(episode_s=0.05)
    env.reset(seed=3)
    steps = 0
    while True:
        _, _, term, trunc, _ = env.step(np.zeros(3))
        steps += 1
        if term or trunc:
            break
    assert trunc and not term and steps == 50
    # Full luff down against the control system: the axis does not follow, the safe state.
    env = HoverEnv(episode_s=10.0, mode="residual")
    env.reset(seed=3)
    for _ in range(10000):
        _, _, term, trunc, info = env.step(np.array([0.0, -1.0, 1.0]))
        if term or trunc:
            break
    assert term, info
    assert info["mode"] != "amc" or any(
        a["source"] in gangway.envs.TERMINAL_SOURCES for a in info["alarms"]
    )


def test_the_environment_is_registered():
    env = gym.make("gangway/Hover-v0", episode_s=0.01)
    obs, _ = env.reset(seed=0)
    assert obs.dtype == np.float32 and obs.shape == (23,)
