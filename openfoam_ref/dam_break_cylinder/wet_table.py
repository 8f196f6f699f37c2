#!/usr/bin/env python3
"""The wet threshold A of the single-cylinder twin against SPH (standard library only).

    python3 openfoam_ref/dam_break_cylinder/wet_table.py [REPO_ROOT]
    python3 openfoam_ref/dam_break_cylinder/wet_table.py --faces WORK_DIR OUT_CSV

Markdown tables to stdout: for every interFoam run of dam_break_cylinder (the default A:
openfoam_ref/results/dam_break_cylinder/<mesh>/; other A: results/dam_break_cylinder_wet/
<mesh>_a<A>/; A from metrics.json) and the SPH runs
results/dam_break_cylinder{,_isothermal}_dx{0.02,0.01,0.005}/ (D/dx = 10, 20, 40; those found;
a run that ends early gives – after its end): T_mean - 300 K at the snapshot t*, the mean heat
flow into the cylinder over t* <= 8.90 and the heat-balance residual; the rise within each
window between the t*; the time mean of each body_wet.csv found (--faces) over the windows;
and, per window, the wet share and the heat per metre of wetted perimeter,
∫q_0 dt / (πD ∫share dt), of the interFoam runs (share of faces with alpha > A, the faces that
take heat there) and of the SPH runs with a near_wall.csv (wet_share,
analysis/near_wall.py).
--faces: from a run's work folder, the share of the cylinder's wall faces (patch body0, all
of one size h/4) whose cell holds alpha > FACE_ALPHAS at every field write, into OUT_CSV
(the flow, and so these shares, do not depend on A: the temperature is passive).
"""
import csv
import glob
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import dam_break_case as dbc  # noqa: E402
import dam_break_post as post  # noqa: E402

T_STARS = [2.43, 4.04, 5.82, 6.79, 8.90]
T_STAR_END = 8.90
MESHES = ["coarse", "medium", "fine"]
SPH = [("SPH carried", "dam_break_cylinder"), ("SPH isothermal", "dam_break_cylinder_isothermal")]
SPH_DX = [(10, "0.02"), (20, "0.01"), (40, "0.005")]
FACE_ALPHAS = [0.99, 0.5, 0.1, 0.01]


def patch_cells(case_dir, patch):
    """The cells next to the faces of a patch (constant/polyMesh/boundary and owner)."""
    import re
    text = open(os.path.join(case_dir, "constant/polyMesh/boundary")).read()
    m = re.search(r"\b%s\s*\{([^}]*)\}" % re.escape(patch), text)
    if not m:
        raise SystemExit("wet_table: no patch %s in %s/constant/polyMesh/boundary" % (patch, case_dir))
    n = int(re.search(r"nFaces\s+(\d+);", m.group(1)).group(1))
    start = int(re.search(r"startFace\s+(\d+);", m.group(1)).group(1))
    owner = post.read_label_list(os.path.join(case_dir, "constant/polyMesh/owner"))
    return owner[start:start + n]


def body_wet_fractions(case_dir, out_csv, patch="body0"):
    """Write t, t_star, wet_<A> (the share of the patch's faces whose cell holds
    alpha > A, A in FACE_ALPHAS) and alpha_mean (the mean alpha of the patch's cells, clipped to
    [0, 1]) at every field write of the run in case_dir."""
    cells = patch_cells(case_dir, patch)
    n = len(post.read_field(os.path.join(case_dir, "0/C")))
    cols = ["t", "t_star"] + ["wet_%g" % a for a in FACE_ALPHAS] + ["alpha_mean"]
    rows = []
    for t, d in post.time_dirs(case_dir):
        alpha = post.read_field(os.path.join(case_dir, d, "alpha.water"), n)
        row = {"t": t, "t_star": dbc.tstar_of_t(t)}
        for a in FACE_ALPHAS:
            row["wet_%g" % a] = sum(alpha[c] > a for c in cells) / len(cells)
        row["alpha_mean"] = sum(min(1.0, max(0.0, alpha[c])) for c in cells) / len(cells)
        rows.append(row)
    post.write_csv(out_csv, cols, rows)


def run_dirs(root, mesh):
    """[(A, folder, metrics)] of the committed interFoam runs on a mesh, A falling (the
    default A's in results/dam_break_cylinder/, the others' in results/dam_break_cylinder_wet/)."""
    res = os.path.join(root, "openfoam_ref/results")
    dirs = [os.path.join(res, "dam_break_cylinder", mesh)] + glob.glob(
        os.path.join(res, "dam_break_cylinder_wet", mesh + "_a*"))
    found = []
    for d in dirs:
        if os.path.isfile(os.path.join(d, "metrics.json")):
            m = json.load(open(os.path.join(d, "metrics.json")))
            found.append((m.get("wet_alpha", dbc.LEGACY_WET_ALPHA), d, m))
    return sorted(found, key=lambda x: -x[0])


