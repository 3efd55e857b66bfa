"""The plant FMU with a controller of your own, through FMPy: the luffing valve holds the
tip's height while the vessel heaves 1 m in the normal sea (eq. 4.2). The loop asks the
luff for the tip speed that cancels the vessel's heave rate (the motion reference unit's)
plus a proportional correction of the height error; the valve's speed per unit effort, up
and down (they differ: the cylinder's areas), is identified first by two small steps in
calm water. Prints the tip's height error with the valves centred and with the loop, and
plots it with matplotlib if that is installed.

    cargo fmu --out fmus
    python examples/fmu_plant.py fmus/gangway-plant.fmu [--duration 60] [--plot tip.png]

Needs `pip install fmpy` (and matplotlib for the plot).
"""

import argparse
import math

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

STEP_S = 0.01


class Plant:
    """One instance of the plant FMU, initialized with the given string parameters."""

    def __init__(self, path, unzipped, **strings):
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzipped,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="plant",
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for name, value in strings.items():
            self.fmu.setString([self.vr[name]], [value])
        self.fmu.exitInitializationMode()
        self.k = 0

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def step(self, luff_effort):
        self.fmu.setReal([self.vr["luff_effort"]], [max(-1.0, min(1.0, luff_effort))])
        self.fmu.doStep(currentCommunicationPoint=self.k * STEP_S, communicationStepSize=STEP_S)
        self.k += 1

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def tip_speed_per_effort(path, unzipped, effort):
    """The tip's vertical speed (m/s) per unit luff effort: the mean over the second half
    of a 1.5 s step of `effort` in calm water."""
    p = Plant(path, unzipped, scenario="luff-step", sea="calm")
    heights = []
    for _ in range(150):
        p.step(effort)
        heights.append(p.get("tip_z_m")[0])
    p.close()
    return (heights[-1] - heights[99]) / (50 * STEP_S) / effort


def run(path, unzipped, duration_s, gain_per_s, up, down):
    """The tip's height error (m) at each step. `gain_per_s` 0: the valves stay centred."""
    p = Plant(path, unzipped, scenario="normal-waves")
    z0 = p.get("tip_z_m")[0]
    times, errors = [], []
    for k in range(round(duration_s / STEP_S)):
        z, heave_rate = p.get("tip_z_m", "mru_heave_rate_m_s")
        wanted = -(heave_rate + gain_per_s * (z - z0)) if gain_per_s > 0 else 0.0
        p.step(wanted / (up if wanted > 0 else down))
        times.append((k + 1) * STEP_S)
        errors.append(p.get("tip_z_m")[0] - z0)
    p.close()
    return times, errors


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("fmu")
    p.add_argument("--duration", type=float, default=60.0, help="simulated time, s")
    p.add_argument("--gain", type=float, default=1.0, help="tip speed per m of height error, 1/s")
    p.add_argument("--plot", help="write the plot to this PNG file")
    p.add_argument("--quick", action="store_true", help="20 s, no plot (for the tests)")
    a = p.parse_args()
    duration = 20.0 if a.quick else a.duration
    unzipped = extract(a.fmu)
    up = tip_speed_per_effort(a.fmu, unzipped, 0.2)
    down = tip_speed_per_effort(a.fmu, unzipped, -0.2)
    print(f"tip speed per unit luff effort: up {up:.3f} m/s, down {down:.3f} m/s")
    t, free = run(a.fmu, unzipped, duration, 0.0, up, down)
    _, held = run(a.fmu, unzipped, duration, a.gain, up, down)
    print(f"tip height error rms: valves centred {rms(free) * 1e3:.1f} mm, luff loop {rms(held) * 1e3:.1f} mm")
    if a.quick:
        return
    try:
        import matplotlib

        matplotlib.use("Agg" if a.plot else matplotlib.get_backend())
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot (pip install matplotlib)")
        return
    plt.plot(t, [e * 1e3 for e in free], label="valves centred")
    plt.plot(t, [e * 1e3 for e in held], label=f"luff loop, {a.gain}/s")
    plt.xlabel("time (s)")
    plt.ylabel("tip height error (mm)")
    plt.legend()
    if a.plot:
        plt.savefig(a.plot, dpi=120)
        print(f"wrote {a.plot}")
    else:
        plt.show()


if __name__ == "__main__":
    main()
