"""Small shared helpers for the thermosph analysis scripts.

Readers for the run outputs of SPEC §5 (SPH runs: `summary.json`, `series.csv`,
`nu_local.csv`; OpenFOAM references: `metrics.json`, `series.csv`, `nu_local.csv`), signal
helpers (Strouhal number and amplitude from a lift signal, time averages), the distance between
two sampled curves, and the Nusselt number from a wall-normal temperature profile.

Only numpy is needed here.
"""
from __future__ import annotations

import csv
import json
import math
import os
import re
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

# --------------------------------------------------------------------------------------------
# readers


def read_csv(path: str) -> Dict[str, np.ndarray]:
    """A CSV file with a header row as {column: float array}. Non-numeric cells become NaN."""
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    if not rows:
        raise ValueError(f"{path}: empty file")
    header = [h.strip() for h in rows[0]]
    data = []
    for r in rows[1:]:
        if not r or all(not c.strip() for c in r):
            continue
        vals = []
        for c in r:
            try:
                vals.append(float(c))
            except ValueError:
                vals.append(math.nan)
        vals += [math.nan] * (len(header) - len(vals))
        data.append(vals[: len(header)])
    arr = np.array(data, dtype=float).reshape(-1, len(header))
    return {h: arr[:, i] for i, h in enumerate(header)}


def _in_dir(path: str, name: str) -> str:
    return os.path.join(path, name) if os.path.isdir(path) else path


def read_series(path: str) -> Dict[str, np.ndarray]:
    """`series.csv` of a run (a file, or a run directory holding one). First column `t`."""
    s = read_csv(_in_dir(path, "series.csv"))
    if "t" not in s:
        raise ValueError(f"{path}: series.csv has no column 't'")
    return s


def read_nu_local(path: str, fold: bool = False) -> Tuple[np.ndarray, np.ndarray]:
    """`nu_local.csv` (theta_deg, nu) sorted by angle. With fold=True the angle is folded onto
    [0, 180] (theta and 360 - theta are the same point of a symmetric profile) and values at
    the same folded angle are averaged."""
    d = read_csv(_in_dir(path, "nu_local.csv"))
    th, nu = d["theta_deg"], d["nu"]
    if fold:
        th, nu = fold_profile(th, nu)
    order = np.argsort(th)
    return th[order], nu[order]


def read_pvd(path: str) -> List[Tuple[float, str]]:
    """(time, absolute file path) of the DataSets of a ParaView `.pvd` index (a file, or a run
    directory holding `frames.pvd`), sorted by time."""
    if os.path.isdir(path):
        path = os.path.join(path, "frames.pvd")
    with open(path) as fh:
        text = fh.read()
    base = os.path.dirname(os.path.abspath(path))
    out = []
    for m in re.finditer(r"<DataSet\b[^>]*>", text):
        tag = m.group(0)
        tm = re.search(r'\btimestep="([^"]+)"', tag)
        fm = re.search(r'\bfile="([^"]+)"', tag)
        if tm and fm:
            out.append((float(tm.group(1)), os.path.normpath(os.path.join(base, fm.group(1)))))
    return sorted(out)


def read_frame(path: str) -> Dict[str, np.ndarray]:
    """All particles of one `.vtu` frame as numpy arrays: x, y, vx, vy, speed, pressure,
    density, mass, kind (int), body (int), and temperature / free_surface (bool) when the frame
    has them. `fluid` is the mask kind == 0."""
    import meshio
    m = meshio.read(path)
    pts = np.asarray(m.points, dtype=float)
    n = len(pts)
    pd = {k: np.asarray(v) for k, v in m.point_data.items()}
    out: Dict[str, np.ndarray] = {"x": pts[:, 0].copy(), "y": pts[:, 1].copy()}
    vel = pd.get("velocity")
    if vel is None:
        vel = np.zeros((n, 2))
    vel = np.asarray(vel, dtype=float).reshape(n, -1)
    out["vx"], out["vy"] = vel[:, 0].copy(), vel[:, 1].copy()
    out["speed"] = np.hypot(out["vx"], out["vy"])
    for k in ("pressure", "density", "mass", "temperature"):
        if k in pd:
            out[k] = np.ravel(pd[k]).astype(float)
    out["kind"] = np.ravel(pd["kind"]).astype(int) if "kind" in pd else np.zeros(n, int)
    out["body"] = np.ravel(pd["body"]).astype(int) if "body" in pd else np.full(n, -1)
    if "free_surface" in pd:
        out["free_surface"] = np.ravel(pd["free_surface"]) > 0.5
    out["fluid"] = out["kind"] == 0
    return out


REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def repo_path(path: str) -> str:
    """`path` relative to the repository root (`..` where it lies outside), with `/`
    separators: how a committed result names a run or a reference, never a machine path."""
    return os.path.relpath(os.path.abspath(path), REPO).replace(os.sep, "/")


def read_case(run_dir: str) -> dict:
    """The resolved `case.toml` of a run directory (or the file itself); {} when absent."""
    import tomllib
    path = os.path.join(run_dir, "case.toml") if os.path.isdir(run_dir) else run_dir
    if not os.path.isfile(path):
        return {}
    with open(path, "rb") as fh:
        return tomllib.load(fh)


def read_json(path: str) -> dict:
    with open(path) as fh:
        return json.load(fh)


def read_summary(path: str) -> dict:
    """`summary.json` of an SPH run (a file or the run directory)."""
    return read_json(_in_dir(path, "summary.json"))


def read_metrics(path: str) -> dict:
    """The metrics of a run directory: `summary.json`['metrics'] (SPH) or `metrics.json`
    (OpenFOAM reference), whichever exists."""
    if os.path.isdir(path):
        s = os.path.join(path, "summary.json")
        m = os.path.join(path, "metrics.json")
        if os.path.exists(s):
            return dict(read_json(s).get("metrics", {}))
        if os.path.exists(m):
            return read_json(m)
        raise FileNotFoundError(f"{path}: neither summary.json nor metrics.json")
    d = read_json(path)
    return dict(d.get("metrics", d))


# --------------------------------------------------------------------------------------------
# angles


def fold_theta(theta_deg) -> np.ndarray:
    """Angles (deg, 0 at the front stagnation point, either sense) folded onto [0, 180]."""
    t = np.mod(np.asarray(theta_deg, dtype=float), 360.0)
    return np.where(t > 180.0, 360.0 - t, t)


def fold_profile(theta_deg, values, decimals: int = 6) -> Tuple[np.ndarray, np.ndarray]:
    """Fold a profile around the cylinder onto [0, 180], averaging coincident angles."""
    th = np.round(fold_theta(theta_deg), decimals)
    v = np.asarray(values, dtype=float)
    uniq, inv = np.unique(th, return_inverse=True)
    acc = np.zeros_like(uniq)
    cnt = np.zeros_like(uniq)
    np.add.at(acc, inv, v)
    np.add.at(cnt, inv, 1)
    return uniq, acc / cnt


# --------------------------------------------------------------------------------------------
# signals


