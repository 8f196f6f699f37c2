"""How fluid particles pack against a round body over an SPH run: per frame, the particles of
the first layer (nearer the surface than Δx), those nearer than Δx/2 (the lattice's first row;
closer means pressed against the wall) and those behind the surface (inside the body), and the
smallest distance, in Δx. A diagnostic of the wall's hold on the fluid: the heat a Dirichlet
body gives a particle grows as it comes closer (module `scheme::energy`). And how much of the
body is wet: `wet_share`, the share of the surface, cut into arcs of 2Δx, whose arc holds a
first-layer particle (the counterpart of interFoam's share of body faces whose cell holds water,
`openfoam_ref/dam_break_cylinder/wet_table.py --faces`), and `first_layer_fill`, the first layer's
count over that of a full first row, 2π(R + Δx/2)/Δx.

    python analysis/near_wall.py RUN_DIR [--body 0] [--out near_wall.csv]

The body must be a circle or a ring of the run's case.toml (`[[body]]` with `center` and
`diameter`).
"""
import argparse
import csv
import math
import os
import sys
from typing import Dict, List

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import read_case, read_frame, read_pvd  # noqa: E402


def packing(x, y, center, radius: float, dx: float) -> Dict[str, float]:
    """Counts of fluid particles at (x, y) by their distance d from the circle's surface."""
    rx, ry = np.asarray(x, dtype=float) - center[0], np.asarray(y, dtype=float) - center[1]
    d = (np.hypot(rx, ry) - radius) / dx
    arcs = max(4, int(round(math.pi * radius / dx)))  # arcs of about 2Δx
    full_row = 2.0 * math.pi * (radius + 0.5 * dx) / dx
    if d.size == 0:
        return {"first_layer": 0, "closer_than_half": 0, "inside": 0, "min_d_dx": math.nan,
                "wet_share": 0.0, "first_layer_fill": 0.0}
    first = d < 1.0
    arc = np.floor((np.arctan2(ry[first], rx[first]) + math.pi) / (2.0 * math.pi) * arcs)
    wet = np.unique(np.clip(arc, 0, arcs - 1)).size
    return {"first_layer": int(np.sum(first)), "closer_than_half": int(np.sum(d < 0.5)),
            "inside": int(np.sum(d < 0.0)), "min_d_dx": float(d.min()),
            "wet_share": wet / arcs, "first_layer_fill": float(np.sum(first)) / full_row}


def body_of(case: dict, b: int):
    """(center, radius) of body b, and dx and the t* length (None without one) of a resolved
    case (`common.read_case`)."""
    bodies = case.get("body", [])
    if b >= len(bodies):
        raise SystemExit("near_wall: the case has no body %d" % b)
    body = bodies[b]
    if "center" not in body or "diameter" not in body:
        raise SystemExit("near_wall: body %d is not a circle or ring with center and diameter" % b)
    c = body["center"]
    length = case.get("output", {}).get("t_star_length")
    return (float(c[0]), float(c[1])), 0.5 * float(body["diameter"]), float(case["numerics"]["dx"]), length


def run_packing(run: str, b: int = 0) -> List[dict]:
    center, radius, dx, length = body_of(read_case(run), b)
    scale = math.sqrt(9.81 / length) if length else None
    rows = []
    for t, path in read_pvd(run):
        fr = read_frame(path)
        f = fr["fluid"]
        row = {"t": t, "t_star": t * scale if scale else math.nan}
        row.update(packing(fr["x"][f], fr["y"][f], center, radius, dx))
        rows.append(row)
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--body", type=int, default=0)
    ap.add_argument("--out", default=None, help="CSV to write (default: print)")
    a = ap.parse_args(argv)
    rows = run_packing(a.run, a.body)
    cols = ["t", "t_star", "first_layer", "closer_than_half", "inside", "min_d_dx", "wet_share",
            "first_layer_fill"]
    fh = open(a.out, "w", newline="") if a.out else sys.stdout
    w = csv.DictWriter(fh, fieldnames=cols)
    w.writeheader()
    for r in rows:
        w.writerow({k: (round(v, 6) if isinstance(v, float) else v) for k, v in r.items()})
    if a.out:
        fh.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
