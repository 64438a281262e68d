#!/usr/bin/env python3
"""Helpers of the objectivity test.

    rotation.py velocity CASE OMEGA CX CY [VX VY] : write CASE/0/U,
        solid-body rotation about (CX, CY) at OMEGA rad/s plus a translation
        (VX, VY) m/s (default none), from CASE/0/C
    rotation.py check CASE TIME E RADIUS CX CY : print the mean and extreme
        E_xx, E_yy, E_xy of the cells within RADIUS of the centre where
        alpha.solid > 0.99, relative to E
    rotation.py largest CASE TIME : the largest |E| (Frobenius) over every
        cell that holds dense phase (alpha.solid >= 1e-3, the solver's
        alphaMin), and the number of those cells
"""
import re
import sys


def read_internal(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s+(\d+)\s*\(", text)
    if not m:
        m = re.search(r"internalField\s+uniform\s+([^;]*);", text)
        return None, m.group(1)
    n = int(m.group(1))
    body = text[m.end():]
    if body.lstrip().startswith("("):
        items = re.findall(r"\(([^()]*)\)", body)[:n]
        return [list(map(float, it.split())) for it in items], None
    return [float(v) for v in body.split()[:n]], None


def velocity(case, omega, cx, cy, vx=0.0, vy=0.0):
    C, _ = read_internal(f"{case}/0/C")
    with open(f"{case}/0/U", "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class volVectorField; object U; }\n")
        f.write("dimensions [0 1 -1 0 0 0 0];\n")
        f.write(f"internalField nonuniform List<vector> {len(C)}\n(\n")
        for x, y, _z in C:
            f.write(f"({vx - omega*(y - cy):.17g} {vy + omega*(x - cx):.17g} 0)\n")
        f.write(");\n")
        f.write("boundaryField\n{\n    \".*\" { type slip; }\n"
                "    frontAndBack { type empty; }\n}\n")


def check(case, time, e, radius, cx, cy):
    C, _ = read_internal(f"{case}/0/C")
    alpha, _ = read_internal(f"{case}/{time}/alpha.solid")
    E, uniform = read_internal(f"{case}/{time}/E")
    sel = [i for i, (x, y, _z) in enumerate(C)
           if (x - cx)**2 + (y - cy)**2 < radius**2 and alpha[i] > 0.99]
    if not sel:
        print("no interior cells")
        sys.exit(1)
    for name, k in (("Exx", 0), ("Exy", 1), ("Eyy", 3)):
        vals = [E[i][k]/e for i in sel]
        print(f"{name}/e cells {len(sel)} min {min(vals):.5f} "
              f"max {max(vals):.5f} mean {sum(vals)/len(vals):.5f}")


def largest(case, time):
    alpha, _ = read_internal(f"{case}/{time}/alpha.solid")
    E, uniform = read_internal(f"{case}/{time}/E")
    if E is None:
        E = [list(map(float, uniform.strip("()").split()))]*len(alpha)
    sel = [i for i, a in enumerate(alpha) if a >= 1e-3]
    big = max((xx*xx + 2*xy*xy + 2*xz*xz + yy*yy + 2*yz*yz + zz*zz)**0.5
              for xx, xy, xz, yy, yz, zz in (E[i] for i in sel))
    partial = sum(1 for i in sel if alpha[i] < 0.999)
    print(f"largest |E| {big:.3e} over {len(sel)} cells with dense phase "
          f"({partial} of them partly filled)")


cmd = sys.argv[1]
if cmd == "velocity":
    velocity(sys.argv[2], *map(float, sys.argv[3:]))
elif cmd == "largest":
    largest(sys.argv[2], sys.argv[3])
else:
    check(sys.argv[2], sys.argv[3], *map(float, sys.argv[4:8]))
