#!/usr/bin/env python3
"""Geometry and mesh of the heated cylinder in potential flow (non-dimensional: D = 1, U = 1).

Channel x in [0, 10], y in [0, 6], cylinder axis at (4, 3): blockage D/H = 1/6. The mesh is the
O-grid of heated_cylinder/make_mesh.py with this channel and a wall ratio chosen per Pe: the
first wall cell (on the block diagonals) is delta_0 / 10 on the coarse mesh, delta_0 =
sqrt(pi kappa R / U) / 2 the thin-layer conduction thickness k dT / q'' at the front stagnation
point (0.036 at Pe = 300, 0.020 at Pe = 1000); the finer levels divide every size by 1.5.

    case.py --mesh-args --pe PE     the make_mesh.py options for this channel and Pe

Standard library only.
"""
import argparse
import math
import sys

D, R, U = 1.0, 0.5, 1.0
CENTRE = (4.0, 3.0)
X_MIN, X_MAX, Y_MIN, Y_MAX = 0.0, 10.0, 0.0, 6.0
H = Y_MAX - Y_MIN
T_INF, T_WALL = 300.0, 1000.0
COARSE_N = 24                  # cells per quarter of the cylinder on the coarse mesh
CELLS_PER_DELTA0 = 10.0


def delta0(pe):
    """Thin-layer conduction thickness at the front stagnation point, u_e = 2 U theta."""
    return 0.5 * math.sqrt(math.pi * (U * D / pe) * R / U)


def channel(pe):
    """The make_mesh.mesh_parameters channel: bounds relative to the axis, and the wall ratio."""
    azimuthal = math.pi * D / (4 * COARSE_N)
    return dict(x_in=X_MIN - CENTRE[0], x_out=X_MAX - CENTRE[0], y_side=H / 2, centre=CENTRE,
                wall_ratio=delta0(pe) / CELLS_PER_DELTA0 / azimuthal)


def mesh_args(pe):
    c = channel(pe)
    return ("--x-in %r --x-out %r --y-side %r --centre %r %r --wall-ratio %r"
            % (c["x_in"], c["x_out"], c["y_side"], c["centre"][0], c["centre"][1], c["wall_ratio"]))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh-args", action="store_true", required=True)
    ap.add_argument("--pe", type=float, required=True)
    a = ap.parse_args(argv)
    if not a.pe > 0:
        ap.error("--pe must be positive")
    print(mesh_args(a.pe))
    return 0


if __name__ == "__main__":
    sys.exit(main())
