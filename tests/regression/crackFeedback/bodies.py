"""Rigid bodies per time step from a solver log with rigidity { report true; }.

    bodies.py LOG T1 T2 T3 ...

Prints, for each step, 'time nBodies' and at the given times the body centres
(x) in order; then 'minBodies maxBodies' over all steps and, at each given
time, the spread of the centres (largest x - smallest x)."""
import re
import sys


def read_steps(path):
    steps = []  # (time, [centre x of each body])
    time = None
    for line in open(path):
        m = re.match(r"^Time = (\S+)", line)
        if m:
            time = float(m.group(1))
            steps.append((time, []))
            continue
        m = re.match(r"^    body \d+: .* centre \(([^ ]+) ", line)
        if m and steps:
            steps[-1][1].append(float(m.group(1)))
    return steps


def main(argv):
    steps = [s for s in read_steps(argv[1]) if s[1]]
    if not steps:
        sys.exit("no rigid bodies reported in %s" % argv[1])
    counts = [len(c) for _, c in steps]
    print("bodies %d %d" % (min(counts), max(counts)))
    for wanted in argv[2:]:
        t = float(wanted)
        time, centres = min(steps, key=lambda s: abs(s[0] - t))
        print("spread %g %d %.9f" % (time, len(centres), max(centres) - min(centres)))


if __name__ == "__main__":
    main(sys.argv)
