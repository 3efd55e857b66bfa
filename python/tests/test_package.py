"""The package against the command line and the library: run, stepping, errors, the GIL."""

import json
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import gangway

GANGWAY = os.environ.get("GANGWAY_BIN", "gangway")


def cli(*args, cwd=None):
    return subprocess.run([GANGWAY, *args], capture_output=True, text=True, cwd=cwd)


def test_scenarios_lists_the_shipped_ones_as_the_cli_does():
    names = gangway.scenarios()
    out = cli("run", "--help")
    assert out.returncode == 0, out.stderr
    for name in ["luff-step", "operation-normal", "fault-hose-burst"]:
        assert name in names
    assert all(n in out.stdout for n in names)


# Whatever depends on the wall clock, and nothing else, may differ.
WALL = {"wall_time_s", "real_time_factor", "controller_wall_time_s"}


@pytest.mark.parametrize("name", ["luff-step", "fault-supply-loss"])
def test_run_gives_the_clis_summary(tmp_path, name):
    out = cli("run", "--scenario", name, "--no-record", "--summary", str(tmp_path / "s.json"))
    assert out.returncode == 0, out.stderr
    theirs = json.loads((tmp_path / "s.json").read_text())
    ours = gangway.run(name, signals=False)["summary"]
    for k in WALL:
        theirs.pop(k, None)
        ours.pop(k, None)
    assert ours == theirs


def test_run_returns_every_plant_step_as_arrays_and_a_dataframe():
    r = gangway.run("luff-step", duration_s=2.0)
    t = r["sim_time"]
    assert t.shape == (1001,) and t[0] == 0.0 and t[-1] == pytest.approx(2.0)
    assert np.all(np.diff(t) > 0)
    luff = r["signals"]["pressures/luffing/actuator_a_bar"]
    assert luff.shape == t.shape
    # The summary's peak is the signal's.
    assert r.summary["luffing"]["port_a"]["peak_bar"] == pytest.approx(luff.max(), rel=1e-12)
    frame = r.to_pandas()
    assert frame.index.name == "sim_time_s" and len(frame) == len(t)
    assert frame["pressures/luffing/actuator_a_bar"].iloc[-1] == luff[-1]


def test_stepping_under_the_runs_own_commands_reproduces_the_run_bit_for_bit():
    r = gangway.run("luff-step", duration_s=3.0)
    sim = gangway.Simulation("luff-step", "external", cycle_s=0.002, duration_s=3.0)
    commands = [r.signals[f"valves/{c}/valve_command"] for c in ("slew", "luffing", "telescope")]
    # Row k + 1 holds the command the plant stepped under in step k.
    for k in range(len(r.sim_time) - 1):
        sim.step(efforts=[c[k + 1] for c in commands])
    out = sim.outputs()
    assert sim.time == pytest.approx(3.0)
    assert out["luff_a_pressure_bar"] == r.signals["pressures/luffing/actuator_a_bar"][-1]
    assert np.degrees(out["luff_angle_rad"]) == pytest.approx(
        r.signals["joints/angles/luff_angle_deg"][-1], rel=0, abs=1e-12
    )


def test_a_bad_input_raises_the_clis_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(
        'duration_s = 5.0\ndynamics = "equivalent"\ncontrol = "valves"\n'
        '[vessel]\nsea_state = "calm"\nheel_deg = 90.0\n'
    )
    out = cli("run", "--scenario", str(bad), "--no-record", cwd=tmp_path)
    assert out.returncode == 2
    line = out.stderr.strip().splitlines()[-1].removeprefix("error: ")
    with pytest.raises(gangway.Error) as e:
        gangway.Scenario(str(bad))
    assert str(e.value) == line
    assert isinstance(e.value, ValueError)
    with pytest.raises(gangway.Error, match=r"^vessel.heel_deg = 90: must be within \[-45, 45\] deg$"):
        gangway.Scenario("luff-step", vessel__heel_deg=90.0)
    with pytest.raises(gangway.Error, match="unknown field"):
        gangway.Scenario("luff-step", overrides={"vessel.heel": 1.0})
    with pytest.raises(gangway.Error, match="efforts"):
        gangway.Simulation("luff-step", "external").step(efforts=[0.0, float("nan"), 0.0])
    with pytest.raises(gangway.Error, match="controller"):
        gangway.Simulation("luff-step", "mine")


