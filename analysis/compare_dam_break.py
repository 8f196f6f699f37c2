#!/usr/bin/env python3
"""Compare an SPH dam-break run with the OpenFOAM (interFoam) references (SPEC §2.2-2.3, §5).

    python3 analysis/compare_dam_break.py SPH_DIR [--ref openfoam_ref/results/<case>] [--out DIR]

SPH_DIR is a thermosph run directory: `series.csv` (t, t_star, front_x, fx_b, fy_b, q_b,
heat_content, t_mean, t_max, kinetic_energy, mass, max_speed, dt), `frames/*.vtu` (+ `frames.pvd`)
and `summary.json`. --ref is a reference case folder holding one folder per mesh
(`coarse/`, `medium/`, `fine/`, each with `series.csv`, `series_steps.csv`, `metrics.json` and
`free_surface_tstar_<t*>.csv`), or a single mesh folder; default
`openfoam_ref/results/<summary.json case>`. The finest mesh present is the reference; the
others are drawn too, so the plots carry the mesh-to-mesh spread.

What is compared (PNG plots and a Markdown table in --out, default SPH_DIR/compare_dam_break/;
the numbers also in compare_dam_break.json):
  * surge front x(t*) (same definition on both sides: the furthest water within FRONT_BAND =
    0.05 m of the floor; for particles max x + dx/2);
  * the free surface at each t* with an SPH frame and a reference contour: SPH free-surface
    particles (point field `free_surface` == 1 if the frame has it, else the topmost fluid
    particle of every column of width dx) against the OpenFOAM alpha = 0.5 point cloud, as
    the distance from each SPH surface particle to the nearest contour point (mean, 95th
    percentile) and the reverse (contour to particles; sensitive to the column fallback,
    which only sees upper surfaces);
  * force on each obstacle fx_b, fy_b (t*): peak values, and the rms difference on the common
    time interval (reference resampled at the SPH times);
  * heat flow q_b(t*), mean water temperature t_mean(t*), heat content, and the heat balance of
    each run: heat_content(t) - heat_content(0) against int sum_b q_b dt (trapezoidal).
The point-cloud distance is used instead of common.curve_distance because a free surface
that overturns is not a single-valued y(x).
"""
from __future__ import annotations

import argparse
import glob
import json
import math
import os
import re
import sys
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)
import common  # noqa: E402

G = 9.81
L_WY = 0.6
FRONT_BAND = 0.05
T_STAR_TOL = 0.03
FRONT_T_STARS = (0.5, 1.0, 1.5, 2.0)   # the surge reaches the right wall at t* ~ 2.4
MESH_ORDER = ["smoke", "coarse", "medium", "fine"]
OBSTACLES = {
    "dam_break_cylinder": [("cylinder", (1.5, 0.2))],
    "dam_break_two_cylinders": [("cylinder", (1.5, 0.2)), ("cylinder", (1.9, 0.2))],
    "dam_break_cylinder_square": [("cylinder", (1.5, 0.2)), ("square", (1.9, 0.2))],
}


def t_star(t):
    return np.asarray(t, dtype=float) * math.sqrt(G / L_WY)


# --------------------------------------------------------------------------------------------
# geometry helpers (tested on known answers)


def nearest_distances(a: np.ndarray, b: np.ndarray, chunk: int = 2048) -> np.ndarray:
    """For every point of a (N x 2), the distance to the nearest point of b (M x 2)."""
    a = np.asarray(a, dtype=float).reshape(-1, 2)
    b = np.asarray(b, dtype=float).reshape(-1, 2)
    if len(a) == 0 or len(b) == 0:
        return np.full(len(a), np.nan)
    out = np.empty(len(a))
    for i in range(0, len(a), chunk):
        d2 = ((a[i:i + chunk, None, :] - b[None, :, :]) ** 2).sum(axis=2)
        out[i:i + chunk] = np.sqrt(d2.min(axis=1))
    return out


