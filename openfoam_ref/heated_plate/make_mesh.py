#!/usr/bin/env python3
"""Write system/blockMeshDict for the heated plate: a channel x in [0, 1.5] m, y in [0, 0.25] m
whose floor is heated on 0.2 <= x <= 1.2 m, one cell thick in z (span 1 m, `empty`).

Blocks: three in x (upstream floor [0, 0.2], heated floor [0.2, 1.2], downstream floor
[1.2, 1.5]), one in y. Grading (geometric, `heated_cylinder/make_mesh.geometric_cells`): in x
toward the leading edge x = 0.2 of the heated segment from both sides, in y toward the floor.
The cell sizes of a level are those of the coarse mesh divided by the refinement factor f
(the expansion ratios stay), so every direction is refined by the same ratio:

    coarse f = 1, medium f = 2, fine f = 4 (ratio 2)

Coarse sizes (m): 2e-3 at x = 0.2 (both sides), 2e-2 at the inlet and at x = 1.2, 3e-2 at the
outlet; 2.5e-4 at the floor, 2.5e-2 at the top.

Patches: inlet, outlet, top, floor_upstream, heated, floor_downstream, frontAndBack (empty).

Standard library only.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from case_modules import load  # noqa: E402

geometric_cells = load("heated_cylinder/make_mesh.py").geometric_cells

LEVELS = {"coarse": 1.0, "medium": 2.0, "fine": 4.0}
X0, X_LEAD, X_TRAIL, X1 = 0.0, 0.2, 1.2, 1.5     # inlet, heated segment, outlet (m)
HEIGHT = 0.25                                    # channel height (m)
SPAN = 1.0                                       # z thickness (m): integrals are per metre
# coarse cell sizes (m)
H_INLET, H_LEAD, H_TRAIL, H_OUTLET = 2e-2, 2e-3, 2e-2, 3e-2
H_FLOOR, H_TOP = 2.5e-4, 2.5e-2


def mesh_parameters(f):
    """Cells and expansion ratios (blockMesh: last cell / first cell) of each block."""
    n_up, g_up = geometric_cells(X_LEAD - X0, H_INLET / f, H_LEAD / f)
    n_heat, g_heat = geometric_cells(X_TRAIL - X_LEAD, H_LEAD / f, H_TRAIL / f)
    n_down, g_down = geometric_cells(X1 - X_TRAIL, H_TRAIL / f, H_OUTLET / f)
    n_y, g_y = geometric_cells(HEIGHT, H_FLOOR / f, H_TOP / f)
    return dict(f=f, n_up=n_up, g_up=g_up, n_heat=n_heat, g_heat=g_heat, n_down=n_down,
                g_down=g_down, n_y=n_y, g_y=g_y, first_cell_height=first_cell(HEIGHT, n_y, g_y),
                first_cell_width=first_cell(X_TRAIL - X_LEAD, n_heat, g_heat))


def first_cell(length, n, expansion):
    """Size of the first cell of a blockMesh edge of `n` cells and expansion ratio `expansion`."""
    if n == 1 or abs(expansion - 1.0) < 1e-12:
        return length / n
    r = expansion ** (1.0 / (n - 1))
    return length * (r - 1.0) / (r ** n - 1.0)


def cell_edges(length, n, expansion, start=0.0):
    """Cell boundaries along a blockMesh edge (n + 1 values)."""
    r = expansion ** (1.0 / (n - 1)) if n > 1 else 1.0
    h = first_cell(length, n, expansion)
    out = [start]
    for _ in range(n):
        out.append(out[-1] + h)
        h *= r
    out[-1] = start + length
    return out


def cells_within(p, depth):
    """Number of floor cells whose centre lies within `depth` of the floor."""
    e = cell_edges(HEIGHT, p["n_y"], p["g_y"])
    return sum(1 for a, b in zip(e[:-1], e[1:]) if 0.5 * (a + b) < depth)


def cell_count(p):
    return (p["n_up"] + p["n_heat"] + p["n_down"]) * p["n_y"]


def block_mesh_dict(p, mesh_name):
    xs = (X0, X_LEAD, X_TRAIL, X1)
    verts = []
    for z in (0.0, SPAN):
        for y in (0.0, HEIGHT):
            for x in xs:
                verts.append("    (%.10g %.10g %.10g)" % (x, y, z))
    # vertex index: 8 per z-plane... (x index i, y index j, z index k) -> k*8 + j*4 + i

    def v(i, j, k):
        return k * 8 + j * 4 + i

    blocks = []
    for i, (n, g) in enumerate(((p["n_up"], p["g_up"]), (p["n_heat"], p["g_heat"]),
                                (p["n_down"], p["g_down"]))):
        ids = (v(i, 0, 0), v(i + 1, 0, 0), v(i + 1, 1, 0), v(i, 1, 0),
               v(i, 0, 1), v(i + 1, 0, 1), v(i + 1, 1, 1), v(i, 1, 1))
        blocks.append("    hex (%s) (%d %d 1) simpleGrading (%.8g %.8g 1)"
                      % (" ".join(map(str, ids)), n, p["n_y"], g, p["g_y"]))

    def face(a, b):  # a quad from edge (a, b) in the z = 0 plane, extruded
        return "(%d %d %d %d)" % (a, b, b + 8, a + 8)

    patches = [
        ("inlet", "patch", [face(v(0, 0, 0), v(0, 1, 0))]),
        ("outlet", "patch", [face(v(3, 0, 0), v(3, 1, 0))]),
        ("top", "patch", [face(v(i, 1, 0), v(i + 1, 1, 0)) for i in range(3)]),
        ("floor_upstream", "wall", [face(v(0, 0, 0), v(1, 0, 0))]),
        ("heated", "wall", [face(v(1, 0, 0), v(2, 0, 0))]),
        ("floor_downstream", "wall", [face(v(2, 0, 0), v(3, 0, 0))]),
    ]
    bnd = "".join("    %s\n    {\n        type %s;\n        faces\n        (\n%s\n        );\n    }\n"
                  % (name, typ, "\n".join("            " + f for f in faces))
                  for name, typ, faces in patches)
    return f"""/*--------------------------------*- C++ -*----------------------------------*\\
  blockMeshDict for the heated plate (openfoam_ref/heated_plate)
  generated by openfoam_ref/heated_plate/make_mesh.py --mesh {mesh_name}
  cells: {cell_count(p)}; first floor cell {p['first_cell_height']:.4g} m,
  first heated cell {p['first_cell_width']:.4g} m wide at x = {X_LEAD}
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
{chr(10).join(verts)}
);

blocks
(
{chr(10).join(blocks)}
);

edges
(
);

boundary
(
{bnd});

defaultPatch
{{
    name frontAndBack;
    type empty;
}}

// ************************************************************************* //
"""


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", choices=sorted(LEVELS), required=True)
    ap.add_argument("--out", default="-", help="output file (default stdout)")
    ap.add_argument("--info", action="store_true", help="print the parameters and cell count")
    a = ap.parse_args(argv)
    p = mesh_parameters(LEVELS[a.mesh])
    if a.info:
        for k, val in p.items():
            print(f"{k} = {val}")
        print(f"cells = {cell_count(p)}")
        return 0
    text = block_mesh_dict(p, a.mesh)
    if a.out == "-":
        sys.stdout.write(text)
    else:
        with open(a.out, "w") as fh:
            fh.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
