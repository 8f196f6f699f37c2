#!/usr/bin/env python3
"""Is the calm state hydrostatic? The SPEC §2.2 check of the dam break at t* = 47.63.

    python3 analysis/hydrostatic_check.py DIR [--t-star 47.63] [--depth-h 1]
    python3 analysis/hydrostatic_check.py --openfoam CASE_DIR [--t-star 47.63] [--depth 0.04]

Reads the frame of DIR (a `thermosph run` directory) nearest the requested t*, and compares
the fluid pressure with ρ0 g (η(x) − y), η(x) the local free-surface height: the highest fluid
particle (plus Δx/2) in columns of width 2Δx; in the columns over a body (its x-extent) the
highest water is the body's gap or a film on its top, not the pool's surface, and η there is
interpolated linearly from the nearest free columns on either side. Only particles at least `--depth-h` kernel
supports (2h each) below η(x) count ("away from the free surface", where the kernel is not cut).
Prints and returns the relative L2 error and the largest relative deviation, and the state of
motion of the water (largest and mass-weighted rms speed, kinetic energy per metre).

`--openfoam`: the same check on an interFoam dam-break case (openfoam_ref/dam_break_cylinder,
its work directory): the field directory nearest t*; η(x) the highest alpha = 0.5 point (faces
interpolated) in columns of width `--column` (m), bridged over the bodies as above; water cells (alpha ≥ 0.99) at least `--depth`
(m) below η count, volume-weighted; the gauge pressure is p less the air's pressure at η(x)
(a straight-line fit p(y) over the cells with alpha < 0.01: the air's own weight).
"""
from __future__ import annotations

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)
import plot_frames  # noqa: E402

OF_DAM_BREAK = os.path.join(os.path.dirname(HERE), "openfoam_ref", "dam_break_cylinder")


def bridge_bodies(eta, width, spans):
    """η of the columns (width `width`, column k over [k w, (k + 1) w]) that overlap a body's
    x-extent (spans: (x_min, x_max) each) interpolated from the nearest free columns."""
    eta = np.asarray(eta, dtype=float).copy()
    k = np.arange(len(eta))
    blocked = np.zeros(len(eta), bool)
    for a, b in spans:
        blocked |= ((k + 1) * width > a) & (k * width < b)
    free = np.isfinite(eta) & ~blocked
    if blocked.any() and free.any():
        centres = (k + 0.5) * width
        eta[blocked] = np.interp(centres[blocked], centres[free], eta[free])
    return eta


def body_spans(case):
    """(x_min, x_max) of each body of a case (circle: centre ± D/2; square: centre ± side/2)."""
    out = []
    for b in case.get("body", []):
        half = 0.5 * (b["diameter"] if b.get("shape") == "circle" else b.get("side", 0.0))
        if half > 0.0:
            out.append((b["center"][0] - half, b["center"][0] + half))
    return out


def hydrostatic_error(x, y, p, rho0, g, dx, depth, spans=()):
    """(relative L2 error, max relative error, particles used) of p against ρ0 g (η − y)."""
    x, y, p = map(np.asarray, (x, y, p))
    col = np.floor(x / (2.0 * dx)).astype(int)
    eta = np.full(col.max() + 1, -np.inf)
    np.maximum.at(eta, col, y)
    eta = bridge_bodies(eta + 0.5 * dx, 2.0 * dx, spans)
    surf = eta[col]
    use = y < surf - depth
    exact = rho0 * g * (surf[use] - y[use])
    err = p[use] - exact
    return float(np.sqrt((err ** 2).sum() / (exact ** 2).sum())), float(np.abs(err / exact).max()), int(use.sum())


def motion(vx, vy, mass):
    """Largest speed, mass-weighted rms speed and kinetic energy Σ ½ m |u|² of the water."""
    v2 = np.asarray(vx) ** 2 + np.asarray(vy) ** 2
    m = np.asarray(mass, dtype=float)
    return {"max_speed": float(np.sqrt(v2.max())), "rms_speed": float(np.sqrt((m * v2).sum() / m.sum())),
            "kinetic_energy": float(0.5 * (m * v2).sum())}


