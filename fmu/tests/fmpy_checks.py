"""The FMUs checked by third parties: FMPy (validation, simulation, reset, rollback, bad
input, equality with `gangway run`) and libcosim through libcosimpy (the OSP system
structure). Run by fmu/tests/fmu.rs with the test peers' Python; each check prints one JSON
line of what it measured and exits non-zero with the reason when a check fails.

    fmpy_checks.py validate DIR
    fmpy_checks.py simulate DIR
    fmpy_checks.py interface FMU            reset, rollback, a bad parameter, a NaN input, a bad step
    fmpy_checks.py equal-cli FMU SUMMARY SCENARIO_TOML
    fmpy_checks.py osp STRUCTURE_DIR DURATION_S       the structure in libcosim
    fmpy_checks.py master STRUCTURE_DIR DURATION_S    the structure in a master written here
"""

import json
import math
import os
import sys
import tomllib
from ctypes import byref

import fmpy
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, calloc, free
from fmpy.logging import addLoggerProxy
from fmpy.validation import validate_fmu

FMUS = ["gangway-plant.fmu", "gangway-controller.fmu", "gangway.fmu"]
BUTTONS = {"amc": 1, "bumper": 2, "disconnect": 4, "reset": 8, "park": 16}


def fail(why):
    print(f"FAILED: {why}")
    sys.exit(1)