def cloud_distance(a, b) -> Dict[str, float]:
    """Distance between two point clouds sampling curves: a -> b and b -> a nearest-point
    statistics (mean, p95, max) and the symmetric mean."""
    dab = nearest_distances(a, b)
    dba = nearest_distances(b, a)
    if len(dab) == 0 or len(dba) == 0:
        return {k: math.nan for k in ("mean", "p95", "max", "mean_ref_to_sph", "p95_ref_to_sph",
                                      "symmetric_mean")}
    return {"mean": float(np.mean(dab)), "p95": float(np.percentile(dab, 95)),
            "max": float(np.max(dab)), "mean_ref_to_sph": float(np.mean(dba)),
            "p95_ref_to_sph": float(np.percentile(dba, 95)),
            "symmetric_mean": 0.5 * float(np.mean(dab) + np.mean(dba)),
            "n_sph": int(len(dab)), "n_ref": int(len(dba))}


def front_from_particles(x, y, dx: float, band: float = FRONT_BAND, x_max: float = 3.0) -> float:
    """Surge front of a particle cloud: max x of the particles with y <= band, plus dx/2
    (the particle's half spacing: a full cell of water ends dx/2 beyond its centre)."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    sel = y <= band
    if not np.any(sel):
        return math.nan
    return float(min(np.max(x[sel]) + 0.5 * dx, x_max))


def front_from_cells(xc, yc, alpha, dx, band: float = FRONT_BAND, x_max: float = 3.0) -> float:
    """Surge front of a cell field (the definition of the OpenFOAM extraction, vectorised):
    max of x_c + (alpha_c - 0.5) dx_c over cells with alpha_c >= 0.5 and y_c <= band."""
    xc, yc, alpha = (np.asarray(v, dtype=float) for v in (xc, yc, alpha))
    dx = np.broadcast_to(np.asarray(dx, dtype=float), xc.shape)
    sel = (yc <= band) & (alpha >= 0.5)
    if not np.any(sel):
        return math.nan
    return float(min(np.max(xc[sel] + (np.minimum(alpha[sel], 1.0) - 0.5) * dx[sel]), x_max))


def column_top_particles(x, y, dx: float) -> np.ndarray:
    """Fallback free surface: the topmost particle of every column of width dx."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if len(x) == 0:
        return np.zeros((0, 2))
    col = np.floor(x / dx).astype(int)
    order = np.lexsort((-y, col))
    first = np.ones(len(order), bool)
    first[1:] = col[order][1:] != col[order][:-1]
    idx = order[first]
    return np.column_stack([x[idx], y[idx]])


def heat_balance(t, q_total, heat_content) -> Dict[str, float]:
    """Heat gained (heat_content(t_end) - heat_content(t_0)) against int q dt (trapezoid)."""
    t = np.asarray(t, dtype=float)
    q = np.asarray(q_total, dtype=float)
    h = np.asarray(heat_content, dtype=float)
    ok = np.isfinite(t) & np.isfinite(q) & np.isfinite(h)
    t, q, h = t[ok], q[ok], h[ok]
    if len(t) < 2:
        return {"gained": math.nan, "integral": math.nan, "error": math.nan}
    integral = float(np.sum(0.5 * (q[1:] + q[:-1]) * np.diff(t)))
    gained = float(h[-1] - h[0])
    err = (gained - integral) / integral if integral != 0 else math.nan
    return {"gained": gained, "integral": integral, "error": err}


def rms_difference(t_a, y_a, t_b, y_b) -> float:
    """rms of y_a - y_b on the common interval, y_b interpolated at the times of a."""
    t_a, y_a = np.asarray(t_a, float), np.asarray(y_a, float)
    t_b, y_b = np.asarray(t_b, float), np.asarray(y_b, float)
    lo, hi = max(t_a.min(), t_b.min()), min(t_a.max(), t_b.max())
    sel = (t_a >= lo) & (t_a <= hi)
    if not np.any(sel):
        return math.nan
    d = y_a[sel] - np.interp(t_a[sel], t_b, y_b)
    return float(np.sqrt(np.mean(d ** 2)))


