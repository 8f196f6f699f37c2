#!/usr/bin/env python3
"""Markdown table of the heated-cylinder mesh study from openfoam_ref/results/heated_cylinder.

    python3 openfoam_ref/heated_cylinder/table.py [RESULTS_ROOT]

One row per (Re, mesh): cells, CPU time (OpenFOAM ExecutionTime), Cd, Cl amplitude, St, mean Nu,
L/D, and the relative change of each from the next-coarser mesh; with all three meshes, a
Richardson extrapolation (refinement ratio 1.5, observed order p, grid convergence index of the
fine mesh with safety factor 1.25). Standard library only.
"""
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "results", "heated_cylinder")
MESHES = ("coarse", "medium", "fine")
COLS = (("cd_mean", "Cd", 4), ("cl_amplitude", "Cl amp.", 4), ("strouhal", "St", 4),
        ("nu_mean", "Nu", 4), ("recirculation_length", "L/D", 4))


def fmt(v, d):
    return "–" if v is None else f"{v:.{d}f}"


def change(a, b):
    if a is None or b is None or a == 0:
        return ""
    return f" ({100 * (b - a) / abs(a):+.2f}%)"


def main(argv):
    root = argv[1] if len(argv) > 1 else ROOT
    head = ["Re", "mesh", "cells", "CPU s"] + [c[1] for c in COLS]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for re_dir in sorted(os.listdir(root), key=lambda s: float(s[2:]) if s[2:].isdigit() else 1e9):
        prev = None
        found = {}
        for mesh in MESHES:
            p = os.path.join(root, re_dir, mesh, "metrics.json")
            if not os.path.exists(p):
                continue
            m = json.load(open(p))
            row = [re_dir[2:], mesh + ("†" if "mapFields" in m.get("initial_condition", "") else ""),
                   str(m.get("cells")), f"{m.get('execution_time_s', 0):.0f}"]
            for key, _name, d in COLS:
                v = m.get(key)
                if key == "cl_amplitude" and m.get("strouhal") is None:
                    v = None
                row.append(fmt(v, d) + (change(prev.get(key), v) if prev and v is not None else ""))
            print("| " + " | ".join(row) + " |")
            prev = m
            found[mesh] = m
        if all(k in found for k in MESHES):
            ext = ["", "Richardson", "", ""]
            for key, _name, d in COLS:
                vals = [found[k].get(key) for k in MESHES]
                if key == "cl_amplitude" and found["fine"].get("strouhal") is None:
                    vals = [None]
                ext.append(richardson(vals, d))
            print("| " + " | ".join(ext) + " |")
        found = {}
    return 0


def richardson(vals, d, r=1.5):
    """Extrapolated value (observed order p, GCI of the fine mesh) from coarse, medium, fine."""
    if len(vals) != 3 or any(v is None for v in vals):
        return "–"
    f3, f2, f1 = vals
    e21, e32 = f1 - f2, f2 - f3
    if e21 == 0:
        return f"{f1:.{d}f} (converged)"
    if abs(e21 / f1) < 1e-3 and abs(e32 / f2) < 1e-3:
        return f"{f1:.{d}f} (changes < 0.1%)"
    if e32 == 0 or e32 / e21 <= 0:
        return "oscillatory"
    p = math.log(e32 / e21) / math.log(r)
    if p <= 0:
        return f"diverging (p = {p:.2f})"
    fe = f1 + e21 / (r ** p - 1)
    gci = 1.25 * abs(e21 / f1) / (r ** p - 1)
    return f"{fe:.{d}f} (p = {p:.1f}, GCI {100 * gci:.2f}%)"


if __name__ == "__main__":
    sys.exit(main(sys.argv))