def openfoam_runs(root):
    """[(mesh, A, metrics)] of the committed interFoam runs, coarse to fine, A falling."""
    return [(mesh, a, m) for mesh in MESHES for a, _, m in run_dirs(root, mesh)]


def openfoam_row(m):
    """T_mean - 300 K at T_STARS (None where the run stops short), mean q_0, balance residual."""
    at = m["at_t_star"]
    rise = [at["%.2f" % ts]["t_mean"] - dbc.T_REF if "%.2f" % ts in at else None for ts in T_STARS]
    done = m["t_star_end"] >= T_STAR_END - 1e-6
    return rise, m["q_0_mean"] if done else None, m["heat_balance_error"]


def sph_row(path):
    """The same from an SPH series.csv: t_mean linear in t* between rows (a run that ends
    short of a t* by less than 1e-3 gives its last row), mean q_0 = heat_supplied / t at
    t* = 8.90, residual (heat_content - heat_supplied) / heat_supplied there."""
    rows = _rows(path)
    rise = [None if v is None else v - dbc.T_REF for v in (_at(rows, "t_mean", ts) for ts in T_STARS)]
    supplied, heat = _at(rows, "heat_supplied", T_STAR_END), _at(rows, "heat_content", T_STAR_END)
    if supplied is None:  # a run that ends before t* = 8.90
        return rise, None, None
    t_end = min(dbc.t_of_tstar(T_STAR_END), rows[-1]["t"])
    return rise, supplied / t_end, (heat - supplied) / supplied


def _k(v):
    return "–" if v is None else "%.2f" % v


def main():
    if sys.argv[1:2] == ["--faces"]:
        if len(sys.argv) != 4:
            raise SystemExit("usage: wet_table.py --faces WORK_DIR OUT_CSV")
        body_wet_fractions(sys.argv[2], sys.argv[3])
        return
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(HERE))
    runs = openfoam_runs(root)
    print("| run | A | " + " | ".join("t* = %.2f" % ts for ts in T_STARS)
          + " | mean q_0 (MW/m), t* ≤ 8.90 | heat balance |")
    print("|---|---|" + "---|" * (len(T_STARS) + 2))
    windows = []
    for mesh, a, m in runs:
        rise, q, err = openfoam_row(m)
        windows.append(("interFoam %s" % mesh, "%g" % a, rise))
        print("| interFoam %s | %g | %s | %s | %+.3f %% |" % (
            mesh, a, " | ".join(_k(v) for v in rise), "–" if q is None else "%.2f" % (q / 1e6),
            100 * err))
    for label, case in SPH:
        for ddx, dx in SPH_DX:
            p = os.path.join(root, "results", "%s_dx%s" % (case, dx), "series.csv")
            if not os.path.isfile(p):
                continue
            rise, q, err = sph_row(p)
            windows.append(("%s, D/Δx = %d" % (label, ddx), "–", rise))
            print("| %s, D/Δx = %d | – | %s | %s | %s |" % (
                label, ddx, " | ".join(_k(v) for v in rise), "–" if q is None else "%.2f" % (q / 1e6),
                "–" if err is None else "%+.1e %%" % (100 * err)))
    print()
    print("Rise of T_mean (K) within each window of t*:")
    print()
    print("| run | A | " + " | ".join("%.2f–%.2f" % w for w in zip([0.0] + T_STARS[:-1], T_STARS))
          + " |")
    print("|---|---|" + "---|" * len(T_STARS))
    for label, a, rise in windows:
        inc = [None if r is None or p is None else r - p for p, r in zip([0.0] + rise[:-1], rise)]
        print("| %s | %s | %s |" % (label, a, " | ".join(_k(v) for v in inc)))
    # one body_wet.csv per mesh (the shares do not depend on A): that of the highest A holding one
    wet = []
    for mesh in MESHES:
        found = [os.path.join(d, "body_wet.csv") for _, d, _ in run_dirs(root, mesh)
                 if os.path.isfile(os.path.join(d, "body_wet.csv"))]
        wet += [(mesh, found[0])] if found else []
    if not wet:
        return
    print()
    print("Time mean, over each window of t*, of the share of the cylinder's wall faces whose "
          "cell holds alpha > %s (body_wet.csv):" % " / ".join("%g" % a for a in FACE_ALPHAS))
    print()
    print("| mesh | " + " | ".join("%.2f–%.2f" % w for w in zip([0.0] + T_STARS[:-1], T_STARS)) + " |")
    print("|---|" + "---|" * len(T_STARS))
    for mesh, p in wet:
        rows = _rows(p)
        cells = []
        for lo, hi in zip([0.0] + T_STARS[:-1], T_STARS):
            w = [r for r in rows if lo < r["t_star"] <= hi + 1e-6]
            cells.append("–" if not w or rows[-1]["t_star"] < hi - 1e-6 else " / ".join(
                "%.2f" % (sum(r["wet_%g" % a] for r in w) / len(w)) for a in FACE_ALPHAS))
        print("| %s | %s |" % (mesh, " | ".join(cells)))
    wetted_length_table(root, dict(wet))


