"""Gymnasium environments over the twin (needs ``gymnasium``).

:class:`HoverEnv` (``gangway/Hover-v0``): the operability study's AMC case. The gangway in
the walk-to-work layout holds its tip beside the turbine in an irregular sea (JONSWAP through
the built-in vessel's RAOs), and the agent either adds a residual to the twin's own control
system's valve efforts (``mode="residual"``, the default) or sets the efforts itself
(``mode="efforts"``).

- **Episode.** ``reset(seed=…)`` draws the sea's seed, and Hs, Tp and heading uniformly from
  their ranges, from ``self.np_random``. In residual mode the control system first runs the
  template's own warm-up (AMC at 5 s, the 0.7 m approach, settled at 30 s) with no residual;
  the episode then lasts ``episode_s``. In efforts mode the episode starts at the working
  pose at t = 0 and the setpoint is where the tip is then.
- **Observation.** The sensor frame's 23 channels (:func:`gangway.sensor_channels`), each
  divided by its scale (:data:`OBSERVATION_SCALES`), as float32.
- **Action.** Three values in [-1, 1]: slew, luff, telescope (the residual, or the efforts),
  held for ``step_cycles`` controller cycles of 1 ms.
- **Reward.** ``1 - (e / 0.1 m)**2 - effort_weight * sum(a**2)``, where ``e`` is the
  hover error after the step (the control system's own in residual mode; in efforts mode
  the distance of the tip from where it was at reset), in units of the 100 mm criterion: a
  step held within the criterion earns up to one, so that ending an episode early (a safe
  state, a stop) forfeits what the rest of it would have earned.
- **Termination.** In residual mode, the control system leaving AMC (its safe state, or a
  setpoint out of reach): the hover it is measured by has ended. In either mode, a plant
  alarm of an end stop loaded or a relief valve passing flow. **Truncation** after
  ``episode_s``.
- **Info.** ``hover_error_m``, ``time_s``, ``mode`` and the ``alarms`` raised in the step.

The same seed gives the same episode, bit for bit.
"""

from __future__ import annotations

from typing import Any, Optional

import gymnasium as gym
import numpy as np

from . import Scenario, Simulation, sensor_channels

#: Each channel's scale, by the end of its name: the observation is value / scale.
OBSERVATION_SCALES = {
    "_angle_rad": 1.0,
    "_extension_m": 10.0,
    "_pressure_bar": 250.0,
    "_force_n": 1.0e4,
    "_rate_m_s": 1.0,
    "_rate_rad_s": 0.1,
    "_rad": 0.1,
    "_m": 3.0,
}

#: The hover criterion the reward is measured in, in m.
HOVER_CRITERION_M = 0.1

#: Plant alarms that end an episode.
TERMINAL_SOURCES = ("plant.end_stop", "plant.relief")


def _scales() -> np.ndarray:
    scales = []
    for name in sensor_channels():
        scale = next(s for end, s in OBSERVATION_SCALES.items() if name.endswith(end))
        scales.append(scale)
    return np.asarray(scales, dtype=np.float64)


