#!/usr/bin/env python3
"""Extract the SPH-comparable observables from a heated-cylinder OpenFOAM run.

    extract.py --work WORKDIR --out RESULTSDIR --re RE --mesh MESH

Reads (all under WORKDIR/postProcessing, restarts merged, later restarts win):
  forceCoeffs/<t0>/coefficient.dat    Cd, Cl every time step
  forces/<t0>/force.dat               the force's pressure and viscous parts (when present)
  wallGradT/<t0>/surfaceFieldValue.dat area average of n.grad(T) on the cylinder
  wallSample/<t>/gradT_cylinder.raw    face centres and grad(T) on the cylinder
  centreline/<t>/wake_U.xy             u on the wake centre line (latest time)
and log.checkMesh, log.pimpleFoam.* (cells, ExecutionTime).

Writes into RESULTSDIR:
  series.csv     t, cd, cl, nu_mean, fx_0, fy_0, q_0 (resampled every 0.05 time units)
  nu_local.csv   theta_deg, nu (time-averaged over the statistics window for Re = 100, the final
                 time for the steady cases); theta = 0 at the front stagnation point, increasing
                 over the upper side (y > 0) to 180 at the rear, then the lower side to 360
  centreline_u.csv  x, ux at the final time (steady cases)
  metrics.json   cd_mean (cd_pressure_mean, cd_viscous_mean), cl_amplitude, strouhal, nu_mean,
                 recirculation_length, ... (see README)

Non-dimensional: D = 1, U = 1, rho = 1, rho c_p = 1, T_w - T_inf = 30.
Statistics window (Re = 100): whole lift periods between upward zero crossings of Cl; starting
from the last complete period, earlier periods are added while their period and Cl amplitude
differ from the last one's by less than 1 %, at most 10 periods, and only periods lying inside
the interval where the wall temperature gradient was sampled.

Standard library only.
"""
import argparse
import glob
import json
import math
import os
import re
import sys

D = 1.0
U_INF = 1.0
T_WALL, T_INF = 330.0, 300.0
PR = 0.71
SERIES_DT = 0.05
MAX_PERIODS = 10
STEADY_TOL = 0.01


def _time_dirs(base):
    out = []
    for d in glob.glob(os.path.join(base, "*")):
        try:
            out.append((float(os.path.basename(d)), d))
        except ValueError:
            pass
    return sorted(out)


def read_fo_table(work, fo, fname):
    """Merge a function object's table over restarts: {column: [values]} sorted by time."""
    rows = {}
    header = None
    for t0, d in _time_dirs(os.path.join(work, "postProcessing", fo)):
        path = os.path.join(d, fname)
        if not os.path.exists(path):
            continue
        new = {}
        with open(path) as fh:
            for line in fh:
                if line.startswith("#"):
                    # vector columns are written "(a_x a_y a_z)": one name per component
                    parts = [n for p in line[1:].split("\t")
                             for n in (p.strip()[1:-1].split() if p.strip().startswith("(")
                                       else [p.strip()] if p.strip() else [])]
                    if parts and parts[0] == "Time":
                        header = parts
                    continue
                vals = line.replace("(", " ").replace(")", " ").split()
                if not vals:
                    continue
                try:
                    new[float(vals[0])] = [float(v) for v in vals[1:]]
                except ValueError:
                    continue
        # a restart at t0 replaces everything from t0 on
        rows = {t: v for t, v in rows.items() if t < t0}
        rows.update(new)
    if header is None:
        raise RuntimeError(f"no table in postProcessing/{fo}")
    ts = sorted(rows)
    cols = {"Time": ts}
    for i, name in enumerate(header[1:]):
        cols[name] = [rows[t][i] for t in ts]
    return cols


def interp(ts, ys, t):
    """Linear interpolation in a sorted table."""
    lo, hi = 0, len(ts) - 1
    if t <= ts[0]:
        return ys[0]
    if t >= ts[-1]:
        return ys[-1]
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if ts[mid] <= t:
            lo = mid
        else:
            hi = mid
    w = (t - ts[lo]) / (ts[hi] - ts[lo])
    return ys[lo] * (1 - w) + ys[hi] * w


