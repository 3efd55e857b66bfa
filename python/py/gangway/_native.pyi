"""Type stubs of the native module `gangway._native` (the Rust library through PyO3).

The package `gangway` wraps it; use that.
"""

from typing import Any, Optional, Sequence

import numpy as np
import numpy.typing as npt

class Error(ValueError):
    """A bad input, or a run that cannot go on: the one line the command line prints."""

def scenarios() -> list[str]: ...
def sensor_channels() -> list[str]: ...
def run(scenario: Scenario, signals: bool = True) -> tuple[str, list[str], list[float]]: ...
def inertia(
    slew_deg: float = 0.0,
    luff_deg: float = 0.0,
    telescope_m: float = 0.0,
    heel_deg: float = 0.0,
    trim_deg: float = 0.0,
    model_dir: Optional[str] = None,
) -> str: ...
def static_pose(
    slew_deg: float = 0.0,
    luff_deg: float = 0.0,
    telescope_m: float = 0.0,
    heel_deg: float = 0.0,
    trim_deg: float = 0.0,
    backend: str = "multibody",
    turbine: bool = False,
    model_dir: Optional[str] = None,
) -> str: ...
def sizing(model_dir: Optional[str] = None) -> str: ...
def operability(
    hs_m: list[float],
    tp_s: list[float],
    heading_deg: list[float],
    duration_s: float = 1200.0,
    seeds: list[int] = ...,
    modes: list[str] = ...,
    dynamics: str = "multibody",
    layout: str = "walk-to-work",
    spreading_s: Optional[float] = None,
    jobs: Optional[int] = None,
    model_dir: Optional[str] = None,
) -> str: ...

class Scenario:
    def __init__(
        self,
        name_or_path: str,
        overrides: Optional[dict[str, Any]] = None,
        layout: Optional[str] = None,
        model_dir: Optional[str] = None,
    ) -> None: ...
    @staticmethod
    def operability_case(
        mode: str = "amc",
        overrides: Optional[dict[str, Any]] = None,
        layout: str = "walk-to-work",
        model_dir: Optional[str] = None,
    ) -> Scenario: ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def duration_s(self) -> float: ...
    @property
    def backend(self) -> str: ...
    @property
    def control(self) -> str: ...

class Simulation:
    def __init__(
        self, scenario: Scenario, controller: Optional[str] = None, cycle_s: Optional[float] = None
    ) -> None: ...
    def step(
        self,
        efforts: Optional[Sequence[float]] = None,
        joystick: Optional[Sequence[float]] = None,
        buttons: Optional[Sequence[str]] = None,
        dt: Optional[float] = None,
    ) -> list[dict[str, Any]]: ...
    def sensors(self) -> dict[str, float]: ...
    def sensor_array(self) -> npt.NDArray[np.float64]: ...
    def outputs(self) -> dict[str, Any]: ...
    @property
    def time(self) -> float: ...
    @property
    def duration_s(self) -> float: ...
    @property
    def cycle_s(self) -> float: ...
    @property
    def alarms(self) -> list[dict[str, Any]]: ...
    @property
    def modes(self) -> list[tuple[float, str, Optional[str]]]: ...
