#!/usr/bin/env python3
"""Markdown table of the heated-cylinder mesh study from openfoam_ref/results/heated_cylinder.

    python3 openfoam_ref/heated_cylinder/table.py [RESULTS_ROOT]

One row per (Re, mesh): cells, CPU time (OpenFOAM ExecutionTime), Cd, Cl amplitude, St, mean Nu,
L/D, and the relative change of each from the next-coarser mesh. Standard library only.
"""
import json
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
        for mesh in MESHES:
            p = os.path.join(root, re_dir, mesh, "metrics.json")
            if not os.path.exists(p):
                continue
            m = json.load(open(p))
            row = [re_dir[2:], mesh + ("*" if "mapFields" in m.get("initial_condition", "") else ""),
                   str(m.get("cells")), f"{m.get('execution_time_s', 0):.0f}"]
            for key, _name, d in COLS:
                v = m.get(key)
                if key == "cl_amplitude" and m.get("strouhal") is None:
                    v = None
                row.append(fmt(v, d) + (change(prev.get(key), v) if prev and v is not None else ""))
            print("| " + " | ".join(row) + " |")
            prev = m
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
