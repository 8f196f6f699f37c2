#!/usr/bin/env python3
"""Write system/blockMeshDict for a cylinder in a channel: the heated cylinder (SPEC §2.1), and
with other parameters the heated cylinder in potential flow (heated_cylinder_potential/).

Domain (non-dimensional, D = 1), by default: x in [-6, 12], y in [-5, 5], cylinder of radius 0.5
at the origin, one cell thick in z (span 1, front/back `empty`). `--x-in`, `--x-out`,
`--y-side` (relative to the cylinder axis), `--centre` (where the axis is) and `--wall-ratio`
(first wall cell / azimuthal cell size, default 0.3) set another channel.

Topology: an O-grid of four blocks between the cylinder and a square of half-width A around it,
and eight Cartesian blocks from the square to the rectangular boundary (a 3 x 3 block layout whose
centre block is replaced by the O-grid).

Resolution: `--n N` is the number of cells along a quarter of the cylinder (4N around it).
Every other length scale of the mesh (first wall cell = wall ratio x azimuthal cell size, cell
size at the square, far-field cell sizes) is tied to N, so that a change of N by a factor r refines the mesh by r in each direction.
The standard levels are coarse N = 24, medium N = 36, fine N = 54 (ratio 1.5).

Standard library only.
"""
import argparse
import math
import sys

LEVELS = {"coarse": 24, "medium": 36, "fine": 54}

R = 0.5          # cylinder radius
A = 2.0          # half-width of the square around the O-grid
# the channel of the heated cylinder (SPEC 2.1), relative to the cylinder axis
CHANNEL = dict(x_in=-6.0, x_out=12.0, y_side=5.0, centre=(0.0, 0.0), wall_ratio=0.3)


def geometric_cells(length, first, last):
    """Number of cells n and expansion ratio (last/first) of a geometric grading of `length`
    whose first and last cells are close to `first` and `last`."""
    if abs(last - first) < 1e-12 * first:
        return max(1, round(length / first)), 1.0
    # cells s_k = first * q^k, k = 0..n-1, sum = length and s_{n-1} = last:
    # length = (last * q - first) / (q - 1)  =>  q = (length - first) / (length - last)
    q = (length - first) / (length - last)
    n = 1 + math.log(last / first) / math.log(q)
    n = max(1, int(round(n)))
    return n, last / first


def mesh_parameters(n_quarter, channel=None):
    c = dict(CHANNEL, **(channel or {}))
    f = n_quarter / 24.0                       # refinement factor relative to the coarse mesh
    h_square = 2 * A / n_quarter              # cell size along the square's sides
    # first radial cell: wall ratio x azimuthal size (on the block diagonals; at the middle of
    # a block side the radial line is (A - R) / (A sqrt 2 - R) = 0.64 times as long)
    h_wall = c["wall_ratio"] * (math.pi * 2 * R / (4 * n_quarter))
    # radial edges of the O-grid run along the diagonals, from the circle to the square corners
    l_radial = A * math.sqrt(2) - R
    n_r, g_r = geometric_cells(l_radial, h_wall, h_square * math.sqrt(2) * 0.75)
    n_up, g_up = geometric_cells(abs(c["x_in"]) - A, h_square, 0.40 / f)
    n_down, g_down = geometric_cells(c["x_out"] - A, h_square, 0.25 / f)
    n_side, g_side = geometric_cells(c["y_side"] - A, h_square, 0.40 / f)
    return dict(n=n_quarter, n_r=n_r, g_r=g_r, n_up=n_up, g_up=g_up, n_down=n_down,
                g_down=g_down, n_side=n_side, g_side=g_side, h_wall=h_wall,
                h_wall_min=h_wall * (A - R) / l_radial, h_square=h_square, channel=c)


def cell_count(p):
    n = p["n"]
    ogrid = 4 * n * p["n_r"]
    outer = (p["n_up"] + n + p["n_down"]) * (2 * p["n_side"] + n) - n * n
    return ogrid + outer


