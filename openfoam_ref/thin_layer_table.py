#!/usr/bin/env python3
"""Markdown tables of the thin-layer checks from openfoam_ref/results: the heated plate and the
heated cylinder in potential flow (README, "Heated plate" and "Heated cylinder in potential
flow").

    python3 openfoam_ref/thin_layer_table.py [RESULTS_ROOT]

Per run: cells, CPU time, the heat flow (Q' in MW/m, or mean Nu) and its error against the
thin-layer answers; per study of three meshes the observed order, from the errors where the
answer is exact (slip plate: p = ln(e_1/e_2)/ln r for each pair of meshes), from the changes
otherwise (p = ln(d_12/d_23)/ln r), and the Richardson value. Standard library only.
"""
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "results")
MESHES = ("coarse", "medium", "fine")


def pct(x):
    return f"{100 * x:+.3f} %"


def cpu(seconds):
    return f"{seconds:.2g}" if seconds < 10 else f"{seconds:.0f}"


def load(path):
    p = os.path.join(path, "metrics.json")
    return json.load(open(p)) if os.path.exists(p) else None


def order_from_errors(errs, r):
    return " / ".join(f"{math.log(a / b) / math.log(r):.2f}" for a, b in zip(errs[:-1], errs[1:])
                      if a and b and a / b > 0)


def richardson(vals, r):
    """Observed order from the changes and the extrapolated value, or None if not monotone."""
    d1, d2 = vals[1] - vals[0], vals[2] - vals[1]
    if d1 == 0 or d2 == 0 or d1 / d2 <= 1:
        return None
    p = math.log(d1 / d2) / math.log(r)
    return p, vals[2] + d2 / (r ** p - 1)


def plate(root):
    base = os.path.join(root, "heated_plate")
    print("| case | mesh | cells | first cell (mm) | Δx at x = 0.2 (mm) | CPU s | Q' (MW/m) | "
          "error vs thin layer | vs boundary layer | observed order |")
    print("|" + "---|" * 10)
    for variant in sorted(os.listdir(base), key=lambda v: ("noslip" in v, v)):
        runs = [(m, load(os.path.join(base, variant, m))) for m in MESHES]
        runs = [(m, r) for m, r in runs if r]
        if not runs:
            continue
        errs = [r["q_total_error"] for _, r in runs]
        noslip = runs[0][1]["wall"] == "noslip"
        if noslip and len(runs) == 3:
            rich = richardson([r["q_total"] for _, r in runs], 2.0)
            order = (f"{rich[0]:.2f} (changes), Richardson {rich[1] / 1e6:.4f} "
                     f"({pct(rich[1] / runs[0][1]['q_total_thin_layer'] - 1)})") if rich else "–"
        else:
            order = order_from_errors([abs(e) for e in errs], 2.0) if len(runs) == 3 else "–"
        for i, (m, r) in enumerate(runs):
            bl = pct(r["q_total_error_boundary_layer"]) if noslip else "–"
            print(f"| {variant} | {m}{' †' if 'mapFields' in r.get('initial_condition', '') else ''}"
                  f" | {r['cells']} | {1e3 * r['first_cell_height']:.3f} | "
                  f"{1e3 * r['first_cell_width']:.2f} | {cpu(r['execution_time_s'])} | "
                  f"{r['q_total'] / 1e6:.4f} | {pct(r['q_total_error'])} | {bl} | "
                  f"{order if i == len(runs) - 1 else ''} |")


def cylinder(root):
    base = os.path.join(root, "heated_cylinder_potential")
    print("| Pe | mesh | cells | first cell / D | cells in δ0 | CPU s | mean Nu | vs (8/π)√(Pe/2π) | "
          "vs × blockage | vs thin layer with OpenFOAM u_e | u_t / 2U sin θ | observed order, Richardson |")
    print("|" + "---|" * 12)
    for variant in sorted(os.listdir(base), key=lambda s: float(s[2:])):
        runs = [(m, load(os.path.join(base, variant, m))) for m in MESHES]
        runs = [(m, r) for m, r in runs if r]
        rich = richardson([r["nu_mean"] for _, r in runs], 1.5) if len(runs) == 3 else None
        for i, (m, r) in enumerate(runs):
            last = i == len(runs) - 1
            extra = ""
            if last and rich:
                extra = (f"{rich[0]:.2f}, {rich[1]:.4f} ({pct(rich[1] / r['nu_thin_layer_blockage'] - 1)}"
                         " vs × blockage)")
            lo, hi = r["surface_speed_ratio_range"]
            print(f"| {r['pe']:g} | {m} | {r['cells']} | {r['first_cell_height']:.5f} | "
                  f"{r['cells_in_thermal_layer_front']['block_diagonal']}–"
                  f"{r['cells_in_thermal_layer_front']['block_middle']} | "
                  f"{cpu(r['execution_time_s'])} | {r['nu_mean']:.4f} | {pct(r['nu_error_thin_layer'])} | "
                  f"{pct(r['nu_error_thin_layer_blockage'])} | "
                  f"{pct(r['nu_error_thin_layer_surface_speed'])} | "
                  f"{r['surface_speed_ratio_mean']:.4f} ({lo:.4f}–{hi:.4f}) | {extra} |")


def main(argv):
    root = argv[1] if len(argv) > 1 else ROOT
    plate(root)
    print()
    cylinder(root)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