def _rows(path):
    return [dict((k, float(v)) for k, v in r.items()) for r in csv.DictReader(open(path))]


def _at(rows, key, ts):
    """key linear in t* between rows (None outside them)."""
    for a, b in zip(rows[:-1], rows[1:]):
        if a["t_star"] <= ts <= b["t_star"]:
            w = (ts - a["t_star"]) / (b["t_star"] - a["t_star"]) if b["t_star"] > a["t_star"] else 0.0
            return a[key] + w * (b[key] - a[key])
    if rows and abs(rows[-1]["t_star"] - ts) < 1e-3:
        return rows[-1][key]
    return None


def window_mean(rows, key, lo, hi):
    """Time mean of key over lo <= t* <= hi (trapezoid on the rows and the interpolated ends;
    None when the rows do not cover the window)."""
    ends = [_at(rows, key, lo), _at(rows, key, hi)]
    if None in ends:
        return None
    pts = [(lo, ends[0])] + [(r["t_star"], r[key]) for r in rows if lo < r["t_star"] < hi] + [(hi, ends[1])]
    return sum(0.5 * (u[1] + v[1]) * (v[0] - u[0]) for u, v in zip(pts[:-1], pts[1:])) / (hi - lo)


def wetted_length_table(root, wet):
    """Wet share and heat per metre of wetted perimeter per window (see the module text): the
    heat is the rise of heat_content over the window (one body: the body's heat)."""
    perimeter = 2.0 * math.pi * dbc.R_CYL
    runs = []
    for mesh in MESHES:
        if mesh not in wet:
            continue
        shares = _rows(wet[mesh])
        for a, d, _ in run_dirs(root, mesh):
            if "wet_%g" % a in shares[0] and os.path.isfile(os.path.join(d, "series.csv")):
                runs.append(("interFoam %s, A = %g" % (mesh, a), _rows(os.path.join(d, "series.csv")),
                             shares, "wet_%g" % a))
    for ddx, dx in SPH_DX:
        d = os.path.join(root, "results", "dam_break_cylinder_isothermal_dx%s" % dx)
        if os.path.isfile(os.path.join(d, "near_wall.csv")):
            runs.append(("SPH isothermal, D/Δx = %d" % ddx, _rows(os.path.join(d, "series.csv")),
                         _rows(os.path.join(d, "near_wall.csv")), "wet_share"))
    if not runs:
        return
    print()
    print("Per window of t*: the cylinder's wet share (time mean; interFoam: faces whose cell "
          "holds alpha > A, the faces that take heat; SPH: wet_share of near_wall.csv) and the "
          "heat per metre of wetted perimeter, ΔQ / (2πR Δt share) (MW/m²):")
    print()
    print("| run | " + " | ".join("%.2f–%.2f" % w for w in zip([0.0] + T_STARS[:-1], T_STARS)) + " |")
    print("|---|" + "---|" * len(T_STARS))
    for label, q, shares, key in runs:
        cells = []
        for lo, hi in zip([0.0] + T_STARS[:-1], T_STARS):
            q0, q1, share = _at(q, "heat_content", lo), _at(q, "heat_content", hi), window_mean(shares, key, lo, hi)
            if None in (q0, q1, share):
                cells.append("–")
                continue
            span = dbc.t_of_tstar(hi) - dbc.t_of_tstar(lo)
            cells.append("%.2f, %s" % (share, "%.0f" % ((q1 - q0) / (perimeter * span * share) / 1e6)
                                       if share > 0 else "–"))
        print("| %s | %s |" % (label, " | ".join(cells)))


if __name__ == "__main__":
    main()
