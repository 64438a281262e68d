#!/usr/bin/env python3
"""Period and decay of the fundamental shear mode of the elastic column.

    analyse.py PROBES_U H MODULUS RHO

PROBES_U is the probes output of U at the N cell centres of the block
(equally spaced, bottom to top). The fundamental mode of a column clamped at
y = 0 and free at y = H is sin(pi y / 2H); its amplitude
a(t) = 2/N sum_i u_x(y_i) sin(pi y_i / 2H) oscillates as cos(2 pi t / T) with
T = 4 H / c, c = sqrt(G/rho), G = k_em/2 (docs/elasticity.md).
Prints the measured period, the analytic one, the amplitude after two
periods relative to the start, and the largest amplitude of the odd-even
(checkerboard) mode sum_i (-1)^i u_i / N relative to the initial velocity.
"""
import math
import re
import sys


def main():
    path, H, modulus, rho = sys.argv[1], *map(float, sys.argv[2:5])
    ys, times, amps = [], [], []
    oddEven, u0 = 0.0, None
    for line in open(path):
        if line.startswith("#"):
            m = re.match(r"#\s+Probe\s+\d+\s+\(([^)]*)\)", line)
            if m:
                ys.append(float(m.group(1).split()[1]))
            continue
        parts = line.split(None, 1)
        if len(parts) < 2:
            continue
        vecs = re.findall(r"\(([^)]*)\)", parts[1])
        ux = [float(v.split()[0]) for v in vecs]
        n = len(ux)
        if u0 is None:
            u0 = max(abs(u) for u in ux)
        # amplitude of the odd-even (checkerboard) mode of the profile
        oddEven = max(oddEven, abs(sum((-1)**i*u for i, u in enumerate(ux)))/n)
        a = 2.0/n*sum(u*math.sin(math.pi*y/(2*H)) for u, y in zip(ux, ys))
        times.append(float(parts[0]))
        amps.append(a)

    G = modulus/2
    T = 4*H/math.sqrt(G/rho)
    # zero crossings by linear interpolation
    crossings = []
    for k in range(1, len(amps)):
        a0, a1 = amps[k-1], amps[k]
        if (a0 > 0) != (a1 > 0) and a0 != a1:
            t0, t1 = times[k-1], times[k]
            crossings.append(t0 + (t1 - t0)*a0/(a0 - a1))
    if len(crossings) < 3:
        print(f"only {len(crossings)} zero crossings")
        sys.exit(1)
    Tm = 2*(crossings[-1] - crossings[0])/(len(crossings) - 1)
    a0 = abs(amps[0])
    window = [abs(a) for t, a in zip(times, amps) if 1.75*T <= t <= 2.25*T]
    a2 = max(window) if window else float("nan")
    print(f"crossings {len(crossings)}")
    print(f"period measured {Tm:.6g} s analytic {T:.6g} s "
          f"error {abs(Tm - T)/T*100:.3f} %")
    print(f"amplitude start {a0:.6g} after two periods {a2:.6g} "
          f"decay {(1 - a2/a0)*100:.3f} %")
    print(f"odd-even mode: largest amplitude {oddEven/u0:.4g} of the initial velocity")
    print(f"RESULT {abs(Tm - T)/T:.6g} {1 - a2/a0:.6g} {oddEven/u0:.6g}")


main()
