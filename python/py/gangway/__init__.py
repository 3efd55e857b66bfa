"""The gangway twin from Python: scenarios, runs as NumPy arrays, stepping, reports.

A digital twin of a motion-compensated offshore gangway (king slew, luffing cylinder,
winch-driven telescope) on a service operation vessel beside a wind turbine. The physics is
the Rust library's (rapier multibody or the spec's equivalent-inertia model, the three
hydraulic circuits); every call that simulates releases the GIL.

    >>> import gangway
    >>> r = gangway.run("luff-step", duration_s=5.0)
    >>> r["summary"]["luffing"]["port_a"]["peak_bar"]          # doctest: +SKIP
    >>> sim = gangway.Simulation("luff-step", controller="external")
    >>> sim.step(efforts=[0.0, 0.5, 0.0])                       # doctest: +SKIP

Bad input raises :class:`gangway.Error` (a ``ValueError``) with the one line the command
line prints. Units are SI unless a name says otherwise (``*_bar``, ``*_deg``).
"""

from __future__ import annotations

import json
from typing import Any, Mapping, Optional, Sequence

import numpy as np

from . import _native
from ._native import Error, sensor_channels

__all__ = [
    "Error",
    "RunResult",
    "Scenario",
    "Simulation",
    "inertia",
    "operability",
    "OperabilityResult",
    "run",
    "scenarios",
    "sensor_channels",
    "sizing",
    "static",
]


def scenarios() -> list[str]:
    """The embedded scenarios' names, as ``gangway run --help`` lists them."""
    return list(_native.scenarios())


def _overrides(overrides: Optional[Mapping[str, Any]], kwargs: Mapping[str, Any]) -> dict:
    """Overrides from a dict (keys as ``--set`` takes them) and keyword arguments (``__``
    for a dot: ``vessel__heel_deg=2``)."""
    merged = dict(overrides or {})
    for key, value in kwargs.items():
        merged[key.replace("__", ".")] = value
    return merged


class Scenario:
    """A scenario, checked with its overrides exactly as the TOML is.

    ``Scenario(name_or_path, overrides=None, *, layout=None, model_dir=None, **kwargs)``:
    a shipped scenario by name (see :func:`scenarios`) or a scenario file by path.
    ``overrides`` maps keys as ``gangway run --set`` takes them (``"vessel.heel_deg"``,
    ``"model.turbine.radius_m"``, ``"control.link.jitter_s"``, ``"duration_s"``) to values
    in the files' units; keyword arguments do the same with ``__`` for each dot
    (``vessel__heel_deg=2.0``). ``sea`` takes a sea state's name (``"severe"``) or an
    irregular sea as a dict (``{"spectrum": "jonswap", "hs_m": 2.5, "tp_s": 8.0,
    "heading_deg": 150}``). ``layout``: ``"spec"`` (default), ``"walk-to-work"`` or a file.
    A bad value raises :class:`Error` naming the key, the value and why.
    """

    def __init__(
        self,
        name_or_path: str,
        overrides: Optional[Mapping[str, Any]] = None,
        *,
        layout: Optional[str] = None,
        model_dir: Optional[str] = None,
        **kwargs: Any,
    ) -> None:
        self._native = _native.Scenario(
            str(name_or_path), _overrides(overrides, kwargs), layout, model_dir
        )

    @classmethod
    def operability_case(
        cls,
        mode: str = "amc",
        overrides: Optional[Mapping[str, Any]] = None,
        *,
        layout: str = "walk-to-work",
        model_dir: Optional[str] = None,
        **kwargs: Any,
    ) -> "Scenario":
        """The operability study's case template (``"amc"``: AMC holding the tip beside the
        turbine; ``"bumper"``: the bumper pressed on it) in ``layout``, with overrides (its
        sea as ``sea={...}``, its ``duration_s``)."""
        s = cls.__new__(cls)
        s._native = _native.Scenario.operability_case(
            mode, _overrides(overrides, kwargs), layout, model_dir
        )
        return s

    @property
    def name(self) -> str:
        """Its name."""
        return self._native.name

    @property
    def description(self) -> str:
        """What it shows."""
        return self._native.description

    @property
    def duration_s(self) -> float:
        """Its duration, as overridden, in s."""
        return self._native.duration_s

    @property
    def backend(self) -> str:
        """``"multibody"`` or ``"equivalent"``."""
        return self._native.backend

    @property
    def control(self) -> str:
        """Its controller: ``"valves"`` (the valve timeline) or ``"plc"``."""
        return self._native.control

    def __repr__(self) -> str:
        return repr(self._native)