def time_average(ts, ys, ta, tb):
    """Trapezoidal time average of a sampled signal over [ta, tb]."""
    pts = [(ta, interp(ts, ys, ta))] + [(t, y) for t, y in zip(ts, ys) if ta < t < tb] + \
          [(tb, interp(ts, ys, tb))]
    s = 0.0
    for (t0, y0), (t1, y1) in zip(pts[:-1], pts[1:]):
        s += 0.5 * (y0 + y1) * (t1 - t0)
    return s / (tb - ta)


def up_crossings(ts, ys, mean=0.0):
    out = []
    for i in range(1, len(ts)):
        a, b = ys[i - 1] - mean, ys[i] - mean
        if a < 0.0 <= b and b != a:
            out.append(ts[i - 1] + (ts[i] - ts[i - 1]) * (-a) / (b - a))
    return out


def shedding_window(ts, cl, t_min):
    """Whole periods (rule in the module doc). Returns dict or None."""
    ups = [t for t in up_crossings(ts, cl) if t >= t_min]
    if len(ups) < 3:
        return None
    periods = []
    for a, b in zip(ups[:-1], ups[1:]):
        seg = [c for t, c in zip(ts, cl) if a <= t <= b]
        periods.append(dict(t0=a, t1=b, period=b - a, amp=0.5 * (max(seg) - min(seg))))
    last = periods[-1]
    chosen = [last]
    for p in reversed(periods[:-1]):
        if len(chosen) >= MAX_PERIODS:
            break
        if abs(p["period"] / last["period"] - 1) < 0.01 and abs(p["amp"] / last["amp"] - 1) < 0.01:
            chosen.insert(0, p)
        else:
            break
    return dict(t_start=chosen[0]["t0"], t_end=chosen[-1]["t1"], n_periods=len(chosen),
                periods=[p["period"] for p in chosen], amplitudes=[p["amp"] for p in chosen])


def read_raw(path):
    """Rows of numbers of a `surfaces` sample in raw format (x y z and the field's components)."""
    with open(path) as fh:
        return [[float(v) for v in line.split()] for line in fh
                if line.strip() and not line.startswith("#")]


def read_wall_samples(work, centre=(0.0, 0.0), delta_t=T_WALL - T_INF):
    """{time: [(theta_deg, nu), ...]} from the surfaces samples of grad(T) on a cylinder of
    diameter D with its axis at `centre`, Nu = D n.grad(T) / delta_t."""
    out = {}
    for t, d in _time_dirs(os.path.join(work, "postProcessing", "wallSample")):
        path = os.path.join(d, "gradT_cylinder.raw")
        if not os.path.exists(path):
            continue
        pts = []
        for x, y, _z, gx, gy, _gz in (row[:6] for row in read_raw(path)):
            x, y = x - centre[0], y - centre[1]
            r = math.hypot(x, y)
            # normal out of the fluid (into the body): -(x, y)/r; n.grad(T) = snGrad(T)
            sn = -(gx * x + gy * y) / r
            nu = D * sn / delta_t
            theta = math.degrees(math.atan2(y, -x)) % 360.0
            pts.append((theta, nu))
        pts.sort()
        out[t] = pts
    return out


def read_centreline(work):
    tds = _time_dirs(os.path.join(work, "postProcessing", "centreline"))
    if not tds:
        return None
    path = os.path.join(tds[-1][1], "wake_U.xy")
    if not os.path.exists(path):
        return None
    xs, us = [], []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(s) for s in line.split()]
            xs.append(v[0])
            us.append(v[1])
    return tds[-1][0], xs, us


