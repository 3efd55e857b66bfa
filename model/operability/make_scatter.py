#!/usr/bin/env python3
"""scatter-north-atlantic.csv, written by make_scatter.py: a North Atlantic wave scatter
diagram in (Hs, Tp).

Source: the joint model of Hs and Tz that DNV-RP-C205 (section 3.6.3, app. C) gives for the
North Atlantic: Hs a 3-parameter Weibull (scale 3.041 m, shape 1.484, location 0.661 m);
ln Tz given Hs normal with mean a0 + a1 Hs^a2 (0.70, 1.27, 0.131) and standard deviation
b0 + b1 exp(b2 Hs) (0.1334, 0.0264, -0.1906). Tz = Tp (0.6673 + 0.05037 g - 0.006230 g^2
+ 0.0003341 g^3) (DNV-RP-C205 3.5.5.4) with the same JONSWAP g as the study's cases:
DNV-RP-C205 3.5.5.5's g(Tp / sqrt(Hs)), 5 up to 3.6, exp(5.75 - 1.15 Tp / sqrt(Hs)) to 5,
1 beyond, at the Hs bin's centre (Tp = 1.25-1.41 Tz).
The parameters are as the literature quotes DNV-RP-C205's North Atlantic model; they were
not checked against the standard itself here. For a site, use a measured diagram
(gangway operability --scatter FILE).

Cells: Hs bins 0.5 m wide up to 12 m, each row's hs_m its upper bound; Tp bins 1 s wide,
tp_s their centre, 2-22 s. The probability is P(Hs in bin) x P(Tp in bin | Hs at the bin's
centre). A cell steeper than DNV-RP-C205 3.5.5.4's limit (S_p = 2 pi Hs / (g Tp^2) above
1/15 at Tp <= 8 s, 1/25 at Tp >= 15 s, linear between; g = 9.81 m/s^2) is a breaking sea,
not a sea state: the joint model's tail puts 0.077 % of the time there (43 cells), left out. Run: python3 make_scatter.py > scatter-north-atlantic.csv (standard library only).
"""
import math

ALPHA, BETA, GAMMA = 3.041, 1.484, 0.661
A0, A1, A2 = 0.70, 1.27, 0.131
B0, B1, B2 = 0.1334, 0.0264, -0.1906


def jonswap_gamma(hs, tp):
    """DNV-RP-C205 3.5.5.5: the peak enhancement from Tp / sqrt(Hs) (src/sim/waves/spectrum.rs)."""
    r = tp / math.sqrt(hs)
    return 5.0 if r <= 3.6 else math.exp(5.75 - 1.15 * r) if r < 5.0 else 1.0


def tz_over_tp(g):
    return 0.6673 + 0.05037 * g - 0.006230 * g**2 + 0.0003341 * g**3


def breaking_hs(tp):
    short, long = 1.0 / 15.0, 1.0 / 25.0
    sp = short if tp <= 8 else long if tp >= 15 else short + (long - short) * (tp - 8) / 7
    return sp * 9.81 * tp * tp / (2.0 * math.pi)


def hs_cdf(h):
    return 0.0 if h <= GAMMA else 1.0 - math.exp(-(((h - GAMMA) / ALPHA) ** BETA))


def tp_cdf(tp, hs):
    mu = A0 + A1 * hs**A2
    sigma = B0 + B1 * math.exp(B2 * hs)
    tz = tp * tz_over_tp(jonswap_gamma(hs, tp))  # increasing in tp: a CDF in Tp
    return 0.5 * (1.0 + math.erf((math.log(tz) - mu) / (sigma * math.sqrt(2.0))))


print(__doc__.strip().replace("\n", "\n# ").join(["# ", ""]))
print("hs_m,tp_s,probability")
for i in range(24):
    lo, hi = 0.5 * i, 0.5 * (i + 1)
    p_hs = hs_cdf(hi) - hs_cdf(lo)
    if p_hs <= 0.0:
        continue
    mid = 0.5 * (lo + hi)
    for tp in range(2, 23):
        p = p_hs * (tp_cdf(tp + 0.5, mid) - tp_cdf(tp - 0.5, mid))
        if p >= 1e-7 and hi <= breaking_hs(tp) * (1 + 1e-12):
            print(f"{hi:.1f},{tp:.1f},{p:.7f}")
