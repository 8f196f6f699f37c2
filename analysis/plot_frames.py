#!/usr/bin/env python3
"""Particle pictures of an SPH run: temperature (or speed), pressure, and a panel figure.

    python3 analysis/plot_frames.py DIR [--out-dir D] [--t-star 2.43 4.04 ...] [--all]
        [--field temperature|pressure|speed] [--tol 1e-3] [--symmetric] [--p-range LO HI]
        [--cmap jet] [--dpi 150]

DIR is a run directory of `thermosph run CASE --out DIR`: `frames.pvd` (the time index of
`frames/frame_NNNNN.vtu`, VTK XML UnstructuredGrid, one vertex per particle with the point data
velocity, pressure, density, mass, temperature (heat on), kind (0 fluid, 1 wall/body ghost,
2 buffer), body, free_surface), `series.csv` and the resolved `case.toml`.

Frames: t* = t sqrt(|g| / L) with L = output.t_star_length and g = material.gravity of
case.toml (or the ratio t_star / t of series.csv). By default the frames whose t* lies within
--tol (1e-3) of the paper's values 2.43, 4.04, 5.82, 6.79, 8.90, 47.63 (the nearest frame per
value); --t-star overrides the list (values of t when the case has no t*); --all takes every
frame.

Written into --out-dir (default DIR/figures), each path printed on stdout:
  * `<case>_<field>_tstar_<t*>.png` for every selected frame: the fluid particles (kind 0)
    coloured by temperature (K; fixed range from the case: the lowest of the fluid initial and
    Dirichlet wall temperatures to the highest of the body and wall temperatures), or by speed
    |u| (m/s, 0 to the largest over the selected frames) when heat is off;
  * `<case>_pressure_tstar_<t*>.png` at t* = 2.43 and 47.63 when selected (the paper's fig. 6;
    range from the frame in kPa, or the pressure coefficient Cp = (p − p0)/(½ ρ0 U²) when the
    case has an inflow of speed U; --symmetric for +-max|p| with a diverging map, --p-range to fix
    it);
  * `<case>_<field>_panels.png`: all selected frames in one figure with one colour bar (the
    paper's figs. 5, 7, 8), when there are 2 to MAX_PANELS of them.
With --field the single pictures and the panels show that field only (no extra pressure
pictures). Obstacles (`[[body]]`: circle, square; ring = solid outside the circle) are grey
patches, the tank its outline (solid where there is a wall). The marker diameter is set from
the drawn axes so that particles of spacing numerics.dx tile the picture. A case with an inflow
of speed U (a body of diameter D in a stream) is drawn in the stream's scales: Cp, |u|/U,
x/D, y/D and t U/D.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
from typing import Dict, List, NamedTuple, Optional, Sequence, Tuple

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)
import common  # noqa: E402

PAPER_T_STARS = (2.43, 4.04, 5.82, 6.79, 8.90, 47.63)
PRESSURE_T_STARS = (2.43, 47.63)
T_STAR_TOL = 1e-3
MAX_PANELS = 12
# marker diameter over dx: circles of diameter dx on a square lattice cover pi/4 of it, and
# sqrt(2) dx covers it completely; in between the particles stay visible and nearly tile
MARKER_SCALE = 1.4
BODY_COLOUR = "0.55"
FIELDS = ("temperature", "pressure", "speed")
UNITS = {"temperature": "T (K)", "pressure": "p (kPa)", "speed": "|u| (m/s)"}
STREAM_UNITS = {"pressure": "Cp = (p − p0) / (½ ρ0 U²)", "speed": "|u| / U"}


class Stream(NamedTuple):
    """The scales of a body in a stream: background pressure p0, dynamic pressure q = ½ρ0U²,
    the inflow speed U and the first body's diameter D (None without a body)."""
    p0: float
    q: float
    u: float
    d: Optional[float]


