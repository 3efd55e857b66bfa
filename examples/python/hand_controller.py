"""A hand-written controller in a Python loop: a proportional luff loop that raises the
boom to 3 degrees from parked and holds it there, the twin's plant stepped every 10 ms with
the valve efforts this program sets (`controller="external"`).

    python examples/python/hand_controller.py [--quick]
"""

import argparse
import math

import gangway

TARGET_DEG = 3.0
GAIN_PER_DEG = 0.2


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="6 s instead of 12 s")
    a = p.parse_args()
    duration = 6.0 if a.quick else 12.0
    sim = gangway.Simulation("luff-step", "external", cycle_s=0.01, duration_s=duration)
    print(" time (s)  luff (deg)  effort  luff A (bar)")
    while sim.time < duration - 1e-9:
        s = sim.sensors()
        luff_deg = math.degrees(s["luff_angle_rad"])
        effort = max(-1.0, min(1.0, GAIN_PER_DEG * (TARGET_DEG - luff_deg)))
        if round(sim.time * 100) % 100 == 0:
            print(f"{sim.time:9.2f}  {luff_deg:10.3f}  {effort:6.3f}  {s['luff_a_pressure_bar']:12.2f}")
        sim.step(efforts=[0.0, effort, 0.0])
    final = math.degrees(sim.sensors()["luff_angle_rad"])
    print(f"held at {final:.3f} deg (target {TARGET_DEG} deg)")


if __name__ == "__main__":
    main()
