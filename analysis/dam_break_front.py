#!/usr/bin/env python3
"""Dam-break surge front against Martin & Moyce 1952 (SPEC §3), at one or more resolutions.

    python3 analysis/dam_break_front.py RUN_DIR [RUN_DIR ...] [--openfoam OF_DIR [OF_DIR ...]]
        [--a 0.146] [--g 9.81] [--reference ../shared/reference/dam_break_martin_moyce_1952.csv]
        [--t-min 1 --t-max 3]

Each RUN_DIR is a `thermosph run dam_break` directory (its `series.csv` has `t`, `front_x`).
Each OF_DIR is an interFoam reference of the same problem (`openfoam_ref/run.sh dam_break`):
a mesh folder `openfoam_ref/results/dam_break/<mesh>/` (`series.csv` with `t`, `front_x`;
`metrics.json` with `a_over_h`), or the folder `openfoam_ref/results/dam_break/` itself, which
stands for its coarse, medium and fine meshes (those present).
Z = front_x/a and T = t √(2g/a); each front is interpolated linearly in t at each measured T.
Prints a Markdown table (Z measured, then Z of each OpenFOAM mesh and of each SPH run with its
relative difference from the measurement, and with OpenFOAM runs the difference
Z_SPH − Z_OpenFOAM against the finest OpenFOAM mesh given) and, with two or more runs of a kind,
the changes between successive resolutions at each T. The largest |difference| over T in
[t-min, t-max] is printed per run (the issue's 10% criterion).
"""
from __future__ import annotations

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)
from common import read_metrics, read_series, read_summary  # noqa: E402

OPENFOAM_MESHES = ("coarse", "medium", "fine")
DEFAULT_REF = os.path.normpath(os.path.join(HERE, "..", "..", "shared", "reference", "dam_break_martin_moyce_1952.csv"))


def read_reference(path: str):
    """[(series, T, Z)] from the reference CSV (comment lines start with '#')."""
    out = []
    with open(path) as fh:
        rows = [l.strip() for l in fh if l.strip() and not l.lstrip().startswith("#")]
    header = [h.strip() for h in rows[0].split(",")]
    i_s, i_t, i_z = header.index("series"), header.index("T"), header.index("Z")
    for r in rows[1:]:
        c = [v.strip() for v in r.split(",")]
        out.append((c[i_s], float(c[i_t]), float(c[i_z])))
    return out


def front_at(t, front_x, times):
    """front_x interpolated linearly at `times` (NaN outside the run)."""
    t, f = np.asarray(t, float), np.asarray(front_x, float)
    ok = np.isfinite(f)
    return np.interp(times, t[ok], f[ok], left=np.nan, right=np.nan)


def compare(runs, reference, a: float, g: float):
    """{'rows': [(series, T, Z_exp, [Z_run...])], 'labels': [...]} for runs = [(label, t, front_x)]."""
    scale = np.sqrt(2.0 * g / a)
    rows = []
    for series, tt, z in reference:
        zs = [float(front_at(t, fx, tt / scale)) / a for _, t, fx in runs]
        rows.append((series, tt, z, zs))
    return {"rows": rows, "labels": [r[0] for r in runs]}


def max_deviation(table, t_min: float, t_max: float):
    """Largest |Z_run/Z_exp − 1| over t_min ≤ T ≤ t_max, per run."""
    out = []
    for k in range(len(table["labels"])):
        d = [abs(zs[k] / z - 1.0) for _, tt, z, zs in table["rows"] if t_min <= tt <= t_max and np.isfinite(zs[k])]
        out.append(max(d) if d else float("nan"))
    return out


