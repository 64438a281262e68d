#!/usr/bin/env python3
"""blockMotion.py CASE TIME...: for each time, the centroid x of the dense
phase (alpha-weighted over all cells), its mean velocity (momentum over mass,
alpha-weighted) and the largest speed in its cells (alpha > 0.5).
Prints one line per time: time x_c u_mean speed_max."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../bin"))
from foamFields import read_internal_field  # noqa: E402


def motion(case, time):
    C = read_internal_field(os.path.join(case, "0", "C"))
    a = read_internal_field(os.path.join(case, time, "alpha.sand"))
    U = read_internal_field(os.path.join(case, time, "U"))
    if isinstance(U, tuple) and U[0] == "uniform":
        U = [U[1]] * len(a)
    mass = sum(a)
    xc = sum(ai * c[0] for ai, c in zip(a, C)) / mass
    um = sum(ai * u[0] for ai, u in zip(a, U)) / mass
    smax = max((u[0] ** 2 + u[1] ** 2) ** 0.5 for u, ai in zip(U, a) if ai > 0.5)
    return xc, um, smax


if __name__ == "__main__":
    case = sys.argv[1]
    for t in sys.argv[2:]:
        xc, um, smax = motion(case, t)
        print(f"{t} {xc!r} {um!r} {smax!r}")
