"""The plant FMU's speed in its importers, as real-time factors (simulated seconds per wall
second), and the call overhead per communication step. A benchmark, not a test:

    cargo fmu --out target/fmus
    target/tmp/python-peers/bin/python fmu/bench/fmu_speed.py target/fmus [--duration 20]

Prints, for the `luff-step` plant (multibody) and the `normal-waves` plant (a sea to move):
  - FMPy, one doStep of the whole duration: the FMU's own cost, no per-step calls;
  - FMPy, doStep every 2 ms with every Real output read (what a co-simulation does);
  - libcosim (the OSP structure's importer), the plant alone at a 2 ms base step, with a
    last-value observer;
  and the overhead per 2 ms step (the second less the first, over the steps), with what
  FMPy's calls cost by themselves: reading every Real output without a step, and a call
  that does nothing.
"""

import argparse
import json
import os
import shutil
import sys
import tempfile
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def instance(path, scenario):
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setString([vr["scenario"]], [scenario])
    fmu.exitInitializationMode()
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    return fmu, outputs


def fmpy_whole(path, scenario, duration):
    fmu, _ = instance(path, scenario)
    t0 = time.perf_counter()
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=duration)
    wall = time.perf_counter() - t0
    fmu.terminate()
    fmu.freeInstance()
    return wall


def fmpy_steps(path, scenario, duration, h=0.002):
    fmu, outputs = instance(path, scenario)
    n = round(duration / h)
    t0 = time.perf_counter()
    for k in range(n):
        fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        fmu.getReal(outputs)
    wall = time.perf_counter() - t0
    fmu.terminate()
    fmu.freeInstance()
    return wall, n


def fmpy_calls(path, scenario, n=20000):
    """What FMPy's calls cost without a step: reading every Real output, and a call that
    does nothing (fmi2GetTypesPlatform), in µs each."""
    fmu, outputs = instance(path, scenario)
    t0 = time.perf_counter()
    for _ in range(n):
        fmu.getReal(outputs)
    get = (time.perf_counter() - t0) / n * 1e6
    t0 = time.perf_counter()
    for _ in range(n):
        fmu.getTypesPlatform()
    empty = (time.perf_counter() - t0) / n * 1e6
    fmu.terminate()
    fmu.freeInstance()
    return get, empty


def libcosim(path, scenario, duration, h=0.002):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    d = tempfile.mkdtemp()
    shutil.copy(path, os.path.join(d, "gangway-plant.fmu"))
    with open(os.path.join(d, "OspSystemStructure.xml"), "w") as f:
        f.write(f"""<?xml version="1.0" encoding="UTF-8"?>
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime><BaseStepSize>{h}</BaseStepSize><Algorithm>fixedStep</Algorithm>
  <Simulators><Simulator name="plant" source="gangway-plant.fmu" stepSize="{h}">
    <InitialValues><InitialValue variable="scenario"><String value="{scenario}"/></InitialValue></InitialValues>
  </Simulator></Simulators>
</OspSystemStructure>
""")
    execution = CosimExecution.from_osp_config_file(osp_path=d)
    execution.add_observer(CosimObserver.create_last_value())
    t0 = time.perf_counter()
    ok = execution.simulate_until(target_time=round(duration * 1e9))
    wall = time.perf_counter() - t0
    if not ok:
        sys.exit("libcosim failed")
    return wall


def main():
    p = argparse.ArgumentParser()
    p.add_argument("dir")
    p.add_argument("--duration", type=float, default=20.0)
    a = p.parse_args()
    path = os.path.join(a.dir, "gangway-plant.fmu")
    for scenario in ("luff-step", "normal-waves"):
        whole = fmpy_whole(path, scenario, a.duration)
        stepped, n = fmpy_steps(path, scenario, a.duration)
        cosim = libcosim(path, scenario, a.duration)
        get_us, empty_us = fmpy_calls(path, scenario)
        print(json.dumps({
            "scenario": scenario,
            "simulated_s": a.duration,
            "rtf_fmpy_one_step": round(a.duration / whole, 1),
            "rtf_fmpy_2ms_steps": round(a.duration / stepped, 1),
            "rtf_libcosim_2ms": round(a.duration / cosim, 1),
            "fmpy_overhead_per_step_us": round((stepped - whole) / n * 1e6, 1),
            "libcosim_overhead_per_step_us": round((cosim - whole) / n * 1e6, 1),
            "fmpy_get_outputs_us": round(get_us, 2),
            "fmpy_empty_call_us": round(empty_us, 2),
        }))


if __name__ == "__main__":
    main()
