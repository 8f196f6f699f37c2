#!/usr/bin/env bash
# Smoke test of the OpenFOAM reference chain: the heated cylinder, coarse mesh, Re = 100, for
# 3 time units (about half a minute of CPU), in a temporary directory (the committed results
# are not touched). Checks that the outputs exist and that Cd is finite and positive.
#   openfoam_ref/smoke_test.sh [--keep]
# Exit codes: 0 pass, 1 fail, 77 OpenFOAM not installed (skipped).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if ! command -v blockMesh >/dev/null 2>&1 || ! command -v pimpleFoam >/dev/null 2>&1; then
    echo "smoke_test: SKIPPED, OpenFOAM not installed (apt-get install -y openfoam)"
    exit 77
fi
tmp="$(mktemp -d -t thermosph-of-smoke.XXXXXX)"
[ "${1:-}" = "--keep" ] || trap 'rm -rf "$tmp"' EXIT
export OF_WORK_ROOT="$tmp/work" OF_RESULTS_ROOT="$tmp/results"
start=$(date +%s)
if ! "$here/run.sh" heated_cylinder --mesh coarse --re 100 --t-end 3 > "$tmp/run.log" 2>&1; then
    cat "$tmp/run.log"; echo "smoke_test: FAIL, run.sh failed"; exit 1
fi
res="$OF_RESULTS_ROOT/heated_cylinder/re100/coarse"
work="$OF_WORK_ROOT/heated_cylinder-re100-coarse"
for f in "$res/series.csv" "$res/nu_local.csv" "$res/metrics.json"; do
    [ -s "$f" ] || { echo "smoke_test: FAIL, $f missing or empty"; exit 1; }
done
ls "$work"/VTK/*.vtk "$work"/VTK/*/*.vtk >/dev/null 2>&1 || \
    ls "$work"/VTK >/dev/null 2>&1 || { echo "smoke_test: FAIL, no VTK output"; exit 1; }
python3 - "$res" <<'PY'
import csv, json, math, sys
res = sys.argv[1]
m = json.load(open(res + "/metrics.json"))
cd = m["cd_mean"]
assert cd is not None and math.isfinite(cd) and cd > 0, f"cd_mean = {cd}"
assert math.isfinite(m["nu_mean"]) and m["nu_mean"] > 0, f"nu_mean = {m['nu_mean']}"
# the forces function object's pressure and viscous parts add up to forceCoeffs' Cd
parts = m["cd_pressure_mean"] + m["cd_viscous_mean"]
assert abs(parts - cd) <= 1e-6 * abs(cd), f"cd parts {parts} vs cd_mean {cd}"
rows = list(csv.DictReader(open(res + "/series.csv")))
assert len(rows) > 10 and list(rows[0])[:4] == ["t", "cd", "cl", "nu_mean"], "series.csv header"
assert all(math.isfinite(float(r["cd"])) and float(r["cd"]) > 0 for r in rows[5:]), "cd(t)"
assert abs(float(rows[-1]["t"]) - 3.0) < 1e-6, "t_end"
nl = list(csv.DictReader(open(res + "/nu_local.csv")))
assert len(nl) == 96 and all(float(r["nu"]) > 0 for r in nl), "nu_local.csv"
print(f"smoke_test: cd_mean = {cd:.4f}, nu_mean = {m['nu_mean']:.3f}, cells = {m['cells']}, "
      f"ExecutionTime = {m['execution_time_s']} s")
PY
echo "smoke_test: PASS in $(( $(date +%s) - start )) s"
