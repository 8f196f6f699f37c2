"""Synthetic run directories with known answers, for the tests of the analysis scripts.

`write_sph_cylinder_run(dir, ...)` writes what an SPH run of the heated cylinder writes
(SPEC §5): `summary.json` (with `metrics`), `series.csv` (t, cd, cl, nu_mean, fx_0, fy_0, q_0,
kinetic_energy, mass, max_speed, dt) and `nu_local.csv` (theta_deg, nu).
`write_reference_cylinder(dir, ...)` writes an OpenFOAM-reference-shaped directory
(`metrics.json`, `series.csv`, `nu_local.csv`).

The signals: Cd(t) = cd_mean + cd_amp sin(4 pi f t), Cl(t) = cl_amp sin(2 pi f t) after a
start-up ramp, f = St U / D; Nu(theta) = nu_shape(theta) scaled to the requested mean.

    python3 analysis/synthetic.py OUTDIR [--st 0.17 --cd 1.45 --cl-amp 0.34 --nu 5.2]
"""
from __future__ import annotations

import argparse
import json
import math
import os

import numpy as np


def nu_shape(theta_deg):
    """A local Nusselt profile of the usual shape (maximum at the front stagnation point,
    minimum near separation, a weak rise at the rear); mean over the circle = 1."""
    th = np.radians(np.asarray(theta_deg, dtype=float))
    f = 1.0 + 0.55 * np.cos(th) + 0.25 * np.cos(2 * th)
    return f  # mean of cos(k th) over the circle is 0, so the mean is 1


def _signals(t, st, cd, cd_amp, cl_amp, nu, ramp):
    w = 2 * math.pi * st
    env = 1.0 - np.exp(-np.maximum(t, 0.0) / ramp) if ramp > 0 else np.ones_like(t)
    cl = cl_amp * env * np.sin(w * t)
    cdv = cd + cd_amp * env * np.sin(2 * w * t + 0.3)
    nuv = nu * (1.0 + 0.01 * env * np.sin(2 * w * t))
    return cdv, cl, nuv


def _write_series(path, t, columns):
    names = ["t"] + list(columns)
    with open(path, "w") as fh:
        fh.write(",".join(names) + "\n")
        for i in range(len(t)):
            fh.write(",".join("%.10g" % v for v in [t[i]] + [columns[c][i] for c in columns]) + "\n")


def _write_nu_local(path, n_theta, nu, full_circle=True):
    if full_circle:
        th = (np.arange(n_theta) + 0.5) * 360.0 / n_theta
    else:
        th = np.linspace(0.0, 180.0, n_theta)
    with open(path, "w") as fh:
        fh.write("theta_deg,nu\n")
        for a, v in zip(th, nu * nu_shape(th)):
            fh.write("%.8g,%.8g\n" % (a, v))


def write_sph_cylinder_run(out, st=0.17, cd=1.45, cd_amp=0.01, cl_amp=0.34, nu=5.2,
                           t_end=60.0, dt_out=0.02, ramp=5.0, n_theta=72, dx=0.02,
                           write_metrics=True, full_circle=False):
    """An SPH-shaped heated-cylinder run. Returns the metrics it was built with."""
    os.makedirs(out, exist_ok=True)
    t = np.arange(0.0, t_end + 0.5 * dt_out, dt_out)
    cdv, cl, nuv = _signals(t, st, cd, cd_amp, cl_amp, nu, ramp)
    kappa = 0.01 / 0.71
    _write_series(os.path.join(out, "series.csv"), t, {
        "kinetic_energy": 0.5 * 180.0 * np.ones_like(t), "mass": 180.0 * np.ones_like(t),
        "max_speed": 1.6 * np.ones_like(t), "dt": 1e-3 * np.ones_like(t),
        "fx_0": 0.5 * cdv, "fy_0": 0.5 * cl, "q_0": kappa * math.pi * 30.0 * nuv,
        "cd": cdv, "cl": cl, "nu_mean": nuv,
    })
    _write_nu_local(os.path.join(out, "nu_local.csv"), n_theta, nu, full_circle)
    metrics = {"cd_mean": cd, "cl_amplitude": cl_amp, "strouhal": st, "nu_mean": nu}
    summary = {"case": "heated_cylinder", "dx": dx, "particles": 123456, "steps": 60000,
               "t_end": t_end, "wall_seconds": 100.0, "particle_steps_per_second": 7.4e7,
               "threads": 2, "metrics": metrics if write_metrics else {}}
    with open(os.path.join(out, "summary.json"), "w") as fh:
        json.dump(summary, fh, indent=2)
    return metrics


def write_reference_cylinder(out, st=0.18, cd=1.48, cl_amp=0.36, nu=5.3, t_end=80.0,
                             dt_out=0.05, mesh="fine", cells=37012, n_theta=216,
                             recirculation_length=None, steady=False):
    """An OpenFOAM-reference-shaped directory (metrics.json, series.csv, nu_local.csv)."""
    os.makedirs(out, exist_ok=True)
    t = np.arange(0.0, t_end + 0.5 * dt_out, dt_out)
    if steady:
        cl_amp, st = 0.0, None
    cdv, cl, nuv = _signals(t, st or 0.0, cd, 0.0 if steady else 0.01, cl_amp, nu, 5.0)
    if not steady:
        _write_series(os.path.join(out, "series.csv"), t, {
            "cd": cdv, "cl": cl, "nu_mean": nuv, "fx_0": 0.5 * cdv, "fy_0": 0.5 * cl})
    _write_nu_local(os.path.join(out, "nu_local.csv"), n_theta, nu, True)
    metrics = {"case": "heated_cylinder", "mesh": mesh, "cells": cells, "cd_mean": cd,
               "cl_amplitude": cl_amp, "strouhal": st, "nu_mean": nu,
               "recirculation_length": recirculation_length, "execution_time_s": 10.0}
    with open(os.path.join(out, "metrics.json"), "w") as fh:
        json.dump(metrics, fh, indent=2)
    return metrics


def main(argv=None):
    ap = argparse.ArgumentParser(description="write a synthetic SPH heated-cylinder run")
    ap.add_argument("out")
    ap.add_argument("--st", type=float, default=0.17)
    ap.add_argument("--cd", type=float, default=1.45)
    ap.add_argument("--cl-amp", type=float, default=0.34)
    ap.add_argument("--nu", type=float, default=5.2)
    ap.add_argument("--t-end", type=float, default=60.0)
    a = ap.parse_args(argv)
    write_sph_cylinder_run(a.out, st=a.st, cd=a.cd, cl_amp=a.cl_amp, nu=a.nu, t_end=a.t_end)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
