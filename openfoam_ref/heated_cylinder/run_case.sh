#!/usr/bin/env bash
# Heated cylinder in a channel (SPEC 2.1), OpenFOAM reference.
#   run_case.sh --mesh coarse|medium|fine [--re 20|40|100] [--t-end T] [--resume]
#               [--map-from WORKDIR] [--max-co C] [--extract-only] [--no-vtk]
# --map-from: start from the latest fields of another run of the same Re (mapFields), without
#             the start-up kick (used for the fine meshes, to skip the start-up transient).
# Normally called through openfoam_ref/run.sh, which sets up the environment.
# Work (scratch): $OF_WORK_ROOT/heated_cylinder-re<RE>-<mesh>/
# Results:        $OF_RESULTS_ROOT/heated_cylinder/re<RE>/<mesh>/{series.csv,nu_local.csv,metrics.json,...}
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
OF_WORK_ROOT="${OF_WORK_ROOT:-$here/../work}"
OF_RESULTS_ROOT="${OF_RESULTS_ROOT:-$here/../results}"

MESH=""; RE=100; TEND=""; RESUME=0; EXTRACT_ONLY=0; VTK=1; MAPFROM=""; COSET="" 
while [ $# -gt 0 ]; do
    case "$1" in
        --mesh) MESH="$2"; shift 2 ;;
        --re) RE="$2"; shift 2 ;;
        --t-end) TEND="$2"; shift 2 ;;
        --resume|--continue) RESUME=1; shift ;;
        --extract-only) EXTRACT_ONLY=1; shift ;;
        --no-vtk) VTK=0; shift ;;
        --map-from) MAPFROM="$(cd "$2" && pwd)"; shift 2 ;;
        --max-co) COSET="$2"; shift 2 ;;
        -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
        *) echo "run_case.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
case "$MESH" in coarse|medium|fine) ;; *) echo "run_case.sh: --mesh coarse|medium|fine required" >&2; exit 2 ;; esac

# --- per-Reynolds-number settings ------------------------------------------------------------
# steady cases (Re 20, 40): time-accurate pimpleFoam run to a steady state at a larger Courant
# number; shedding (Re 100): Co 0.5, a start-up kick, statistics over whole shedding periods.
# Steady cases (Re 20, 40) use simpleFoam (SIMPLEC), the steady form of the same equations
# (pimpleFoam of v1912 has no local time stepping, and marching in time to the steady state costs
# about ten times more); --t-end is then the maximum number of iterations, and the run stops
# earlier when the residuals of p and U fall below 1e-7 and 1e-9. Re 100: pimpleFoam, Co 0.5,
# a start-up kick, statistics over whole shedding periods.
# (PIMPLE_STEADY=1 in the environment marches the steady cases with pimpleFoam instead.)
STEADY=0; MAXCO=0.5; NOUTER=1
case "$RE" in
    20)  DEF_TEND=8000; KICK=0; STEADY=1 ;;
    40)  DEF_TEND=8000; KICK=0; STEADY=1 ;;
    100) DEF_TEND=110; MAXCO=0.5; NOUTER=1; KICK=1 ;;
    *)   echo "run_case.sh: --re must be 20, 40 or 100" >&2; exit 2 ;;
esac
if [ "${PIMPLE_STEADY:-0}" = 1 ] && [ "$STEADY" = 1 ]; then STEADY=0; DEF_TEND=80; MAXCO=0.5; NOUTER=1; fi
if [ -n "$MAPFROM" ]; then
    KICK=0
    case "$RE" in 100) DEF_TEND=70 ;; *) [ "$STEADY" = 1 ] || DEF_TEND=40 ;; esac
fi
TEND="${TEND:-$DEF_TEND}"
# write interval: endTime must be a write time (10 time units, or fewer for short runs)
if [ "$STEADY" = 1 ]; then
    WRITEINT=1000
else
    WRITEINT=$(python3 -c "import math; t=float('$TEND'); print(repr(t / math.ceil(t / 10.0)))")
fi
NU=$(python3 -c "print(repr(1.0/$RE))")
KAPPA=$(python3 -c "print(repr(1.0/$RE/0.71))")