def stream(case: dict) -> Optional[Stream]:
    """The stream scales of a case with an inflow of speed U > 0; None otherwise. Such a case
    is drawn in them: pressure as Cp = (p − p0)/(½ρ0U²), speed as |u|/U, lengths as x/D and
    time as t U/D (the cylinder cases are non-dimensional; the labels hold for any D and U)."""
    for ob in case.get("open_boundary", []) or []:
        if ob.get("kind") == "inflow":
            u = math.hypot(*[float(v) for v in ob.get("velocity", (0.0, 0.0))])
            rho0 = float(case.get("material", {}).get("rho0", 0.0))
            if u > 0 and rho0 > 0:
                bodies = [b for b in case.get("body", []) or [] if b.get("diameter")]
                d = float(bodies[0]["diameter"]) if bodies else None
                return Stream(float(case.get("numerics", {}).get("p0", 0.0)), 0.5 * rho0 * u * u, u, d)
    return None


def unit_label(case: dict, field: str) -> str:
    if stream(case) is not None and field in STREAM_UNITS:
        return STREAM_UNITS[field]
    return UNITS[field]


def axis_labels(case: dict) -> Tuple[str, str]:
    """The axis labels: x (m), y (m); x/D, y/D for a body in a stream (see `_label_axes`)."""
    st = stream(case)
    if st is None:
        return "x (m)", "y (m)"
    return ("x/D", "y/D") if st.d else ("x", "y")


def time_label(case: dict, t: float) -> str:
    """A frame's time without t*: "t = … s", or "t U/D = …" for a body in a stream."""
    st = stream(case)
    if st is None:
        return "t = %.4g s" % t
    if st.d:
        return "t U/D = %.4g" % (t * st.u / st.d)
    return "t = %.4g" % t


# --------------------------------------------------------------------------------------------
# readers


read_case = common.read_case
read_pvd = common.read_pvd
read_frame = common.read_frame


def kind_counts(frame: Dict[str, np.ndarray]) -> Dict[int, int]:
    """Number of particles of each kind in a frame."""
    k, c = np.unique(frame["kind"], return_counts=True)
    return {int(a): int(b) for a, b in zip(k, c)}


# --------------------------------------------------------------------------------------------
# time and frame selection


def t_star_factor(case: dict, run_dir: Optional[str] = None) -> Optional[float]:
    """sqrt(|g| / L) with L = output.t_star_length, so that t* = factor * t; else the ratio
    t_star / t of the run's series.csv; None when the run has no t*."""
    L = case.get("output", {}).get("t_star_length")
    g = case.get("material", {}).get("gravity")
    if L and g is not None:
        gm = math.hypot(*[float(v) for v in g])
        if gm > 0:
            return math.sqrt(gm / float(L))
    if run_dir and os.path.isfile(os.path.join(run_dir, "series.csv")):
        s = common.read_series(run_dir)
        if "t_star" in s:
            ok = (s["t"] > 0) & np.isfinite(s["t_star"])
            if np.any(ok):
                return float(np.median(s["t_star"][ok] / s["t"][ok]))
    return None


def select_frames(frames: Sequence[Tuple[float, str]], factor: Optional[float],
                  t_stars: Optional[Sequence[float]] = PAPER_T_STARS, tol: float = T_STAR_TOL,
                  all_frames: bool = False) -> List[Tuple[float, float, str]]:
    """(t*, t, path) of the chosen frames. all_frames: every frame; else for each requested t*
    the frame nearest to it if its t* = factor * t is within tol (requests without such a frame
    are left out). factor None: t* is t."""
    f = 1.0 if factor is None else factor
    if all_frames:
        return [(f * t, t, p) for t, p in frames]
    out = []
    if not frames:
        return out
    ts = np.array([f * t for t, _ in frames])
    for want in t_stars or ():
        i = int(np.argmin(np.abs(ts - want)))
        if abs(ts[i] - want) <= tol and not any(p == frames[i][1] for _, _, p in out):
            out.append((float(ts[i]), frames[i][0], frames[i][1]))
    return sorted(out)


# --------------------------------------------------------------------------------------------
# case geometry


def temperature_range(case: dict) -> Optional[Tuple[float, float]]:
    """(lowest of the fluid initial and wall temperatures, highest of the body and wall
    temperatures) of the case; None when it gives no temperatures."""
    lo = [float(b["temperature"]) for b in case.get("fluid", []) if "temperature" in b]
    hi = [float(b["temperature"]) for b in case.get("body", []) if "temperature" in b]
    walls = [float(v) for v in case.get("domain", {}).get("wall_temperature", {}).values()]
    lo, hi = lo + walls, hi + walls
    if not lo and not hi:
        return None
    a, b = min(lo or hi), max(hi or lo)
    if not b > a:
        a, b = a - 0.5, b + 0.5
    return a, b