def block_mesh_dict(p):
    n = p["n"]
    ch = p["channel"]
    X = [ch["x_in"], -A, A, ch["x_out"]]
    Y = [-ch["y_side"], -A, A, ch["y_side"]]
    c = R / math.sqrt(2)
    pts = []
    for j in range(4):
        for i in range(4):
            pts.append((X[i], Y[j]))
    pts += [(-c, -c), (c, -c), (-c, c), (c, c)]        # 16, 17, 18, 19
    xc, yc = ch["centre"]
    pts = [(x + xc, y + yc) for x, y in pts]
    npts = len(pts)
    z0, z1 = -0.5, 0.5

    def hexa(v, cells, grading):
        vv = list(v) + [k + npts for k in v]
        return "    hex (%s) (%d %d 1) simpleGrading (%.6g %.6g 1)" % (
            " ".join(str(k) for k in vv), cells[0], cells[1], grading[0], grading[1])

    nx = [p["n_up"], n, p["n_down"]]
    gx = [1.0 / p["g_up"], 1.0, p["g_down"]]
    ny = [p["n_side"], n, p["n_side"]]
    gy = [1.0 / p["g_side"], 1.0, p["g_side"]]
    blocks = []
    for bj in range(3):
        for bi in range(3):
            if bi == 1 and bj == 1:
                continue
            v0 = 4 * bj + bi
            blocks.append(hexa((v0, v0 + 1, v0 + 5, v0 + 4), (nx[bi], ny[bj]), (gx[bi], gy[bj])))
    # O-grid: local x1 along the square/circle (azimuthal, N cells), x2 radial (circle -> square)
    # the radial grading is from the wall (fine) outwards, expansion ratio g_r
    gr = p["g_r"]
    nr = p["n_r"]
    # (circle points clockwise, so that each hex is right-handed)
    # bottom quarter: circle 17 -> 16, square 6 -> 5
    blocks.append(hexa((17, 16, 5, 6), (n, nr), (1.0, gr)))
    # right quarter: circle 19 -> 17, square 10 -> 6
    blocks.append(hexa((19, 17, 6, 10), (n, nr), (1.0, gr)))
    # top quarter: circle 18 -> 19, square 9 -> 10
    blocks.append(hexa((18, 19, 10, 9), (n, nr), (1.0, gr)))
    # left quarter: circle 16 -> 18, square 5 -> 9
    blocks.append(hexa((16, 18, 9, 5), (n, nr), (1.0, gr)))

    arcs = []
    for (a, b, ang) in ((16, 17, -90), (17, 19, 0), (19, 18, 90), (18, 16, 180)):
        xm, ym = xc + R * math.cos(math.radians(ang)), yc + R * math.sin(math.radians(ang))
        for dz, z in ((0, z0), (npts, z1)):
            arcs.append("    arc %d %d (%.10g %.10g %g)" % (a + dz, b + dz, xm, ym, z))

    def faces(quads):
        out = []
        for q in quads:
            out.append("            (%d %d %d %d)" % (q[0], q[1], q[1] + npts, q[0] + npts))
        return "\n".join(out)

    inlet = [(0, 4), (4, 8), (8, 12)]
    outlet = [(3, 7), (7, 11), (11, 15)]
    bottom = [(0, 1), (1, 2), (2, 3)]
    top = [(12, 13), (13, 14), (14, 15)]
    cyl = [(16, 17), (17, 19), (19, 18), (18, 16)]
    vert_lines = "\n".join("    (%.10g %.10g %g)" % (x, y, z0) for x, y in pts) + "\n" + \
        "\n".join("    (%.10g %.10g %g)" % (x, y, z1) for x, y in pts)

    return f"""/*--------------------------------*- C++ -*----------------------------------*\\
  blockMeshDict for a cylinder in a channel (openfoam_ref/heated_cylinder/make_mesh.py)
  generated by make_mesh.py --n {n}; axis ({ch['centre'][0]:g}, {ch['centre'][1]:g}), x from {ch['x_in']:g}
  to {ch['x_out']:g} and y within +-{ch['y_side']:g} of it, wall ratio {ch['wall_ratio']:g}
  cells: {cell_count(p)}; first wall cell {p['h_wall']:.5f} D (nominal),
  {4 * n} cells around the cylinder, {nr} radial cells in the O-grid
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      blockMeshDict;
}}

scale 1;

vertices
(
{vert_lines}
);

blocks
(
{chr(10).join(blocks)}
);

edges
(
{chr(10).join(arcs)}
);

boundary
(
    inlet
    {{
        type patch;
        faces
        (
{faces(inlet)}
        );
    }}
    outlet
    {{
        type patch;
        faces
        (
{faces(outlet)}
        );
    }}
    sides
    {{
        type symmetry;
        faces
        (
{faces(bottom)}
{faces(top)}
        );
    }}
    cylinder
    {{
        type wall;
        faces
        (
{faces(cyl)}
        );
    }}
);

defaultPatch
{{
    name frontAndBack;
    type empty;
}}

// ************************************************************************* //
"""


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--mesh", choices=sorted(LEVELS))
    g.add_argument("--n", type=int, help="cells per quarter of the cylinder")
    ap.add_argument("--x-in", type=float, default=CHANNEL["x_in"],
                    help="inlet, relative to the cylinder axis (default %(default)s)")
    ap.add_argument("--x-out", type=float, default=CHANNEL["x_out"],
                    help="outlet, relative to the cylinder axis (default %(default)s)")
    ap.add_argument("--y-side", type=float, default=CHANNEL["y_side"],
                    help="side walls at +- this from the axis (default %(default)s)")
    ap.add_argument("--centre", type=float, nargs=2, default=CHANNEL["centre"],
                    metavar=("X", "Y"), help="the cylinder axis (default 0 0)")
    ap.add_argument("--wall-ratio", type=float, default=CHANNEL["wall_ratio"],
                    help="first wall cell / azimuthal cell size (default %(default)s)")
    ap.add_argument("--out", default="-", help="output file (default stdout)")
    ap.add_argument("--info", action="store_true", help="print the parameters and cell count")
    a = ap.parse_args(argv)
    n = LEVELS[a.mesh] if a.mesh else a.n
    if not a.wall_ratio > 0:
        ap.error("--wall-ratio must be positive")
    if not (a.x_in < -A and a.x_out > A and a.y_side > A):
        ap.error(f"the channel must enclose the O-grid square: --x-in < {-A}, --x-out > {A}, "
                 f"--y-side > {A}")
    p = mesh_parameters(n, dict(x_in=a.x_in, x_out=a.x_out, y_side=a.y_side,
                                centre=tuple(a.centre), wall_ratio=a.wall_ratio))
    if a.info:
        for k, v in p.items():
            print(f"{k} = {v}")
        print(f"cells = {cell_count(p)}")
        return 0
    text = block_mesh_dict(p)
    if a.out == "-":
        sys.stdout.write(text)
    else:
        with open(a.out, "w") as fh:
            fh.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
