#!/usr/bin/env bash
# Smoke test of the dam-break references: each of the three heated scenes on the very coarse
# `smoke` mesh (h = 0.05 m, 0.0125 m at the obstacles) to t = 0.62 s (just past t* = 2.43, so
# that one snapshot, its VTK and free-surface contour are written), and the plain dam break
# (`dam_break`, a/h = 10) to its end t = 0.3 s (a few seconds), in a temporary directory (the
# committed results are not touched). Checks the outputs, that heat enters the water, and that
# the plain front moves out and the water volume is kept.
#   openfoam_ref/dam_break_cylinder/smoke.sh [--keep]
# Exit codes: 0 pass, 1 fail, 77 OpenFOAM not installed (skipped).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ref="$(cd "$here/.." && pwd)"
if ! command -v blockMesh >/dev/null 2>&1 || ! command -v interFoam >/dev/null 2>&1; then
    echo "dam-break smoke: SKIPPED, OpenFOAM not installed (apt-get install -y openfoam)"
    exit 77
fi
tmp="$(mktemp -d -t thermosph-dam-smoke.XXXXXX)"
[ "${1:-}" = "--keep" ] || trap 'rm -rf "$tmp"' EXIT
export OF_WORK_ROOT="$tmp/work" OF_RESULTS_ROOT="$tmp/results"
for case in dam_break_cylinder dam_break_two_cylinders dam_break_cylinder_square; do
    start=$(date +%s)
    if ! "$ref/run.sh" "$case" --mesh smoke --t-end 0.62 > "$tmp/$case.log" 2>&1; then
        tail -n 30 "$tmp/$case.log"; echo "dam-break smoke: FAIL, $case: run.sh failed"; exit 1
    fi
    res="$OF_RESULTS_ROOT/$case/smoke"
    work="$OF_WORK_ROOT/$case-smoke"
    for f in series.csv series_steps.csv metrics.json free_surface_tstar_2.43.csv; do
        [ -s "$res/$f" ] || { echo "dam-break smoke: FAIL, $case: $res/$f missing or empty"; exit 1; }
    done
    ls "$work"/VTK/*/internal.vtu >/dev/null 2>&1 || \
        { echo "dam-break smoke: FAIL, $case: no VTK output in $work/VTK"; exit 1; }
    python3 - "$res" "$case" <<'PY'
import csv, json, math, sys
res, case = sys.argv[1], sys.argv[2]
m = json.load(open(res + "/metrics.json"))
rows = list(csv.DictReader(open(res + "/series.csv")))
nb = 1 if case == "dam_break_cylinder" else 2
cols = ["t", "t_star", "front_x"] + [c for b in range(nb) for c in ("fx_%d" % b, "fy_%d" % b)] \
    + ["q_%d" % b for b in range(nb)] + ["heat_content", "t_mean", "t_max"]
assert list(rows[0])[:len(cols)] == cols, ("series.csv header", list(rows[0]))
assert abs(float(rows[-1]["t"]) - 0.62) < 1e-6, "t_end"
assert all(math.isfinite(float(v)) for r in rows for v in r.values()), "non-finite values"
front = [float(r["front_x"]) for r in rows]
assert front[0] == 1.0 and front[-1] > 1.5, ("front_x", front[0], front[-1])
h = float(rows[-1]["heat_content"])
assert h > 0, "no heat entered the water"
assert 300 < float(rows[-1]["t_mean"]) < float(rows[-1]["t_max"]) <= 1000.5, "t_mean/t_max"
assert m["temperature_route"] == "water", ("temperature route", m["temperature_route"])
e = m["heat_balance_error"]
assert e is not None and abs(e) < 0.02, ("heat balance of the water", e)
assert m["heat_air_phase_max_fraction"] == 0.0, ("heat in the air phase", m["heat_air_phase_max_fraction"])
rm = m["temperature_routes"]["M"]
assert abs(rm["heat_balance_error_total"]) < 0.02, ("mixture route, total heat balance", rm)
surf = list(csv.DictReader(open(res + "/free_surface_tstar_2.43.csv")))
assert len(surf) > 20, "free surface contour"
print("dam-break smoke: %s cells %d, ExecutionTime %.1f s, front %.3f m, heat %.3g J/m, "
      "heat balance %+.2f %%" % (case, m["cells"], m["execution_time_s"], front[-1], h, 100 * e))
PY
    echo "dam-break smoke: $case ok in $(( $(date +%s) - start )) s"
done
start=$(date +%s)
if ! "$ref/run.sh" dam_break --mesh smoke > "$tmp/dam_break.log" 2>&1; then
    tail -n 30 "$tmp/dam_break.log"; echo "dam-break smoke: FAIL, dam_break: run.sh failed"; exit 1
fi
ls "$OF_WORK_ROOT"/dam_break-smoke/VTK/*/internal.vtu >/dev/null 2>&1 || \
    { echo "dam-break smoke: FAIL, dam_break: no VTK output"; exit 1; }
python3 - "$OF_RESULTS_ROOT/dam_break/smoke" <<'PY'
import csv, json, math, sys
res = sys.argv[1]
m = json.load(open(res + "/metrics.json"))
rows = list(csv.DictReader(open(res + "/series.csv")))
cols = ["t", "t_star", "front_x", "front_x_any_height", "water_area", "water_area_alpha_lt_half"]
assert list(rows[0]) == cols, ("series.csv header", list(rows[0]))
assert len(rows) == 61 and abs(float(rows[-1]["t"]) - 0.3) < 1e-9, ("writes every 0.005 s", len(rows))
assert all(math.isfinite(float(v)) for r in rows for v in r.values()), "non-finite values"
front = [float(r["front_x"]) for r in rows]
assert abs(front[0] - 0.146) < 1e-9 and front[-1] > 0.4, ("front_x", front[0], front[-1])
assert m["cells"] == 1200 and m["a_over_h"] == 10.0, (m["cells"], m["a_over_h"])
assert abs(m["water_volume_change"]) < 1e-4, ("water volume", m["water_volume_change"])
print("dam-break smoke: dam_break cells %d, ExecutionTime %.1f s, front %.3f m at t = 0.3 s"
      % (m["cells"], m["execution_time_s"], front[-1]))
PY
echo "dam-break smoke: dam_break ok in $(( $(date +%s) - start )) s"
echo "dam-break smoke: PASS"
