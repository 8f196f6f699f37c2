#!/usr/bin/env bash
# heat_strip_surge: interFoam twin of cases/heat_strip_surge.toml (a shallow dam break surging
# over a floor strip at 1000 K, with the heated dam breaks' heat treatment; see ../README.md,
# "Strip surge"), a scene of the dam-break machinery.  Usage (normally through openfoam_ref/run.sh):
#   openfoam_ref/run.sh heat_strip_surge --mesh coarse|medium|fine|smoke [--t-end T] [--resume]
#                       [--max-co C] [--max-dt DT] [--no-vtk] [--extract-only]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exec python3 "$here/../dam_break_cylinder/run_dam_break.py" --case heat_strip_surge "$@"
