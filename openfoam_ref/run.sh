#!/usr/bin/env bash
# The one entry point for the OpenFOAM references:
#   openfoam_ref/run.sh CASE --mesh coarse|medium|fine [--t-end T] [--resume] [case options]
# Sets up the OpenFOAM environment and runs openfoam_ref/CASE/run_case.sh (see README.md).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/.." && pwd)"

usage() {
    echo "usage: openfoam_ref/run.sh CASE --mesh coarse|medium|fine [--t-end T] [--resume] [case options]" >&2
    echo "cases:" >&2
    for d in "$here"/*/run_case.sh; do
        [ -e "$d" ] && echo "  $(basename "$(dirname "$d")")" >&2
    done
    exit 2
}

[ $# -ge 1 ] || usage
case "$1" in -h|--help) usage ;; esac
CASE="${1%/}"; shift
script="$here/$CASE/run_case.sh"
[ -f "$script" ] || { echo "run.sh: no case '$CASE' ($script missing)" >&2; usage; }

# --- OpenFOAM environment (Debian package: binaries on PATH, data in /usr/share/openfoam)
if [ -z "${WM_PROJECT_DIR:-}" ] || [ ! -d "${WM_PROJECT_DIR}/etc" ]; then
    for d in /usr/share/openfoam /usr/lib/openfoam/openfoam* /opt/openfoam*; do
        if [ -d "$d/etc" ]; then WM_PROJECT_DIR="$d"; break; fi
    done
fi
if ! command -v blockMesh >/dev/null 2>&1 || [ -z "${WM_PROJECT_DIR:-}" ]; then
    echo "run.sh: OpenFOAM not found (need blockMesh on PATH and its etc/ folder)." >&2
    echo "        Debian/Ubuntu: apt-get update && apt-get install -y openfoam" >&2
    exit 3
fi
export WM_PROJECT_DIR
export WM_PROJECT=OpenFOAM
export WM_PROJECT_VERSION="${WM_PROJECT_VERSION:-v1912}"
export FOAM_ETC="$WM_PROJECT_DIR/etc"
export FOAM_SIGFPE="${FOAM_SIGFPE:-true}"
export FOAM_API="${FOAM_API:-1912}"
# no MPI: references run serially on a shared machine
export OF_REF_DIR="$here"
export OF_WORK_ROOT="${OF_WORK_ROOT:-$here/work}"
export OF_RESULTS_ROOT="${OF_RESULTS_ROOT:-$here/results}"
mkdir -p "$OF_WORK_ROOT"

cd "$repo"
exec nice -n "${OF_NICE:-10}" bash "$script" "$@"