# --------------------------------------------------------------------------------------------
# readers


def sph_frames(sph_dir: str) -> List[Tuple[float, str]]:
    pvd = os.path.join(sph_dir, "frames.pvd")
    if os.path.isfile(pvd):
        return common.read_pvd(pvd)
    out = []
    for f in sorted(glob.glob(os.path.join(sph_dir, "frames", "*.vtu"))):
        t = _vtu_time(f)
        if t is not None:
            out.append((t, f))
    return sorted(out)


def _vtu_time(path: str) -> Optional[float]:
    try:
        import meshio
        m = meshio.read(path)
        for k in ("TIME", "time", "t"):
            if k in m.field_data:
                return float(np.ravel(m.field_data[k])[0])
    except Exception:
        pass
    nums = re.findall(r"[-+]?\d+\.\d+(?:[eE][-+]?\d+)?", os.path.basename(path))
    return float(nums[-1]) if nums else None


def read_frame(path: str) -> Dict[str, np.ndarray]:
    """Fluid particles of an SPH frame: x, y, and free_surface (None when absent)."""
    f = common.read_frame(path)
    fl = f["fluid"]
    out = {"x": f["x"][fl], "y": f["y"][fl], "free_surface": f["free_surface"][fl] if "free_surface" in f else None}
    if "temperature" in f:
        out["temperature"] = f["temperature"][fl]
    return out


def estimate_dx(x, y) -> float:
    """Median nearest-neighbour spacing of a particle cloud (subsampled)."""
    p = np.column_stack([x, y])
    if len(p) < 2:
        return math.nan
    rng = np.random.default_rng(0)
    sub = p[rng.choice(len(p), size=min(400, len(p)), replace=False)]
    d2 = ((sub[:, None, :] - p[None, :, :]) ** 2).sum(axis=2)
    d2[d2 == 0] = np.inf
    return float(np.median(np.sqrt(d2.min(axis=1))))


def reference_meshes(ref: str) -> List[Tuple[str, str]]:
    """(mesh name, folder) of the reference meshes, coarse to fine."""
    if os.path.isfile(os.path.join(ref, "series.csv")):
        return [(os.path.basename(os.path.normpath(ref)), ref)]
    found = [(m, os.path.join(ref, m)) for m in MESH_ORDER
             if os.path.isfile(os.path.join(ref, m, "series.csv"))]
    others = sorted(d for d in os.listdir(ref) if os.path.isfile(os.path.join(ref, d, "series.csv"))
                    and d not in MESH_ORDER) if os.path.isdir(ref) else []
    return found + [(d, os.path.join(ref, d)) for d in others]


def read_reference(folder: str) -> dict:
    s = common.read_series(os.path.join(folder, "series.csv"))
    steps_path = os.path.join(folder, "series_steps.csv")
    steps = common.read_series(steps_path) if os.path.isfile(steps_path) else s
    surf = {}
    for f in glob.glob(os.path.join(folder, "free_surface_tstar_*.csv")):
        ts = float(re.search(r"tstar_([\d.]+)\.csv$", f).group(1))
        d = common.read_csv(f)
        surf[ts] = np.column_stack([d["x"], d["y"]]) if len(d.get("x", [])) else np.zeros((0, 2))
    mpath = os.path.join(folder, "metrics.json")
    metrics = common.read_json(mpath) if os.path.isfile(mpath) else {}
    return {"series": s, "steps": steps, "surfaces": surf, "metrics": metrics}


def n_bodies(series: Dict[str, np.ndarray]) -> int:
    n = 0
    while "fx_%d" % n in series:
        n += 1
    return n


# --------------------------------------------------------------------------------------------
# the comparison


def _tstar_of(series):
    return series["t_star"] if "t_star" in series else t_star(series["t"])


def _interp_at(ts_grid, ts, y):
    return float(np.interp(ts, ts_grid, y)) if ts_grid.min() <= ts <= ts_grid.max() else math.nan