def recirculation_length(xs, us):
    """Distance from the rear of the cylinder (x = 0.5) to where u on the centre line turns
    from negative to positive, over D. 0 when there is no reversed flow."""
    started = False
    for i in range(1, len(xs)):
        if us[i - 1] < 0:
            started = True
        if started and us[i - 1] < 0 <= us[i]:
            x0 = xs[i - 1] + (xs[i] - xs[i - 1]) * (-us[i - 1]) / (us[i] - us[i - 1])
            return (x0 - 0.5) / D
    return 0.0


def application(work):
    with open(os.path.join(work, "system", "controlDict")) as fh:
        for line in fh:
            m = re.match(r"application\s+(\w+)\s*;", line)
            if m:
                return m.group(1)
    return "pimpleFoam"


def execution_times(work, app=None):
    """Sums of the last ExecutionTime and ClockTime of the logs log.<app>.* (app: the
    controlDict's application by default); for a solver that prints none (scalarTransportFoam)
    the sums over the restarts of the last cpuTime and clockTime of the timeInfo function
    object (postProcessing/timeInfo/<t0>/timeInfo.dat), when there is one."""
    cpu = clock = 0.0
    found = False
    for log in sorted(glob.glob(os.path.join(work, "log.%s.*" % (app or application(work))))):
        last = None
        with open(log) as fh:
            for line in fh:
                if line.startswith("ExecutionTime"):
                    last = line
        if last:
            m = re.match(r"ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s", last)
            if m:
                found = True
                cpu += float(m.group(1))
                clock += float(m.group(2))
    if not found and app is None:
        for _t0, d in _time_dirs(os.path.join(work, "postProcessing", "timeInfo")):
            rows = [ln.split() for ln in open(os.path.join(d, "timeInfo.dat"))
                    if ln.strip() and not ln.startswith("#")]
            if rows:
                cpu += float(rows[-1][1])
                clock += float(rows[-1][2])
    return cpu, clock


def cell_count(work):
    with open(os.path.join(work, "log.checkMesh")) as fh:
        for line in fh:
            m = re.match(r"\s*cells:\s+(\d+)", line)
            if m:
                return int(m.group(1))
    return None


def fmt(v):
    return "%.8g" % v


