#!/usr/bin/env python3
"""Crust of the lava incline (test script of lavaCrust).

    analyse.py depth KAPPA HK TIME THETA

prints the depth of the isotherm (T - T0)/(T_amb - T0) = THETA in a
semi-infinite solid at T0 cooled for TIME through a surface heat transfer
coefficient (HK = h/k) (Carslaw & Jaeger 2.7, as in lavaCooling).

    analyse.py front TIME_DIR NX DX

prints "RESULT front Tmin Tmax": the largest x of a cell with alpha > 0.5
and the temperature range of the cells with alpha > 0.01.

    analyse.py compare TIME_DIR_A TIME_DIR_B

prints "RESULT d": the largest difference of T, modulus and cohesion
between two runs in the cells with lava (alpha > 0.01 in A), relative to
the largest magnitude of the field in A (cells without lava keep a
placeholder temperature, see thermalModel.H, and are left out).

    analyse.py TIME_DIR NX NY DX T_CRUST T_SOLID

reads alpha.solid, T, modulus and cohesion of the time
directory of a blockMesh box of NX x NY square cells of size DX (cells
numbered along x first) and prints:
- the front: the largest x of a cell with alpha > 0.5;
- per column holding at least 4 full cells (alpha > 0.5) of lava: the
  surface height (sum of alpha DX), and the crust thickness, the depth below
  the surface of the T_CRUST isotherm (linear between cell centres, the
  surface taken at the alpha = 0.5 height); their median;
- the parameter fields in the crust (T < T_SOLID) and at the floor: the
  smallest and largest values;
- RESULT front medianCrust nColumns crustModulusMin floorModulusMax
  crustCohesionMin floorCohesionMax Tmin Tmax (over dense cells alpha > 0.5)
"""
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)),
                                "..", "..", "..", "bin"))
from foamFields import FieldError, read_internal_field  # noqa: E402


def read_field(path):
    """(values, None) of a nonuniform scalar field, (None, value) of a
    uniform one"""
    try:
        values = read_internal_field(path)
    except FieldError as err:
        sys.exit("%s: %s" % (path, err))
    if isinstance(values, tuple) and values and values[0] == "uniform":
        return None, values[1]
    return list(values), None


def isotherm_depth(kappa, hk, t, theta):
    sqrtDt = math.sqrt(kappa*t)

    def theta_at(x):
        s = x/(2*sqrtDt)
        return (math.erfc(s)
                - math.exp(hk*x + hk*hk*kappa*t)*math.erfc(s + hk*sqrtDt))

    lo, hi = 0.0, 20*sqrtDt
    for _ in range(200):
        mid = 0.5*(lo + hi)
        if theta_at(mid) > theta:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)


def main():
    if sys.argv[1] == "depth":
        kappa, hk, t, theta = map(float, sys.argv[2:6])
        print("%.8g" % isotherm_depth(kappa, hk, t, theta))
        return
    if sys.argv[1] == "compare":
        dirA, dirB = sys.argv[2], sys.argv[3]
        alpha, _ = read_field(dirA + "/alpha.solid")
        lava = [c for c in range(len(alpha)) if alpha[c] > 0.01]
        worst = 0.0
        for name in ("T", "modulus", "cohesion"):
            a, _ = read_field(dirA + "/" + name)
            b, _ = read_field(dirB + "/" + name)
            scale = max(abs(v) for v in a)
            d = max(abs(a[c] - b[c]) for c in lava)/scale
            worst = max(worst, d)
            print("%s: %d lava cells, max relative difference %.3e"
                  % (name, len(lava), d))
        print("RESULT %.6g" % worst)
        return
    if sys.argv[1] == "front":
        tdir, nx, dx = sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
        alpha, _ = read_field(tdir + "/alpha.solid")
        T, _ = read_field(tdir + "/T")
        front = max((c % nx + 1)*dx for c in range(len(alpha))
                    if alpha[c] > 0.5)
        lava = [T[c] for c in range(len(alpha)) if alpha[c] > 0.01]
        print("RESULT %.6g %.12g %.12g" % (front, min(lava), max(lava)))
        return
    tdir, nx, ny, dx, Tcrust, Tsolid = sys.argv[1:7]
    nx, ny = int(nx), int(ny)
    dx, Tcrust, Tsolid = float(dx), float(Tcrust), float(Tsolid)

    alpha, _ = read_field(tdir + "/alpha.solid")
    T, _ = read_field(tdir + "/T")
    fields = {}
    for name in ("modulus", "cohesion"):
        values, uniform = read_field(tdir + "/" + name)
        if values is None:
            sys.exit(name + " is uniform (" + uniform + "): not a function "
                     "of T")
        fields[name] = values

    def cell(i, j):
        return j*nx + i

    front = 0.0
    crusts = []
    for i in range(nx):
        column = [alpha[cell(i, j)] for j in range(ny)]
        if any(a > 0.5 for a in column):
            front = max(front, (i + 1)*dx)
        full = [j for j in range(ny) if column[j] > 0.5]
        if len(full) < 4:
            continue
        surface = sum(min(max(a, 0.0), 1.0) for a in column)*dx
        # the isotherm: from the top full cell down, the first crossing
        top = max(full)
        depth = None
        for j in range(top, 0, -1):
            T1, T0 = T[cell(i, j)], T[cell(i, j - 1)]
            if T1 <= Tcrust < T0:
                y1, y0 = (j + 0.5)*dx, (j - 0.5)*dx
                y = y1 + (Tcrust - T1)/(T0 - T1)*(y0 - y1)
                depth = surface - y
                break
        if depth is None:
            depth = 0.0 if T[cell(i, top)] > Tcrust else surface
        crusts.append((i, surface, depth))

    if not crusts:
        sys.exit("no column with 4 full cells of lava")
    for i, surface, depth in crusts[::4]:
        print("x = %.3f m: surface %.4f m, crust %.4f m"
              % ((i + 0.5)*dx, surface, depth))
    median = statistics.median(d for _, _, d in crusts)

    dense = [c for c in range(nx*ny) if alpha[c] > 0.5]
    crust = [c for c in dense if T[c] < Tsolid]
    floor = [cell(i, 0) for i in range(nx) if alpha[cell(i, 0)] > 0.5
             and T[cell(i, 0)] > 1300]
    if not crust or not floor:
        sys.exit("no crust cells (%d) or no hot floor cells (%d)"
                 % (len(crust), len(floor)))
    k, c = fields["modulus"], fields["cohesion"]
    Tmin = min(T[i] for i in dense)
    Tmax = max(T[i] for i in dense)
    print("front %.4f m, median crust %.4f m over %d columns"
          % (front, median, len(crusts)))
    print("crust cells (T < %g K): %d, modulus %.6g..%.6g Pa, cohesion "
          "%.6g..%.6g Pa" % (Tsolid, len(crust), min(k[i] for i in crust),
                            max(k[i] for i in crust),
                            min(c[i] for i in crust),
                            max(c[i] for i in crust)))
    print("hot floor cells: %d, modulus %.6g..%.6g Pa, cohesion %.6g..%.6g Pa"
          % (len(floor), min(k[i] for i in floor), max(k[i] for i in floor),
             min(c[i] for i in floor), max(c[i] for i in floor)))
    print("dense cells: T %.6f..%.6f K" % (Tmin, Tmax))
    print("RESULT %.6g %.6g %d %.10g %.10g %.10g %.10g %.10g %.10g"
          % (front, median, len(crusts), min(k[i] for i in crust),
             max(k[i] for i in floor), min(c[i] for i in crust),
             max(c[i] for i in floor), Tmin, Tmax))


if __name__ == "__main__":
    main()