def compare(sph_dir: str, ref: Optional[str] = None, out: Optional[str] = None,
            plots: bool = True) -> dict:
    summary = {}
    sp = os.path.join(sph_dir, "summary.json")
    if os.path.isfile(sp):
        summary = common.read_json(sp)
    case = summary.get("case", "")
    case = os.path.splitext(os.path.basename(str(case)))[0]
    if ref is None:
        ref = os.path.join(os.path.dirname(HERE), "openfoam_ref", "results", case)
    out = out or os.path.join(sph_dir, "compare_dam_break")
    os.makedirs(out, exist_ok=True)
    meshes = reference_meshes(ref)
    if not meshes:
        raise SystemExit("compare_dam_break: no reference series.csv under %s" % ref)
    refs = [(name, read_reference(folder)) for name, folder in meshes]
    rname, rdat = refs[-1]
    sph = common.read_series(os.path.join(sph_dir, "series.csv"))
    sph_ts = _tstar_of(sph)
    nb = max(1, min(n_bodies(sph), n_bodies(rdat["series"])))
    if not case:
        case = {1: "dam_break_cylinder"}.get(nb, "")
    obstacles = OBSTACLES.get(case, OBSTACLES["dam_break_cylinder"] if nb == 1 else [])

    result = {"sph_dir": common.repo_path(sph_dir), "reference": common.repo_path(ref),
              "reference_mesh": rname, "meshes": [n for n, _ in refs], "case": case}

    # ---- front
    snaps = sorted(rdat["surfaces"]) or [2.43, 4.04, 5.82, 6.79]
    front = []
    for ts in sorted(set(FRONT_T_STARS) | set(snaps)):
        row = {"t_star": ts, "sph": _interp_at(sph_ts, ts, sph["front_x"]) if "front_x" in sph
               else math.nan}
        for name, d in refs:
            row[name] = _interp_at(_tstar_of(d["series"]), ts, d["series"]["front_x"])
        row["diff"] = row["sph"] - row[rname]
        front.append(row)
    result["front"] = front

    # ---- free surfaces
    frames = sph_frames(sph_dir)
    surfaces = []
    for ts in snaps:
        if ts not in rdat["surfaces"] or not frames:
            continue
        ft = [(abs(t_star(t) - ts), t, f) for t, f in frames]
        dts, t_frame, fpath = min(ft)
        if dts > T_STAR_TOL:
            continue
        fr = read_frame(fpath)
        dx = float(summary.get("dx") or estimate_dx(fr["x"], fr["y"]))
        if fr["free_surface"] is not None:
            pts = np.column_stack([fr["x"][fr["free_surface"]], fr["y"][fr["free_surface"]]])
            how = "free_surface field"
        else:
            pts = column_top_particles(fr["x"], fr["y"], dx)
            how = "column tops"
        dist = cloud_distance(pts, rdat["surfaces"][ts])
        dist.update({"t_star": ts, "frame": os.path.basename(fpath), "t_star_frame": float(t_star(t_frame)),
                     "surface_particles": how, "dx": dx,
                     "front_from_frame": front_from_particles(fr["x"], fr["y"], dx)})
        # mesh-to-mesh spread of the reference contour itself
        for name, d in refs[:-1]:
            if ts in d["surfaces"] and len(d["surfaces"][ts]) and len(rdat["surfaces"][ts]):
                dist["ref_%s_to_%s" % (name, rname)] = float(
                    np.mean(nearest_distances(d["surfaces"][ts], rdat["surfaces"][ts])))
        surfaces.append(dist)
        if plots:
            _plot_surface(os.path.join(out, "surface_tstar_%.2f.png" % ts), ts, pts, fr,
                          refs, obstacles)
    result["surfaces"] = surfaces

    # ---- forces and heat
    bodies = []
    for b in range(nb):
        row = {"body": b}
        for comp in ("fx", "fy", "q"):
            c = "%s_%d" % (comp, b)
            if c not in sph or c not in rdat["steps"]:
                continue
            rs = rdat["steps"]
            i = int(np.nanargmax(np.abs(sph[c])))
            j = int(np.nanargmax(np.abs(rs[c])))
            row["peak_%s_sph" % comp] = float(sph[c][i])
            row["peak_%s_sph_t_star" % comp] = float(sph_ts[i])
            row["peak_%s_ref" % comp] = float(rs[c][j])
            row["peak_%s_ref_t_star" % comp] = float(_tstar_of(rs)[j])
            row["rms_diff_%s" % comp] = rms_difference(sph_ts, sph[c], _tstar_of(rs), rs[c])
            # both over the time both cover
            rts = _tstar_of(rs)
            lo, hi = max(float(np.min(sph_ts)), float(np.min(rts))), min(float(np.max(sph_ts)), float(np.max(rts)))
            row["mean_%s_sph" % comp] = common.time_average(sph_ts, sph[c], lo, hi)
            row["mean_%s_ref" % comp] = common.time_average(rts, rs[c], lo, hi)
        bodies.append(row)
    result["bodies"] = bodies

    heat = {}
    for name, series in [("sph", sph)] + [(n, d["steps"]) for n, d in refs]:
        qs = [series["q_%d" % b] for b in range(nb) if "q_%d" % b in series]
        if qs and "heat_content" in series:
            hb = heat_balance(series["t"], np.sum(qs, axis=0), series["heat_content"])
            tm = series.get("t_mean")
            hb["t_mean_end"] = float(tm[-1]) if tm is not None else math.nan
            heat[name] = hb
    result["heat_balance"] = heat
    tm_rows = []
    for ts in snaps:
        row = {"t_star": ts}
        row["sph"] = _interp_at(sph_ts, ts, sph["t_mean"]) if "t_mean" in sph else math.nan
        row[rname] = _interp_at(_tstar_of(rdat["series"]), ts, rdat["series"]["t_mean"])
        tm_rows.append(row)
    result["t_mean"] = tm_rows
    result["heat_windows"] = heat_windows(sph, [(n, d["steps"]) for n, d in refs], nb, snaps)

    if plots:
        _plot_series(out, sph, refs, nb)
    with open(os.path.join(out, "compare_dam_break.json"), "w") as f:
        json.dump(result, f, indent=1, default=_json_default)
    with open(os.path.join(out, "compare_dam_break.md"), "w") as f:
        f.write(markdown(result))
    return result


