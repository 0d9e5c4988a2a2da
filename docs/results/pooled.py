#!/usr/bin/env python3
"""Pools a transfer study's trials over all its controllers: per side, mean and sd of trial
fitness and goals (or successes), then Welch's t-test (two-sided, Student's t through the
regularised incomplete beta function) and Hedges' g, as evoball transfer computes per controller.

usage: pooled.py TRIALS_CSV [CONTROLLER_SUBSTRING]
"""
import csv
import math
import sys


def betacf(a, b, x):
    # continued fraction of the incomplete beta function (Numerical Recipes, 6.4)
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > 1e-300 else 1e-300)
    h = d
    for m in range(1, 500):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > 1e-300 else 1e-300)
        c = 1.0 + aa / c
        c = c if abs(c) > 1e-300 else 1e-300
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > 1e-300 else 1e-300)
        c = 1.0 + aa / c
        c = c if abs(c) > 1e-300 else 1e-300
        de = d * c
        h *= de
        if abs(de - 1.0) < 1e-15:
            break
    return h


def betai(a, b, x):
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    lbt = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log(1 - x)
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(lbt) * betacf(a, b, x) / a
    return 1.0 - math.exp(lbt) * betacf(b, a, 1.0 - x) / b


def welch(a, b):
    na, nb = len(a), len(b)
    ma, mb = sum(a) / na, sum(b) / nb
    va = sum((x - ma) ** 2 for x in a) / (na - 1)
    vb = sum((x - mb) ** 2 for x in b) / (nb - 1)
    se2 = va / na + vb / nb
    t = (ma - mb) / math.sqrt(se2)
    df = se2 ** 2 / ((va / na) ** 2 / (na - 1) + (vb / nb) ** 2 / (nb - 1))
    p = betai(df / 2.0, 0.5, df / (df + t * t))
    sp = math.sqrt(((na - 1) * va + (nb - 1) * vb) / (na + nb - 2))
    g = (ma - mb) / sp * (1.0 - 3.0 / (4.0 * (na + nb) - 9.0))
    return ma, math.sqrt(va), mb, math.sqrt(vb), t, df, p, g


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    sub = sys.argv[2] if len(sys.argv) > 2 else ""
    rows = [r for r in rows if sub in r["controller"]]
    backends = []
    for r in rows:
        if r["backend"] not in backends:
            backends.append(r["backend"])
    f = {b: [float(r["fitness"]) for r in rows if r["backend"] == b] for b in backends}
    s = {b: sum(int(r["success"]) for r in rows if r["backend"] == b) for b in backends}
    ma, sa, mb, sb, t, df, p, g = welch(f[backends[0]], f[backends[1]])
    n = len(f[backends[0]])
    print(f"| pooled ({len(set(r['controller'] for r in rows))} controllers) | {n} | "
          f"{ma:.1f} ± {sa:.1f} | {mb:.1f} ± {sb:.1f} | {p:.3f} | {g:.2f} | "
          f"{s[backends[0]]}/{n} | {s[backends[1]]}/{len(f[backends[1]])} |  (t = {t:.2f}, df = {df:.0f})")


if __name__ == "__main__":
    main()
