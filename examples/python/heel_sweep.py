"""The slew's steady pressure difference against the vessel's heel, the gangway parked
pointing ahead (`gangway static` at each heel), plotted with matplotlib.

    python examples/python/heel_sweep.py [--quick] [--plot heel_sweep.png]

By hand the slew holds m g sin(heel) times the lever of the gangway's centre of mass, so the
pressure difference grows nearly as sin(heel) (the motor's friction takes a little): the
script prints its ratio to the first heel's beside sin(heel) / sin(heel_1).
"""

import argparse
import math

import gangway


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="three heels only")
    p.add_argument("--plot", metavar="PNG", help="write the plot here (needs matplotlib)")
    a = p.parse_args()
    heels = [1.0, 3.0, 5.0] if a.quick else [1.0, 2.0, 3.0, 4.0, 5.0]
    rows = []
    for heel in heels:
        r = gangway.static(heel_deg=heel, backend="equivalent")
        rows.append((heel, r["slew"]["delta_p_bar"], r["luff"]["load_pressure_bar"]))
    print("heel (deg)  slew dp (bar)  ratio  sin ratio  luff load (bar)")
    for heel, dp, luff in rows:
        ratio = dp / rows[0][1]
        sin_ratio = math.sin(math.radians(heel)) / math.sin(math.radians(rows[0][0]))
        print(f"{heel:10.1f}  {dp:13.3f}  {ratio:5.3f}  {sin_ratio:9.3f}  {luff:15.3f}")
    if a.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot([r[0] for r in rows], [r[1] for r in rows], "o-")
        ax.set_xlabel("heel (deg)")
        ax.set_ylabel("slew motor dp (bar)")
        ax.set_title("The slew's holding pressure against heel")
        ax.grid(True)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=100)
        print(f"wrote {a.plot}")


if __name__ == "__main__":
    main()