class HoverEnv(gym.Env):
    """AMC beside the turbine in an irregular sea; see the module's documentation."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        mode: str = "residual",
        step_cycles: int = 1,
        episode_s: float = 60.0,
        hs_m: tuple[float, float] = (1.5, 2.5),
        tp_s: tuple[float, float] = (7.0, 10.0),
        heading_deg: tuple[float, float] = (120.0, 180.0),
        backend: str = "multibody",
        effort_weight: float = 0.01,
        warm_up_s: float = 30.0,
    ) -> None:
        if mode not in ("residual", "efforts"):
            raise ValueError(f"mode = {mode!r}: use 'residual' or 'efforts'")
        if not (isinstance(step_cycles, int) and step_cycles >= 1):
            raise ValueError(f"step_cycles = {step_cycles!r}: must be a whole number, at least 1")
        if not episode_s > 0.0:
            raise ValueError(f"episode_s = {episode_s!r}: must be positive")
        for name, (lo, hi) in (("hs_m", hs_m), ("tp_s", tp_s), ("heading_deg", heading_deg)):
            if not lo <= hi:
                raise ValueError(f"{name} = {(lo, hi)!r}: must be (low, high) with low <= high")
        self.mode = mode
        self.step_cycles = step_cycles
        self.episode_s = float(episode_s)
        self.ranges = {"hs_m": hs_m, "tp_s": tp_s, "heading_deg": heading_deg}
        self.backend = backend
        self.effort_weight = float(effort_weight)
        self.warm_up_s = float(warm_up_s) if mode == "residual" else 0.0
        self._scales = _scales()
        n = len(self._scales)
        # Scaled to order 1; a sensor reading NaN or far out (a fault) is clipped.
        self.observation_space = gym.spaces.Box(-100.0, 100.0, shape=(n,), dtype=np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(3,), dtype=np.float32)
        self.sim: Optional[Simulation] = None
        self.sea: dict = {}
        self._setpoint: Optional[np.ndarray] = None
        self._end_s = 0.0

    def _observation(self) -> np.ndarray:
        x = np.nan_to_num(self.sim.sensor_array() / self._scales, nan=0.0)
        return np.clip(x, -100.0, 100.0).astype(np.float32)

    def _hover_error_m(self, out: dict) -> float:
        e = out["hover_error_m"] if self.mode == "residual" else None
        if e is not None:
            return float(e)
        # Efforts mode, or the control system out of AMC (which ends the episode): from
        # where the tip was at reset.
        return float(np.linalg.norm(np.asarray(out["tip_m"]) - self._setpoint))

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        rng = self.np_random
        draw = {k: float(rng.uniform(lo, hi)) for k, (lo, hi) in self.ranges.items()}
        self.sea = {
            "spectrum": "jonswap",
            "hs_m": draw["hs_m"],
            "tp_s": draw["tp_s"],
            "heading_deg": draw["heading_deg"],
            "seed": int(rng.integers(1, 2**31 - 1)),
        }
        duration = self.warm_up_s + self.episode_s + 1.0
        scenario = Scenario.operability_case(
            "amc", sea=self.sea, duration_s=duration, dynamics=self.backend
        )
        self.sim = Simulation(
            scenario, "residual" if self.mode == "residual" else "external"
        )
        cycles = round(self.warm_up_s / self.sim.cycle_s)
        for _ in range(cycles):
            self.sim.step()
        self._setpoint = np.asarray(self.sim.outputs()["tip_m"])
        self._end_s = self.sim.time + self.episode_s
        info = {"sea": dict(self.sea), "time_s": self.sim.time}
        return self._observation(), info

    def step(self, action):
        if self.sim is None:
            raise RuntimeError("call reset() before step()")
        a = np.clip(np.asarray(action, dtype=np.float64).reshape(3), -1.0, 1.0)
        alarms = self.sim.step(efforts=a.tolist())
        for _ in range(self.step_cycles - 1):
            alarms += self.sim.step()
        out = self.sim.outputs()
        error = self._hover_error_m(out)
        reward = 1.0 - (error / HOVER_CRITERION_M) ** 2 - self.effort_weight * float(np.sum(a * a))
        left_amc = self.mode == "residual" and out["mode"] != "amc"
        terminated = left_amc or any(
            x["source"] in TERMINAL_SOURCES and x["severity"] != "INFO" for x in alarms
        )
        truncated = (not terminated) and self.sim.time >= self._end_s - 1e-9
        info = {
            "hover_error_m": error,
            "time_s": out["time_s"],
            "mode": out["mode"],
            "alarms": alarms,
        }
        return self._observation(), float(reward), bool(terminated), bool(truncated), info


def register() -> None:
    """Registers ``gangway/Hover-v0`` with Gymnasium (done on import of this module)."""
    if "gangway/Hover-v0" not in gym.registry:
        gym.register(id="gangway/Hover-v0", entry_point="gangway.envs:HoverEnv")


register()
