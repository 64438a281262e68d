#!/usr/bin/env python3
"""bodyMotion.py CASE RHO_DENSE RHO_AIR TIME...: the rigid body of a case at
each TIME, from the fields the solver wrote (not from its log):

  cells   the cells of the body (rigidBody >= 0; the one body of the case)
  M, c    mass sum(rho V) and centre of mass, rho = alpha rho_d + (1-alpha) rho_a
  v, w    the rigid motion u = v + w x r that fits the cell velocities
          (least squares over the body's cells: v the mass-weighted mean,
          w from sum m r x u = I_points w)
  fit     the largest |u - v - w x r| over the body's cells, over |v| + |w| R
          (R the largest |r|): 0 for a rigid motion
  P, L    linear momentum M v and angular momentum about c,
          L = sum m r x u + sum (m dx^2/6) w: each cell a cube of side dx
          with its own spin w
  D       the largest |symm(grad U)| (OpenFOAM's grad(U) field, written by
          postProcess) over the body's inner cells (the six face neighbours
          in the body too), over |w|

At TIME 0 the body is the cells with alpha > 0.5 (no rigidBody written).
Prints one JSON object per line."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../bin"))
from foamFields import read_internal_field  # noqa: E402


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def solve3(A, b):
    """x with A x = b, A 3x3 (Cramer's rule)"""
    def det(M):
        return (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1])
                - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0])
                + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]))
    D = det(A)
    x = []
    for k in range(3):
        Ak = [[b[i] if j == k else A[i][j] for j in range(3)] for i in range(3)]
        x.append(det(Ak) / D)
    return x


def field(case, time, name, n):
    values = read_internal_field(os.path.join(case, time, name))
    if isinstance(values, tuple) and values[0] == "uniform":
        return [values[1]] * n
    return values


def motion(case, rho_d, rho_a, time):
    C = read_internal_field(os.path.join(case, "0", "C"))
    V = read_internal_field(os.path.join(case, "0", "V"))
    n = len(C)
    alpha = field(case, time, "alpha.sand", n)
    U = field(case, time, "U", n)
    if float(time) == 0:
        ids = [0 if a > 0.5 else -1 for a in alpha]
    else:
        ids = [int(round(b)) for b in field(case, time, "rigidBody", n)]
    bodies = sorted(set(i for i in ids if i >= 0))
    cells = [i for i in range(n) if ids[i] >= 0]
    m = [(alpha[i] * rho_d + (1 - alpha[i]) * rho_a) * V[i] for i in cells]
    M = sum(m)
    c = [sum(mi * C[i][k] for mi, i in zip(m, cells)) / M for k in range(3)]
    P = [sum(mi * U[i][k] for mi, i in zip(m, cells)) for k in range(3)]
    v = [p / M for p in P]
    r = {i: [C[i][k] - c[k] for k in range(3)] for i in cells}
    Lp = [0.0, 0.0, 0.0]
    Ip = [[0.0] * 3 for _ in range(3)]
    cellI = 0.0
    for mi, i in zip(m, cells):
        ri = r[i]
        rxu = cross(ri, U[i])
        rr = sum(x * x for x in ri)
        for a in range(3):
            Lp[a] += mi * rxu[a]
            for b in range(3):
                Ip[a][b] += mi * ((rr if a == b else 0.0) - ri[a] * ri[b])
        cellI += mi * V[i] ** (2.0 / 3.0) / 6
    w = solve3(Ip, Lp)
    L = [Lp[k] + cellI * w[k] for k in range(3)]
    R = max(sum(x * x for x in r[i]) ** 0.5 for i in cells)
    scale = sum(x * x for x in v) ** 0.5 + sum(x * x for x in w) ** 0.5 * R
    fit = 0.0
    for i in cells:
        wr = cross(w, r[i])
        fit = max(fit, max(abs(U[i][k] - v[k] - wr[k]) for k in range(3)))
    # Inner cells: the cell one dx away along each axis is in the body
    D = None
    if os.path.exists(os.path.join(case, time, "grad(U)")):
        gradU = field(case, time, "grad(U)", n)
        dx = V[cells[0]] ** (1.0 / 3.0)
        where = {tuple(round(C[i][k] / dx * 2) for k in range(3)): i for i in range(n)}
        inBody = set(cells)
        D = 0.0
        nInner = 0
        for i in cells:
            key = tuple(round(C[i][k] / dx * 2) for k in range(3))
            neighbours = []
            for k in range(3):
                for s in (-2, 2):
                    nk = list(key)
                    nk[k] += s
                    neighbours.append(where.get(tuple(nk)))
            if all(j in inBody for j in neighbours):
                nInner += 1
                G = gradU[i]
                for a in range(3):
                    for b in range(3):
                        D = max(D, abs(0.5 * (G[3 * a + b] + G[3 * b + a])))
        D = {"inner": nInner, "value": D / (sum(x * x for x in w) ** 0.5)}
    return {"time": float(time), "bodies": len(bodies), "cells": len(cells), "M": M,
            "c": c, "v": v, "w": w, "P": P, "L": L, "fit": fit / scale, "D": D,
            "sandMass": sum(a * rho_d * Vi for a, Vi in zip(alpha, V)),
            "sandMomentum": [sum(a * rho_d * Vi * u[k] for a, Vi, u in zip(alpha, V, U))
                             for k in range(3)]}


if __name__ == "__main__":
    case, rho_d, rho_a = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    for t in sys.argv[4:]:
        print(json.dumps(motion(case, rho_d, rho_a, t)))
