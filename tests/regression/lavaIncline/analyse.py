#!/usr/bin/env python3
"""Crust of the 3D lava channel (test script of lavaIncline).

    analyse.py TIME_DIR NX NY NZ DX DY DZ T_CRUST T_SOLID KAPPA HK TIME T0 TAMB

reads alpha.lava, T and modulus of the time directory of a blockMesh box of
NX x NY x NZ cells of DX x DY x DZ (cells numbered along x, then y, then z)
and prints:
- the front: the largest x of a cell with alpha > 0.5;
- per column (i, j) holding at least 4 full cells (alpha > 0.5) of lava:
  the crust thickness, the depth below the surface (the alpha integral of
  the column) of the T_CRUST isotherm, linear between cell centres; the
  median over the columns;
- the depth of that isotherm in a semi-infinite solid at T0 cooled for TIME
  through a surface heat transfer coefficient (HK = h/k) into TAMB
  (Carslaw & Jaeger 2.7, isotherm_depth of ../lavaCrust/analyse.py);
- the modulus in the crust (T < T_SOLID) and at the hot floor (T > 1300 K);
- RESULT front medianCrust conductionDepth nColumns crustModulusMin
  floorModulusMax
"""
import os
import statistics
import sys

here = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "bin"))
sys.path.insert(0, os.path.join(here, "..", "lavaCrust"))
from foamFields import FieldError, read_internal_field  # noqa: E402
from analyse import isotherm_depth  # noqa: E402  (lavaCrust's)


def read_field(path):
    try:
        values = read_internal_field(path)
    except FieldError as err:
        sys.exit("%s: %s" % (path, err))
    if isinstance(values, tuple) and values and values[0] == "uniform":
        sys.exit("%s is uniform: not a function of T" % path)
    return list(values)


def main():
    if len(sys.argv) != 15:
        sys.exit(__doc__)
    tdir = sys.argv[1]
    nx, ny, nz = map(int, sys.argv[2:5])
    dx, dy, dz, Tcrust, Tsolid, kappa, hk, t, T0, Tamb = map(float, sys.argv[5:15])
    alpha = read_field(tdir + "/alpha.lava")
    T = read_field(tdir + "/T")
    modulus = read_field(tdir + "/modulus")
    if len(alpha) != nx*ny*nz:
        sys.exit("%s: %d cells, expected %d" % (tdir, len(alpha), nx*ny*nz))

    def cell(i, j, k):
        return (k*ny + j)*nx + i

    front = max((c % nx + 1)*dx for c in range(len(alpha)) if alpha[c] > 0.5)
    crusts = []
    for j in range(ny):
        for i in range(nx):
            column = [alpha[cell(i, j, k)] for k in range(nz)]
            full = [k for k in range(nz) if column[k] > 0.5]
            if len(full) < 4:
                continue
            surface = sum(min(max(a, 0.0), 1.0) for a in column)*dz
            top = max(full)
            depth = None
            for k in range(top, 0, -1):
                T1, T0c = T[cell(i, j, k)], T[cell(i, j, k - 1)]
                if T1 <= Tcrust < T0c:
                    z1, z0 = (k + 0.5)*dz, (k - 0.5)*dz
                    depth = surface - (z1 + (Tcrust - T1)/(T0c - T1)*(z0 - z1))
                    break
            if depth is None:
                depth = 0.0 if T[cell(i, j, top)] > Tcrust else surface
            crusts.append(depth)
    if not crusts:
        sys.exit("no column with 4 full cells of lava")
    median = statistics.median(crusts)
    theta = (T0 - Tcrust)/(T0 - Tamb)
    conduction = isotherm_depth(kappa, hk, t, theta)

    dense = [c for c in range(len(alpha)) if alpha[c] > 0.5]
    crust = [c for c in dense if T[c] < Tsolid]
    floor = [cell(i, j, 0) for j in range(ny) for i in range(nx)
             if alpha[cell(i, j, 0)] > 0.5 and T[cell(i, j, 0)] > 1300]
    if not crust or not floor:
        sys.exit("no crust cells (%d) or no hot floor cells (%d)" % (len(crust), len(floor)))
    print("front %.4f m; crust (the %g K isotherm) %.4f m median over %d columns "
          "(quartiles %.4f %.4f), 1D conduction %.4f m"
          % (front, Tcrust, median, len(crusts),
             statistics.quantiles(crusts, n=4)[0], statistics.quantiles(crusts, n=4)[2],
             conduction))
    print("crust cells (T < %g K): %d, modulus %.6g..%.6g Pa; hot floor cells: %d, "
          "modulus %.6g..%.6g Pa"
          % (Tsolid, len(crust), min(modulus[c] for c in crust), max(modulus[c] for c in crust),
             len(floor), min(modulus[c] for c in floor), max(modulus[c] for c in floor)))
    print("RESULT %.6g %.6g %.6g %d %.10g %.10g"
          % (front, median, conduction, len(crusts), min(modulus[c] for c in crust),
             max(modulus[c] for c in floor)))


if __name__ == "__main__":
    main()