def heat_on(case: dict, frame: Optional[dict] = None) -> bool:
    if "physics" in case:
        on = bool(case["physics"].get("heat", False))
        return on and (frame is None or "temperature" in frame)
    return frame is not None and "temperature" in frame


def domain_extent(case: dict, frame: Optional[dict] = None) -> Tuple[float, float]:
    d = case.get("domain", {})
    if "width" in d and "height" in d:
        return float(d["width"]), float(d["height"])
    fl = frame["fluid"]
    return float(frame["x"][fl].max()), float(frame["y"][fl].max())


def case_dx(case: dict, frame: Optional[dict] = None) -> float:
    dx = case.get("numerics", {}).get("dx")
    if dx:
        return float(dx)
    if frame is not None:   # median nearest-neighbour spacing of a subsample
        p = np.column_stack([frame["x"][frame["fluid"]], frame["y"][frame["fluid"]]])
        sub = p[np.random.default_rng(0).choice(len(p), size=min(300, len(p)), replace=False)]
        d2 = ((sub[:, None] - p[None]) ** 2).sum(-1)
        d2[d2 == 0] = np.inf
        return float(np.median(np.sqrt(d2.min(1))))
    return 0.01


def draw_geometry(ax, case: dict, width: float, height: float, pad: float):
    """Obstacles as grey patches, the tank outline (solid on wall sides, dashed elsewhere)."""
    import matplotlib.patches as mp
    from matplotlib.path import Path
    for b in case.get("body", []):
        c = [float(v) for v in b["center"]]
        shape = b.get("shape", "circle")
        if shape == "circle":
            ax.add_patch(mp.Circle(c, 0.5 * float(b["diameter"]), fc=BODY_COLOUR, ec="none",
                                   zorder=3))
        elif shape == "square":
            s = float(b["side"])
            ax.add_patch(mp.Rectangle((c[0] - s / 2, c[1] - s / 2), s, s, fc=BODY_COLOUR,
                                      ec="none", zorder=3))
        elif shape == "ring":   # the solid outside the circle, within the plotted area
            r = 0.5 * float(b["diameter"])
            x0, y0, x1, y1 = -pad, -pad, width + pad, height + pad
            th = np.linspace(0, 2 * np.pi, 181)[::-1]
            circ = np.column_stack([c[0] + r * np.cos(th), c[1] + r * np.sin(th)])
            verts = np.vstack([[[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]], circ])
            codes = ([Path.MOVETO] + [Path.LINETO] * 3 + [Path.CLOSEPOLY]
                     + [Path.MOVETO] + [Path.LINETO] * (len(circ) - 2) + [Path.CLOSEPOLY])
            ax.add_patch(mp.PathPatch(Path(verts, codes), fc=BODY_COLOUR, ec="none", zorder=3))
    walls = set(case.get("domain", {}).get("walls", ["left", "right", "bottom", "top"]))
    sides = {"bottom": ([0, width], [0, 0]), "top": ([0, width], [height, height]),
             "left": ([0, 0], [0, height]), "right": ([width, width], [0, height])}
    for s, (xs, ys) in sides.items():
        ax.plot(xs, ys, color="k", lw=1.2 if s in walls else 0.6,
                ls="-" if s in walls else "--", zorder=4)


# --------------------------------------------------------------------------------------------
# plotting


def _mpl():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def drawn(frame: dict) -> np.ndarray:
    """The particles a picture shows: fluid (kind 0) and open-boundary buffers (kind 2)."""
    return frame["fluid"] | (frame["kind"] == 2)


def field_values(frame: dict, field: str, case: Optional[dict] = None) -> np.ndarray:
    """The drawn particles' values: T (K), |u|, p in kPa; Cp and |u|/U for a body in a stream."""
    fl = drawn(frame)
    if field == "temperature":
        return frame["temperature"][fl]
    if field == "pressure":
        st = stream(case or {})
        if st is not None:
            return (frame["pressure"][fl] - st.p0) / st.q
        return frame["pressure"][fl] / 1000.0
    if field == "speed":
        st = stream(case or {})
        return frame["speed"][fl] / (st.u if st is not None else 1.0)
    raise ValueError(f"unknown field {field!r}")


