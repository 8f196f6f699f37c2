#!/usr/bin/env bash
# heat_pool: interFoam twin of the SPEC §3 heat problems "a pool whose floor is suddenly hot" and
# "thin films" (still water under air, floor at 1000 K from t = 0; see ../README.md, "Heated
# pool"), a scene of the dam-break machinery.  Usage (normally through openfoam_ref/run.sh):
#   openfoam_ref/run.sh heat_pool --mesh coarse|medium|fine|smoke|n2|n32 --variant pool|film
#                       [--t-end T] [--resume] [--max-dt DT] [--no-vtk] [--extract-only]
# --mesh nN: N cells across the water depth (any N); --max-dt: maxDeltaT in s (default 0.01).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exec python3 "$here/../dam_break_cylinder/run_dam_break.py" --case heat_pool "$@"
