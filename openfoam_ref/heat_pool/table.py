#!/usr/bin/env python3
"""The heated pool's results against the exact 1D answer (standard library only).

    python3 openfoam_ref/heat_pool/table.py [RESULTS_ROOT]     # default openfoam_ref/results

Exact heat per metre of floor of a water layer of depth H, suddenly held at T_w − T_0 = 700 K
at y = 0, adiabatic at y = H (the surface: the air has no heat capacity), kappa = k/(rho c_p):
  images (any t):  Q/W = rho c_p dT 2 sqrt(kappa t) [1/sqrt(pi) + 2 sum_j (-1)^j ierfc(j H/sqrt(kappa t))]
  modes (check):   Q/W = rho c_p dT H [1 - sum_n 8/((2n+1)^2 pi^2) exp(-(2n+1)^2 pi^2 kappa t/(4 H^2))]
  semi-infinite:   Q/W = 2 k dT sqrt(t/(pi kappa))   (the j = 0 term; the pool is within 1e-20 of it)
ierfc(x) = exp(-x^2)/sqrt(pi) - x erfc(x). Prints markdown: heat per mesh at the comparison
times with the relative error, the observed order between successive meshes (refinement ratio
2), and for the film the largest error over 0.1 <= t <= 0.5 s per number of cells across it.
"""
import csv
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "dam_break_cylinder"))
import dam_break_case as dbc  # noqa: E402

DT = dbc.T_BODY - dbc.T_REF
RHO_CP_DT = dbc.RHO_W * dbc.CP_W * DT
TIMES = {"pool": (0.1, 0.25, 0.5, 1.0), "film": (0.1, 0.25, 0.5)}
WINDOW = (0.1, 0.5)                         # the film's 5 % question


def ierfc(x):
    return math.exp(-x * x) / math.sqrt(math.pi) - x * math.erfc(x)


def heat_exact(t, depth, kappa=dbc.KAPPA):
    """Q/W (J/m^2) by images; 0 at t = 0."""
    if t <= 0:
        return 0.0
    r = math.sqrt(kappa * t)
    s, j = 1.0 / math.sqrt(math.pi), 1
    while True:
        term = 2.0 * (-1) ** j * ierfc(j * depth / r)
        s += term
        if abs(term) < 1e-17:
            return RHO_CP_DT * 2.0 * r * s
        j += 1


def heat_modes(t, depth, kappa=dbc.KAPPA):
    """Q/W by the eigenfunction series (the check of heat_exact)."""
    s, n = 0.0, 0
    while True:
        m = 2 * n + 1
        term = 8.0 / (m * m * math.pi ** 2) * math.exp(-m * m * math.pi ** 2 * kappa * t / (4 * depth ** 2))
        s += term
        if term < 1e-18 and m * m * math.pi ** 2 * kappa * t / (4 * depth ** 2) > 40:
            return RHO_CP_DT * depth * (1.0 - s)
        n += 1


def heat_semi_infinite(t, kappa=dbc.KAPPA):
    return 2.0 * dbc.RHO_W * dbc.CP_W * kappa * DT * math.sqrt(t / (math.pi * kappa))


def read(run_dir):
    m = json.load(open(os.path.join(run_dir, "metrics.json")))
    with open(os.path.join(run_dir, "series.csv")) as f:
        rows = [{k: float(v) if v else None for k, v in r.items()} for r in csv.DictReader(f)]
    return m, rows


def at(rows, t):
    for r in rows:
        if abs(r["t"] - t) < 1e-9:
            return r
    return None


def order(e_coarse, e_fine):
    """log2 of the ratio of two errors (or differences) at refinement ratio 2."""
    if e_coarse and e_fine and e_coarse * e_fine > 0:
        return math.log(e_coarse / e_fine, 2)
    return None


def time_step_tag(name):
    """"" for the default maxDeltaT, else the run's _dt<DT> suffix."""
    return name[name.index("_dt"):] if "_dt" in name else ""


