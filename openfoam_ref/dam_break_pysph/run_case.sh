#!/usr/bin/env bash
# dam_break_pysph: interFoam reference of the SPH `dam_break_pysph` case (cases/dam_break_pysph.toml,
# PySPH's dam_break_2d set-up, open top; see ../README.md, "PySPH dam break").  Usage (normally
# through openfoam_ref/run.sh):
#   openfoam_ref/run.sh dam_break_pysph --mesh coarse|medium|fine|smoke [--t-end T] [--resume]
#                       [--max-co C] [--no-vtk] [--extract-only] [--column W H]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exec python3 "$here/../dam_break_cylinder/run_dam_break.py" --case dam_break_pysph "$@"