def test_the_sensor_frame_is_in_the_documented_order_and_units():
    sim = gangway.Simulation("luff-step")
    sim.step()
    d = sim.sensors()
    names = gangway.sensor_channels()
    assert list(d) == names and len(names) == 23
    a = sim.sensor_array()
    assert a.dtype == np.float64 and list(a) == [d[n] for n in names]
    out = sim.outputs()
    # The transmitters' bar, the plant's bar: the same pressure within the encoder's rounding.
    assert d["luff_a_pressure_bar"] == pytest.approx(out["luff_a_pressure_bar"], abs=0.1)
    assert 50.0 < d["luff_a_pressure_bar"] < 100.0


def test_the_residual_controller_with_no_residual_is_the_plc_bit_for_bit():
    case = gangway.Scenario.operability_case(
        "amc", sea={"spectrum": "jonswap", "hs_m": 2.0, "tp_s": 8.0, "heading_deg": 150.0}, duration_s=8.0
    )
    own, residual = gangway.Simulation(case), gangway.Simulation(case, "residual")
    for _ in range(6000):
        own.step()
        residual.step(efforts=[0.0, 0.0, 0.0])
    assert own.outputs() == residual.outputs()
    assert [m[1] for m in own.modes] == ["amc"]
    # A residual moves the valves by itself.
    residual.step(efforts=[0.0, 0.2, 0.0])
    residual.step()
    assert residual.outputs()["efforts"][1] != own.outputs()["efforts"][1]


def test_simulating_calls_release_the_gil():
    spans = {}

    def work(k):
        start = time.perf_counter()
        gangway.run("severe-waves", duration_s=20.0, signals=False)
        spans[k] = (start, time.perf_counter())

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    # While they run, this thread runs Python too.
    counted = 0
    while any(t.is_alive() for t in threads):
        counted += 1
    for t in threads:
        t.join()
    (a0, a1), (b0, b1) = spans[0], spans[1]
    # Held, the second call could start only after the first had ended.
    assert a0 < b1 and b0 < a1, spans
    assert counted > 1000


def test_reports_are_the_clis_json():
    s = gangway.sizing()
    out = cli("sizing", "--json")
    assert out.returncode == 0, out.stderr
    assert s == json.loads(out.stdout)
    i = gangway.inertia(luff_deg=5.0, telescope_m=2.0)
    theirs = json.loads(cli("inertia", "--luff-deg", "5", "--tele-m", "2", "--json").stdout)
    assert i == theirs
    with pytest.raises(gangway.Error, match="telescope_m = 20"):
        gangway.inertia(telescope_m=20.0)


@pytest.mark.parametrize(
    "example", ["heel_sweep.py", "sea_state_sweep.py", "hand_controller.py", "random_policy.py"]
)
def test_the_examples_run_quick(example):
    path = os.path.join(os.environ.get("GANGWAY_EXAMPLES", "examples/python"), example)
    out = subprocess.run(
        [sys.executable, path, "--quick"], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip(), "printed nothing"


def test_operability_is_the_clis_study(tmp_path):
    args = dict(hs_m=[1.0, 2.0, 3.0], tp_s=[8.0], heading_deg=[90.0, 180.0], duration_s=5.0,
                dynamics="equivalent")
    ours = gangway.operability(**args, jobs=2)
    out = cli("operability", "--hs-m", "1:3:1", "--tp-s", "8", "--heading-deg", "90:180:90",
              "--duration-s", "5", "--dynamics", "equivalent", "--out", str(tmp_path / "o"))
    assert out.returncode == 0, out.stderr
    theirs = json.loads((tmp_path / "o" / "cases.json").read_text())
    assert dict(ours) == theirs
    table, tp, heading = ours.limits("amc")
    assert table.shape == (1, 2) and list(heading) == [90.0, 180.0]
    for line in ours["lines"]:
        j = list(heading).index(line["heading_deg"])
        expect = np.nan if line["limit_hs_m"] is None else line["limit_hs_m"]
        assert np.isnan(table[0, j]) if np.isnan(expect) else table[0, j] == expect
    frame = ours.to_pandas()
    assert len(frame) == 2 and set(frame.columns) >= {"limit_hs_m", "cases"}
    with pytest.raises(gangway.Error, match="hs-m = \\(empty\\)"):
        gangway.operability(hs_m=[], tp_s=[8.0], heading_deg=[180.0])