def tag_text(tag):
    return " (maxDeltaT %s)" % tag[3:] if tag else ""


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    root = os.path.join(argv[0] if argv else os.path.join(HERE, "..", "results"), "heat_pool")
    for depth in dbc.POOL_DEPTH.values():   # the exact answer, two ways
        for t in (0.01, 0.1, 0.5, 1.0):
            a, b = heat_exact(t, depth), heat_modes(t, depth)
            assert abs(a - b) <= 1e-9 * a, (depth, t, a, b)
    for variant in dbc.POOL_SCENES:
        vdir = os.path.join(root, variant)
        if not os.path.isdir(vdir):
            continue
        depth, times = dbc.POOL_DEPTH[variant], TIMES[variant]
        runs = {}
        for name in os.listdir(vdir):
            if os.path.isfile(os.path.join(vdir, name, "metrics.json")):
                runs[name] = read(os.path.join(vdir, name))
        print("\n%s (H = %g m, W = %g m): Q/W in MJ/m^2 (relative error)\n" % (variant, depth, dbc.POOL_WIDTH))
        print("| mesh | N | cells | steps | max dt (s) | " + " | ".join("t = %g s" % t for t in times)
              + " | balance (rect.) |")
        print("|---|---|---|---|---|" + "---|" * len(times) + "---|")
        print("| exact | | | | | " + " | ".join("%.4f" % (heat_exact(t, depth) / 1e6) for t in times)
              + " | |")
        if variant == "pool":
            print("| semi-infinite | | | | | " + " | ".join("%.4f" % (heat_semi_infinite(t) / 1e6)
                                                        for t in times) + " | |")
        ordered = sorted(runs, key=lambda n: (time_step_tag(n), runs[n][0]["cells_across_depth"]))
        heat = {}
        for name in ordered:
            m, rows = runs[name]
            cells = []
            heat[name] = {}
            for t in times:
                r = at(rows, t)
                if r is None:
                    cells.append("–")
                    continue
                q = heat[name][t] = r["heat_content"] / m["floor_width"]
                cells.append("%.4f (%+.2f%%)" % (q / 1e6, 100 * (q / heat_exact(t, depth) - 1.0)))
            print("| %s | %d | %d | %d | %.3g | %s | %+.1e |" % (
                name, m["cells_across_depth"], m["cells"], m["time_steps"], m["dt_max_used"],
                " | ".join(cells), m["heat_balance_error_rect"]))
        # observed orders along each time step's ladder of meshes (N doubling)
        for tag in sorted(set(map(time_step_tag, ordered))):
            lad = [n for n in ordered if time_step_tag(n) == tag]
            for a, b in zip(lad[:-1], lad[1:]):
                if runs[b][0]["cells_across_depth"] != 2 * runs[a][0]["cells_across_depth"]:
                    continue
                ps = [order(heat[a][t] / heat_exact(t, depth) - 1, heat[b][t] / heat_exact(t, depth) - 1)
                      if t in heat[a] and t in heat[b] else None for t in times]
                print("| p, errors N %d→%d%s | | | | | %s | |" % (
                    runs[a][0]["cells_across_depth"], runs[b][0]["cells_across_depth"], tag_text(tag), " | ".join(
                    "%.2f" % p if p is not None else "–" for p in ps)))
            for a, b, c in zip(lad[:-2], lad[1:-1], lad[2:]):
                if [runs[x][0]["cells_across_depth"] for x in (a, b, c)] != \
                        [runs[a][0]["cells_across_depth"] * k for k in (1, 2, 4)]:
                    continue
                ps = [order(heat[b][t] - heat[a][t], heat[c][t] - heat[b][t])
                      if all(t in heat[x] for x in (a, b, c)) else None for t in times]
                print("| p, differences N %d→%d→%d%s | | | | | %s | |" % tuple(
                    [runs[x][0]["cells_across_depth"] for x in (a, b, c)] + [tag_text(tag), " | ".join(
                    "%.2f" % p if p is not None else "–" for p in ps)]))
        if variant == "film":
            print("\nfilm: largest |error| of the heat over %g <= t <= %g s\n" % WINDOW)
            print("| N cells across the film | mesh | max abs error | at t (s) |")
            print("|---|---|---|---|")
            for name in ordered:
                m, rows = runs[name]
                worst = max(((abs(r["heat_content"] / m["floor_width"] / heat_exact(r["t"], depth) - 1.0), r["t"])
                             for r in rows if WINDOW[0] - 1e-9 <= r["t"] <= WINDOW[1] + 1e-9),
                            default=None)
                if worst:
                    print("| %d | %s | %.2f%% | %g |" % (m["cells_across_depth"], name, 100 * worst[0], worst[1]))


if __name__ == "__main__":
    main()