def window_heat(t, q, t0: float, t1: float) -> float:
    """∫ q dt over [t0, t1] (trapezoid, the ends interpolated): the heat a body gave the water
    in that window (J/m); NaN where the series does not cover it."""
    t, q = np.asarray(t, dtype=float), np.asarray(q, dtype=float)
    if len(t) < 2 or t0 < t[0] - 1e-9 or t1 > t[-1] + 1e-9:
        return math.nan
    return common.time_average(t, q, t0, t1) * (t1 - t0)


def heat_windows(sph, refs, nb: int, snaps) -> List[dict]:
    """Per body, the heat into the water between consecutive t* of `snaps` (the first window from
    the start of each series), for SPH and each reference mesh: where in time the two solvers'
    heat uptakes part."""
    edges = [0.0] + sorted(snaps)
    runs = [(name, series, _tstar_of(series)) for name, series in [("sph", sph)] + list(refs)]
    rows = []
    for b in range(nb):
        c = "q_%d" % b
        for a, e in zip(edges[:-1], edges[1:]):
            row = {"body": b, "t_star_from": a, "t_star_to": e}
            for name, series, ts in runs:
                if c not in series:
                    continue
                # the first window starts with the series; the ends allow for rounding of t*
                tol = 1e-6 * max(1.0, e)
                ta = float(series["t"][0]) if a == 0.0 else (float(np.interp(a, ts, series["t"])) if a >= ts[0] - tol else math.nan)
                tb = float(np.interp(e, ts, series["t"])) if e <= ts[-1] + tol else math.nan
                row[name] = window_heat(series["t"], series[c], ta, tb) if math.isfinite(ta + tb) else math.nan
            rows.append(row)
    return rows


