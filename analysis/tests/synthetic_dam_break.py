"""Synthetic dam-break inputs with known answers, for test_compare_dam_break.py.

`write_sph_run(dir)` writes what an SPH run of the single-cylinder dam break writes (SPEC §5):
`summary.json`, `series.csv` (t, t_star, front_x, fx_0, fy_0, q_0, heat_content, t_mean, t_max,
kinetic_energy, mass, max_speed, dt), `frames/*.vtu` (meshio, vertex cells, point data
velocity, pressure, density, temperature, kind, body and, in the first frame only,
free_surface) and `frames.pvd`.
`write_reference(dir)` writes an OpenFOAM-reference-shaped mesh folder: `series.csv`,
`series_steps.csv`, `metrics.json`, `free_surface_tstar_<t*>.csv`.

Known answers:
  * SPH front x_f(t) = min(1 + 2 t, 3); reference front = SPH front + FRONT_OFFSET;
  * free surface: SPH particles on a lattice of spacing DX whose column tops lie exactly on
    y_s(x) = 0.4 + 0.01 sin(2 pi x / 3); the reference contour is y_s(x) + SURFACE_OFFSET, so
    the surface distance is SURFACE_OFFSET (to within the small slope, < 0.1 %);
  * q_0 rises linearly from 0 at T_HIT to Q0 at T_HIT + RAMP and stays there; heat_content is
    its exact integral: the heat balance closes exactly (the trapezoidal rule is exact for a
    piecewise linear q whose kinks are sample times);
  * fx_0 = FX_AMP sin(pi t / 2.2) (SPH) and 1.1 times that (reference).
"""
from __future__ import annotations

import json
import math
import os

import numpy as np

G, L_WY = 9.81, 0.6
DX = 0.02
FRONT_OFFSET = 0.05
SURFACE_OFFSET = 0.01
Q0 = 2.0e7
T_HIT = 0.3
RAMP = 0.1
FX_AMP = 500.0
T_END = 2.2


def t_star(t):
    return np.asarray(t) * math.sqrt(G / L_WY)


def t_of_tstar(ts):
    return ts / math.sqrt(G / L_WY)


def surface_y(x):
    return 0.4 + 0.01 * np.sin(2 * np.pi * np.asarray(x) / 3.0)


def front(t):
    return np.minimum(1.0 + 2.0 * np.asarray(t), 3.0)


def _series(t, scale_fx=1.0, front_offset=0.0):
    r = np.clip((t - T_HIT) / RAMP, 0.0, 1.0)
    q = Q0 * r
    heat = np.where(t <= T_HIT + RAMP, 0.5 * Q0 * RAMP * r ** 2, Q0 * (t - T_HIT - 0.5 * RAMP))
    return {
        "t": t, "t_star": t_star(t), "front_x": np.minimum(front(t) + front_offset, 3.0),
        "fx_0": scale_fx * FX_AMP * np.sin(np.pi * t / T_END), "fy_0": 0.1 * FX_AMP * np.sin(np.pi * t / T_END),
        "q_0": q, "heat_content": heat,
        "t_mean": 300.0 + heat / (1000.0 * 4180.0 * 0.6),
        "t_max": np.where(t >= T_HIT, 900.0, 300.0),
    }


def _write_csv(path, cols, data):
    with open(path, "w") as f:
        f.write(",".join(cols) + "\n")
        for i in range(len(data["t"])):
            f.write(",".join("%.10g" % data[c][i] for c in cols) + "\n")


def lattice(dx=DX, x0=0.0, x1=3.0):
    """Particles on columns x_i = x0 + (i + 1/2) dx, from the top y_s(x_i) down in steps dx."""
    xs, ys = [], []
    for xi in np.arange(x0 + dx / 2, x1, dx):
        top = float(surface_y(xi))
        y = np.arange(top, 0.0, -dx)
        xs.append(np.full(len(y), xi))
        ys.append(y)
    return np.concatenate(xs), np.concatenate(ys)


