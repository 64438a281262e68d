#!/bin/sh
# Re-tiling benchmark: prints times and quality of retileSurface and of CGAL's
# isotropic_remeshing on the same ~100k-triangle marching-tetrahedra surface.
# Usage: bench/retile/run.sh [BUILD_DIR] [TARGET_VERTICES] [CELLS]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-${CREVASSE_BUILD:-$here/../../build}}
bench="$build/bin/retileBench"
if [ ! -x "$bench" ]; then
    echo "Error: $bench not found: build the project first (./Allwmake or cmake --build $build)" >&2
    exit 1
fi
"$bench" "${2:-2000}" "${3:-72}"
