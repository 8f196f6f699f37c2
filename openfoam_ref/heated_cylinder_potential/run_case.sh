#!/usr/bin/env bash
# Heated cylinder in potential flow: a free-slip cylinder (D = 1, T = 1000) in a channel with
# free-slip side walls, uniform inflow U = 1, T = 300; the potential flow (potentialFoam), then
# the steady temperature (scalarTransportFoam), kappa = 1/Pe.
#   run_case.sh --mesh coarse|medium|fine [--pe 300|1000] [--t-end N] [--resume]
#               [--extract-only] [--no-vtk]
# --t-end: the maximum number of iterations of the steady temperature solve (default 2000).
# Normally called through openfoam_ref/run.sh, which sets up the environment.
# Work (scratch): $OF_WORK_ROOT/heated_cylinder_potential-pe<PE>-<mesh>/
# Results:        $OF_RESULTS_ROOT/heated_cylinder_potential/pe<PE>/<mesh>/
#                 {metrics.json,nu_local.csv,surface_speed.csv,convergence.csv}
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
OF_WORK_ROOT="${OF_WORK_ROOT:-$here/../work}"
OF_RESULTS_ROOT="${OF_RESULTS_ROOT:-$here/../results}"

MESH=""; PE=300; TEND=2000; RESUME=0; EXTRACT_ONLY=0; VTK=1
while [ $# -gt 0 ]; do
    case "$1" in
        --mesh) MESH="$2"; shift 2 ;;
        --pe) PE="$2"; shift 2 ;;
        --t-end) TEND="$2"; shift 2 ;;
        --resume|--continue) RESUME=1; shift ;;
        --extract-only) EXTRACT_ONLY=1; shift ;;
        --no-vtk) VTK=0; shift ;;
        -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
        *) echo "run_case.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
case "$MESH" in coarse|medium|fine) ;; *) echo "run_case.sh: --mesh coarse|medium|fine required" >&2; exit 2 ;; esac
case "$PE" in 300|1000) ;; *) echo "run_case.sh: --pe must be 300 or 1000" >&2; exit 2 ;; esac
case "$TEND" in ''|*[!0-9]*) echo "run_case.sh: --t-end must be a whole number of iterations" >&2; exit 2 ;; esac

KAPPA=$(python3 -c "print(repr(1.0 / $PE))")
NONORTH=10
# the channel x in [0, 10], y in [0, 6], axis (4, 3), and the wall grading for this Pe (case.py)
MESH_ARGS="$(python3 "$here/case.py" --mesh-args --pe "$PE")"

variant="pe$PE"
work="$OF_WORK_ROOT/heated_cylinder_potential-$variant-$MESH"
results="$OF_RESULTS_ROOT/heated_cylinder_potential/$variant/$MESH"

CASE_LABEL="heated_cylinder_potential $variant $MESH"
# shellcheck source=../case_lib.sh
. "$here/../case_lib.sh"

if [ "$EXTRACT_ONLY" = 0 ]; then
  if ! resume_case "$work" "$work/potential_done" "$TEND" "$here/template"; then
    sed -i -e "s|@KAPPA@|$KAPPA|" "$work/constant/transportProperties"
    sed -i -e "s|@ENDTIME@|$TEND|g" "$work/system/controlDict"
    sed -i -e "s|@NONORTH@|$NONORTH|" "$work/system/fvSolution"
    check_filled "$work/0" "$work/constant" "$work/system"
    # shellcheck disable=SC2086
    python3 "$here/../heated_cylinder/make_mesh.py" --mesh "$MESH" $MESH_ARGS \
        --out "$work/system/blockMeshDict"
    cd "$work"
    step "blockMesh"; run_tool log.blockMesh blockMesh
    step "checkMesh"; run_tool log.checkMesh checkMesh
    step "potentialFoam ($NONORTH non-orthogonal correctors)"
    run_tool log.potentialFoam.1 potentialFoam -writePhi -writephi
    # U = -grad(Phi) (Gauss linear) instead of potentialFoam's fvc::reconstruct(phi), which is
    # wrong on this mesh (potential_velocity.py); the temperature is carried by phi itself
    step "U = -grad(Phi)"
    run_tool log.gradPhi postProcess -func "grad(Phi)" -time 0 -fields '(Phi)'
    run_tool log.potentialVelocity python3 "$here/potential_velocity.py" .
    step "surface speed of the potential flow"
    run_tool log.surfaceSpeed postProcess -dict system/surfaceSpeed -time 0 -fields '(Phi U)'
    touch potential_done
  fi
  cd "$work"
  log=$(next_log scalarTransportFoam)
  step "scalarTransportFoam, at most $TEND iterations (log: $work/$log)"
  rm -f run_complete
  run_tool "$log" scalarTransportFoam
  echo "$TEND" > run_complete
  if [ "$VTK" = 1 ]; then
      step "foamToVTK (latest time, scratch only)"
      run_tool log.foamToVTK foamToVTK -latestTime -fields '(U T)'
  fi
fi

step "extracting observables into $results"
mkdir -p "$results"
python3 "$here/extract.py" --work "$work" --out "$results" --pe "$PE" --mesh "$MESH"
step "done"
