#!/usr/bin/env python3
"""Compare |dev E|(t) and tr E of the plastic shear with the flow rule.

    analyse.py CASE GAMMA_DOT K_YP K_YR E_V

The strain of a homogeneous simple shear u_x = GAMMA_DOT y (frozen flow,
non-objective update) with the initial strain E = E_V I obeys, by the flow
rule on the deviator (docs/elasticity.md),

    d(dev E)/dt = D - k_yr max(0, |dev E| - k_yp) dev E/|dev E|,
    d(tr E)/dt = 0,

D = GAMMA_DOT/2 (e_x e_y + e_y e_x), |D| = GAMMA_DOT/sqrt(2). dev E keeps
the direction of D, so with t_y = k_yp/|D| the yield time,

    |dev E| = |D| t                                          t <= t_y,
    |dev E| = k_yp + |D|/k_yr (1 - exp(-k_yr (t - t_y)))     t >  t_y,

and tr E = 3 E_V. For every written time, prints the largest relative
error of |dev E| over the cells, and the largest change of tr E relative
to 3 E_V; RESULT: the worst of each over the times after 0.
"""
import glob
import math
import os
import re
import sys


def internal(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s+(\d+)\s*\(", text)
    if not m:
        m = re.search(r"internalField\s+uniform\s+\(([^)]*)\)", text)
        return [list(map(float, m.group(1).split()))]
    n = int(m.group(1))
    items = re.findall(r"\(([^()]*)\)", text[m.end():])[:n]
    return [list(map(float, it.split())) for it in items]


def exact(t, magD, kyp, kyr):
    ty = kyp/magD
    if t <= ty:
        return magD*t
    return kyp + magD/kyr*(1 - math.exp(-kyr*(t - ty)))


def main():
    case = sys.argv[1]
    gamma, kyp, kyr, ev = map(float, sys.argv[2:6])
    magD = gamma/math.sqrt(2)
    times = []
    for d in glob.glob(os.path.join(case, "[0-9]*")):
        try:
            t = float(os.path.basename(d))
        except ValueError:
            continue
        if t > 0 and os.path.isfile(os.path.join(d, "E")):
            times.append((t, d))
    if not times:
        print("no written times")
        sys.exit(1)
    worstDev, worstTr = 0.0, 0.0
    for t, d in sorted(times):
        ref = exact(t, magD, kyp, kyr)
        devErr, trErr = 0.0, 0.0
        for xx, xy, xz, yy, yz, zz in internal(os.path.join(d, "E")):
            tr = xx + yy + zz
            m = tr/3
            magDev = math.sqrt((xx - m)**2 + (yy - m)**2 + (zz - m)**2
                               + 2*(xy*xy + xz*xz + yz*yz))
            devErr = max(devErr, abs(magDev/ref - 1))
            trErr = max(trErr, abs(tr/(3*ev) - 1))
        worstDev, worstTr = max(worstDev, devErr), max(worstTr, trErr)
        print(f"t {t:.4g} |dev E| flow rule {ref:.6g}: largest error "
              f"{devErr*100:.3f} %; tr E change {trErr:.2e}")
    print(f"RESULT {worstDev:.6g} {worstTr:.6g}")


main()