def colour_range(case: dict, frames: Sequence[dict], field: str, symmetric: bool = False,
                 p_range: Optional[Sequence[float]] = None) -> Tuple[float, float]:
    """The colour limits of a field over the given frames (temperature: from the case)."""
    if field == "temperature":
        r = temperature_range(case)
        if r is not None:
            return r
    if field == "pressure" and p_range is not None:
        return float(p_range[0]), float(p_range[1])
    vals = np.concatenate([field_values(f, field, case) for f in frames])
    vals = vals[np.isfinite(vals)]
    if not len(vals):
        return 0.0, 1.0
    if field == "speed":
        lo, hi = 0.0, float(vals.max())
    elif field == "pressure" and symmetric:
        m = float(np.abs(vals).max())
        lo, hi = -m, m
    else:
        lo, hi = float(vals.min()), float(vals.max())
    if not hi > lo:
        lo, hi = lo - 0.5, hi + 0.5
    return lo, hi


def default_cmap(field: str, symmetric: bool = False) -> str:
    if field == "pressure":
        return "RdBu_r" if symmetric else "jet"
    return "jet" if field == "temperature" else "viridis"


def marker_size(ax, dx: float, scale: float = MARKER_SCALE) -> float:
    """Scatter size (points^2) of a circle of diameter scale*dx in data units of the drawn
    axes (call after the figure layout is final)."""
    fig = ax.figure
    fig.canvas.draw()
    bb = ax.get_window_extent()
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    pts_per_unit = min(bb.width / abs(x1 - x0), bb.height / abs(y1 - y0)) * 72.0 / fig.dpi
    return (scale * dx * pts_per_unit) ** 2


def _draw_particles(ax, case, frame, field, vmin, vmax, cmap, dx, width, height, window=None):
    pad = max(1.5 * dx, 0.01 * max(width, height))
    fl = drawn(frame)
    v = field_values(frame, field, case)
    order = np.argsort(v, kind="stable") if field == "temperature" else slice(None)
    sc = ax.scatter(frame["x"][fl][order], frame["y"][fl][order], c=v[order], s=1.0,
                    marker="o", linewidths=0, cmap=cmap, vmin=vmin, vmax=vmax, zorder=2)
    draw_geometry(ax, case, width, height, pad)
    if window is not None:   # a close-up: (x0, x1, y0, y1)
        ax.set_xlim(window[0], window[1])
        ax.set_ylim(window[2], window[3])
    else:
        xs = frame["x"][fl]
        ax.set_xlim(min(-pad, xs.min() - pad), max(width + pad, xs.max() + pad))
        ax.set_ylim(-pad, height + pad)
    ax.set_aspect("equal")
    for sp in ax.spines.values():   # the tank outline is the frame
        sp.set_color("0.75")
        sp.set_linewidth(0.5)
    return sc


def _t_label(ts: float, has_t_star: bool, case: dict) -> str:
    return ("t* = %.2f" % ts) if has_t_star else time_label(case, ts)


def _label_axes(ax, case: dict, x: bool = True, y: bool = True) -> None:
    """Axis labels of the case's scales; for a body in a stream the ticks read x/D, y/D."""
    xl, yl = axis_labels(case)
    st = stream(case)
    for on, axis, label in ((x, ax.xaxis, xl), (y, ax.yaxis, yl)):
        if st is not None and st.d and st.d != 1.0:
            from matplotlib.ticker import FuncFormatter
            axis.set_major_formatter(FuncFormatter(lambda v, _, d=st.d: "%g" % (v / d)))
        if on:
            axis.set_label_text(label)


