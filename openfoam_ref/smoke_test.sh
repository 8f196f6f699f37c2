#!/usr/bin/env bash
# Smoke test of the OpenFOAM reference chain: the heated cylinder, coarse mesh, Re = 100, for
# 3 time units (about half a minute of CPU); the heated plate (slip floor, U = 3, coarse) and
# the heated cylinder in potential flow (Pe = 300, coarse), a few seconds each; in a temporary
# directory (the committed results are not touched). Checks that the outputs exist, that Cd is
# finite and positive, and that the two heat flows are within 1 % of their thin-layer answers
# (measured: -0.19 % and +0.17 %).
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
for args in "heated_plate --mesh coarse --u 3 --wall slip" "heated_cylinder_potential --mesh coarse --pe 300"; do
    # shellcheck disable=SC2086
    if ! "$here/run.sh" $args > "$tmp/run_${args%% *}.log" 2>&1; then
        cat "$tmp/run_${args%% *}.log"; echo "smoke_test: FAIL, run.sh $args failed"; exit 1
    fi
done
python3 - "$OF_RESULTS_ROOT" <<'PY'
import csv, json, math, os, sys
root = sys.argv[1]
res = os.path.join(root, "heated_plate", "u3_slip", "coarse")
m = json.load(open(os.path.join(res, "metrics.json")))
# thin-layer answer Q' = 2 k dT sqrt(L U / (pi kappa)), independent of extract.py
k, kappa = 1000 * 4180 * 1e-6 / 0.0015, 1e-6 / 0.0015
exact = 2 * k * 700 * math.sqrt(1.0 * 3.0 / (math.pi * kappa))
assert abs(m["q_total"] / exact - 1) < 0.01, f"heated plate q_total {m['q_total']} vs {exact}"
rows = list(csv.DictReader(open(os.path.join(res, "series.csv"))))
assert list(rows[0]) == ["t", "q_walls"], "series.csv header"
assert abs(float(rows[-1]["q_walls"]) / m["q_total"] - 1) < 1e-7, "series.csv ends at q_total"
ql = list(csv.DictReader(open(os.path.join(res, "q_local.csv"))))
assert len(ql) == m["cells_x_heated"] and list(ql[0]) == ["x", "q_wall"], "q_local.csv"
res = os.path.join(root, "heated_cylinder_potential", "pe300", "coarse")
c = json.load(open(os.path.join(res, "metrics.json")))
pe = 300.0
# (8/pi) sqrt(Pe/(2 pi)), raised by the channel's first-order image correction (D/H = 1/6)
nu_thin = 8 / math.pi * math.sqrt(pe / (2 * math.pi)) * math.sqrt(1 + math.pi ** 2 / (12 * 36))
assert abs(c["nu_mean"] / nu_thin - 1) < 0.01, f"potential-flow cylinder Nu {c['nu_mean']} vs {nu_thin}"
# q_0 = kappa A dT Nu / D, A the faces' area: pi D within 2e-4 on the coarse mesh
assert abs(c["q_0"] / (math.pi / pe * 700 * c["nu_mean"]) - 1) < 5e-4, "q_0 convention"
for name, cols in (("nu_local.csv", ["theta_deg", "nu"]), ("surface_speed.csv", ["theta_deg", "u_t"])):
    rows = list(csv.DictReader(open(os.path.join(res, name))))
    assert len(rows) == 96 and list(rows[0]) == cols, name
ut = {round(float(r["theta_deg"]), 3): float(r["u_t"]) for r in
      csv.DictReader(open(os.path.join(res, "surface_speed.csv")))}
top = min(ut, key=lambda t: abs(t - 90))
assert abs(ut[top] / 2 - 1.023) < 0.02, f"surface speed at the top {ut[top]}"
print(f"smoke_test: heated plate Q' {m['q_total']:.5g} W/m ({100 * (m['q_total'] / exact - 1):+.2f} %), "
      f"potential-flow cylinder Nu {c['nu_mean']:.4f} ({100 * (c['nu_mean'] / nu_thin - 1):+.2f} %)")
PY
echo "smoke_test: PASS in $(( $(date +%s) - start )) s"
