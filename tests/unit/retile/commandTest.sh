#!/bin/sh
# retileSurface and surfaceQuality from the command line: results, reproducibility,
# refused input (message, exit code 1, no output file).
# Usage: commandTest.sh RETILE_SURFACE SURFACE_QUALITY
set -u
retile=$1
quality=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# An octahedron: closed, Euler characteristic 2.
cat > octa.off <<'MESH'
OFF
6 8 0
1 0 0
-1 0 0
0 1 0
0 -1 0
0 0 1
0 0 -1
3 0 2 4
3 2 1 4
3 1 3 4
3 3 0 4
3 2 0 5
3 1 2 5
3 3 1 5
3 0 3 5
MESH

"$retile" octa.off a.off -vertices 40 -seed 5 > log.txt 2>&1 || fail "retileSurface exit code $?: $(cat log.txt)"
"$retile" octa.off b.off -vertices 40 -seed 5 > /dev/null 2>&1
cmp -s a.off b.off || fail "same seed gave different output"
"$quality" a.off -reference octa.off > q.txt 2>&1 || fail "surfaceQuality exit code $?"
grep -q "^vertices  *40$" q.txt || fail "not 40 vertices: $(cat q.txt)"
grep -q "^Euler characteristic  *2$" q.txt || fail "Euler characteristic changed: $(cat q.txt)"
grep -q "^non-manifold edges  *0$" q.txt || fail "non-manifold result"
grep -q "old vertices left    0" log.txt || fail "old vertices left: $(cat log.txt)"

expect_error() {   # expect_error PATTERN OUT command...
    pattern=$1; out=$2; shift 2
    "$@" > err.txt 2>&1
    code=$?
    [ "$code" -eq 1 ] || fail "$*: exit code $code, expected 1"
    grep -q "$pattern" err.txt || fail "$*: message lacks '$pattern': $(cat err.txt)"
    [ ! -e "$out" ] || fail "$*: wrote $out"
}

# Non-manifold: a third triangle on edge (0 2).
sed 's/^6 8 0$/7 9 0/' octa.off > nm.off
sed -i '8a 0.5 0.5 -0.3' nm.off
echo "3 0 2 6" >> nm.off
expect_error "non-manifold edge (0 2)" o1.off "$retile" nm.off o1.off -vertices 20
printf 'OFF\n0 0 0\n' > empty.off
expect_error "Error: " o2.off "$retile" empty.off o2.off -vertices 20
sed 's/^0 0 1$/nan 0 1/' octa.off > nan.off
expect_error "Error: nan.off" o3.off "$retile" nan.off o3.off -vertices 20
expect_error "at least 4" o4.off "$retile" octa.off o4.off -vertices 3
expect_error "per input triangle" o5.off "$retile" octa.off o5.off -vertices 100000
expect_error "not an integer" o6.off "$retile" octa.off o6.off -vertices many
expect_error "cannot open\|No such\|not found" o7.off "$retile" missing.off o7.off -vertices 20
printf '0 0 1\n2 2\n' > pts.txt
expect_error "pts.txt: line 2" o8.off "$retile" octa.off o8.off -vertices 20 -fixed pts.txt
printf '9 9 9\n' > far.txt
expect_error "fixed point 0" o9.off "$retile" octa.off o9.off -vertices 20 -fixed far.txt

"$retile" -help | grep -q "Usage: retileSurface" || fail "-help"
"$quality" -help | grep -q "Usage: surfaceQuality" || fail "-help"

[ "$failures" -eq 0 ] && echo "all command checks passed"
[ "$failures" -eq 0 ]