def _json_default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    raise TypeError(type(o))


def _fmt(v, spec=".4g"):
    try:
        if v is None or not math.isfinite(float(v)):
            return "–"
    except (TypeError, ValueError):
        return str(v)
    return format(float(v), spec)


def markdown(r: dict) -> str:
    ref = r["reference_mesh"]
    lines = ["# Dam break: SPH against OpenFOAM (%s)" % (r.get("case") or "?"), "",
             "SPH run: `%s`  " % r["sph_dir"],
             "Reference: `%s` (meshes %s; the finest, **%s**, is the reference)" % (
                 r["reference"], ", ".join(r["meshes"]), ref), ""]
    lines += ["## Surge front x (m)", "",
              "| t* | SPH | " + " | ".join("OpenFOAM %s" % m for m in r["meshes"]) + " | SPH − ref |",
              "|---|---|" + "---|" * len(r["meshes"]) + "---|"]
    for row in r["front"]:
        lines.append("| %.2f | %s | %s | %s |" % (row["t_star"], _fmt(row["sph"]),
                     " | ".join(_fmt(row.get(m)) for m in r["meshes"]), _fmt(row["diff"], "+.3g")))
    lines += ["", "## Free surface: SPH surface particles to the OpenFOAM α = 0.5 contour (m)", "",
              "| t* | frame t* | surface particles | mean | p95 | max | contour→SPH mean | "
              "reference mesh spread |", "|---|---|---|---|---|---|---|---|"]
    for s in r["surfaces"]:
        spread = ", ".join("%s: %s" % (k[4:].split("_to_")[0], _fmt(v, ".3g"))
                           for k, v in s.items() if k.startswith("ref_"))
        lines.append("| %.2f | %.3f | %s | %s | %s | %s | %s | %s |" % (
            s["t_star"], s["t_star_frame"], s["surface_particles"], _fmt(s["mean"], ".3g"),
            _fmt(s["p95"], ".3g"), _fmt(s["max"], ".3g"), _fmt(s["mean_ref_to_sph"], ".3g"),
            spread or "–"))
    if not r["surfaces"]:
        lines.append("| – | no SPH frame within Δt* = %.2f of a reference contour | | | | | | |"
                     % T_STAR_TOL)
    lines += ["", "## Obstacles (force N/m, heat flow W/m)", "",
              "| body | quantity | peak SPH (t*) | peak ref (t*) | mean SPH | mean ref | rms diff |",
              "|---|---|---|---|---|---|---|"]
    for b in r["bodies"]:
        for comp in ("fx", "fy", "q"):
            if "peak_%s_sph" % comp not in b:
                continue
            lines.append("| %d | %s | %s (%.2f) | %s (%.2f) | %s | %s | %s |" % (
                b["body"], comp, _fmt(b["peak_%s_sph" % comp]), b["peak_%s_sph_t_star" % comp],
                _fmt(b["peak_%s_ref" % comp]), b["peak_%s_ref_t_star" % comp],
                _fmt(b["mean_%s_sph" % comp]), _fmt(b["mean_%s_ref" % comp]),
                _fmt(b["rms_diff_%s" % comp])))
    lines += ["", "## Heat balance (heat gained by the water vs ∫ Σ q_b dt, J/m)", "",
              "| run | gained | ∫ Σq dt | error | t_mean at end (K) |", "|---|---|---|---|---|"]
    for name, h in r["heat_balance"].items():
        lines.append("| %s | %s | %s | %s | %s |" % (name, _fmt(h["gained"]), _fmt(h["integral"]),
                     _fmt(100 * h["error"] if math.isfinite(h["error"]) else math.nan, "+.2f") + " %",
                     _fmt(h["t_mean_end"], ".5g")))
    if r.get("heat_windows"):
        lines += ["", "## Heat into the water per window of t* (J/m)", "",
                  "| body | t* | SPH | " + " | ".join("OpenFOAM %s" % m for m in r["meshes"]) + " | SPH / ref |",
                  "|---|---|---|" + "---|" * len(r["meshes"]) + "---|"]
        for w in r["heat_windows"]:
            ratio = w.get("sph", math.nan) / w[ref] if w.get(ref) else math.nan
            lines.append("| %d | %.2f–%.2f | %s | %s | %s |" % (
                w["body"], w["t_star_from"], w["t_star_to"], _fmt(w.get("sph")),
                " | ".join(_fmt(w.get(m)) for m in r["meshes"]), _fmt(ratio, ".3f")))
    lines += ["", "## Mean water temperature (K)", "", "| t* | SPH | OpenFOAM %s |" % ref, "|---|---|---|"]
    for row in r["t_mean"]:
        lines.append("| %.2f | %s | %s |" % (row["t_star"], _fmt(row["sph"], ".6g"), _fmt(row[ref], ".6g")))
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------------------------
# plots