def openfoam_error(cx, cy, vol, p, alpha, surface, rho0, g, column, depth, spans=()):
    """(relative L2, max relative, cells used) of an interFoam pressure field against
    ρ0 g (η − y); `surface` the (x, y) alpha = 0.5 points (see the module text)."""
    cx, cy, vol, p, alpha = map(np.asarray, (cx, cy, vol, p, alpha))
    sx, sy = np.asarray(surface, dtype=float).reshape(-1, 2).T
    ncol = int(np.floor(max(cx.max(), sx.max()) / column)) + 1
    eta = np.full(ncol, -np.inf)
    np.maximum.at(eta, np.floor(sx / column).astype(int), sy)
    eta = bridge_bodies(eta, column, spans)
    air = alpha < 0.01
    slope, icpt = np.polyfit(cy[air], p[air], 1) if air.sum() > 1 else (0.0, 0.0)
    e = eta[np.floor(cx / column).astype(int)]
    use = (alpha >= 0.99) & (cy < e - depth)
    exact = rho0 * g * (e[use] - cy[use])
    err = p[use] - (icpt + slope * e[use]) - exact
    w = vol[use]
    return (float(np.sqrt((w * err ** 2).sum() / (w * exact ** 2).sum())), float(np.abs(err / exact).max()),
            int(use.sum()))


def check_openfoam(case_dir, t_star=47.63, depth=0.04, column=0.02):
    if OF_DAM_BREAK not in sys.path:
        sys.path.insert(0, OF_DAM_BREAK)
    import dam_break_case as dbc
    import dam_break_post as post
    import json
    with open(os.path.join(case_dir, "case_info.json")) as fh:
        scene = dbc.CASE_NAMES[json.load(fh)["case"]]
    t, d = min(post.time_dirs(case_dir), key=lambda td: abs(dbc.tstar_of_t(td[0], scene) - t_star))
    mesh = post.CaseMesh(case_dir)
    field = lambda name: post.read_field(os.path.join(case_dir, d, name), mesh.n)  # noqa: E731
    alpha, p, u = np.array(field("alpha.water")), np.array(field("p")), np.array(field("U"))
    c, vol = np.array(mesh.C), np.array(mesh.V) / dbc.SPAN
    half = {"cylinder": dbc.R_CYL, "square": dbc.HALF_SQ}
    spans = [(x - half[kind], x + half[kind]) for kind, (x, _y) in dbc.SCENES[scene]]
    e2, emax, n = openfoam_error(c[:, 0], c[:, 1], vol, p, alpha, post.surface_points(mesh, alpha),
                                 dbc.RHO_W, dbc.G, column, depth, spans)
    water = alpha >= 0.5
    out = {"t": t, "t_star": dbc.tstar_of_t(t, scene), "relative_l2": e2, "max_relative": emax, "cells": n}
    out.update(motion(u[water, 0], u[water, 1], dbc.RHO_W * (alpha * vol)[water]))
    return out


def check(run_dir, t_star=47.63, depth_h=1.0):
    case = plot_frames.read_case(run_dir)
    frames = plot_frames.read_pvd(os.path.join(run_dir, "frames.pvd"))
    factor = plot_frames.t_star_factor(case, run_dir) or 1.0
    t, path = min(frames, key=lambda f: abs(f[0] * factor - t_star))
    fr = plot_frames.read_frame(path)
    fl = fr["fluid"]
    dx = plot_frames.case_dx(case, fr)
    h = case["numerics"]["h_over_dx"] * dx
    g = abs(case["material"]["gravity"][1])
    rho0 = case["material"]["rho0"]
    e2, emax, n = hydrostatic_error(fr["x"][fl], fr["y"][fl], fr["pressure"][fl], rho0, g, dx, depth_h * 2.0 * h,
                                    body_spans(case))
    out = {"t": t, "t_star": t * factor, "relative_l2": e2, "max_relative": emax, "particles": n}
    out.update(motion(fr["vx"][fl], fr["vy"][fl], fr["mass"][fl]))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir", help="a thermosph run directory, or with --openfoam an interFoam case")
    ap.add_argument("--t-star", type=float, default=47.63)
    ap.add_argument("--depth-h", type=float, default=1.0, help="minimum depth in kernel supports (2h)")
    ap.add_argument("--openfoam", action="store_true", help="run_dir is an interFoam dam-break case")
    ap.add_argument("--depth", type=float, default=0.04, help="--openfoam: minimum depth (m)")
    ap.add_argument("--column", type=float, default=0.02, help="--openfoam: column width for η(x) (m)")
    a = ap.parse_args(argv)
    if a.openfoam:
        r = check_openfoam(a.run_dir, a.t_star, a.depth, a.column)
        used = f"{r['cells']} water cells ≥ {a.depth} m deep"
    else:
        r = check(a.run_dir, a.t_star, a.depth_h)
        used = f"{r['particles']} particles ≥ {a.depth_h} supports deep"
    print(f"t* = {r['t_star']:.3f}: pressure vs ρ0 g (η − y), {used}: "
          f"relative L2 {r['relative_l2']:.3e}, max {r['max_relative']:.3e}; water: max speed "
          f"{r['max_speed']:.3g} m/s, rms {r['rms_speed']:.3g} m/s, kinetic energy {r['kinetic_energy']:.4g} J/m")
    return r


if __name__ == "__main__":
    main()
