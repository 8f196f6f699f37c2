#!/usr/bin/env bash
# dam_break: interFoam reference of the plain dam break of SPEC §3 (cases/dam_break.toml, Martin
# & Moyce 1952; see ../README.md, "Plain dam break").  Usage (normally through openfoam_ref/run.sh):
#   openfoam_ref/run.sh dam_break --mesh coarse|medium|fine|smoke [--t-end T] [--resume]
#                       [--max-co C] [--no-vtk] [--extract-only]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exec python3 "$here/../dam_break_cylinder/run_dam_break.py" --case dam_break "$@"
