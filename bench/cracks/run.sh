#!/bin/bash
# Crack generator timing (thesis: 106k triangles took 8 minutes, 2k vertices under a minute).
# Usage: bench/cracks/run.sh [BUILD_DIR]   (default: build-cracks next to this repo's root)
# Jittered planar grids over the unit square, isotropic stress 1, toughness 0.9 x spacing,
# N_T = 150 iterations, eta = 6 splits per iteration, R = 10 relaxation steps.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build-cracks}
bench=$build/bin/crackBench
[ -x "$bench" ] || { echo "no $bench: build target crackBench first" >&2; exit 1; }

printf '%-24s %9s %8s %9s %9s %9s %7s %7s %9s %10s\n' case triangles points setup_s grow_s cpu_s splits cracks length target
row() {  # name cells stress target_seconds
    read -r tris pts setup grow cpu splits cracks length ends failed < <("$bench" "$2" 150 6 10 "$3" 0.9)
    total=$(awk -v a="$setup" -v b="$grow" 'BEGIN { printf "%.3f", a + b }')
    verdict=$(awk -v t="$total" -v c="$cpu" -v m="$4" 'BEGIN { print ((t < m) ? "met" : ((c < m) ? "cpu-met" : "MISSED")) }')
    printf '%-24s %9s %8s %9s %9s %9s %7s %7s %9s %10s\n' "$1" "$tris" "$pts" "$setup" "$grow" "$cpu" "$splits" "$cracks" "$length" "<$4s:$verdict"
}
row "2k vertices, isotropic" 45 isotropic 0.5
row "2k vertices, directional" 45 directional 0.5
row "100k tris, isotropic" 224 isotropic 10
row "100k tris, directional" 224 directional 10
echo "(setup_s + grow_s = wall time; cpu_s = process CPU time, which is what counts on a shared machine)"
