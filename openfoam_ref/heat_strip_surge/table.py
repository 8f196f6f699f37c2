#!/usr/bin/env python3
"""The strip surge's results per mesh (standard library only).

    python3 openfoam_ref/heat_strip_surge/table.py [RESULTS_ROOT]   # default openfoam_ref/results

Prints markdown: per mesh the cells, steps, CPU time, end time and heat balance; then
T_mean - 300 K and q_walls at the comparison times (metrics.json "at_t"), in brackets the
relative change from the next-coarser mesh run to that time; and the shares of the strip's
floor cells that are wet (alpha >= 0.5) and heated (alpha > 0.99, the mask).
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MESHES = ("coarse", "medium", "fine")


def load(root):
    out = []
    for mesh in MESHES:
        p = os.path.join(root, "heat_strip_surge", mesh, "metrics.json")
        if os.path.isfile(p):
            out.append((mesh, json.load(open(p))))
    return out


def change(new, old):
    return "" if old in (None, 0) or new is None else " (%+.1f%%)" % (100.0 * (new / old - 1.0))


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    root = argv[0] if argv else os.path.join(HERE, "..", "results")
    runs = load(root)
    if not runs:
        raise SystemExit("table.py: no results in %s/heat_strip_surge/" % root)
    print("| mesh | h (mm) | cells | steps | CPU s | t end (s) | heat gained (MJ/m) | balance (rect.) | front x at 0.25 / 0.5 s (m) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for mesh, m in runs:
        fr = [m["at_t"].get(t, {}).get("front_x") for t in ("0.25", "0.5")]
        print("| %s | %g | %d | %d | %.0f | %g | %.4g | %+.1e | %s |" % (
            mesh, 1e3 * m["h"], m["cells"], m["time_steps"], m["execution_time_s"], m["t_end"],
            1e-6 * m["heat_gained_J_per_m"], m["heat_balance_error_rect"] or 0.0,
            " / ".join("–" if f is None else "%.3f" % f for f in fr)))
    times = sorted({t for _, m in runs for t in m["at_t"]}, key=float)
    print()
    print("| t (s) | " + " | ".join("T_mean − 300 K %s" % mesh for mesh, _ in runs) + " | "
          + " | ".join("q_walls MW/m %s" % mesh for mesh, _ in runs) + " |")
    print("|---|" + "---|" * (2 * len(runs)))
    for t in times:
        cells_t, cells_q, prev = [], [], None
        for _, m in runs:
            r = m["at_t"].get(t)
            dt = None if r is None else r["t_mean"] - 300.0
            q = None if r is None else r["q_walls"]
            cells_t.append("–" if dt is None else "%.3f%s" % (dt, change(dt, prev and prev[0])))
            cells_q.append("–" if q is None else "%.3f%s" % (1e-6 * q, change(q, prev and prev[1])))
            prev = (dt, q)
        print("| %s | %s | %s |" % (t, " | ".join(cells_t), " | ".join(cells_q)))
    print()
    print("| t (s) | " + " | ".join("strip wet / heated %s" % mesh for mesh, _ in runs) + " |")
    print("|---|" + "---|" * len(runs))
    for t in times:
        cells = []
        for _, m in runs:
            r = m["at_t"].get(t)
            cells.append("–" if r is None or r.get("strip_wet_fraction") is None else
                         "%.2f / %.2f" % (r["strip_wet_fraction"], r["strip_heated_fraction"]))
        print("| %s | %s |" % (t, " | ".join(cells)))


if __name__ == "__main__":
    main()