def _mpl():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _draw_obstacles(ax, obstacles):
    import matplotlib.patches as mp
    for kind, (xc, yc) in obstacles:
        if kind == "cylinder":
            ax.add_patch(mp.Circle((xc, yc), 0.1, color="0.4", zorder=3))
        else:
            ax.add_patch(mp.Rectangle((xc - 0.1, yc - 0.1), 0.2, 0.2, color="0.4", zorder=3))


def _plot_surface(path, ts, pts, frame, refs, obstacles):
    plt = _mpl()
    fig, ax = plt.subplots(figsize=(9, 6.2))
    ax.plot(frame["x"], frame["y"], ".", ms=1, color="0.8", label="SPH fluid particles")
    for name, d in refs:
        if ts in d["surfaces"] and len(d["surfaces"][ts]):
            c = d["surfaces"][ts]
            ax.plot(c[:, 0], c[:, 1], ".", ms=2, label="OpenFOAM α = 0.5 (%s)" % name)
    if len(pts):
        ax.plot(pts[:, 0], pts[:, 1], "k.", ms=3, label="SPH surface particles")
    _draw_obstacles(ax, obstacles)
    ax.set_xlim(0, 3)
    ax.set_ylim(0, 2)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("free surface at t* = %.2f" % ts)
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _plot_series(out, sph, refs, nb):
    plt = _mpl()
    sts = _tstar_of(sph)

    def panel(fname, cols, ylabel, use_steps=True):
        fig, axes = plt.subplots(len(cols), 1, figsize=(8, 2.8 * len(cols)), squeeze=False)
        for ax, c in zip(axes[:, 0], cols):
            for name, d in refs:
                s = d["steps"] if use_steps and c in d["steps"] else d["series"]
                if c in s:
                    ax.plot(_tstar_of(s), s[c], lw=0.8, label="OpenFOAM %s" % name)
            if c in sph:
                ax.plot(sts, sph[c], "k", lw=1.0, label="SPH")
            ax.set_ylabel("%s %s" % (c, ylabel))
            ax.grid(alpha=0.3)
        axes[-1, 0].set_xlabel("t* = t (g/L)^1/2")
        axes[0, 0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, fname), dpi=110)
        plt.close(fig)

    panel("front.png", ["front_x"], "(m)", use_steps=False)
    panel("forces.png", [c for b in range(nb) for c in ("fx_%d" % b, "fy_%d" % b)], "(N/m)")
    panel("heat.png", ["q_%d" % b for b in range(nb)] + ["heat_content", "t_mean"], "")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sph_dir")
    ap.add_argument("--ref", default=None, help="openfoam_ref/results/<case> or one mesh folder")
    ap.add_argument("--out", default=None)
    ap.add_argument("--no-plots", action="store_true")
    a = ap.parse_args(argv)
    r = compare(a.sph_dir, a.ref, a.out, plots=not a.no_plots)
    print(markdown(r))


if __name__ == "__main__":
    main()