def _scenario(scenario: "Scenario | str", overrides: Mapping[str, Any]) -> Scenario:
    if isinstance(scenario, Scenario):
        if overrides:
            raise Error("overrides: give them to Scenario(...), not with a Scenario")
        return scenario
    return Scenario(scenario, **overrides)


class RunResult(dict):
    """What :func:`run` returns: a dict with ``"summary"`` (the CLI's ``--summary`` JSON as a
    dict), ``"signals"`` (name → NumPy array, one value per plant step: the recording's
    plot signals as ``group/series_unit``) and ``"sim_time"`` (s)."""

    @property
    def summary(self) -> dict:
        return self["summary"]

    @property
    def signals(self) -> dict:
        return self["signals"]

    @property
    def sim_time(self) -> np.ndarray:
        return self["sim_time"]

    def to_pandas(self):
        """The signals as a ``pandas.DataFrame`` indexed by ``sim_time_s`` (needs pandas)."""
        import pandas as pd

        frame = pd.DataFrame(self["signals"])
        frame.index = pd.Index(self["sim_time"], name="sim_time_s")
        return frame


def run(scenario: "Scenario | str", *, signals: bool = True, **overrides: Any) -> RunResult:
    """Runs a scenario to its end under its own controller, as ``gangway run`` does
    (without a recording). ``scenario``: a :class:`Scenario` or a name or path, with
    ``overrides`` as keyword arguments (as :class:`Scenario` takes them). The GIL is
    released while it runs."""
    s = _scenario(scenario, overrides)
    summary, names, values = _native.run(s._native, signals)
    result = RunResult(summary=json.loads(summary), signals={}, sim_time=np.empty(0))
    if names:
        table = np.asarray(values, dtype=np.float64).reshape(-1, len(names))
        result["sim_time"] = table[:, 0].copy()
        result["signals"] = {n: table[:, k].copy() for k, n in enumerate(names) if k > 0}
    return result


class Simulation:
    """A run stepped from Python.

    ``Simulation(scenario, controller=None, *, cycle_s=None)``: ``controller`` is None for
    the scenario's own (its valve timeline or the PLC), ``"plc"`` for the twin's control
    system, ``"external"`` for your efforts (``step(efforts=[slew, luff, telescope])``,
    held until set again, at ``cycle_s``, default the PLC's 1 ms) or ``"residual"`` for the
    PLC with your residual added to its efforts. :meth:`step` runs one controller cycle.
    """

    def __init__(
        self,
        scenario: "Scenario | str",
        controller: Optional[str] = None,
        *,
        cycle_s: Optional[float] = None,
        **overrides: Any,
    ) -> None:
        s = _scenario(scenario, overrides)
        self.scenario = s
        self._native = _native.Simulation(s._native, controller, cycle_s)

    def step(
        self,
        efforts: Optional[Sequence[float]] = None,
        joystick: Optional[Sequence[float]] = None,
        buttons: Optional[Sequence[str]] = None,
        dt: Optional[float] = None,
    ) -> list[dict]:
        """One controller cycle, or ``dt`` s (a whole number of the plant's 1 ms ticks).
        ``efforts``: the valves (external) or the residual (residual), each in [-1, 1];
        ``joystick`` (radius, slew, height, unused) and ``buttons`` (``amc``, ``bumper``,
        ``disconnect``, ``reset``, ``park``) take over the operator's panel from the
        scenario's timeline. Returns the alarms raised in it."""
        return self._native.step(
            None if efforts is None else [float(e) for e in efforts],
            None if joystick is None else [float(j) for j in joystick],
            None if buttons is None else list(buttons),
            dt,
        )

    def sensors(self) -> dict[str, float]:
        """The sensor frame now: channel name → value in the unit of its name."""
        return self._native.sensors()

    def sensor_array(self) -> np.ndarray:
        """The sensor frame as a float64 array in the order of :func:`sensor_channels`."""
        return self._native.sensor_array()

    def outputs(self) -> dict:
        """The plant's state now: joints, tip, contact, pressures (bar), the commands it
        steps under and, under the control system, its mode and the hover error (m)."""
        return self._native.outputs()

    @property
    def time(self) -> float:
        """The simulated time, in s."""
        return self._native.time

    @property
    def duration_s(self) -> float:
        """The scenario's duration, in s."""
        return self._native.duration_s

    @property
    def cycle_s(self) -> float:
        """The controller's cycle, in s."""
        return self._native.cycle_s

    @property
    def alarms(self) -> list[dict]:
        """Every alarm so far: ``time_s``, ``severity``, ``source``, ``message``."""
        return self._native.alarms

    @property
    def modes(self) -> list[tuple]:
        """The control system's mode changes so far: (time_s, mode, reason or None)."""
        return self._native.modes

    def __repr__(self) -> str:
        return repr(self._native)


