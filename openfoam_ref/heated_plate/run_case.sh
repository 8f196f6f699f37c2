#!/usr/bin/env bash
# Heated plate: uniform flow along a floor heated to 1000 K on 0.2 <= x <= 1.2 m (water at
# Pr = 0.0015), OpenFOAM reference for the thin-layer (slug-flow) heat transfer.
#   run_case.sh --mesh coarse|medium|fine [--u 1|3] [--wall slip|noslip] [--t-end T] [--resume]
#               [--map-from WORKDIR] [--max-co C] [--extract-only] [--no-vtk]
# --wall slip:   the flow is exactly uniform: U is prescribed and scalarTransportFoam solves the
#                steady temperature (--t-end = the maximum number of iterations, default 2000)
# --wall noslip: pimpleFoam (laminar) with the scalarTransport function object, marched to a
#                steady state (--t-end in seconds, default 4.5/U: three passages of the channel)
# --map-from:    (no slip) start from the latest fields of another run of the same U (mapFields);
#                --t-end then defaults to 1.5/U (one passage)
# --max-co:      (no slip) another Courant number than 1 (a time-step check, kept apart: work and
#                results directories get the suffix _co<C>)
# Normally called through openfoam_ref/run.sh, which sets up the environment.
# Work (scratch): $OF_WORK_ROOT/heated_plate-u<U>_<wall>-<mesh>/
# Results:        $OF_RESULTS_ROOT/heated_plate/u<U>_<wall>/<mesh>/{series.csv,q_local.csv,metrics.json}
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
OF_WORK_ROOT="${OF_WORK_ROOT:-$here/../work}"
OF_RESULTS_ROOT="${OF_RESULTS_ROOT:-$here/../results}"

MESH=""; U=1; WALL=slip; TEND=""; RESUME=0; EXTRACT_ONLY=0; VTK=1; MAPFROM=""; COSET=""
while [ $# -gt 0 ]; do
    case "$1" in
        --mesh) MESH="$2"; shift 2 ;;
        --u) U="$2"; shift 2 ;;
        --wall) WALL="$2"; shift 2 ;;
        --t-end) TEND="$2"; shift 2 ;;
        --resume|--continue) RESUME=1; shift ;;
        --extract-only) EXTRACT_ONLY=1; shift ;;
        --no-vtk) VTK=0; shift ;;
        --map-from) MAPFROM="$(cd "$2" && pwd)"; shift 2 ;;
        --max-co) COSET="$2"; shift 2 ;;
        -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
        *) echo "run_case.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
case "$MESH" in coarse|medium|fine) ;; *) echo "run_case.sh: --mesh coarse|medium|fine required" >&2; exit 2 ;; esac
case "$U" in 1|3) ;; *) echo "run_case.sh: --u must be 1 or 3 (m/s)" >&2; exit 2 ;; esac
case "$WALL" in slip|noslip) ;; *) echo "run_case.sh: --wall must be slip or noslip" >&2; exit 2 ;; esac

# water (the dam-break scenes' values, dam_break_cylinder/dam_break_case.py)
read -r NU KAPPA < <(cd "$here/../dam_break_cylinder" && python3 -c \
    "import dam_break_case as d; print(repr(d.NU_W), repr(d.KAPPA))")
if [ "$WALL" = slip ]; then
    APP=scalarTransportFoam; DDT=steadyState; DELTAT=1; ADJUST=no; MAXCO=1
    [ -z "$MAPFROM$COSET" ] || { echo "run_case.sh: --map-from, --max-co are for --wall noslip" >&2; exit 2; }
    TEND="${TEND:-2000}"; WRITECONTROL=timeStep; WRITEINT="$TEND"; FLOOR_U=slip
    T_TOL=1e-12; T_RESIDUAL=1e-10
else
    # Co 1: the steady state is the target (the coarse mesh at Co 0.5 is the check)
    APP=pimpleFoam; DDT=backward; DELTAT=1e-4; ADJUST=yes; MAXCO="${COSET:-1}"
    PASSAGES=$([ -n "$MAPFROM" ] && echo 1.5 || echo 4.5)
    TEND="${TEND:-$(python3 -c "print(repr($PASSAGES / $U))")}"; WRITECONTROL=adjustableRunTime
    WRITEINT=$(python3 -c "import math; t=float('$TEND'); print(repr(t / math.ceil(t / 0.5)))")
    FLOOR_U=noSlip; T_TOL=1e-9; T_RESIDUAL=1e-10
fi

variant="u${U}_$WALL"
work="$OF_WORK_ROOT/heated_plate-$variant-$MESH"
results="$OF_RESULTS_ROOT/heated_plate/$variant/$MESH"
if [ -n "$COSET" ]; then work="$work-co$COSET"; results="${results}_co$COSET"; fi

CASE_LABEL="heated_plate $variant $MESH"
# shellcheck source=../case_lib.sh
. "$here/../case_lib.sh"

if [ "$EXTRACT_ONLY" = 0 ]; then
  if ! resume_case "$work" "$work/constant/polyMesh" "$TEND" "$here/template"; then
    [ "$WALL" = slip ] && rm "$work/system/temperatureTransport" "$work/system/velocityProfiles"
    sed -i -e "s|@U@|$U|g" -e "s|@FLOOR_U@|$FLOOR_U|" "$work/0/U"
    sed -i -e "s|@NU@|$NU|" -e "s|@KAPPA@|$KAPPA|" "$work/constant/transportProperties"
    sed -i -e "s|@APPLICATION@|$APP|" -e "s|@ENDTIME@|$TEND|" -e "s|@DELTAT@|$DELTAT|" \
           -e "s|@ADJUST@|$ADJUST|" -e "s|@MAXCO@|$MAXCO|" -e "s|@WRITECONTROL@|$WRITECONTROL|" \
           -e "s|@WRITEINTERVAL@|$WRITEINT|" "$work/system/controlDict"
    [ -f "$work/system/temperatureTransport" ] && \
        sed -i -e "s|@KAPPA@|$KAPPA|" "$work/system/temperatureTransport"
    sed -i -e "s|@DDT@|$DDT|" "$work/system/fvSchemes"
    sed -i -e "s|@T_TOL@|$T_TOL|" -e "s|@T_RESIDUAL@|$T_RESIDUAL|" "$work/system/fvSolution"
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
  log=$(next_log "$APP")
  step "$APP to $([ "$WALL" = slip ] && echo "iteration" || echo "t =") $TEND (log: $work/$log)"
  rm -f run_complete
  run_tool "$log" "$APP"
  echo "$TEND" > run_complete
  if [ "$VTK" = 1 ]; then
      step "foamToVTK (latest time, scratch only)"
      run_tool log.foamToVTK foamToVTK -latestTime -fields '(U p T)'
  fi
  rm -rf postProcessing/uProfiles
fi
if [ "$WALL" = noslip ] && [ ! -d "$work/postProcessing/uProfiles" ]; then
    step "velocity profiles (latest time)"
    [ -f "$work/system/velocityProfiles" ] || cp "$here/template/system/velocityProfiles" "$work/system/"
    (cd "$work" && run_tool log.velocityProfiles postProcess -dict system/velocityProfiles \
        -latestTime -fields '(U)')
fi

step "extracting observables into $results"
mkdir -p "$results"
python3 "$here/extract.py" --work "$work" --out "$results" --u "$U" --wall "$WALL" --mesh "$MESH"
step "done"
