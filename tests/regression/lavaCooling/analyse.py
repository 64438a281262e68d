#!/usr/bin/env python3
"""Analytic checks of the surface cooling of a still lava slab (test script
of lavaCooling). Modes:

  lumped LOG T0 TAMB TAU
      mean dense-phase temperature T(t) from the solver log against
      TAMB + (T0 - TAMB) exp(-t/TAU), TAU = rho c_p H / h
  radiation LOG T0 TAMB B
      against the closed form of rho c_p H dT/dt = -eps sigma (T^4 - Ta^4):
      t = B [F(T0) - F(T)] with F(T) = (ln((T-a)/(T+a)) - 2 atan(T/a))/(4a^3)
      and B = rho c_p H/(eps sigma)
  profile FIELD NX H DY T0 TAMB D HK TIME
      the cell temperatures at TIME against the semi-infinite solid cooled
      through a surface heat transfer coefficient (Carslaw & Jaeger 2.7):
      (T - T0)/(Ta - T0) = erfc(s) - exp(HK x + HK^2 D t) erfc(s + HK sqrt(D t)),
      s = x/(2 sqrt(D t)), x the depth below the surface, HK = h/k

  rigid TIME_DIR T_COLD T_HOT
      the lava cells (alpha > 0.5) below T_COLD and above T_HOT, and how
      many of each are rigid (field rigid): RESULT nCold nColdRigid nHot
      nHotRigid

Every mode also prints the bounds of T over the run (from the log) or the
field. Prints RESULT lines the test reads.
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)),
                                "..", "..", "..", "bin"))
from foamFields import FieldError, read_internal_field  # noqa: E402


def log_series(path):
    """(time, min, max, mean) per step from the solver log."""
    rows = []
    time = None
    pattern = re.compile(
        r"^Temperature: min (\S+) max (\S+) mean \(dense\) (\S+)")
    with open(path) as f:
        for line in f:
            if line.startswith("Time = "):
                time = float(line.split()[2])
            m = pattern.match(line)
            if m and time is not None:
                rows.append((time, float(m.group(1)), float(m.group(2)),
                             float(m.group(3))))
    if not rows:
        sys.exit("no temperature lines in " + path)
    return rows


def bounds(rows):
    return min(r[1] for r in rows), max(r[2] for r in rows)


def compare(rows, model, T0, Tamb, label):
    """Largest relative error of T - Tamb at a quarter, half and all of the
    run."""
    end = rows[-1][0]
    worst = 0.0
    for frac in (0.25, 0.5, 1.0):
        t, _, _, mean = min(rows, key=lambda r: abs(r[0] - frac*end))
        exact = model(t)
        err = abs((mean - Tamb)/(exact - Tamb) - 1)
        worst = max(worst, err)
        print("%s t = %.3f s: T = %.4f K, analytic %.4f K, error %.3f %%"
              % (label, t, mean, exact, 100*err))
    lo, hi = bounds(rows)
    print("bounds over the run: min %.12g max %.12g" % (lo, hi))
    print("RESULT %.6g %.12g %.12g" % (worst, lo, hi))


def radiation_time(T, T0, a, B):
    def F(x):
        return (math.log((x - a)/(x + a)) - 2*math.atan(x/a))/(4*a**3)
    return B*(F(T0) - F(T))


def radiation_temperature(t, T0, a, B):
    """Invert t(T) by bisection on (a, T0]."""
    lo, hi = a*(1 + 1e-12), T0
    for _ in range(200):
        mid = 0.5*(lo + hi)
        if radiation_time(mid, T0, a, B) > t:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)


def main():
    mode = sys.argv[1]
    if mode == "lumped":
        log, T0, Tamb, tau = sys.argv[2], *map(float, sys.argv[3:6])
        compare(log_series(log),
                lambda t: Tamb + (T0 - Tamb)*math.exp(-t/tau),
                T0, Tamb, "lumped")
    elif mode == "radiation":
        log, T0, Tamb, B = sys.argv[2], *map(float, sys.argv[3:6])
        compare(log_series(log),
                lambda t: radiation_temperature(t, T0, Tamb, B),
                T0, Tamb, "radiation")
    elif mode == "profile":
        field = sys.argv[2]
        nx = int(sys.argv[3])
        H, dy, T0, Tamb, D, hk, t = map(float, sys.argv[4:11])
        try:
            values = list(read_internal_field(field))
        except FieldError as err:
            sys.exit("%s: %s" % (field, err))
        ny = len(values)//nx
        sqrtDt = math.sqrt(D*t)
        worst = 0.0
        lo, hi = min(values), max(values)
        for j in range(ny):
            yc = (j + 0.5)*dy
            if yc > H:
                break
            T = sum(values[j*nx:(j + 1)*nx])/nx
            x = H - yc
            s = x/(2*sqrtDt)
            theta = (math.erfc(s)
                     - math.exp(hk*x + hk*hk*D*t)*math.erfc(s + hk*sqrtDt))
            exact = T0 + (Tamb - T0)*theta
            err = abs(T - exact)/(T0 - Tamb)
            worst = max(worst, err)
            if x < 4*sqrtDt:
                print("depth %.4f m: T = %.3f K, analytic %.3f K"
                      % (x, T, exact))
        print("largest error %.3f %% of T0 - Tamb; field bounds %.12g %.12g"
              % (100*worst, lo, hi))
        print("RESULT %.6g %.12g %.12g" % (worst, lo, hi))
    elif mode == "rigid":
        tdir, Tcold, Thot = sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
        try:
            alpha = list(read_internal_field(tdir + "/alpha.solid"))
            T = list(read_internal_field(tdir + "/T"))
            rigid = read_internal_field(tdir + "/rigid")
            cohesion = list(read_internal_field(tdir + "/cohesion"))
        except FieldError as err:
            sys.exit(str(err))
        if isinstance(rigid, tuple):
            rigid = [rigid[1]]*len(alpha)
        lava = [c for c in range(len(alpha)) if alpha[c] > 0.5]
        cold = [c for c in lava if T[c] < Tcold]
        hot = [c for c in lava if T[c] > Thot]
        coldRigid = sum(1 for c in cold if rigid[c] > 0.5)
        hotRigid = sum(1 for c in hot if rigid[c] > 0.5)
        print("lava below %g K: %d cells, %d rigid (cohesion %.4g..%.4g Pa)"
              % (Tcold, len(cold), coldRigid,
                 min(cohesion[c] for c in cold) if cold else 0,
                 max(cohesion[c] for c in cold) if cold else 0))
        print("lava above %g K: %d cells, %d rigid (cohesion %.4g..%.4g Pa)"
              % (Thot, len(hot), hotRigid,
                 min(cohesion[c] for c in hot) if hot else 0,
                 max(cohesion[c] for c in hot) if hot else 0))
        print("RESULT %d %d %d %d" % (len(cold), coldRigid, len(hot), hotRigid))
    else:
        sys.exit("unknown mode " + mode)


if __name__ == "__main__":
    main()