def plot_frame(frame: dict, case: dict, path: str, field: str = "temperature",
               t_star: Optional[float] = None, vlim: Optional[Tuple[float, float]] = None,
               cmap: Optional[str] = None, figsize: Tuple[float, float] = (8.0, 5.6),
               dpi: int = 150, symmetric: bool = False, has_t_star: bool = True,
               title: Optional[str] = None, window: Optional[Sequence[float]] = None) -> str:
    """One frame's fluid particles coloured by `field` into the PNG `path` (figsize * dpi
    pixels). vlim: colour limits (default colour_range of this frame)."""
    plt = _mpl()
    width, height = domain_extent(case, frame)
    dx = case_dx(case, frame)
    vmin, vmax = vlim if vlim is not None else colour_range(case, [frame], field, symmetric)
    fig, ax = plt.subplots(figsize=figsize, dpi=dpi, layout="constrained")
    sc = _draw_particles(ax, case, frame, field, vmin, vmax,
                         cmap or default_cmap(field, symmetric), dx, width, height, window)
    cb = fig.colorbar(sc, ax=ax, shrink=0.9, pad=0.02)
    cb.set_label(unit_label(case, field))
    _label_axes(ax, case)
    name = case.get("case", {}).get("name", "")
    if title is None:
        title = "%s, %s" % (name, field) if name else field
        if t_star is not None:
            title += ", " + _t_label(t_star, has_t_star, case)
    ax.set_title(title)
    sc.set_sizes([marker_size(ax, dx)])
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def plot_panels(frames: Sequence[dict], t_stars: Sequence[float], case: dict, path: str,
                field: str = "temperature", vlim: Optional[Tuple[float, float]] = None,
                cmap: Optional[str] = None, dpi: int = 150, symmetric: bool = False,
                has_t_star: bool = True, panel_width: float = 4.6) -> str:
    """All frames in one figure (2 columns when there are 4 or more), one shared colour bar."""
    plt = _mpl()
    n = len(frames)
    ncols = n if n < 4 else 2
    nrows = math.ceil(n / ncols)
    width, height = domain_extent(case, frames[0])
    dx = case_dx(case, frames[0])
    vmin, vmax = vlim if vlim is not None else colour_range(case, frames, field, symmetric)
    figsize = (panel_width * ncols + 1.0, panel_width * height / width * nrows + 0.8)
    fig, axes = plt.subplots(nrows, ncols, figsize=figsize, dpi=dpi, squeeze=False,
                             layout="constrained")
    cm = cmap or default_cmap(field, symmetric)
    scs = []
    for k, ax in enumerate(axes.ravel()):
        if k >= n:
            ax.set_visible(False)
            continue
        scs.append(_draw_particles(ax, case, frames[k], field, vmin, vmax, cm, dx, width,
                                   height))
        ax.set_title(_t_label(t_stars[k], has_t_star, case), fontsize=10)
        _label_axes(ax, case, x=k // ncols == nrows - 1 or k + ncols >= n, y=k % ncols == 0)
    cb = fig.colorbar(scs[0], ax=axes.ravel().tolist(), shrink=0.8, pad=0.02)
    cb.set_label(unit_label(case, field))
    name = case.get("case", {}).get("name", "")
    fig.suptitle("%s, %s" % (name, field) if name else field)
    s = marker_size(axes.ravel()[0], dx)
    for sc in scs:
        sc.set_sizes([s])
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


# --------------------------------------------------------------------------------------------
# driver


def _tag(ts: float, has_t_star: bool) -> str:
    return ("tstar_%.2f" % ts) if has_t_star else ("t_%.4f" % ts)


def make_figures(run_dir: str, out_dir: Optional[str] = None,
                 t_stars: Optional[Sequence[float]] = None, all_frames: bool = False,
                 field: Optional[str] = None, tol: float = T_STAR_TOL, symmetric: bool = False,
                 p_range: Optional[Sequence[float]] = None, cmap: Optional[str] = None,
                 dpi: int = 150, window: Optional[Sequence[float]] = None) -> List[str]:
    """The PNGs of a run directory (see the module doc); returns their paths."""
    case = read_case(run_dir)
    factor = t_star_factor(case, run_dir)
    has_t_star = factor is not None
    frames = read_pvd(run_dir)
    if t_stars is None:
        t_stars = PAPER_T_STARS if has_t_star else ()
        if not has_t_star and not all_frames and frames:   # no t*: the last frame
            t_stars = (frames[-1][0],)
    sel = select_frames(frames, factor, t_stars, tol, all_frames)
    if not sel:
        have = ", ".join("%.4g" % ((factor or 1.0) * t) for t, _ in frames)
        var = "t*" if has_t_star else "t"
        print("no frame within %g of the requested %s %s (frames at %s = %s)"
              % (tol, var, list(t_stars), var, have), file=sys.stderr)
        return []
    out_dir = out_dir or os.path.join(run_dir, "figures")
    os.makedirs(out_dir, exist_ok=True)
    name = case.get("case", {}).get("name") or os.path.basename(os.path.normpath(run_dir))
    data = [read_frame(p) for _, _, p in sel]
    tss = [ts for ts, _, _ in sel]
    main_field = field or ("temperature" if heat_on(case, data[0]) else "speed")
    if main_field == "temperature" and not all("temperature" in d for d in data):
        raise SystemExit("%s: the frames have no temperature (heat off)" % run_dir)
    vlim = colour_range(case, data, main_field, symmetric, p_range)
    written = []
    per_frame_lim = main_field == "pressure" and p_range is None
    for ts, d in zip(tss, data):
        zoom = "" if window is None else "_x%g-%g_y%g-%g" % tuple(window)
        p = os.path.join(out_dir, "%s_%s_%s%s.png" % (name, main_field, _tag(ts, has_t_star), zoom))
        lim = colour_range(case, [d], main_field, symmetric) if per_frame_lim else vlim
        written.append(plot_frame(d, case, p, main_field, ts, lim, cmap, dpi=dpi,
                                  symmetric=symmetric, has_t_star=has_t_star, window=window))
    if field is None and has_t_star:
        for ts, d in zip(tss, data):
            if any(abs(ts - w) <= tol for w in PRESSURE_T_STARS):
                p = os.path.join(out_dir, "%s_pressure_%s.png" % (name, _tag(ts, True)))
                lim = colour_range(case, [d], "pressure", symmetric, p_range)
                written.append(plot_frame(d, case, p, "pressure", ts, lim, None, dpi=dpi,
                                          symmetric=symmetric))
    if window is None and 2 <= len(data) <= MAX_PANELS:
        p = os.path.join(out_dir, "%s_%s_panels.png" % (name, main_field))
        written.append(plot_panels(data, tss, case, p, main_field, vlim, cmap, dpi=dpi,
                                   symmetric=symmetric, has_t_star=has_t_star))
    elif len(data) > MAX_PANELS:
        print("%d frames: no panel figure (at most %d)" % (len(data), MAX_PANELS),
              file=sys.stderr)
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir", help="a thermosph run directory (frames.pvd, frames/, case.toml)")
    ap.add_argument("--out-dir", default=None, help="default RUN_DIR/figures")
    ap.add_argument("--t-star", type=float, nargs="+", default=None,
                    help="t* values to draw (default the paper's %s)" % (PAPER_T_STARS,))
    ap.add_argument("--all", action="store_true", help="every frame")
    ap.add_argument("--field", choices=FIELDS, default=None,
                    help="only this field (default temperature, or speed when heat is off, "
                         "plus pressure at t* = 2.43 and 47.63)")
    ap.add_argument("--tol", type=float, default=T_STAR_TOL, help="t* matching tolerance")
    ap.add_argument("--symmetric", action="store_true",
                    help="pressure colour range +-max|p| with a diverging colour map")
    ap.add_argument("--p-range", type=float, nargs=2, default=None, metavar=("LO", "HI"),
                    help="fixed pressure colour range in kPa (Cp for a body in a stream)")
    ap.add_argument("--cmap", default=None, help="colour map of the main field "
                    "(default jet for temperature and pressure, viridis for speed)")
    ap.add_argument("--dpi", type=int, default=150)
    ap.add_argument("--window", type=float, nargs=4, default=None, metavar=("X0", "X1", "Y0", "Y1"),
                    help="draw only this part of the domain (a close-up; no panel figure)")
    a = ap.parse_args(argv)
    paths = make_figures(a.run_dir, a.out_dir, a.t_star, a.all, a.field, a.tol, a.symmetric,
                         a.p_range, a.cmap, a.dpi, a.window)
    for p in paths:
        print(p)
    return 0 if paths else 1


if __name__ == "__main__":
    sys.exit(main())