class Logged:
    """An FMU instance driven through FMPy's FMU2Slave, its logger's lines kept."""

    def __init__(self, path, name="instance"):
        self.md = read_model_description(path)
        self.dir = extract(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.lines = []

        def logger(env, instance, status, category, message):
            self.lines.append((status, category.decode(), message.decode()))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=self.callbacks)

    def start(self, strings=None, reals=None):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for k, v in (strings or {}).items():
            self.fmu.setString([self.vr[k]], [v])
        for k, v in (reals or {}).items():
            self.fmu.setReal([self.vr[k]], [v])
        self.fmu.exitInitializationMode()

    def reals(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def outputs(self):
        return [v.name for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def validate(directory):
    found = {}
    for name in FMUS:
        problems = validate_fmu(os.path.join(directory, name))
        if problems:
            fail(f"{name}: validate_fmu reported {problems}")
        md = read_model_description(os.path.join(directory, name), validate=True)
        found[name] = len(md.modelVariables)
    print(json.dumps({"validated": found}))


def simulate(directory):
    ran = {}
    for name in FMUS:
        result = fmpy.simulate_fmu(os.path.join(directory, name), stop_time=0.2, output_interval=0.002)
        for column in result.dtype.names:
            values = result[column]
            if values.dtype.kind == "f" and not all(math.isfinite(x) for x in values):
                fail(f"{name}: {column} is not finite")
        ran[name] = len(result)
    print(json.dumps({"simulated_rows": ran}))


def run_steps(f, n, h, t0=0.0):
    """n steps of h from t0; each step's Real outputs."""
    names = f.outputs()
    rows = []
    for k in range(n):
        f.fmu.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
        rows.append(f.reals(names))
    return rows


def interface(path):
    h = 0.002
    # Reset: a run, a reset, the same run again.
    f = Logged(path)
    f.start()
    first = run_steps(f, 100, h)
    f.fmu.reset()
    f.start()
    again = run_steps(f, 100, h)
    if first != again:
        fail("the run after fmi2Reset differs from the first")
    # Rollback: a state at t1, on to t2, back to t1 and on again.
    f.fmu.reset()
    f.start()
    run_steps(f, 50, h)
    state = f.fmu.getFMUstate()
    ahead = run_steps(f, 100, h, 50 * h)
    f.fmu.setFMUstate(state)
    replay = run_steps(f, 100, h, 50 * h)
    f.fmu.freeFMUstate(state)
    if ahead != replay:
        diff = max(abs(a - b) for ra, rb in zip(ahead, replay) for a, b in zip(ra, rb))
        fail(f"the run rolled back differs from the one that never was (max {diff})")
    # A step that is not whole: refused, logged, the state unchanged.
    before = f.reals(f.outputs())
    try:
        f.fmu.doStep(currentCommunicationPoint=150 * h, communicationStepSize=0.0015)
        fail("a 1.5 ms step was accepted")
    except fmpy.fmi1.FMICallException as e:
        if e.status != 3:
            fail(f"a 1.5 ms step gave status {e.status}, not fmi2Error")
    if f.reals(f.outputs()) != before:
        fail("a refused step changed the outputs")
    step_line = f.lines[-1][2]
    # A NaN input: refused, logged, never NaN out.
    inputs = [v for v in f.md.modelVariables if v.causality == "input" and v.type == "Real"]
    nan_line = None
    if inputs:
        try:
            f.fmu.setReal([inputs[0].valueReference], [float("nan")])
            fail(f"{inputs[0].name} = NaN was accepted")
        except fmpy.fmi1.FMICallException as e:
            if e.status != 3:
                fail(f"a NaN input gave status {e.status}")
        nan_line = f.lines[-1][2]
        if inputs[0].name not in nan_line:
            fail(f"the NaN input's message does not name {inputs[0].name}: {nan_line}")
        f.fmu.doStep(currentCommunicationPoint=150 * h, communicationStepSize=h)
        if not all(math.isfinite(x) for x in f.reals(f.outputs())):
            fail("an output is not finite after a refused NaN input")
    f.close()
    # A bad parameter: fmi2Error at the end of initialization, one logged line naming it.
    g = Logged(path, "bad")
    try:
        g.start(strings={"scenario": "no-such-scenario"})
        fail("a scenario that does not exist was accepted")
    except fmpy.fmi1.FMICallException as e:
        if e.status != 3:
            fail(f"a bad parameter gave status {e.status}")
    errors = [m for (s, c, m) in g.lines if s == 3]
    if len(errors) != 1 or "scenario = no-such-scenario" not in errors[0] or "--scenario" in errors[0] or "\n" in errors[0]:
        fail(f"a bad parameter's message: {errors}")
    g.fmu.freeInstance()
    print(json.dumps({"reset": "equal", "rollback": "equal", "bad_step": step_line, "nan_input": nan_line, "bad_parameter": errors[0]}))


def operator_at(timeline, t):
    joystick, buttons = [0.0] * 4, 0
    for e in timeline:
        if e["time_s"] > t:
            break
        if "joystick" in e:
            joystick = e["joystick"]
        if "buttons" in e:
            buttons = sum(BUTTONS[b] for b in e["buttons"])
    return joystick, buttons


def equal_cli(path, summary_path, scenario_path):
    """The whole twin driven by FMPy with the scenario's operator, its statistics gathered
    as `gangway run`'s summary gathers them (at every plant step), against that summary."""
    with open(scenario_path, "rb") as fh:
        scenario = tomllib.load(fh)
    with open(summary_path) as fh:
        cli = json.load(fh)
    timeline = scenario.get("operator", [])
    h = 0.002
    steps = round(scenario["duration_s"] / h)
    f = Logged(path)
    f.start(strings={"scenario": os.path.splitext(os.path.basename(scenario_path))[0]})
    ports = [f"{a}_{s}_pressure_pa" for a in ("slew", "luff", "telescope") for s in ("a", "b")]
    names = ports + ["contact_force_x_n", "contact_force_y_n", "contact_force_z_n", "tip_error_m", "bumper_force_n"]
    vrs = [f.vr[n] for n in names]
    joy_vrs = [f.vr[f"joystick_{k}"] for k in range(1, 5)]
    mode_vr, hold_vr = f.vr["mode"], f.vr["holding_setpoint"]
    sums, peaks = [0.0] * 6, [-math.inf] * 6
    peak_contact = 0.0
    amc = {"samples": 0, "max": -math.inf}
    for k in range(steps):
        t = k * h
        joystick, buttons = operator_at(timeline, t)
        f.fmu.setReal(joy_vrs, joystick)
        f.fmu.setInteger([f.vr["buttons"]], [buttons])
        f.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        v = f.fmu.getReal(vrs)
        for i in range(6):
            sums[i] += v[i]
            peaks[i] = max(peaks[i], v[i])
        peak_contact = max(peak_contact, math.sqrt(v[6] * v[6] + v[7] * v[7] + v[8] * v[8]))
        mode = f.fmu.getInteger([mode_vr])[0]
        holding = f.fmu.getBoolean([hold_vr])[0]
        if mode == 1 and holding:
            amc["samples"] += 1
            amc["max"] = max(amc["max"], v[9] * 1e3)
    f.close()
    worst = 0.0
    compared = {}

    def same(name, ours, theirs):
        nonlocal worst
        d = abs(ours - theirs) / max(abs(theirs), 1e-300)
        worst = max(worst, d if theirs != 0 else abs(ours))
        compared[name] = [ours, theirs]

    for i, port in enumerate(ports):
        axis, side = port.split("_")[0], port.split("_")[1]
        circuit = cli[{"luff": "luffing"}.get(axis, axis)][f"port_{side}"]
        same(port + " peak_bar", peaks[i] / 1e5, circuit["peak_bar"])
        same(port + " mean_bar", sums[i] / steps / 1e5, circuit["mean_bar"])
    same("peak_contact_force_n", peak_contact, cli["peak_contact_force_n"])
    same("amc samples", amc["samples"], cli["control"]["amc"]["tip_error_mm"]["samples"])
    same("amc tip_error_mm max", amc["max"], cli["control"]["amc"]["tip_error_mm"]["max"])
    if worst > 1e-12:
        fail(f"the FMU differs from gangway run by {worst:.3e} (relative): {json.dumps(compared)}")
    print(json.dumps({"steps": steps, "worst_relative_difference": worst, "compared": compared}))


class Coupled:
    """What both masters gather at every base step of the coupled plant and controller: the
    hover error (|controller setpoint - plant tip| while in AMC and holding), the pressures'
    peaks and the vessel's largest speed."""

    def __init__(self):
        self.amc = {"samples": 0, "max": -math.inf, "sum_sq": 0.0}
        self.peaks = [-math.inf] * 6
        self.speed = 0.0
        # The plant stepped under the controller's outputs of the step before (none, mode
        # 0, before the first).
        self.sp, self.mode, self.holding = [0.0] * 3, 0, False

    def observe(self, tip, vessel_velocity, ports, sp, mode, holding):
        self.speed = max(self.speed, math.sqrt(sum(x * x for x in vessel_velocity)))
        for i, p in enumerate(ports):
            self.peaks[i] = max(self.peaks[i], p)
        if self.mode == 1 and self.holding:
            e = math.sqrt(sum((a - b) ** 2 for a, b in zip(self.sp, tip))) * 1e3
            self.amc["samples"] += 1
            self.amc["max"] = max(self.amc["max"], e)
            self.amc["sum_sq"] += e * e
        self.sp, self.mode, self.holding = sp, mode, holding

    def summary(self, steps):
        amc = dict(self.amc)
        amc["rms"] = math.sqrt(amc.pop("sum_sq") / max(amc["samples"], 1))
        return {
            "steps": steps,
            "amc_tip_error_mm": amc,
            "peak_pressure_bar": [p / 1e5 for p in self.peaks],
            "max_vessel_speed_m_s": self.speed,
        }


TIP = [f"tip_{c}_m" for c in "xyz"]
SETPOINT = [f"setpoint_{c}_m" for c in "xyz"]
VESSEL_VELOCITY = [f"mru_{d}_rate_m_s" for d in ("surge", "sway", "heave")]
PORTS = [f"{a}_{s}_pressure_pa" for a in ("slew", "luff", "telescope") for s in ("a", "b")]


def structure(structure_dir):
    """The system structure's simulators (name, FMU, step, initial values) and connections,
    read with the standard library's XML parser."""
    import xml.etree.ElementTree as ET

    ns = {"o": "http://opensimulationplatform.com/MSMI/OSPSystemStructure"}
    root = ET.parse(os.path.join(structure_dir, "OspSystemStructure.xml")).getroot()
    base = float(root.find("o:BaseStepSize", ns).text)
    simulators = {}
    for sim in root.find("o:Simulators", ns):
        initial = []
        values = sim.find("o:InitialValues", ns)
        for iv in values if values is not None else []:
            value = iv[0]
            kind = value.tag.split("}")[1]
            initial.append((iv.get("variable"), kind, value.get("value")))
        simulators[sim.get("name")] = (sim.get("source"), float(sim.get("stepSize")), initial)
    connections = []
    for c in root.find("o:Connections", ns):
        (a, b) = c.findall("o:Variable", ns)
        connections.append((a.get("simulator"), a.get("name"), b.get("simulator"), b.get("name")))
    return base, simulators, connections


def osp(structure_dir, duration_s):
    """The plant and the controller coupled by libcosim through the system structure."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    base, simulators, _ = structure(structure_dir)
    vr = {}
    for name, (source, step, _) in simulators.items():
        if step != base:
            fail(f"{name} steps at {step} s, not the base step {base} s: this check samples both every base step")
        md = read_model_description(os.path.join(structure_dir, source))
        vr[name] = {v.name: v.valueReference for v in md.modelVariables}
    execution = CosimExecution.from_osp_config_file(osp_path=structure_dir)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    plant = execution.slave_index_from_instance_name("plant")
    controller = execution.slave_index_from_instance_name("controller")
    steps = round(float(duration_s) / base)
    pv, cv = vr["plant"], vr["controller"]
    coupled = Coupled()
    for k in range(steps):
        if not execution.step(1):
            from libcosimpy._internal import get_last_error_message

            fail(f"libcosim stopped at step {k}: {get_last_error_message()}")
        coupled.observe(
            observer.last_real_values(plant, [pv[n] for n in TIP]),
            observer.last_real_values(plant, [pv[n] for n in VESSEL_VELOCITY]),
            observer.last_real_values(plant, [pv[n] for n in PORTS]),
            observer.last_real_values(controller, [cv[n] for n in SETPOINT]),
            observer.last_integer_values(controller, [cv["mode"]])[0],
            observer.last_boolean_values(controller, [cv["holding_setpoint"]])[0],
        )
    print(json.dumps(coupled.summary(steps)))


def master(structure_dir, duration_s):
    """The same system structure stepped by a master written here over FMPy, as the FMI 2.0
    standard's fixed-step (Jacobi) master steps it: the initial values set, the connections
    passed in initialization mode, then per base step both FMUs step from t and the outputs
    at t + h pass to the connected inputs. libcosim's run must equal this one exactly."""
    base, simulators, connections = structure(structure_dir)
    setters = {"Real": "setReal", "Integer": "setInteger", "Boolean": "setBoolean", "String": "setString"}
    parse = {"Real": float, "Integer": int, "Boolean": lambda v: v == "true", "String": str}
    fmus, types, vrs = {}, {}, {}
    for name, (source, _, initial) in simulators.items():
        f = Logged(os.path.join(structure_dir, source), name)
        types[name] = {v.name: v.type for v in f.md.modelVariables}
        vrs[name] = f.vr
        fmus[name] = f
        f.fmu.setupExperiment(startTime=0.0)
        f.fmu.enterInitializationMode()
        for variable, kind, value in initial:
            getattr(f.fmu, setters[kind])([f.vr[variable]], [parse[kind](value)])

    def transfer():
        # Every output read first, then every input set (a Jacobi exchange).
        values = []
        for a, x, b, y in connections:
            kind = types[a][x]
            get = {"Real": "getReal", "Integer": "getInteger", "Boolean": "getBoolean"}[kind]
            values.append((b, y, kind, getattr(fmus[a].fmu, get)([vrs[a][x]])[0]))
        for b, y, kind, value in values:
            getattr(fmus[b].fmu, setters[kind])([vrs[b][y]], [value])

    transfer()
    for f in fmus.values():
        f.fmu.exitInitializationMode()
    steps = round(float(duration_s) / base)
    p, c = fmus["plant"], fmus["controller"]
    coupled = Coupled()
    for k in range(steps):
        for f in fmus.values():
            f.fmu.doStep(currentCommunicationPoint=k * base, communicationStepSize=base)
        coupled.observe(
            p.reals(TIP),
            p.reals(VESSEL_VELOCITY),
            p.reals(PORTS),
            c.reals(SETPOINT),
            c.fmu.getInteger([c.vr["mode"]])[0],
            c.fmu.getBoolean([c.vr["holding_setpoint"]])[0],
        )
        transfer()
    for f in fmus.values():
        f.close()
    print(json.dumps(coupled.summary(steps)))


if __name__ == "__main__":
    mode, args = sys.argv[1], sys.argv[2:]
    {"validate": validate, "simulate": simulate, "interface": interface, "equal-cli": equal_cli, "osp": osp, "master": master}[mode](*args)
