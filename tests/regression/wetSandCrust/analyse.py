#!/usr/bin/env python3
"""Deposit of the wet-sand slump (test script of wetSandCrust).

    analyse.py TIME_DIR NX NY NZ DX L0 H0

reads alpha.sand of the time directory of a blockMesh box of NX x NY x NZ
cubic cells of size DX (numbered along x, then y, then z) and prints, from
the column heights h(x, y) = DX * sum over z of alpha:
- the runout (L - L0)/L0, L the mean over y of the largest x where the
  deposit is at least one cell (DX) high;
- the height H/H0 at the symmetry plane (the first column of cells, mean
  over y);
- RESULT runout height
"""
import os
import sys

here = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "bin"))
from foamFields import FieldError, read_internal_field  # noqa: E402


def main():
    if len(sys.argv) != 8:
        sys.exit(__doc__)
    tdir = sys.argv[1]
    nx, ny, nz = map(int, sys.argv[2:5])
    dx, L0, H0 = map(float, sys.argv[5:8])
    try:
        alpha = list(read_internal_field(tdir + "/alpha.sand"))
    except FieldError as err:
        sys.exit("%s/alpha.sand: %s" % (tdir, err))
    if len(alpha) != nx*ny*nz:
        sys.exit("%s: %d cells, expected %d" % (tdir, len(alpha), nx*ny*nz))

    def height(i, j):
        return dx*sum(min(max(alpha[(k*ny + j)*nx + i], 0.0), 1.0) for k in range(nz))

    lengths = []
    for j in range(ny):
        reach = 0.0
        for i in range(nx):
            if height(i, j) >= dx:
                reach = (i + 1)*dx
        lengths.append(reach)
    L = sum(lengths)/ny
    H = sum(height(0, j) for j in range(ny))/ny
    print("deposit: length %.4f m (runout %.3f), height at the centre %.4f m (%.3f of H0)"
          % (L, (L - L0)/L0, H, H/H0))
    print("RESULT %.6g %.6g" % ((L - L0)/L0, H/H0))


if __name__ == "__main__":
    main()