def markdown(table, ref=None, against=()) -> str:
    """The table; with `ref` (index of a run, e.g. the finest OpenFOAM mesh) one more column per
    run index in `against` holding Z_run − Z_ref."""
    lab = table["labels"]
    diff = [k for k in against if ref is not None]
    head = lab + [f"Δ {lab[k]}" for k in diff]
    lines = ["| series | T | Z exp. | " + " | ".join(head) + " |", "|---|---|---|" + "---|" * len(head)]
    for s, tt, z, zs in table["rows"]:
        if not any(np.isfinite(v) for v in zs):
            continue  # after every run's end (or past the tank's far wall)
        cells = [f"{v:.3f} ({100 * (v / z - 1):+.1f}%)" if np.isfinite(v) else "—" for v in zs]
        cells += [f"{zs[k] - zs[ref]:+.3f}" if np.isfinite(zs[k] - zs[ref]) else "—" for k in diff]
        lines.append(f"| {s} | {tt:.2f} | {z:.3f} | " + " | ".join(cells) + " |")
    if diff:
        lines.append(f"\nΔ X = Z of X − Z of {lab[ref]}.")
    return "\n".join(lines)


def resolution_changes(table, idx):
    """[(series, T, [Z_{k+1} − Z_k for successive runs k of idx])] at the T where all are defined."""
    out = []
    for s, tt, z, zs in table["rows"]:
        v = [zs[k] for k in idx]
        if len(v) > 1 and all(np.isfinite(v)):
            out.append((s, tt, [b - a for a, b in zip(v[:-1], v[1:])]))
    return out


def openfoam_dirs(path: str):
    """The mesh folders an OF_DIR stands for: itself if it holds series.csv, else its
    coarse/medium/fine subfolders that do."""
    if os.path.isfile(os.path.join(path, "series.csv")):
        return [path]
    return [os.path.join(path, m) for m in OPENFOAM_MESHES
            if os.path.isfile(os.path.join(path, m, "series.csv"))]


def openfoam_label(path: str) -> str:
    try:
        return f"OpenFOAM a/h = {float(read_metrics(path)['a_over_h']):.0f}"
    except (OSError, KeyError, TypeError, ValueError):
        return "OpenFOAM " + os.path.basename(os.path.normpath(path))


def sph_label(path: str, a: float) -> str:
    try:
        return f"a/Δx = {a / float(read_summary(path)['dx']):.0f}"
    except (OSError, KeyError, ValueError):
        return os.path.basename(os.path.normpath(path))


def load_front(path: str):
    """(t, front_x) of a run's series.csv; ValueError when it has no front_x."""
    s = read_series(path)
    if "front_x" not in s:
        raise ValueError(f"{path}: series.csv has no front_x column")
    return s["t"], s["front_x"]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="*", help="SPH run directories")
    ap.add_argument("--openfoam", nargs="+", default=[], metavar="OF_DIR",
                    help="OpenFOAM dam_break results: mesh folders or their parent folder")
    ap.add_argument("--a", type=float, default=0.146)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--reference", default=DEFAULT_REF)
    ap.add_argument("--t-min", type=float, default=1.0)
    ap.add_argument("--t-max", type=float, default=3.0)
    args = ap.parse_args(argv)
    of_dirs = [m for d in args.openfoam for m in openfoam_dirs(d)]
    if args.openfoam and not of_dirs:
        print(f"{' '.join(args.openfoam)}: no OpenFOAM series.csv found", file=sys.stderr)
        return 2
    if not (args.runs or of_dirs):
        ap.error("give SPH run directories, --openfoam folders, or both")
    runs = []
    for d, label in [(d, openfoam_label(d)) for d in of_dirs] + [(d, sph_label(d, args.a)) for d in args.runs]:
        try:
            runs.append((label, *load_front(d)))
        except ValueError as e:
            print(e, file=sys.stderr)
            return 2
    n_of = len(of_dirs)
    table = compare(runs, read_reference(args.reference), args.a, args.g)
    ref = n_of - 1 if n_of else None
    print(markdown(table, ref, range(n_of, len(runs))))
    for lab, dev in zip(table["labels"], max_deviation(table, args.t_min, args.t_max)):
        print(f"{lab}: largest |Z/Z_exp − 1| for {args.t_min} ≤ T ≤ {args.t_max}: {100 * dev:.1f}%")
    for kind, idx in (("OpenFOAM meshes", range(n_of)), ("resolutions", range(n_of, len(runs)))):
        for s, tt, ch in resolution_changes(table, list(idx)):
            print(f"{s} T = {tt:.2f}: changes between {kind} " + " → ".join(f"{c:+.3f}" for c in ch))
    return 0


if __name__ == "__main__":
    sys.exit(main())
