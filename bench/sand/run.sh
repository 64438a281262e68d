#!/bin/bash
#------------------------------------------------------------------------------
# Speed of the sand model: tutorials/sand/columnCollapse (90 x 30 cells) for a
# fixed number of fixed time steps, by interFoam (the same case: it ignores
# rheologyProperties) and by rigidPlasticInterFoam with rigidity and friction
# on. Prints the times and their ratio (target: at most 1.5).
#
#   bench/sand/run.sh [STEPS]        (default 400 steps of 2e-4 s)
#------------------------------------------------------------------------------
cd "$(dirname "$0")/../.." || exit 1
. etc/bashrc || exit 1
steps=${1:-400}
deltaT=2e-4
work=$(mktemp -d /tmp/benchSand.XXXXXX)
trap 'rm -rf "$work"' EXIT

prepare() {
    cp -r tutorials/sand/columnCollapse "$1"
    (
        cd "$1" || exit 1
        ./Allclean > /dev/null 2>&1
        . "$WM_PROJECT_DIR/bin/tools/RunFunctions"
        restore0Dir > /dev/null
        foamDictionary -entry adjustTimeStep -set no system/controlDict
        foamDictionary -entry deltaT -set $deltaT system/controlDict
        foamDictionary -entry endTime -set "$(python3 -c "print($steps*$deltaT)")" system/controlDict
        foamDictionary -entry writeControl -set timeStep system/controlDict
        foamDictionary -entry writeInterval -set $((steps + 1)) system/controlDict
        blockMesh && setFields
    ) > "$1.prepare.log" 2>&1 || { echo "preparation failed: $1.prepare.log"; exit 1; }
}

timeSolver() {  # timeSolver CASE SOLVER -> seconds (best of 2)
    local best=""
    for _ in 1 2
    do
        rm -rf "$1"/[1-9]* "$1"/0.[0-9]*
        local t0 t1
        t0=$(date +%s.%N)
        (cd "$1" && "$2" > "log.$2" 2>&1) || { echo "$2 failed: $1/log.$2" 1>&2; exit 1; }
        t1=$(date +%s.%N)
        best=$(python3 -c "t = $t1 - $t0; b = '$best'; print(min(t, float(b)) if b else t)")
    done
    echo "$best"
}

prepare "$work/interFoam"
prepare "$work/rigidPlastic"
tInter=$(timeSolver "$work/interFoam" interFoam)
tRigid=$(timeSolver "$work/rigidPlastic" rigidPlasticInterFoam)

printf '%-34s %10s\n' "solver (90x30 cells, $steps steps)" "time [s]"
printf '%-34s %10.2f\n' "interFoam" "$tInter"
printf '%-34s %10.2f\n' "rigidPlasticInterFoam (sand)" "$tRigid"
printf '%-34s %10.2f   (target <= 1.5)\n' "ratio" "$(python3 -c "print($tRigid/$tInter)")"