def time_average(t, y, t0: Optional[float] = None, t1: Optional[float] = None) -> float:
    """Trapezoidal time average of y(t) over [t0, t1] (default: the whole signal)."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    t0 = t[0] if t0 is None else t0
    t1 = t[-1] if t1 is None else t1
    if not t1 > t0:
        raise ValueError("empty averaging window")
    inner = (t > t0) & (t < t1)
    tt = np.concatenate([[t0], t[inner], [t1]])
    yy = np.concatenate([[np.interp(t0, t, y)], y[inner], [np.interp(t1, t, y)]])
    return float(np.sum(0.5 * (yy[1:] + yy[:-1]) * np.diff(tt)) / (t1 - t0))


# The rule of thermosph's wake statistics (src/diagnostics.rs, `wake_statistics`): an up-crossing
# counts once the signal has been below -HYSTERESIS and rises above +HYSTERESIS times its largest
# excursion from the level, and crossings count as periods only if the periods repeat (standard
# deviation over mean at most MAX_PERIOD_SPREAD, with three or more crossings).
HYSTERESIS = 0.3
MAX_PERIOD_SPREAD = 0.1


def up_crossings(t, y, level: float = 0.0, hysteresis: float = 0.0) -> np.ndarray:
    """Times where y crosses `level` upwards (linear interpolation between samples). With
    hysteresis > 0, a crossing counts only when y, having been below level - eps, rises above
    level + eps (eps = hysteresis * max |y - level|; the last crossing before that rise)."""
    t = np.asarray(t, dtype=float)
    a = np.asarray(y, dtype=float) - level
    i = np.nonzero((a[:-1] < 0.0) & (a[1:] >= 0.0))[0]
    ups = t[i] + (t[i + 1] - t[i]) * (-a[i]) / (a[i + 1] - a[i])
    if hysteresis <= 0.0 or not len(a):
        return ups
    eps = hysteresis * float(np.abs(a).max())
    out, armed, cross = [], False, None
    for k in range(1, len(a)):
        if a[k] < -eps:
            armed = True
        if a[k - 1] < 0.0 <= a[k]:
            cross = ups[np.searchsorted(i, k - 1)]
        if armed and a[k] > eps:
            if cross is not None:
                out.append(cross)
                cross = None
            armed = False
    return np.array(out)


def period_spread(ups) -> float:
    """Standard deviation over mean of the periods between successive crossings (NaN for
    fewer than three crossings)."""
    p = np.diff(np.asarray(ups, dtype=float))
    return float(p.std() / p.mean()) if len(p) >= 2 else math.nan


def shedding_periods(t, cl, t_min: Optional[float] = None, detrend: bool = True):
    """Whole lift periods between upward crossings of the mean after t_min.
    Returns (starts, ends, amplitudes) with amplitude = (max - min)/2 in each period."""
    t = np.asarray(t, dtype=float)
    cl = np.asarray(cl, dtype=float)
    if t_min is not None:
        keep = t >= t_min
        t, cl = t[keep], cl[keep]
    level = float(np.mean(cl)) if detrend and len(cl) else 0.0
    ups = up_crossings(t, cl, level)
    starts, ends, amps = [], [], []
    for a, b in zip(ups[:-1], ups[1:]):
        seg = cl[(t >= a) & (t <= b)]
        if len(seg) < 2:
            continue
        starts.append(a)
        ends.append(b)
        amps.append(0.5 * (seg.max() - seg.min()))
    return np.array(starts), np.array(ends), np.array(amps)


def strouhal(t, cl, d: float = 1.0, u: float = 1.0, t_min: Optional[float] = None,
             method: str = "crossings", hysteresis: float = 0.0,
             max_spread: float = math.inf) -> float:
    """Strouhal number f D / U of a lift signal.

    method="crossings": the number of whole periods between the first and the last upward
    crossing of the signal's mean after t_min, over that time (needs >= 1 whole period);
    `hysteresis` and `max_spread` as in thermosph's wake statistics (HYSTERESIS,
    MAX_PERIOD_SPREAD: NaN when the periods do not repeat).
    method="fft": the peak of the Hann-windowed spectrum of the signal resampled uniformly,
    refined by a parabola through the three highest bins.
    Returns NaN when there is no oscillation to measure."""
    t = np.asarray(t, dtype=float)
    cl = np.asarray(cl, dtype=float)
    if t_min is not None:
        keep = t >= t_min
        t, cl = t[keep], cl[keep]
    if len(t) < 4:
        return math.nan
    if method == "crossings":
        ups = up_crossings(t, cl, float(np.mean(cl)), hysteresis)
        if len(ups) < 2 or period_spread(ups) > max_spread:
            return math.nan
        f = (len(ups) - 1) / (ups[-1] - ups[0])
    elif method == "fft":
        n = len(t)
        tu = np.linspace(t[0], t[-1], n)
        yu = np.interp(tu, t, cl)
        yu = (yu - yu.mean()) * np.hanning(n)
        spec = np.abs(np.fft.rfft(yu))
        freqs = np.fft.rfftfreq(n, tu[1] - tu[0])
        k = int(np.argmax(spec[1:]) + 1)
        if spec[k] <= 0:
            return math.nan
        if 1 <= k < len(spec) - 1:
            a, b, c = np.log(spec[k - 1:k + 2] + 1e-300)
            den = a - 2 * b + c
            shift = 0.5 * (a - c) / den if den != 0 else 0.0
        else:
            shift = 0.0
        f = (k + shift) * (freqs[1] - freqs[0])
    else:
        raise ValueError(f"unknown method {method!r}")
    return f * d / u


def amplitude(t, y, t_min: Optional[float] = None) -> float:
    """Oscillation amplitude: mean over whole periods of (max - min)/2; NaN if none."""
    _s, _e, amps = shedding_periods(t, y, t_min)
    return float(np.mean(amps)) if len(amps) else math.nan


_trapezoid = getattr(np, "trapezoid", None) or getattr(np, "trapz")  # numpy >= 2 / older


def fundamental_amplitude(t, y, t0: float, t1: float, periods: int) -> float:
    """Amplitude of the first harmonic of y over [t0, t1], which holds `periods` whole periods:
    2 |integral (y - mean) exp(-i w t) dt| / (t1 - t0), w = 2 pi periods / (t1 - t0), by the
    trapezoidal rule on the samples (y interpolated linearly at t0 and t1). Uncorrelated noise
    averages out of it (thermosph's `cl_fundamental` is the same measure)."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if not (t1 > t0) or periods < 1:
        return math.nan
    inner = (t > t0) & (t < t1)
    tt = np.concatenate([[t0], t[inner], [t1]])
    yy = np.concatenate([[np.interp(t0, t, y)], y[inner], [np.interp(t1, t, y)]])
    yy = yy - _trapezoid(yy, tt) / (t1 - t0)
    w = 2.0 * math.pi * periods / (t1 - t0)
    c = _trapezoid(yy * np.cos(w * tt), tt)
    s = _trapezoid(yy * np.sin(w * tt), tt)
    return 2.0 * math.hypot(c, s) / (t1 - t0)


def rms(t, y, t0: Optional[float] = None, t1: Optional[float] = None) -> float:
    """Root mean square of the fluctuation about the time mean."""
    m = time_average(t, y, t0, t1)
    return math.sqrt(max(0.0, time_average(t, (np.asarray(y) - m) ** 2, t0, t1)))


# --------------------------------------------------------------------------------------------
# curves


def curve_distance(x_a, y_a, x_b, y_b, n: int = 2001) -> Dict[str, float]:
    """Distance between two sampled curves y_a(x) and y_b(x) on the overlap of their x ranges,
    both linearly interpolated on n uniform points:
      rms  = sqrt(mean (y_a - y_b)^2)   (the L2 distance over the length of the overlap)
      max  = max |y_a - y_b|
      mean = mean (y_a - y_b)           (signed bias)
      rel_rms = rms / mean |y_b|       (relative to curve b, the reference)
    """
    x_a, y_a = _sorted(x_a, y_a)
    x_b, y_b = _sorted(x_b, y_b)
    lo, hi = max(x_a[0], x_b[0]), min(x_a[-1], x_b[-1])
    if not hi > lo:
        raise ValueError("the curves do not overlap")
    x = np.linspace(lo, hi, n)
    d = np.interp(x, x_a, y_a) - np.interp(x, x_b, y_b)
    ref = float(np.mean(np.abs(np.interp(x, x_b, y_b))))
    r = float(np.sqrt(np.mean(d ** 2)))
    return {"rms": r, "max": float(np.max(np.abs(d))), "mean": float(np.mean(d)),
            "rel_rms": r / ref if ref > 0 else math.nan, "x_min": float(lo), "x_max": float(hi)}


def _sorted(x, y):
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    o = np.argsort(x)
    return x[o], y[o]


# --------------------------------------------------------------------------------------------
# heat transfer


def wall_gradient(n, temperature, order: int = 2, points: Optional[int] = None) -> float:
    """dT/dn at n = 0 from samples T(n) along the wall normal (n >= 0, n = 0 at the wall;
    the sample at the wall itself may be included). A least-squares polynomial of degree
    `order` through the `points` samples nearest the wall (default order + 2)."""
    n = np.asarray(n, dtype=float)
    T = np.asarray(temperature, dtype=float)
    o = np.argsort(n)
    n, T = n[o], T[o]
    k = points if points is not None else order + 2
    k = min(max(k, order + 1), len(n))
    coef = np.polynomial.polynomial.polyfit(n[:k], T[:k], order)
    return float(coef[1])


def nusselt_from_profile(n, temperature, t_wall: float, t_inf: float, d: float = 1.0,
                         order: int = 2, points: Optional[int] = None) -> float:
    """Nu = D (-dT/dn)|_w / (T_w - T_inf), n pointing from the wall into the fluid."""
    return -d * wall_gradient(n, temperature, order, points) / (t_wall - t_inf)


def particle_noise(x, y, v, targets, dx: float, radius: float = 1.9) -> np.ndarray:
    """Particle-scale noise of a field v on scattered points: for each target index i, v_i minus
    the value at x_i of the least-squares plane through its neighbours j != i within
    radius * dx (1.9: on a square lattice the 4 nearest and the 4 diagonal ones, of the other
    and of the same parity). A smooth field leaves O(dx^2) (its curvature); an odd-even (checkerboard)
    pattern or particle noise leaves its own amplitude, which averaging over the neighbours
    cannot hide. NaN for a target with fewer than 6 neighbours."""
    x, y, v = (np.asarray(a, dtype=float) for a in (x, y, v))
    targets = np.asarray(targets, dtype=int)
    out = np.full(len(targets), np.nan)
    r2 = (radius * dx) ** 2
    # neighbour search by cells of the search radius
    h = radius * dx
    cx, cy = np.floor(x / h).astype(np.int64), np.floor(y / h).astype(np.int64)
    cells: Dict[Tuple[int, int], List[int]] = {}
    for k, key in enumerate(zip(cx.tolist(), cy.tolist())):
        cells.setdefault(key, []).append(k)
    for n, i in enumerate(targets):
        cand = [j for a in (-1, 0, 1) for b in (-1, 0, 1)
                for j in cells.get((int(cx[i]) + a, int(cy[i]) + b), ())]
        cand = np.asarray(cand, dtype=int)
        ddx, ddy = x[cand] - x[i], y[cand] - y[i]
        keep = (ddx * ddx + ddy * ddy < r2) & (cand != i)
        if keep.sum() < 6:
            continue
        a = np.column_stack([np.ones(keep.sum()), ddx[keep], ddy[keep]])
        coef, *_ = np.linalg.lstsq(a, v[cand[keep]], rcond=None)
        out[n] = v[i] - coef[0]
    return out


def relative_error(value, reference) -> float:
    """(value - reference) / |reference|; NaN when either is missing or the reference is 0."""
    if value is None or reference is None:
        return math.nan
    value, reference = float(value), float(reference)
    if not (math.isfinite(value) and math.isfinite(reference)) or reference == 0.0:
        return math.nan
    return (value - reference) / abs(reference)


def finite(x) -> bool:
    try:
        return x is not None and math.isfinite(float(x))
    except (TypeError, ValueError):
        return False


def mesh_changes(values: Sequence[float]) -> list:
    """Relative change from each entry to the next (coarse -> medium -> fine)."""
    out = []
    for a, b in zip(values[:-1], values[1:]):
        out.append(relative_error(b, a))
    return out