def inertia(
    slew_deg: float = 0.0,
    luff_deg: float = 0.0,
    telescope_m: float = 0.0,
    *,
    heel_deg: float = 0.0,
    trim_deg: float = 0.0,
    model_dir: Optional[str] = None,
) -> dict:
    """``gangway inertia --json``: the joint-space mass matrix and gravity load at a pose,
    beside the spec's hand model."""
    return json.loads(
        _native.inertia(slew_deg, luff_deg, telescope_m, heel_deg, trim_deg, model_dir)
    )


def static(
    slew_deg: float = 0.0,
    luff_deg: float = 0.0,
    telescope_m: float = 0.0,
    *,
    heel_deg: float = 0.0,
    trim_deg: float = 0.0,
    backend: str = "multibody",
    turbine: bool = False,
    model_dir: Optional[str] = None,
) -> dict:
    """``gangway static --json``: the gangway settled at a pose with the valves centred,
    its pressures and whether it held."""
    return json.loads(
        _native.static_pose(
            slew_deg, luff_deg, telescope_m, heel_deg, trim_deg, backend, turbine, model_dir
        )
    )


def sizing(*, model_dir: Optional[str] = None) -> dict:
    """``gangway sizing --json``: the spec's section 3.3 sizing from the model."""
    return json.loads(_native.sizing(model_dir))


class OperabilityResult(dict):
    """What :func:`operability` returns: the CLI's ``cases.json`` as a dict (``"study"``, the
    grid and settings; ``"lines"``, each (mode, Tp, heading, seed) line's limiting Hs and its
    cases in the order they ran)."""

    def limits(self, mode: str = "amc") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The limiting Hs of ``mode`` as an array over (Tp, heading), the lowest over the
        seeds (NaN where even the grid's lowest Hs fails), with the Tp and heading axes."""
        tp = np.asarray(self["study"]["tp_s"], dtype=float)
        heading = np.asarray(self["study"]["heading_deg"], dtype=float)
        table = np.full((len(tp), len(heading)), np.inf)
        for line in self["lines"]:
            if line["mode"] != mode:
                continue
            i = int(np.flatnonzero(tp == line["tp_s"])[0])
            j = int(np.flatnonzero(heading == line["heading_deg"])[0])
            limit = line["limit_hs_m"]
            table[i, j] = min(table[i, j], np.nan if limit is None else limit)
        table[np.isinf(table)] = np.nan
        return table, tp, heading

    def to_pandas(self):
        """One row per line: mode, tp_s, heading_deg, seed, limit_hs_m, first_fail_hs_m and
        the number of cases run (needs pandas)."""
        import pandas as pd

        rows = [
            {
                "mode": l["mode"],
                "tp_s": l["tp_s"],
                "heading_deg": l["heading_deg"],
                "seed": l["seed"],
                "limit_hs_m": l["limit_hs_m"],
                "first_fail_hs_m": l["first_fail_hs_m"],
                "cases": len(l["cases"]),
            }
            for l in self["lines"]
        ]
        return pd.DataFrame(rows)


def operability(
    hs_m: Sequence[float],
    tp_s: Sequence[float],
    heading_deg: Sequence[float],
    *,
    duration_s: float = 1200.0,
    seeds: Sequence[int] = (1,),
    modes: Sequence[str] = ("amc",),
    dynamics: str = "multibody",
    layout: str = "walk-to-work",
    spreading_s: Optional[float] = None,
    jobs: Optional[int] = None,
    model_dir: Optional[str] = None,
) -> OperabilityResult:
    """``gangway operability`` on this machine's cores (``jobs`` threads, default all): the
    limiting Hs of each (mode, Tp, heading, seed) line over the ``hs_m`` grid (its highest Hs first, then bisection),
    each case ``duration_s`` measured after its template's warm-up, judged by the shipped
    criteria. The GIL is released while it runs."""
    text = _native.operability(
        [float(h) for h in hs_m],
        [float(t) for t in tp_s],
        [float(h) for h in heading_deg],
        float(duration_s),
        [int(s) for s in seeds],
        list(modes),
        dynamics,
        layout,
        spreading_s,
        jobs,
        model_dir,
    )
    return OperabilityResult(json.loads(text))