def write_sph_run(d, t_frames=(2.43, 4.04)):
    import meshio
    os.makedirs(os.path.join(d, "frames"), exist_ok=True)
    t = np.round(np.arange(0.0, T_END + 1e-9, 0.01), 10)
    s = _series(t)
    n = len(t)
    s.update(kinetic_energy=np.full(n, 1.0), mass=np.full(n, 600.0), max_speed=np.full(n, 3.0),
             dt=np.full(n, 1e-4))
    cols = ["t", "t_star", "front_x", "fx_0", "fy_0", "q_0", "heat_content", "t_mean", "t_max",
            "kinetic_energy", "mass", "max_speed", "dt"]
    _write_csv(os.path.join(d, "series.csv"), cols, s)
    x, y = lattice()
    fluid_top = np.isclose(y, surface_y(x))
    # a few wall particles below the floor (kind 1) that must be ignored
    wx = np.arange(0.0, 3.0, DX)
    wy = np.full(len(wx), -DX / 2)
    px = np.concatenate([x, wx])
    py = np.concatenate([y, wy])
    kind = np.concatenate([np.zeros(len(x)), np.ones(len(wx))]).astype(np.int32)
    npts = len(px)
    pvd = ['<?xml version="1.0"?>', '<VTKFile type="Collection" version="0.1">', "<Collection>"]
    for k, ts in enumerate(t_frames):
        tt = t_of_tstar(ts)
        pd = {"velocity": np.zeros((npts, 3)), "pressure": np.zeros(npts),
              "density": np.full(npts, 1000.0), "temperature": np.full(npts, 300.0),
              "kind": kind, "body": np.full(npts, -1, dtype=np.int32)}
        if k == 0:
            pd["free_surface"] = np.concatenate([fluid_top, np.zeros(len(wx), bool)]).astype(np.int32)
        pts = np.column_stack([px, py, np.zeros(npts)])
        m = meshio.Mesh(pts, [("vertex", np.arange(npts).reshape(-1, 1))], point_data=pd)
        name = "frame_%05d.vtu" % k
        m.write(os.path.join(d, "frames", name))
        pvd.append('<DataSet timestep="%.10g" group="" part="0" file="frames/%s"/>' % (tt, name))
    pvd += ["</Collection>", "</VTKFile>"]
    open(os.path.join(d, "frames.pvd"), "w").write("\n".join(pvd) + "\n")
    json.dump({"case": "dam_break_cylinder", "dx": DX, "particles": int(len(x)), "steps": 22000,
               "t_end": T_END, "wall_seconds": 10.0, "particle_steps_per_second": 1e6,
               "threads": 1, "metrics": {}}, open(os.path.join(d, "summary.json"), "w"))
    return d


def write_reference(d, t_stars=(2.43, 4.04, 5.82, 6.79), offset=SURFACE_OFFSET, t_end=T_END):
    os.makedirs(d, exist_ok=True)
    t = np.round(np.arange(0.0, t_end + 1e-9, 0.02), 10)
    s = _series(t, 1.1, FRONT_OFFSET)
    s.update(heat_air=np.zeros(len(t)), water_area=np.full(len(t), 0.6))
    cols = ["t", "t_star", "front_x", "fx_0", "fy_0", "q_0", "heat_content", "t_mean", "t_max",
            "heat_air", "water_area"]
    _write_csv(os.path.join(d, "series.csv"), cols, s)
    ts_ = np.round(np.arange(0.0, t_end + 1e-9, 0.001), 10)
    ss = _series(ts_, 1.1, FRONT_OFFSET)
    ss["water_area"] = np.full(len(ts_), 0.6)
    _write_csv(os.path.join(d, "series_steps.csv"),
               ["t", "t_star", "fx_0", "fy_0", "q_0", "heat_content", "t_mean", "water_area"], ss)
    xs = np.linspace(0.0, 3.0, 3001)
    for ts in t_stars:
        with open(os.path.join(d, "free_surface_tstar_%.2f.csv" % ts), "w") as f:
            f.write("x,y\n")
            for x, y in zip(xs, surface_y(xs) + offset):
                f.write("%.8g,%.8g\n" % (x, y))
    json.dump({"mesh": os.path.basename(d), "cells": 1000, "execution_time_s": 1.0,
               "heat_balance_error": 0.0}, open(os.path.join(d, "metrics.json"), "w"))
    return d
