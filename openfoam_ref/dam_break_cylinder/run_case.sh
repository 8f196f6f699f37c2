#!/usr/bin/env bash
# dam_break_cylinder: interFoam reference of the SPEC §2.2-2.3 dam-break scene (see ../README.md,
# "Dam-break references").  Usage (normally through openfoam_ref/run.sh):
#   openfoam_ref/run.sh dam_break_cylinder --mesh coarse|medium|fine [--t-end T] [--resume]
#                       [--max-co C] [--no-vtk] [--extract-only] [--wet-alpha A]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exec python3 "$here/../dam_break_cylinder/run_dam_break.py" --case dam_break_cylinder "$@"
