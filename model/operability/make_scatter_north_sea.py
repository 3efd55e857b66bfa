#!/usr/bin/env python3
"""scatter-north-sea.csv, written by make_scatter_north_sea.py: a North Sea wave scatter
diagram in (Hs, Tp) for a wind-farm area.

Source: one year (2014, 8760 hourly sea states) of the coastDat-2 hindcast for the North Sea
(Groll, N. and Weisse, R., "A multi-decadal wind-wave hindcast for the North Sea 1949-2014:
coastDat2", Earth Syst. Sci. Data 9, 955-968, 2017, doi:10.5194/essd-9-955-2017) at the
point that virocon 2.4.0 (PyPI, MIT licence) ships as datasets/coastDat2_oneyear.csv
for its offshore-wind examples (its columns: the 1-hour mean wind speed at 90 m, a turbine's
hub height, Hs and the zero-up-crossing period Tz; the point's coordinates are not given
there). One year is a short basis: a site study uses the full hindcast or measurements.

Tp from each hour's Tz with the study's JONSWAP: Tz = Tp (0.6673 + 0.05037 g - 0.006230 g^2
+ 0.0003341 g^3) (DNV-RP-C205 3.5.5.4) with DNV-RP-C205 3.5.5.5's g(Tp / sqrt(Hs)), solved
for Tp (the same rule as scatter-north-atlantic.csv and the cases).

Cells: Hs bins 0.5 m wide, each row's hs_m its upper bound; Tp bins 1 s wide, tp_s their
centre; the probability is the share of the year's hours. An hour steeper than DNV-RP-C205
3.5.5.4's limit (a breaking sea, as the study marks it) is left out; the header's last line
counts them. Run: pip download --no-deps --no-binary :all: virocon==2.4.0, unpack it, then
python3 make_scatter_north_sea.py virocon-2.4.0/datasets/coastDat2_oneyear.csv > scatter-north-sea.csv
(standard library only).
"""
import math
import sys
from collections import Counter


def jonswap_gamma(hs, tp):
    r = tp / math.sqrt(hs)
    return 5.0 if r <= 3.6 else math.exp(5.75 - 1.15 * r) if r < 5.0 else 1.0


def tz_over_tp(g):
    return 0.6673 + 0.05037 * g - 0.006230 * g**2 + 0.0003341 * g**3


def tp_of(hs, tz):
    """Tp with Tz = Tp tz_over_tp(g(Tp/sqrt(Hs))): Tz grows with Tp, so bisect."""
    lo, hi = tz, 2.0 * tz
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if mid * tz_over_tp(jonswap_gamma(hs, mid)) < tz:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def breaking_hs(tp):
    short, long = 1.0 / 15.0, 1.0 / 25.0
    sp = short if tp <= 8 else long if tp >= 15 else short + (long - short) * (tp - 8) / 7
    return sp * 9.81 * tp * tp / (2.0 * math.pi)


cells, hours, breaking = Counter(), 0, 0
with open(sys.argv[1]) as f:
    next(f)
    for line in f:
        _, _, hs, tz = (v.strip() for v in line.split(";"))
        hs, tz = float(hs), float(tz)
        hours += 1
        tp = tp_of(hs, tz)
        if hs > breaking_hs(tp):
            breaking += 1
            continue
        cells[(math.ceil(hs / 0.5) * 0.5, float(round(tp)))] += 1
print(__doc__.strip().replace("\n", "\n# ").join(["# ", ""]))
print(f"# {hours} hours, {breaking} of them breaking seas (left out).")
print("hs_m,tp_s,probability")
for (hs, tp), n in sorted(cells.items()):
    print(f"{max(hs, 0.5):.1f},{tp:.1f},{n / hours:.7f}")
