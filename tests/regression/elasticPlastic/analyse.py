#!/usr/bin/env python3
"""Helpers of the plastic-flow test.

    analyse.py magE CASE TIME  : min and max |E| (Frobenius) over the cells
    analyse.py displacement CASE T_RELEASE T_END : the displacement of the
        top cell, X = int u_x dt from the probes, at the release and averaged
        over the last 0.4 s (one shear period)
"""
import glob
import math
import re
import sys


def internal(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s+(\d+)\s*\(", text)
    n = int(m.group(1))
    items = re.findall(r"\(([^()]*)\)", text[m.end():])[:n]
    return [list(map(float, it.split())) for it in items]


def magE(case, time):
    mags = [math.sqrt(xx*xx + 2*xy*xy + 2*xz*xz + yy*yy + 2*yz*yz + zz*zz)
            for xx, xy, xz, yy, yz, zz in internal(f"{case}/{time}/E")]
    print(f"magE min {min(mags):.6g} max {max(mags):.6g}")


def displacement(case, tRelease, tEnd):
    rows = {}
    for path in sorted(glob.glob(f"{case}/postProcessing/probes/*/U")):
        for line in open(path):
            if line.startswith("#"):
                continue
            parts = line.split(None, 1)
            if len(parts) == 2:
                ux = float(re.findall(r"\(([^)]*)\)", parts[1])[0].split()[0])
                rows[float(parts[0])] = ux
    times = sorted(rows)
    X, t0, u0 = 0.0, 0.0, 0.0
    xs = []
    for t in times:
        X += 0.5*(rows[t] + u0)*(t - t0)
        t0, u0 = t, rows[t]
        xs.append((t, X))
    xRelease = max(x for t, x in xs if t <= tRelease + 1e-12)
    last = [x for t, x in xs if t >= tEnd - 0.4]
    print(f"displacement release {xRelease:.6g} end {sum(last)/len(last):.6g}")


if sys.argv[1] == "magE":
    magE(sys.argv[2], sys.argv[3])
else:
    displacement(sys.argv[2], float(sys.argv[3]), float(sys.argv[4]))
