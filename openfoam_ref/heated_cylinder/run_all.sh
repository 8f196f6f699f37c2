#!/usr/bin/env bash
# The heated-cylinder mesh study: Re = 20, 40, 100 on the coarse and medium meshes from rest,
# then the fine meshes started from the medium solutions (mapFields). Re-running continues where
# it stopped: finished runs are only re-extracted, interrupted ones resumed from their latest time.
#   openfoam_ref/heated_cylinder/run_all.sh [--only coarse|medium|fine] [--re RE]
# Long: run it in the background, e.g.
#   nohup openfoam_ref/heated_cylinder/run_all.sh > openfoam_ref/work/run_all.log 2>&1 &
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
run="$here/../run.sh"
work_root="${OF_WORK_ROOT:-$here/../work}"
ONLY=""; RES="20 40 100"
while [ $# -gt 0 ]; do
    case "$1" in
        --only) ONLY="$2"; shift 2 ;;
        --re) RES="$2"; shift 2 ;;
        *) echo "run_all.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
status=0
one() {  # one MESH RE [extra args]
    local mesh="$1" re="$2"; shift 2
    [ -n "$ONLY" ] && [ "$ONLY" != "$mesh" ] && return 0
    local w="$work_root/heated_cylinder-re$re-$mesh"
    if [ -e "$w/run_complete" ]; then
        "$run" heated_cylinder --mesh "$mesh" --re "$re" --extract-only "$@" || status=1
    elif [ -d "$w/constant/polyMesh" ]; then
        "$run" heated_cylinder --mesh "$mesh" --re "$re" --resume "$@" || status=1
    else
        "$run" heated_cylinder --mesh "$mesh" --re "$re" "$@" || status=1
    fi
}
for mesh in coarse medium; do
    for re in $RES; do one "$mesh" "$re"; done
done
for re in $RES; do
    src="$work_root/heated_cylinder-re$re-medium"
    if [ -e "$src/run_complete" ]; then
        one fine "$re" --map-from "$src"
    else
        echo "run_all.sh: medium Re $re not finished, fine Re $re skipped" >&2; status=1
    fi
done
exit $status