def main(argv=None):
    ap = argparse.ArgumentParser(description="extract heated-cylinder observables")
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--re", type=float, required=True)
    ap.add_argument("--mesh", required=True)
    a = ap.parse_args(argv)
    work, out = a.work, a.out
    os.makedirs(out, exist_ok=True)
    nu_visc = 1.0 / a.re
    kappa = nu_visc / PR

    fc = read_fo_table(work, "forceCoeffs", "coefficient.dat")
    wg = read_fo_table(work, "wallGradT", "surfaceFieldValue.dat")
    ts, cd, cl = fc["Time"], fc["Cd"], fc["Cl"]
    # Cd's pressure and viscous parts, 2 F_x/(rho U^2 D) (span 1); runs before the forces
    # function object have none
    split, ft = {}, []
    try:
        fo = read_fo_table(work, "forces", "force.dat")
        ft = fo["Time"]
        split = {"cd_pressure_mean": [2.0 * f / (U_INF ** 2 * D) for f in fo["pressure_x"]],
                 "cd_viscous_mean": [2.0 * f / (U_INF ** 2 * D) for f in fo["viscous_x"]]}
    except (RuntimeError, KeyError):
        pass
    tg = wg["Time"]
    gkey = [k for k in wg if k != "Time"][0]
    nu_t = [D * g / (T_WALL - T_INF) for g in wg[gkey]]
    area = math.pi * D  # per unit span
    t_last = min(ts[-1], tg[-1])

    app = application(work)
    steady_solver = app == "simpleFoam"
    if steady_solver:
        # SIMPLE iterations are not time: a convergence history instead of series.csv
        for stale in ("series.csv",):
            if os.path.exists(os.path.join(out, stale)):
                os.remove(os.path.join(out, stale))
        with open(os.path.join(out, "convergence.csv"), "w") as fh:
            fh.write("iteration,cd,cl,nu_mean\n")
            step = max(1, int(round(len(ts) / 400)))
            idx = list(range(0, len(ts), step))
            if idx[-1] != len(ts) - 1:
                idx.append(len(ts) - 1)
            for i in idx:
                fh.write(",".join(fmt(v) for v in (ts[i], cd[i], cl[i],
                                                    interp(tg, nu_t, ts[i]))) + "\n")
    # series.csv, resampled
    with (open(os.devnull, "w") if steady_solver else
          open(os.path.join(out, "series.csv"), "w")) as fh:
        fh.write("t,cd,cl,nu_mean,fx_0,fy_0,q_0\n")
        k = 0
        while k * SERIES_DT <= t_last + 1e-9:
            t = k * SERIES_DT
            if t >= ts[0]:
                c_d, c_l = interp(ts, cd, t), interp(ts, cl, t)
                n_u = interp(tg, nu_t, t)
                q = kappa * area * n_u * (T_WALL - T_INF) / D
                fh.write(",".join(fmt(v) for v in (t, c_d, c_l, n_u, 0.5 * c_d, 0.5 * c_l, q)) + "\n")
            k += 1

    samples = read_wall_samples(work)
    metrics = dict(case="heated_cylinder", re=a.re, pr=PR, mesh=a.mesh, cells=cell_count(work),
                   solver=("simpleFoam (SIMPLEC, steady)" if steady_solver else
                           "pimpleFoam (laminar, backward, Co 0.5)") +
                   " + scalarTransport (OpenFOAM v1912)",
                   t_end=t_last)
    shedding = a.re > 50
    if shedding:
        t_min = min(samples) if samples else ts[0]
        win = shedding_window(ts, cl, t_min)
        if win is None:
            # too short for shedding statistics (e.g. the smoke test): averages over the second
            # half of the run, no Strouhal number
            print("extract.py: fewer than two whole shedding periods; averages over the second "
                  "half of the run, strouhal = null", file=sys.stderr)
            ta, tb = 0.5 * t_last, t_last
            win = dict(t_start=ta, t_end=tb, n_periods=0, periods=[float("nan")],
                       amplitudes=[0.5 * (max(c for t, c in zip(ts, cl) if t >= ta) -
                                          min(c for t, c in zip(ts, cl) if t >= ta))])
        ta, tb = win["t_start"], win["t_end"]
        metrics["cd_mean"] = time_average(ts, cd, ta, tb)
        for part, col in split.items():
            metrics[part] = time_average(ft, col, ta, tb)
        seg_cd = [c for t, c in zip(ts, cd) if ta <= t <= tb]
        metrics["cd_amplitude"] = 0.5 * (max(seg_cd) - min(seg_cd))
        metrics["cl_amplitude"] = sum(win["amplitudes"]) / len(win["amplitudes"])
        cl_ms = time_average(ts, [c * c for c in cl], ta, tb)
        metrics["cl_rms"] = math.sqrt(cl_ms)
        metrics["strouhal"] = win["n_periods"] * D / ((tb - ta) * U_INF) if win["n_periods"] else None
        metrics["nu_mean"] = time_average(tg, nu_t, ta, tb)
        metrics["recirculation_length"] = None
        metrics["window"] = dict(rule="whole Cl periods (upward zero crossings); from the last "
                                      "one back while period and amplitude are within 1%% of the "
                                      "last, at most %d" % MAX_PERIODS,
                                 t_start=ta, t_end=tb, n_periods=win["n_periods"],
                                 period_spread=((max(win["periods"]) - min(win["periods"])) /
                                                (sum(win["periods"]) / len(win["periods"])))
                                 if win["n_periods"] else None,
                                 amplitude_spread=(max(win["amplitudes"]) - min(win["amplitudes"])) /
                                 metrics["cl_amplitude"])
        sel = [t for t in samples if ta <= t < tb] or ([max(samples)] if samples else [])
    else:
        # drift over the last 10 time units (pimpleFoam) or the last 10 % of the iterations
        t10 = t_last - (0.1 * t_last if steady_solver else 10.0)
        metrics["cd_mean"] = cd[-1]
        for part, col in split.items():
            metrics[part] = col[-1]
        metrics["cl_amplitude"] = 0.0
        metrics["cl_final"] = cl[-1]
        metrics["strouhal"] = None
        metrics["nu_mean"] = nu_t[-1]
        metrics["cd_change_last"] = abs(cd[-1] - interp(ts, cd, t10)) / cd[-1]
        metrics["nu_change_last"] = abs(nu_t[-1] - interp(tg, nu_t, t10)) / nu_t[-1]
        metrics["change_window"] = [t10, t_last]
        metrics["steady"] = metrics["cd_change_last"] < STEADY_TOL * 0.1 and \
            metrics["nu_change_last"] < STEADY_TOL * 0.1
        if steady_solver:
            metrics["iterations"] = int(t_last)
            try:
                txt = open(os.path.join(work, "system", "fvSolution")).read()
                rc = txt[txt.index("residualControl"):]
                rc = rc[rc.index("{") + 1:rc.index("}")]
                metrics["residual_control"] = {k: float(v) for k, v in
                                               re.findall(r"(\w+)\s+([0-9.eE+-]+)\s*;", rc)}
            except (OSError, ValueError):
                pass
            metrics["t_end"] = None
        cline = read_centreline(work)
        if cline is not None:
            tc, xs, us = cline
            metrics["recirculation_length"] = recirculation_length(xs, us)
            with open(os.path.join(out, "centreline_u.csv"), "w") as fh:
                fh.write("x,ux\n")
                for i in range(0, len(xs), 5):
                    fh.write(f"{fmt(xs[i])},{fmt(us[i])}\n")
        else:
            metrics["recirculation_length"] = None
        sel = [max(samples)] if samples else []

    if sel:
        faces = samples[sel[0]]
        acc = [0.0] * len(faces)
        for t in sel:
            pts = samples[t]
            if len(pts) != len(faces):
                raise RuntimeError(f"wall sample at t = {t} has {len(pts)} faces, not {len(faces)}")
            for i, (_th, nu) in enumerate(pts):
                acc[i] += nu
        with open(os.path.join(out, "nu_local.csv"), "w") as fh:
            fh.write("theta_deg,nu\n")
            for (th, _nu), s in zip(faces, acc):
                fh.write(f"{fmt(th)},{fmt(s / len(sel))}\n")
        metrics["nu_local_samples"] = len(sel)
        # area-weighted mean of the local profile (a check on nu_mean)
        metrics["nu_mean_from_local"] = sum(acc) / len(sel) / len(faces)

    cpu, clock = execution_times(work)
    metrics["execution_time_s"] = cpu
    metrics["clock_time_s"] = clock
    metrics["timing_note"] = "ExecutionTime is CPU time of one serial process on a shared " \
                             "2-core machine; clock time includes contention"
    mapped = os.path.join(work, "mapped_from.txt")
    if os.path.exists(mapped):
        with open(mapped) as fh:
            metrics["initial_condition"] = "mapFields from " + os.path.basename(fh.read().strip())
    elif shedding:
        metrics["initial_condition"] = "rest (uniform U = 1); start-up kick: cylinder rotating " \
                                       "at omega = 1 for t <= 3, ramped to 0 at t = 3.5"
    else:
        metrics["initial_condition"] = "rest (uniform U = 1)"
    try:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import make_mesh
        p = make_mesh.mesh_parameters(make_mesh.LEVELS[a.mesh])
        metrics["cells_around_cylinder"] = 4 * p["n"]
        metrics["first_cell_height"] = p["h_wall"]
    except Exception:  # noqa: BLE001 -- mesh info is optional
        pass
    with open(os.path.join(out, "metrics.json"), "w") as fh:
        json.dump(metrics, fh, indent=2, sort_keys=True)
        fh.write("\n")
    print(json.dumps({k: metrics[k] for k in ("cd_mean", "cl_amplitude", "strouhal", "nu_mean",
                                               "recirculation_length", "cells")}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
