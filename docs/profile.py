#!/usr/bin/env python3
"""Where a run's time goes: the README's profile table, remade on this machine.

Runs `gangway run` under `perf record` (on-CPU samples of every thread, 4999 Hz) for each
backend, unrecorded and recorded to a file, on 300 s of `severe-waves` (the bench's runs),
and 60 s of `operation-severe` under the PLC; sorts each sample by the function it landed in
and prints each part's share of all the run's samples, as a markdown table.

Needs `perf` (apt install linux-perf) and a release build (`cargo build --release`).
Usage: python3 docs/profile.py [path/to/gangway]
"""

import re
import subprocess
import sys
import tempfile
from pathlib import Path

PARTS = [
    # (part, test on (thread, shared object, symbol)), first match wins.
    ("recorder, its threads", lambda t, d, s: t != "gangway"),
    ("rapier (with parry, nalgebra)", lambda t, d, s: re.search(r"rapier3d|parry3d|nalgebra", s)),
    (
        "recorder, on the simulation's thread",
        lambda t, d, s: re.search(r"gangway::recording|runtime::signals|\bre_|rerun|\barrow_|lz4", s),
    ),
    ("hydraulics", lambda t, d, s: "hydraulics::" in s),
    ("controller", lambda t, d, s: "gangway::control::" in s),
    ("trigonometry (libm)", lambda t, d, s: "libm" in d),
    ("memory (libc, kernel)", lambda t, d, s: "libc" in d or "kernel" in d),
    ("plant, vessel motion, runner, sensors, alarms", lambda t, d, s: True),
]

# The table's columns, in the order of a step's data flow.
COLUMNS = [
    "rapier (with parry, nalgebra)",
    "hydraulics",
    "controller",
    "plant, vessel motion, runner, sensors, alarms",
    "trigonometry (libm)",
    "memory (libc, kernel)",
    "recorder, on the simulation's thread",
    "recorder, its threads",
]

RUNS = [
    ("multibody", "severe-waves", 300, False),
    ("multibody, recorded", "severe-waves", 300, True),
    ("equivalent", "severe-waves", 300, False),
    ("equivalent, recorded", "severe-waves", 300, True),
    ("multibody under the PLC", "operation-severe", 60, False),
]


def shares(data):
    report = subprocess.run(
        ["perf", "report", "-i", str(data), "--no-children", "--sort", "comm,dso,sym",
         "--stdio", "-g", "none", "-F", "overhead,comm,dso,sym"],
        capture_output=True, text=True, check=True,
    ).stdout
    parts = {p: 0.0 for p, _ in PARTS}
    for line in report.splitlines():
        m = re.match(r"\s*([\d.]+)%\s+(\S+)\s+(\S+)\s+\[[.k]\]\s+(.*)$", line)
        if not m:
            continue
        share, thread, dso, sym = float(m[1]), m[2], m[3], m[4]
        for part, test in PARTS:
            if test(thread, dso, sym):
                parts[part] += share
                break
    return parts


def main():
    gangway = sys.argv[1] if len(sys.argv) > 1 else "target/release/gangway"
    assert sorted(COLUMNS) == sorted(p for p, _ in PARTS)
    print("| run | " + " | ".join(COLUMNS) + " |")
    print("| --- " * (len(COLUMNS) + 1) + "|")
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        for name, scenario, duration, recorded in RUNS:
            data = tmp / "perf.data"
            out = ["--out", str(tmp / "run.rrd")] if recorded else ["--no-record"]
            dynamics = ["--dynamics", "equivalent"] if name.startswith("equivalent") else []
            subprocess.run(
                ["perf", "record", "-q", "-F", "4999", "-o", str(data), gangway, "run",
                 "--scenario", scenario, "--duration", str(duration)] + dynamics + out,
                check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            )
            parts = shares(data)
            print(f"| {name} | " + " | ".join(f"{parts[p]:.0f} %" for p in COLUMNS) + " |")


if __name__ == "__main__":
    main()
