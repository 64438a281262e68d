#!/bin/bash
#------------------------------------------------------------------------------
# Speed of the sand model: tutorials/sand/columnCollapse (90 x 30 cells) for a
# fixed number of fixed time steps, by interFoam (the same case: it ignores
# rheologyProperties) and by rigidPlasticInterFoam with rigidity and friction
# on. Prints the CPU and wall times and their ratios (target: at most 1.5).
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

timeSolver() {  # timeSolver CASE SOLVER -> "cpu wall" seconds (best of 2 each)
    # CPU time (user + system) is the figure on a shared machine, where the
    # wall time is the others' load; the wall time is printed beside it
    local bestCpu="" bestWall=""
    for _ in 1 2
    do
        rm -rf "$1"/[1-9]* "$1"/0.[0-9]*
        (cd "$1" && /usr/bin/time -o "time.$2" -f "%U %S %e" "$2" > "log.$2" 2>&1) \
            || { echo "$2 failed: $1/log.$2" 1>&2; exit 1; }
        read -r user sys wall < "$1/time.$2"
        read -r bestCpu bestWall < <(awk -v u="$user" -v s="$sys" -v w="$wall" -v bc="$bestCpu" -v bw="$bestWall" \
            'BEGIN { c = u + s; if (bc != "" && bc < c) c = bc; if (bw != "" && bw < w) w = bw; print c, w }')
    done
    echo "$bestCpu $bestWall"
}

prepare "$work/interFoam"
prepare "$work/rigidPlastic"
read -r cInter wInter < <(timeSolver "$work/interFoam" interFoam)
read -r cRigid wRigid < <(timeSolver "$work/rigidPlastic" rigidPlasticInterFoam)

printf '%-34s %9s %9s\n' "solver (90x30 cells, $steps steps)" "cpu [s]" "wall [s]"
printf '%-34s %9.2f %9.2f\n' "interFoam" "$cInter" "$wInter"
printf '%-34s %9.2f %9.2f\n' "rigidPlasticInterFoam (sand)" "$cRigid" "$wRigid"
printf '%-34s %9.2f %9.2f   (target <= 1.5; load %s)\n' "ratio" \
    "$(awk -v a="$cRigid" -v b="$cInter" 'BEGIN{print a/b}')" \
    "$(awk -v a="$wRigid" -v b="$wInter" 'BEGIN{print a/b}')" "$(cut -d' ' -f1 /proc/loadavg)"
