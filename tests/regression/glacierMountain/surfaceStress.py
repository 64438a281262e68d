#!/usr/bin/env python3
"""Surface stress of the glacier over the bumps of its bed.

    surfaceStress.py CASE TIME

For every vertical column of cells in the middle of the valley
(0.2 < y < 0.6 m) and inside the glacier (0.1 < x < 1.45 m, upstream of the
snout), the top-most ice cell (alpha.ice > 0.5) gives the along-valley
surface stress sigmaE_xx. Prints its mean over the columns above convex bed
(bump crests, cos(2 pi (x - 0.5)/0.75) > 0.5) and above concave bed
(troughs, cos < -0.5), and the mean largest principal stress there.
"""
import math
import re
import sys


def internal(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s+(\d+)\s*\(", text)
    n = int(m.group(1))
    body = text[m.end():]
    if body.lstrip().startswith("("):
        return [list(map(float, it.split()))
                for it in re.findall(r"\(([^()]*)\)", body)[:n]]
    return list(map(float, body.split()[:n]))


def largest_eigenvalue(s):
    xx, xy, xz, yy, yz, zz = s
    # symmetric 3x3: closed form (trigonometric)
    p1 = xy*xy + xz*xz + yz*yz
    q = (xx + yy + zz)/3
    if p1 < 1e-300:
        return max(xx, yy, zz)
    p2 = (xx - q)**2 + (yy - q)**2 + (zz - q)**2 + 2*p1
    p = math.sqrt(p2/6)
    b = [[(xx - q)/p, xy/p, xz/p], [xy/p, (yy - q)/p, yz/p],
         [xz/p, yz/p, (zz - q)/p]]
    detb = (b[0][0]*(b[1][1]*b[2][2] - b[1][2]*b[2][1])
            - b[0][1]*(b[1][0]*b[2][2] - b[1][2]*b[2][0])
            + b[0][2]*(b[1][0]*b[2][1] - b[1][1]*b[2][0]))
    r = max(-1.0, min(1.0, detb/2))
    phi = math.acos(r)/3
    return q + 2*p*math.cos(phi)


def main():
    case, time = sys.argv[1], sys.argv[2]
    C = internal(f"{case}/0/C")
    alpha = internal(f"{case}/{time}/alpha.ice")
    sigma = internal(f"{case}/{time}/sigmaE")
    top = {}
    for i, (x, y, z) in enumerate(C):
        if alpha[i] <= 0.5 or not (0.2 < y < 0.6 and 0.1 < x < 1.45):
            continue
        key = (round(x, 4), round(y, 4))
        if key not in top or z > C[top[key]][2]:
            top[key] = i
    groups = {"convex": [], "concave": []}
    for (x, _y), i in top.items():
        c = math.cos(2*math.pi*(x - 0.5)/0.75)
        if c > 0.5:
            groups["convex"].append(i)
        elif c < -0.5:
            groups["concave"].append(i)
    for name, cells in groups.items():
        if not cells:
            print(f"{name}: no columns")
            sys.exit(1)
        sxx = sum(sigma[i][0] for i in cells)/len(cells)
        s1 = sum(largest_eigenvalue(sigma[i]) for i in cells)/len(cells)
        print(f"{name} columns {len(cells)} sigmaE_xx {sxx:.6g} Pa "
              f"largest principal {s1:.6g} Pa")


main()
