#!/usr/bin/env python3
"""Herschel-Bulkley film on an incline against the analytic steady profile.

    analyse.py CASE H N G TAU_Y K FLOW_INDEX MU_0

The case is a column of N cells over the layer 0 < y < H (noSlip at y = 0,
slip at y = H), driven by the body force G = rho g sin(theta) [N/m^3]. The
steady shear stress is tau(y) = G (H - y). The model is regularised,
mu = min(mu_0, (tau_y + K gammaDot^n)/gammaDot): below the stress
tau_c = mu_0 gammaDot_c, where mu_0 gammaDot_c = tau_y + K gammaDot_c^n, it
is Newtonian with mu_0 (the creeping plug on top, thickness tau_c/G),
above it Herschel-Bulkley:
    du/dy = ((G (H - y) - tau_y)/K)^(1/n)             (tau >= tau_c)
    u(y)  = n/(n+1) / (G K^(1/n)) [(G H - tau_y)^((n+1)/n)
                                   - (G (H - y) - tau_y)^((n+1)/n)],
    du/dy = G (H - y)/mu_0                            (tau < tau_c)
    u_s   = u(H - tau_c/G) + tau_c^2/(2 G mu_0).
With mu_0 -> infinity this is the ideal film: plug tau_y/G and
u_s = n/(n+1) (G H - tau_y)^((n+1)/n)/(G K^(1/n)) (printed too: the
regularisation's share). The plug is measured where the shear rate of the
faces crosses gammaDot_c.

Prints the measured and analytic surface velocity, plug thickness and the
largest profile error, and RESULT <surface velocity error> <plug thickness
error [m]> <profile error> <steadiness>: relative errors against u_s; the
steadiness is the largest change of u between the last two written times
relative to u_s.
"""
import math
import os
import re
import sys


def read_ux(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s+(\d+)\s*\(", text)
    if not m:
        m = re.search(r"internalField\s+uniform\s+\(([^)]*)\)", text)
        raise SystemExit("uniform U in %s: the flow did not start" % path)
    n = int(m.group(1))
    body = text[m.end():]
    values = re.findall(r"\(([^()]*)\)", body)[:n]
    return [float(v.split()[0]) for v in values]


def times(case):
    found = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if t > 0 and os.path.isfile(os.path.join(case, d, "U")):
            found.append((t, d))
    return [d for _, d in sorted(found)]


def crossover(tauY, K, n, mu0):
    """gammaDot_c: mu_0 g = tau_y + K g^n (bisection; the root is unique)."""
    lo, hi = 0.0, 1.0
    while mu0*hi - tauY - K*hi**n < 0:
        hi *= 2
    for _ in range(200):
        mid = 0.5*(lo + hi)
        if mu0*mid - tauY - K*mid**n < 0:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)


def main():
    case = sys.argv[1]
    H, N, G, tauY, K, n, mu0 = (float(a) for a in sys.argv[2:9])
    N = int(N)
    written = times(case)
    if len(written) < 2:
        raise SystemExit("fewer than two written times in %s" % case)
    u = read_ux(os.path.join(case, written[-1], "U"))
    u0 = read_ux(os.path.join(case, written[-2], "U"))
    dy = H/N
    p = (n + 1)/n
    rateC = crossover(tauY, K, n, mu0)
    tauC = mu0*rateC
    if G*H <= tauC:
        raise SystemExit("the layer does not yield: G H <= tau_c")
    yC = H - tauC/G

    def sheared(y):
        s = G*(H - y) - tauY
        return n/(n + 1)*((G*H - tauY)**p - s**p)/(G*K**(1/n))

    def exact(y):
        if y <= yC:
            return sheared(y)
        return sheared(yC) + (tauC**2 - (G*(H - y))**2)/(2*G*mu0)

    us = exact(H)
    usIdeal = n/(n + 1)*(G*H - tauY)**p/(G*K**(1/n))
    profile = max(abs(u[i] - exact((i + 0.5)*dy)) for i in range(N))/us
    steady = max(abs(a - b) for a, b in zip(u, u0))/us
    usMeasured = u[-1]

    # Shear rate at the faces y = 0, dy, ..., (N-1) dy (the wall: half a cell)
    faces = [(0.0, u[0]/(0.5*dy))]
    faces += [((i + 1)*dy, (u[i + 1] - u[i])/dy) for i in range(N - 1)]
    # From the top down, the first face sheared faster than gammaDot_c: the
    # plug edge between it and the face above (linear in the shear rate)
    edge = None
    for j in range(len(faces) - 1, -1, -1):
        y, rate = faces[j]
        if abs(rate) > rateC:
            if j == len(faces) - 1:
                edge = y
            else:
                y1, r1 = faces[j + 1]
                edge = y + (y1 - y)*(abs(rate) - rateC)/(abs(rate) - abs(r1))
            break
    if edge is None:
        raise SystemExit("no face sheared faster than %g 1/s" % rateC)
    plugMeasured = H - edge
    plugExact = tauC/G

    print("time %s (previous %s)" % (written[-1], written[-2]))
    print("surface velocity %.6g m/s (top cell), analytic %.6g m/s"
          " (ideal, mu_0 infinite: %.6g m/s)" % (usMeasured, us, usIdeal))
    print("plug (shear rate < gammaDot_c = %.4g 1/s) %.5g m, analytic"
          " tau_c/G = %.5g m (ideal tau_y/G = %.5g m)"
          % (rateC, plugMeasured, plugExact, tauY/G))
    print("largest profile error %.4g of u_s, change over the last write %.3g"
          " of u_s" % (profile, steady))
    print("RESULT %.6g %.6g %.6g %.6g" % (
        abs(usMeasured - us)/us, abs(plugMeasured - plugExact), profile, steady))


if __name__ == "__main__":
    main()
