#!/usr/bin/env python3
"""The cells above the bumpy valley floor, as the cellSet 'ice' for subsetMesh.

    makeBed.py [CASE]     (reads CASE/0/C from postProcess -func writeCellCentres)

The bed height is
    b(x, y) = V (2y/W - 1)^2 + A cos(2 pi (x - X0) / lambda)
with V = 0.1 m the valley depth, W = 0.8 m its width, A = 0.06 m the bump
amplitude, lambda = 0.75 m, X0 = 0.5 m: bump crests (convex bed) at x = 0.5
and 1.25 m, troughs at 0.125, 0.875 and 1.625 m. A cell is kept when its
centre is above the bed.
"""
import math
import os
import re
import sys

V, W, A, LAMBDA, X0 = 0.1, 0.8, 0.06, 0.75, 0.5


def bed(x, y):
    return V*(2*y/W - 1)**2 + A*math.cos(2*math.pi*(x - X0)/LAMBDA)


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    text = open(f"{case}/0/C").read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s+(\d+)\s*\(", text)
    if not m:
        sys.exit("makeBed.py: cannot read 0/C (ASCII expected)")
    n = int(m.group(1))
    centres = re.findall(r"\(([^()]*)\)", text[m.end():])[:n]
    keep = []
    for i, c in enumerate(centres):
        x, y, z = map(float, c.split())
        if z > bed(x, y):
            keep.append(i)
    os.makedirs(f"{case}/constant/polyMesh/sets", exist_ok=True)
    with open(f"{case}/constant/polyMesh/sets/ice", "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class cellSet; "
                "location \"constant/polyMesh/sets\"; object ice; }\n")
        f.write(f"{len(keep)}\n(\n" + "\n".join(map(str, keep)) + "\n)\n")
    print(f"makeBed.py: {len(keep)} of {n} cells above the bed")


main()
