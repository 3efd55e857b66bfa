"""The hover error of the operability study's AMC case over a few sea states, as a pandas
DataFrame: Hs by Tp, the largest tip error in the AMC hold (mm).

    python examples/python/sea_state_sweep.py [--quick]
"""

import argparse

import pandas as pd

import gangway


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="two sea states, 35 s each")
    a = p.parse_args()
    hs = [1.0, 2.0] if a.quick else [1.0, 1.5, 2.0, 2.5]
    tp = [8.0] if a.quick else [6.0, 8.0, 10.0]
    duration = 35.0 if a.quick else 90.0
    rows = []
    for h in hs:
        for t in tp:
            sea = {"spectrum": "jonswap", "hs_m": h, "tp_s": t, "heading_deg": 150.0}
            case = gangway.Scenario.operability_case("amc", sea=sea, duration_s=duration)
            summary = gangway.run(case, signals=False)["summary"]
            hold = summary["control"]["amc_hold"]["tip_error_mm"]
            rows.append({"hs_m": h, "tp_s": t, "hold_max_mm": hold["max"], "hold_rms_mm": hold["rms"]})
    frame = pd.DataFrame(rows)
    print(frame.pivot(index="hs_m", columns="tp_s", values="hold_max_mm").round(1))


if __name__ == "__main__":
    main()