work="$OF_WORK_ROOT/heated_cylinder-re$RE-$MESH"
results="$OF_RESULTS_ROOT/heated_cylinder/re$RE/$MESH"
if [ "${PIMPLE_STEADY:-0}" = 1 ] && [ "$RE" != 100 ]; then
    work="$work-pimple"; results="${results}_pimpleFoam"
fi
if [ -n "$COSET" ]; then
    # time-step sensitivity: another Courant number, kept apart from the standard runs
    MAXCO="$COSET"; work="$work-co$COSET"; results="${results}_co$COSET"
fi

CASE_LABEL="heated_cylinder re$RE $MESH"
# shellcheck source=../case_lib.sh
. "$here/../case_lib.sh"

if [ "$EXTRACT_ONLY" = 0 ]; then
  if ! resume_case "$work" "$work/constant/polyMesh" "$TEND" "$here/template"; then
    if [ "$KICK" = 1 ]; then
        # start-up kick: the cylinder rotates (omega = 1, surface speed 0.5 U) for 0 <= t <= 3,
        # ramped to rest by t = 3.5; this breaks the symmetry so that shedding saturates early.
        CYL_U='        type            rotatingWallVelocity;\n        origin          (0 0 0);\n        axis            (0 0 1);\n        omega           table ((0 1) (3 1) (3.5 0) (1e6 0));\n        value           uniform (0 0 0);'
    else
        CYL_U='        type            noSlip;'
    fi
    if [ "$RE" = 100 ]; then
        # local wall gradient every 0.05 time units over the last 90 time units
        WS_START=$(python3 -c "print(max(0.0, $TEND - 90.0))"); WS_CONTROL=adjustableRunTime; WS_INTERVAL=0.05
    else
        WS_START=0; WS_CONTROL=writeTime; WS_INTERVAL=1
    fi
    if [ "$STEADY" = 1 ]; then
        cp "$work/system/fvSchemes.steady" "$work/system/fvSchemes"
        cp "$work/system/fvSolution.steady" "$work/system/fvSolution"
        sed -i -e "s|^application .*|application     simpleFoam;|" \
               -e "s|^adjustTimeStep .*|adjustTimeStep  no;|" "$work/system/controlDict"
        DELTAT=1
    else
        DELTAT=0.001
    fi
    rm -f "$work/system/"*.steady
    sed -i -e "s|@CYLINDER_U@|$CYL_U|" "$work/0/U"
    sed -i -e "s|@NU@|$NU|" "$work/constant/transportProperties"
    sed -i -e "s|@NOUTER@|$NOUTER|" "$work/system/fvSolution"
    sed -i -e "s|@ENDTIME@|$TEND|" -e "s|@DELTAT@|$DELTAT|" -e "s|@MAXCO@|$MAXCO|" \
           -e "s|@WRITEINTERVAL@|$WRITEINT|" -e "s|@KAPPA@|$KAPPA|" \
           -e "s|@WALLSAMPLE_START@|$WS_START|" -e "s|@WALLSAMPLE_CONTROL@|$WS_CONTROL|" \
           -e "s|@WALLSAMPLE_INTERVAL@|$WS_INTERVAL|" "$work/system/controlDict"
    check_filled "$work/0" "$work/constant" "$work/system"
    python3 "$here/make_mesh.py" --mesh "$MESH" --out "$work/system/blockMeshDict"
    cd "$work"
    step "blockMesh"; run_tool log.blockMesh blockMesh
    step "checkMesh"; run_tool log.checkMesh checkMesh
    if [ -n "$MAPFROM" ]; then
        step "mapFields from $MAPFROM (latest time)"
        run_tool log.mapFields mapFields "$MAPFROM" -sourceTime latestTime -consistent
        echo "$MAPFROM" > mapped_from.txt
    fi
  fi
  cd "$work"
  app=$(sed -n 's/^application *\([A-Za-z]*\);.*/\1/p' system/controlDict)
  log=$(next_log "$app")
  step "$app to t = $TEND (log: $work/$log)"
  rm -f run_complete
  run_tool "$log" "$app"
  echo "$TEND" > run_complete
  if [ "$VTK" = 1 ]; then
      step "foamToVTK (latest time, scratch only)"
      run_tool log.foamToVTK foamToVTK -latestTime -fields '(U p T)'
  fi
fi

step "extracting observables into $results"
mkdir -p "$results"
python3 "$here/extract.py" --work "$work" --out "$results" --re "$RE" --mesh "$MESH"
step "done"
