#!/usr/bin/env python3
"""Write an interFoam case directory for one of the thermosph dam-break scenes (SPEC §2.2-2.3,
and the plain dam break of SPEC §3).

Heated scenes (tank 3.0 m x 2.0 m, water column 1.0 m x 0.6 m in the lower left corner,
obstacles heated to 1000 K, water at 300 K):

    cylinder            one cylinder D = 0.2 m at (1.5, 0.2)
    two_cylinders       cylinders at (1.5, 0.2) and (1.9, 0.2)
    cylinder_square     cylinder at (1.5, 0.2) + square of side 0.2 centred at (1.9, 0.2)

Plain scene (cases/dam_break.toml, Martin & Moyce 1952): no bodies, no heat; tank 4a x 3a,
water column a x 2a, a = 0.146 m; time t* = t sqrt(2g/a) (L_ref = a/2), the T of Martin &
Moyce; uniform mesh of spacing h = a/N, N = 20, 40, 80 (coarse, medium, fine; smoke 10);
fields written every 0.005 s (the SPH output interval) to t = 0.3 s (T = 3.48).

    plain               the SPH `dam_break` case

Open-top scene (cases/dam_break_pysph.toml, PySPH's dam_break_2d set-up): no bodies, no heat;
tank 4 m x 4 m whose top is the atmosphere (the standard atmosphere conditions of OpenFOAM's
damBreak tutorial: totalPressure p0 = 0 for p_rgh, pressureInletOutletVelocity, inletOutlet
alpha with inflow alpha = 0); water column 1 m x 2 m; t* = t sqrt(2g/a) with a = 1 m; uniform
mesh h = 1/33, 1/50, 1/66 m (coarse, medium, fine; smoke 1/10): the spacings nearest the SPH
dx = 0.03 (and 0.02, 0.015) that put grid lines on x = 1 m and y = 2 m; fields written every
0.05 s (the SPH output interval) to t = 1.0 s.

    pysph               the SPH `dam_break_pysph` case

Heated pool (SPEC §3, "a pool whose floor is suddenly hot" and "thin films", case heat_pool):
still water of depth H at 300 K in a narrow tank of floor width POOL_WIDTH = 0.01 m, air above
it up to 1.5 H under a closed, adiabatic top (noSlip, as the heated tank's walls), symmetry
sides; the floor (patch `floor`, noSlip) is heated to 1000 K from t = 0 with the heated bodies'
boundary condition. The problem is 1D (the closed top and incompressibility keep the column at
rest). Uniform square cells of side h; H/h = N cells across the depth, ceil(N/2) cells of air,
max(1, round(W/h)) cells across the floor (square for even N); mesh names coarse, medium,
fine, smoke and n<N> (any N); fields written every 0.01 s; no t*.

    pool                H = 0.2 m, to t = 1.0 s; h = 5, 2.5, 1.25 mm (N = 40, 80, 160; smoke 20)
    film                H = 0.02 m, to t = 0.5 s; N = 4, 8, 16 (coarse, medium, fine; smoke 2)

Strip surge (cases/heat_strip_surge.toml, case heat_strip_surge): a shallow dam break, column
0.4 m x 0.1 m at 300 K in a closed tank 2.0 m x 0.4 m (noSlip, adiabatic walls), whose floor
segment STRIP (0.6 <= x <= 1.6 m, patch `strip`: the middle one of three blocks) is held at
1000 K with the heated bodies' condition; the water route and the settings of the heated
scenes. Uniform squares h = 10, 5, 2.5 mm (coarse, medium, fine; 10, 20, 40 cells across the
initial depth; smoke 20 mm); fields every 0.01 s to t = 1.5 s; t* = t (no scaling).

    strip_surge         the SPH `heat_strip_surge` case

Mesh: Cartesian, built by OpenFOAM's own tools from a script with one resolution parameter h
(the background spacing): blockMesh (uniform h over the tank, one cell thick, `empty` front and
back), two levels of 2D split-hex refinement (refineMesh in x and y only) in boxes around the
obstacles (h/2, then h/4 within 0.07 m of them), and the obstacles cut out with topoSet +
subsetMesh (cells whose centre lies inside are removed; the exposed faces form the wall patch
body<b>). The bodies are therefore staircases of cells of size h/4. Levels: coarse h = 1/40,
medium 1/60, fine 1/80 (h/4 = 6.25, 4.17, 3.13 mm; D/(h/4) = 32, 48, 64); `smoke` h = 1/20 for
the smoke test. These h put grid lines on x = 1.0 m and y = 0.6 m, so the initial column is
exact.
Why not body-fitted: an O-grid blockMesh (and snappyHexMesh-type snapping, which produces the
same kind of skewed cells) was tried first. interFoam (v1912) diverged within a few dozen
time steps on it, even for water at rest with a flat free surface and even for water alone;
velocities grew from round-off at the skewed O-grid corner cells, and the same happened on a
plain sheared two-block tank (26 deg non-orthogonality), whereas icoFoam and pimpleFoam ran
stably on the same O-grid (they use grad(p) for the velocity correction, interFoam
reconstructs it from the face fluxes; this is the likely cause, not proven). The Cartesian
split-hex mesh has no non-orthogonality apart from the refinement interfaces and runs stably.
Cost of the choice: a staircase body (forces and heat flux converge at first order in h/4).

Temperature (passive, as in the SPH model): theta = (T - 300)/700 is carried by the
scalarTransport function object in its mass-flux form with the water's own mass and mass flux,
    d(rho' theta)/dt + div(rhoPhi' theta) = div(D' grad theta),
    rho' = rho - rho_a = (rho_w - rho_a) alpha,  rhoPhi' = rhoPhi - rho_a phi_0 = (rho_w - rho_a) alphaPhi,
    D' = (rho_w - rho_a) kappa min(1, alpha/A), at least DAIR_FRACTION of (rho_w - rho_a) kappa,
built each step by function objects (reference, subtract, limitFields) from interFoam's rho,
rhoPhi (= (rho_w - rho_a) alphaPhi + rho_a phi with the MULES, interface-compressed water flux
alphaPhi and the volume flux phi_0 of the step) and alpha. Divided by rho_w - rho_a this is the
water's energy equation d(alpha theta)/dt + div(alphaPhi theta) = div(kappa alpha' grad theta):
theta moves with the water flux that moves alpha, the air has no heat capacity and (to 1e-5)
no conductivity, so the heat stays with the water by construction and the water's heat
rho_w c_p 700 int alpha theta dV is the conserved quantity. kappa = nu/Pr = 6.667e-4 m^2/s.
The subtraction rhoPhi - phi_0 mixes kg/s and m^3/s (numerically rho_a = 1 kg/m^3), so the
case switches OpenFOAM's dimension checking off (controlDict DebugSwitches dimensionSet 0); the
flow solution is unchanged by that. On each heated body the boundary condition (exprMixed) is
theta = 1 on faces whose cell holds water (alpha > A) and adiabatic elsewhere, so heat
enters only where water touches the body; there D' = (rho_w - rho_a) kappa exactly, so the
measured q_b = rho_w c_p kappa 700 int grad(theta).n dA is the applied flux. The wet threshold
A is WET_ALPHA = 0.5 unless the run sets it (run_dam_break.py --wet-alpha): a face is wet where
its cell lies on the water side of the interface, the alpha = 0.5 contour that the comparisons
take for the free surface. A = 0.99 (the threshold of runs made before the option) heats a
share of the wetted faces that falls with every mesh refinement where the interface cells are
thin or the water aerated, and is no mesh-converged reference (openfoam_ref/README.md, "The wet
threshold A"). A also applies to the boundary condition of the cross-check routes below.
Numerics of the water route: limitedLinear01 convection, the matrix relaxed with factor 1 (as
for every equation of the case: diagonal dominance, a small deferred-correction source) and
theta clipped to [0, 1] after each step (limitFields): in cells of near-zero heat capacity
(alpha ~ 1e-8 at the edge of thin jets) the implicit transport is ill-determined, and without
the clip theta grew without bound there in the two-body scenes. Both act only where the
capacity is tiny; the heat they add or remove is the measured heat-balance residual.
Limits: interface cells hold a mixture whose water carries the cell's theta; in the air theta
is only an (unphysical, heat-free) extension of the water's; T has no effect on the flow.
Three other routes run alongside in every case, as a measured cross-check:
(M) theta with the mixture mass flux rhoPhi and rho, D = rho_w kappa everywhere (`thetaM`, the
reference until the water route was added): conserves water + air heat, but the air (1/1000
of the heat capacity, and the water's conductivity D) takes up 1.2-1.7 % of the heat;
(A) e = alpha theta transported with the mixture flux phi (`alphaTheta`, phase mode:
diffusion only where alpha > 0.99): conservative, but e is not compressed with the interface
and smears into the air; (B) theta transported with the water flux alphaPhi0.water (`theta`,
the function object's phase mode as designed): no heat in the air, but d(theta)/dt lacks the
factor alpha, so heat is destroyed in cells the water leaves.
metrics.json carries the heat balance of all four.
"""
import argparse
import math
import os
import re
import sys

# ---------------------------------------------------------------------------- constants
G = 9.81
L_WY = 0.6
T_REF = 300.0
T_BODY = 1000.0
RHO_W = 1000.0
NU_W = 1.0e-6
CP_W = 4180.0
PR = 0.0015
KAPPA = NU_W / PR                       # 6.6667e-4 m^2/s
K_W = RHO_W * CP_W * KAPPA              # 2786.7 W/(m K)
RHO_A = 1.0
NU_A = 1.48e-5
TRANSPORTED = ("thetaW", "thetaM", "alphaTheta", "theta")   # scalarTransport fields
DAIR_FRACTION = 1.0e-5                  # floor of the water-route diffusivity (air), of rho kappa
WET_ALPHA = 0.5                         # wet threshold A: heated faces and full D' where alpha > A
LEGACY_WET_ALPHA = 0.99                 # A of the cases written before the threshold was an option
SPAN = 1.0                              # mesh thickness in z (m): integrals are per metre
A_PLAIN = 0.146                         # column width a of the plain dam break (m)
TANK = {"heated": (3.0, 2.0), "plain": (4 * A_PLAIN, 3 * A_PLAIN), "pysph": (4.0, 4.0)}
COLUMN = {"heated": (1.0, 0.6), "plain": (A_PLAIN, 2 * A_PLAIN), "pysph": (1.0, 2.0)}
L_REF = {"heated": L_WY, "plain": A_PLAIN / 2, "pysph": 0.5}   # t* = t sqrt(g / L_REF)
WRITE_DT = {"heated": 0.02, "plain": 0.005, "pysph": 0.05}    # field writes (s), also at every t*
OPEN_TOP = ("pysph",)                   # kinds whose tank top is the atmosphere
POOL_CASE = "heat_pool"                 # the heated pool's case: its variants are its scenes
POOL_DEPTH = {"pool": 0.2, "film": 0.02}   # water depth H (m) of each variant
POOL_SCENES = tuple(sorted(POOL_DEPTH))
POOL_WIDTH = 0.01                       # floor width W (m): symmetry sides, a 1D problem
for _s, _h in POOL_DEPTH.items():
    TANK[_s] = (POOL_WIDTH, 1.5 * _h)   # at even N; see Mesh.pool_cells
    COLUMN[_s] = (POOL_WIDTH, _h)
    L_REF[_s] = _h                      # t* = t sqrt(g/H): not used by the pool
    WRITE_DT[_s] = 0.01
# The strip surge (case heat_strip_surge, cases/heat_strip_surge.toml): a shallow dam break
# over a heated floor strip; time is not scaled (t* = t: L_REF = G)
SURGE = "strip_surge"
TANK[SURGE] = (2.0, 0.4)
COLUMN[SURGE] = (0.4, 0.1)
L_REF[SURGE] = G
WRITE_DT[SURGE] = 0.01
STRIP = (0.6, 1.6)                      # the heated floor segment (patch `strip`), x in m
MAX_DT = 0.01                           # maxDeltaT (s) of every scene
R_CYL = 0.1
HALF_SQ = 0.1

MESHES = {"heated": {"coarse": 1.0 / 40.0, "medium": 1.0 / 60.0, "fine": 1.0 / 80.0,
                     # very coarse level for the smoke test only
                     "smoke": 1.0 / 20.0},
          "plain": {"coarse": A_PLAIN / 20, "medium": A_PLAIN / 40, "fine": A_PLAIN / 80,
                    "smoke": A_PLAIN / 10},
          "pysph": {"coarse": 1.0 / 33, "medium": 1.0 / 50, "fine": 1.0 / 66, "smoke": 1.0 / 10},
          "pool": {"coarse": 0.005, "medium": 0.0025, "fine": 0.00125, "smoke": 0.01},
          "film": {"coarse": 0.02 / 4, "medium": 0.02 / 8, "fine": 0.02 / 16, "smoke": 0.02 / 2},
          SURGE: {"coarse": 0.01, "medium": 0.005, "fine": 0.0025, "smoke": 0.02}}

SCENES = {
    "cylinder": [("cylinder", (1.5, 0.2))],
    "two_cylinders": [("cylinder", (1.5, 0.2)), ("cylinder", (1.9, 0.2))],
    "cylinder_square": [("cylinder", (1.5, 0.2)), ("square", (1.9, 0.2))],
    "plain": [],
    "pysph": [],
    "pool": [],
    "film": [],
    SURGE: [],
}
CASE_NAMES = {"dam_break_cylinder": "cylinder",
              "dam_break_two_cylinders": "two_cylinders",
              "dam_break_cylinder_square": "cylinder_square",
              "dam_break": "plain",
              "dam_break_pysph": "pysph",
              "heat_strip_surge": SURGE}
T_STARS = {"cylinder": [2.43, 4.04, 5.82, 6.79, 8.90, 47.63],
           "two_cylinders": [2.43, 4.04, 5.82, 6.79],
           "cylinder_square": [2.43, 4.04, 5.82, 6.79],
           "plain": [],                # plain: one run, field writes every 0.005 s exactly
           "pysph": [],                # pysph: one run, field writes every 0.05 s exactly
           "pool": [], "film": [],     # heated pool: one run, field writes every 0.01 s
           SURGE: []}                  # strip surge: one run, field writes every 0.01 s
T_END = {"plain": 0.3, "pysph": 1.0, "pool": 1.0, "film": 0.5, SURGE: 1.5}   # default end (s), where not T_STAR_END
T_STAR_END = {"cylinder": 8.90, "two_cylinders": 6.79, "cylinder_square": 6.79}


def kind(scene):
    """"plain", "pysph" (no bodies, no heat), "pool", "film" (the heated pool), SURGE (the
    strip surge) or "heated": selects TANK, COLUMN, L_REF, WRITE_DT, MESHES."""
    return scene if scene in ("plain", "pysph", SURGE) + POOL_SCENES else "heated"


def pool(scene):
    """The heated pool's variants: the floor is the heated wall, no bodies."""
    return scene in POOL_SCENES


def heated(scene):
    return kind(scene) == "heated" or pool(scene) or scene == SURGE


def heated_patches(scene):
    """The patches held at 1000 K: the bodies, the pool's floor or the surge's floor strip."""
    if pool(scene):
        return ["floor"]
    if scene == SURGE:
        return ["strip"]
    return ["body%d" % b for b in range(len(SCENES[scene]))]


def scene_of(case, variant=None):
    """The scene of a case (and, for the heated pool, of its variant); ValueError naming what
    is missing or unknown."""
    if case == POOL_CASE:
        if variant not in POOL_SCENES:
            raise ValueError("%s needs --variant %s (got %s)" % (case, "|".join(POOL_SCENES), variant))
        return variant
    if case not in CASE_NAMES:
        raise ValueError("unknown case '%s'" % case)
    if variant is not None:
        raise ValueError("case %s has no variants (got --variant %s)" % (case, variant))
    return CASE_NAMES[case]


def mesh_spacing(scene, mesh):
    """Background spacing h of a mesh name: MESHES of the scene's kind, and for the pool also
    n<N> (N cells across the depth). ValueError naming the mesh otherwise."""
    levels = MESHES[kind(scene)]
    if mesh in levels:
        return levels[mesh]
    m = re.fullmatch(r"n([1-9][0-9]*)", mesh)
    if pool(scene) and m:
        return POOL_DEPTH[scene] / int(m.group(1))
    raise ValueError("mesh '%s' unknown for scene %s (meshes: %s%s)"
                     % (mesh, scene, ", ".join(sorted(levels)), ", n<N>" if pool(scene) else ""))


def t_of_tstar(ts, scene="cylinder"):
    return ts / math.sqrt(G / L_REF[kind(scene)])


def tstar_of_t(t, scene="cylinder"):
    return t * math.sqrt(G / L_REF[kind(scene)])


def default_t_end(scene):
    return T_END[scene] if scene in T_END else t_of_tstar(T_STAR_END[scene], scene)


HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  thermosph dam-break reference ({scene}, h = {h:.6g} m), written by dam_break_case.py
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{loc}";
    object      {obj};
}}
"""


def header(scene, h, cls, loc, obj):
    return HEADER.format(scene=scene, h=h, cls=cls, loc=loc, obj=obj)


# ---------------------------------------------------------------------------- mesh
# Refinement boxes (level 1 halves h, level 2 quarters it) around the obstacles.
REFINE_MARGIN = (0.25, 0.15)      # level-1 box: obstacle tiles +- this (x, y) margin
REFINE2_MARGIN = (0.07, 0.07)     # level-2 box around the obstacles


class Mesh:
    """Uniform Cartesian blockMesh background of spacing h, refined twice (2D, split-hex)
    around the obstacles with refineMesh, obstacles removed with subsetMesh."""

    def __init__(self, scene, h):
        self.scene = scene
        self.h = h
        self.obstacles = SCENES[scene]
        self.tank = TANK[kind(scene)]
        if pool(scene):
            nx, nw, na = self.pool_cells()
            self.tank = (POOL_WIDTH, (nw + na) * h)

    def pool_cells(self):
        """The pool's cells across the floor, across the depth (N = H/h, an integer) and in
        the air above (ceil(N/2): the top at 1.5 H for even N)."""
        depth = POOL_DEPTH[self.scene]
        nw = int(round(depth / self.h))
        if nw < 1 or abs(nw * self.h - depth) > 1e-9 * depth:
            raise ValueError("pool: the depth %g m is not a whole number of cells h = %g m"
                             % (depth, self.h))
        return max(1, int(round(POOL_WIDTH / self.h))), nw, (nw + 1) // 2

    def nxy(self):
        if pool(self.scene):
            nx, nw, na = self.pool_cells()
            return nx, nw + na
        return int(round(self.tank[0] / self.h)), int(round(self.tank[1] / self.h))

    def x_breaks(self):
        """x of the block boundaries: one block, or for the strip surge three blocks whose
        middle floor is the heated strip."""
        Lx = self.tank[0]
        return [0.0, STRIP[0], STRIP[1], Lx] if self.scene == SURGE else [0.0, Lx]

    def walls(self):
        """blockMeshDict patches of the tank. Vertices: bottom row b_k = k (k = 0..nb), top row
        t_k = 2 nb + 1 - k, the back plane + 2 (nb + 1); for one block the faces are (0 1 5 4)
        floor, (1 2 6 5) right, (2 3 7 6) top, (3 0 4 7) left."""
        nb = len(self.x_breaks()) - 1
        back = 2 * (nb + 1)
        b = lambda k: k
        t = lambda k: 2 * nb + 1 - k
        quad = lambda p, q: "(%d %d %d %d)" % (p, q, q + back, p + back)
        floor = [quad(b(k), b(k + 1)) for k in range(nb)]
        right, left = [quad(b(nb), t(nb))], [quad(t(0), b(0))]
        top = [quad(t(k + 1), t(k)) for k in range(nb)]
        patch = lambda name, typ, faces: "    %s { type %s; faces ( %s ); }" % (name, typ, " ".join(faces))
        if pool(self.scene):
            return "\n".join([patch("floor", "wall", floor), patch("walls", "wall", top),
                              patch("sides", "symmetry", right + left)])
        if kind(self.scene) in OPEN_TOP:
            return "\n".join([patch("walls", "wall", floor + right + left),
                              patch("atmosphere", "patch", top)])
        if self.scene == SURGE:
            return "\n".join([patch("walls", "wall", [floor[0], floor[2]] + right + top + left),
                              patch("strip", "wall", [floor[1]])])
        return patch("walls", "wall", floor + right + top + left)

    def boxes(self):
        """The two refinement boxes (none without obstacles)."""
        if not self.obstacles:
            return []
        xs = [c[0] for _, c in self.obstacles]
        x0, x1 = min(xs) - 0.1, max(xs) + 0.1
        y0, y1 = 0.1, 0.3
        mx, my = REFINE_MARGIN
        m2x, m2y = REFINE2_MARGIN
        b1 = (x0 - mx, -1.0, x1 + mx, y1 + my)
        b2 = (x0 - m2x, -1.0, x1 + m2x, y1 + m2y)
        return b1, b2

    def cells_estimate(self):
        nx, ny = self.nxy()
        n = nx * ny
        for lev, (x0, _, x1, y1) in enumerate(self.boxes()):
            n += 3 * (x1 - x0) * y1 / (self.h / 2 ** lev) ** 2
        return int(n)

    def block_mesh_dict(self):
        nx, ny = self.nxy()
        Lx, Ly = self.tank
        xs = self.x_breaks()
        nb = len(xs) - 1
        front = [(x, 0.0) for x in xs] + [(x, Ly) for x in reversed(xs)]
        verts = " ".join("(%g %g 0)" % v for v in front) + "\n    " \
            + " ".join("(%g %g %g)" % (x, y, SPAN) for x, y in front)
        back = 2 * (nb + 1)
        blocks, fb_faces = [], []
        for k in range(nb):
            b0, b1, t1, t0 = k, k + 1, 2 * nb - k, 2 * nb + 1 - k
            nk = nx if nb == 1 else int(round((xs[k + 1] - xs[k]) / self.h))
            blocks.append("hex (%d %d %d %d %d %d %d %d) (%d %d 1) simpleGrading (1 1 1)"
                          % (b0, b1, t1, t0, b0 + back, b1 + back, t1 + back, t0 + back, nk, ny))
            fb_faces += ["(%d %d %d %d)" % (b0, t0, t1, b1),
                         "(%d %d %d %d)" % (b0 + back, b1 + back, t1 + back, t0 + back)]
        out = [header(self.scene, self.h, "dictionary", "system", "blockMeshDict")]
        out.append("""scale 1;
vertices
(
    %(verts)s
);
blocks ( %(blocks)s );
edges ();
boundary
(
%(walls)s
    frontAndBack { type empty; faces ( %(fb)s ); }
%(bodies)s);
mergePatchPairs ();
""" % {"verts": verts, "blocks": "\n         ".join(blocks), "fb": " ".join(fb_faces),
       "walls": self.walls(),
       "bodies": "".join("    body%d { type wall; faces (); }\n" % b
                         for b in range(len(self.obstacles)))})
        return "".join(out)

    def topo_set_dicts(self):
        """topoSetDict files: refine1, refine2, and one per obstacle (cells to keep)."""
        d = {}
        for name, (x0, y0, x1, y1) in zip(("refine1", "refine2"), self.boxes()):
            d[name] = """actions
(
    { name r; type cellSet; action new; source boxToCell;
      sourceInfo { box (%.10g %.10g -1) (%.10g %.10g 2); } }
);
""" % (x0, y0, x1, y1)
        for b, (kind, (xc, yc)) in enumerate(self.obstacles):
            if kind == "cylinder":
                src = ("cylinderToCell; sourceInfo { p1 (%.10g %.10g -1); p2 (%.10g %.10g 2); radius %.10g; }"
                       % (xc, yc, xc, yc, R_CYL))
            else:
                src = ("boxToCell; sourceInfo { box (%.10g %.10g -1) (%.10g %.10g 2); }"
                       % (xc - HALF_SQ, yc - HALF_SQ, xc + HALF_SQ, yc + HALF_SQ))
            d["body%d" % b] = """actions
(
    { name keep; type cellSet; action new; source %s }
    { name keep; type cellSet; action invert; }
);
""" % src
        return d

    def mesh_script(self):
        lines = ["#!/bin/sh", "# written by dam_break_case.py: build the mesh of this case", "set -e",
                 "blockMesh > log.blockMesh 2>&1"]
        for lev in ("refine1", "refine2")[:len(self.boxes())]:
            lines.append("topoSet -dict system/topoSetDict.%s > log.topoSet.%s 2>&1" % (lev, lev))
            lines.append("refineMesh -dict system/refineMeshDict -overwrite > log.refineMesh.%s 2>&1" % lev)
        for b in range(len(self.obstacles)):
            lines.append("topoSet -dict system/topoSetDict.body%d > log.topoSet.body%d 2>&1" % (b, b))
            lines.append("subsetMesh keep -patch body%d -overwrite > log.subsetMesh.body%d 2>&1" % (b, b))
        lines.append("rm -rf constant/polyMesh/sets 0/cellLevel 0/pointLevel 2>/dev/null || true")
        lines.append("rm -rf 0 && cp -r 0.orig 0")
        lines.append("checkMesh > log.checkMesh 2>&1")
        return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------- case files
def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def field_file(scene, h, cls, obj, dims, internal, bcs):
    s = header(scene, h, cls, "0", obj)
    s += "dimensions      %s;\n\ninternalField   %s;\n\nboundaryField\n{\n" % (dims, internal)
    for name, body in bcs:
        s += "    %s\n    {\n%s    }\n" % (name, "".join("        %s\n" % l for l in body))
    return s + "}\n"


WATER_VOLUME_FO = """    waterVolume
    {
        // int alpha.water dV at every step (the water's volume, m^3 over the span)
        type            volFieldValue;
        libs            (fieldFunctionObjects);
        regionType      all;
        operation       volIntegrate;
        fields          (alpha.water);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
"""


def controls(scene, wet_alpha=WET_ALPHA):
    """The function objects of the case: for the plain scene only the water volume; for the
    heated scenes the temperature routes (water route: D' = (rho_w - rho_a) kappa
    min(1, alpha/wet_alpha)), and heat flows and forces on each heated patch."""
    if not heated(scene):
        return [WATER_VOLUME_FO]
    fo = []
    # Reference route: the water's heat. theta carried with the water only:
    #   d(rhoWater theta)/dt + div(rhoPhiWater theta) = div(DthetaW grad theta)
    # rhoWater = rho - rho_a = (rho_w - rho_a) alpha, rhoPhiWater = rhoPhi - rho_a phi_0 =
    # (rho_w - rho_a) alphaPhi0.water (the MULES water flux of the step, phi_0 the volume flux
    # the step's alpha equation used), DthetaW = (rho_w - rho_a) kappa min(1, alpha/A) (floor
    # DAIR_FRACTION). The conserved quantity is (rho_w - rho_a) int alpha theta dV: the air
    # holds no heat. DebugSwitches dimensionSet 0 (controlDict): OpenFOAM's dimension check
    # is switched off, because rhoPhi - phi_0 subtracts a volume flux (m3/s) from a mass flux
    # (kg/s); numerically rho_a = 1 kg/m3, and the result keeps the dimensions kg/s that
    # select scalarTransport's mass-flux form.
    drho = RHO_W - RHO_A
    # Restarts: rhoWater is written at every write time and read back on start (readFields),
    # and rhoWaterOld (ddt of rhoWater, before rhoWater is updated) makes OpenFOAM keep the
    # capacity of the step start as rhoWater's old time from the first step on; with the
    # <field>End copies below a restart continues from exactly the state of the restart time.
    fo.append("""    rhoWaterRestart
    {
        type            readFields;
        libs            (fieldFunctionObjects);
        fields          (rhoWater);
        readOnStart     true;
        executeControl  timeStep;
        writeControl    none;
        log             false;
    }
    rhoWaterOld
    {
        type            ddt;
        libs            (fieldFunctionObjects);
        field           rhoWater;
        result          ddtRhoWater;
        executeControl  timeStep;
        writeControl    none;
        log             false;
    }
    rhoWater
    {
        // (rho_w - rho_a) alpha.water = rho - rho_a
        type            reference;
        libs            (fieldFunctionObjects);
        field           rho;
        result          rhoWater;
        offset          %(mra).10g;
        executeControl  timeStep;
        writeControl    writeTime;
        log             false;
    }
    rhoPhiWater
    {
        // rhoPhi - rho_a phi_0 = (rho_w - rho_a) alphaPhi0.water (rho_a = 1)
        type            subtract;
        libs            (fieldFunctionObjects);
        fields          (rhoPhi phi_0);
        result          rhoPhiWater;
        executeControl  timeStep;
        writeControl    none;
        log             false;
    }
    DthetaWater
    {
        // (rho_w - rho_a) kappa alpha/%(wet)s, then limited to [DAIR, (rho_w - rho_a) kappa]
        type            reference;
        libs            (fieldFunctionObjects);
        field           alpha.water;
        result          DthetaWater;
        scale           %(dsc).10g;
        executeControl  timeStep;
        writeControl    none;
        log             false;
    }
    DthetaWaterLimit
    {
        type            limitFields;
        libs            (fieldFunctionObjects);
        fields          (DthetaWater);
        limit           both;
        min             %(dmin).10g;
        max             %(dmax).10g;
        executeControl  timeStep;
        writeControl    none;
        log             false;
    }
    heatWater
    {
        // reference route: theta carried by the water mass only (see dam_break_case.py)
        type            scalarTransport;
        libs            (solverFunctionObjects);
        field           thetaW;
        phi             rhoPhiWater;
        rho             rhoWater;
        nut             DthetaWater;        // diffusivity field (kg/(m s))
        bounded01       false;
        resetOnStartUp  false;
        nCorr           0;
        executeControl  timeStep;
        writeControl    writeTime;
    }
    thetaWLimit
    {
        // theta within its physical bounds [0, 1]: in cells of near-zero heat capacity
        // (alpha ~ 1e-8 at the edge of thin jets) the transport is ill-determined and, left
        // alone, grows without bound there (seen in the two-body scenes); the heat this clip
        // removes or adds is part of the measured balance residual
        type            limitFields;
        libs            (fieldFunctionObjects);
        fields          (thetaW);
        limit           both;
        min             0;
        max             1;
        executeControl  timeStep;
        writeControl    none;
        log             false;
    }
    gradThetaW
    {
        type            grad;
        libs            (fieldFunctionObjects);
        field           thetaW;
        result          gradThetaW;
        executeControl  timeStep;
        writeControl    none;
        log             false;
    }
    heatWaterIntegrals
    {
        // int alpha thetaW dV, int rhoWater thetaW dV
        type            volFieldValue;
        libs            (fieldFunctionObjects);
        regionType      all;
        operation       weightedVolIntegrate;
        weightField     alpha.water;
        fields          (thetaW);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
    heatWaterAir
    {
        // int (1 - alpha) thetaW dV: air-side temperature excess (no heat: zero capacity)
        type            volFieldValue;
        libs            (fieldFunctionObjects);
        regionType      all;
        operation       weightedVolIntegrate;
        weightField     alpha.air;
        fields          (thetaW);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
""" % {"mra": -RHO_A, "dsc": drho * KAPPA / wet_alpha, "wet": "%g" % wet_alpha,
       "dmin": drho * KAPPA * DAIR_FRACTION,
       "dmax": drho * KAPPA})
    fo.append("""    heat
    {
        // dimensionless heat content per unit volume e = alpha.water*(T-300)/700
        type            scalarTransport;
        libs            (solverFunctionObjects);
        field           alphaTheta;
        phase           alpha.water;        // diffusivity only where alpha > 0.99
        phasePhiCompressed phi;             // mixture volume flux
        D               %.10g;
        bounded01       false;
        resetOnStartUp  false;
        nCorr           0;
        executeControl  timeStep;
        writeControl    writeTime;
    }
    heatPhase
    {
        // temperature excess theta = (T-300)/700 carried by the water flux (alphaPhi0.water)
        type            scalarTransport;
        libs            (solverFunctionObjects);
        field           theta;
        phase           alpha.water;        // diffusivity only where alpha > 0.99
        phasePhiCompressed alphaPhi0.water; // MULES water volume flux
        D               %.10g;
        bounded01       false;
        resetOnStartUp  false;
        nCorr           0;
        executeControl  timeStep;
        writeControl    writeTime;
    }
    heatMass
    {
        // theta carried by the mass flux rhoPhi: rho-weighted, conservative (int rho theta)
        type            scalarTransport;
        libs            (solverFunctionObjects);
        field           thetaM;
        phi             rhoPhi;
        rho             rho;
        D               %.10g;             // rho_water kappa (kg/(m s)), everywhere
        bounded01       false;
        resetOnStartUp  false;
        nCorr           0;
        executeControl  timeStep;
        writeControl    writeTime;
    }
    gradThetaM
    {
        type            grad;
        libs            (fieldFunctionObjects);
        field           thetaM;
        result          gradThetaM;
        executeControl  timeStep;
        writeControl    none;
        log             false;
    }
    heatMassIntegrals
    {
        type            volFieldValue;
        libs            (fieldFunctionObjects);
        regionType      all;
        operation       weightedVolIntegrate;
        weightField     rho;
        fields          (thetaM);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
    heatMassWater
    {
        type            volFieldValue;
        libs            (fieldFunctionObjects);
        regionType      all;
        operation       weightedVolIntegrate;
        weightField     alpha.water;
        fields          (thetaM);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
    gradTheta
    {
        type            grad;
        libs            (fieldFunctionObjects);
        field           theta;
        result          gradTheta;
        executeControl  timeStep;
        writeControl    none;
        log             false;
    }
    heatPhaseIntegrals
    {
        type            volFieldValue;
        libs            (fieldFunctionObjects);
        regionType      all;
        operation       weightedVolIntegrate;
        weightField     alpha.water;
        fields          (theta);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
    gradAlphaTheta
    {
        type            grad;
        libs            (fieldFunctionObjects);
        field           alphaTheta;
        result          gradAlphaTheta;
        executeControl  timeStep;
        writeControl    none;
        log             false;
    }
    heatIntegrals
    {
        type            volFieldValue;
        libs            (fieldFunctionObjects);
        regionType      all;
        operation       volIntegrate;
        fields          (alphaTheta alpha.water);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
    heatAlphaWeighted
    {
        type            volFieldValue;
        libs            (fieldFunctionObjects);
        regionType      all;
        operation       weightedVolIntegrate;
        weightField     alpha.water;
        fields          (alphaTheta);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
""" % (KAPPA, KAPPA, RHO_W * KAPPA))
    for b, patch in enumerate(heated_patches(scene)):
        fo.append("""    heatFluxWater%(b)d
    {
        // int grad(thetaW).n_out dA over %(p)s: times rho_w c_p kappa 700 = heat into the water
        type            surfaceFieldValue;
        libs            (fieldFunctionObjects);
        regionType      patch;
        name            %(p)s;
        operation       areaNormalIntegrate;
        fields          (gradThetaW);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
    heatFlux%(b)d
    {
        // int grad(e).n_out dA over %(p)s: times rho c_p kappa 700 = heat into the water (W)
        type            surfaceFieldValue;
        libs            (fieldFunctionObjects);
        regionType      patch;
        name            %(p)s;
        operation       areaNormalIntegrate;
        fields          (gradAlphaTheta);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
    heatFluxMass%(b)d
    {
        type            surfaceFieldValue;
        libs            (fieldFunctionObjects);
        regionType      patch;
        name            %(p)s;
        operation       areaNormalIntegrate;
        fields          (gradThetaM);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
    heatFluxPhase%(b)d
    {
        type            surfaceFieldValue;
        libs            (fieldFunctionObjects);
        regionType      patch;
        name            %(p)s;
        operation       areaNormalIntegrate;
        fields          (gradTheta);
        writeFields     false;
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
    forces%(b)d
    {
        type            forces;
        libs            (forces);
        patches         (%(p)s);
        rho             rho;
        p               p;
        U               U;
        CofR            (0 0 0);
        executeControl  timeStep;
        writeControl    timeStep;
        log             false;
    }
""" % {"b": b, "p": patch})
    # The solver writes the transported fields one step stale (its write precedes the function
    # objects of the step); <field>End copies them after this step's transport at each write
    # time, and run_dam_break.py puts their values into <field> before a restart.
    fo.append("".join("""    %(f)sEnd
    {
        type            reference;
        libs            (fieldFunctionObjects);
        field           %(f)s;
        result          %(f)sEnd;
        executeControl  writeTime;
        writeControl    writeTime;
        log             false;
    }
""" % {"f": f} for f in TRANSPORTED))
    return fo


def body_bc(wet_alpha=WET_ALPHA):
    """The temperature condition of the heated patches: theta = 1 on faces whose cell holds
    alpha > wet_alpha, adiabatic elsewhere."""
    return ["type exprMixed;", "value uniform 0;", 'valueExpr "1";', 'gradientExpr "0";',
            'fractionExpr "pos(alpha.water - %g)";' % wet_alpha]


def check_wet_alpha(wet_alpha):
    """ValueError unless 0 < wet_alpha < 1 (the wet threshold A)."""
    if not 0.0 < wet_alpha < 1.0:
        raise ValueError("the wet threshold --wet-alpha must lie in (0, 1) (got %g)" % wet_alpha)


def column_of(scene, column=None):
    """The water column (width, height) of a scene, or the given one: the open-top PySPH tank
    only, inside its walls (ValueError otherwise)."""
    if column is None:
        return COLUMN[kind(scene)]
    if kind(scene) != "pysph":
        raise ValueError("--column: only the PySPH dam break (scene pysph) takes another column")
    w, hh = column
    if not (0.0 < w < TANK["pysph"][0] and 0.0 < hh < TANK["pysph"][1]):
        raise ValueError("--column %g %g: the column must lie inside the %g m x %g m tank"
                         % (w, hh, TANK["pysph"][0], TANK["pysph"][1]))
    return (float(w), float(hh))


def write_case(case_dir, scene, h, t_end=None, max_co=0.5, max_dt=MAX_DT, wet_alpha=WET_ALPHA,
               column=None):
    check_wet_alpha(wet_alpha)
    column = column_of(scene, column)
    m = Mesh(scene, h)
    nbody = len(m.obstacles)
    write(os.path.join(case_dir, "system/blockMeshDict"), m.block_mesh_dict())
    for name, body in m.topo_set_dicts().items():
        write(os.path.join(case_dir, "system/topoSetDict.%s" % name),
              header(scene, h, "dictionary", "system", "topoSetDict") + body)
    write(os.path.join(case_dir, "system/refineMeshDict"),
          header(scene, h, "dictionary", "system", "refineMeshDict") + """
set             r;
coordinateSystem global;
globalCoeffs    { tan1 (1 0 0); tan2 (0 1 0); }
directions      (tan1 tan2);
useHexTopology  false;
geometricCut    true;
writeMesh       false;
""")
    write(os.path.join(case_dir, "mesh.sh"), m.mesh_script())
    os.chmod(os.path.join(case_dir, "mesh.sh"), 0o755)
    if t_end is None:
        t_end = default_t_end(scene)
    tank = m.tank
    fo = controls(scene, wet_alpha)
    write(os.path.join(case_dir, "system/controlDict"),
          header(scene, h, "dictionary", "system", "controlDict") + """
application     interFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         %.10g;
deltaT          1e-4;
writeControl    adjustable;
writeInterval   %g;
purgeWrite      0;
writeFormat     ascii;
writePrecision  8;
writeCompression off;
timeFormat      general;
timePrecision   10;
runTimeModifiable yes;
adjustTimeStep  yes;
maxCo           %g;
maxAlphaCo      %g;
maxDeltaT       %g;

DebugSwitches
{
    // rhoPhiWater = rhoPhi - phi_0 (see the function object): no dimension checks
    dimensionSet    0;
}

functions
{
%s}
""" % (t_end, WRITE_DT[kind(scene)], max_co, max_co, max_dt, "".join(fo)))
    write(os.path.join(case_dir, "system/fvSchemes"),
          header(scene, h, "dictionary", "system", "fvSchemes") + """
ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    default                 none;
    div(rhoPhi,U)           Gauss linearUpwind grad(U);
    div(phi,alpha)          Gauss vanLeer;
    div(phirb,alpha)        Gauss linear;
    div(phi,alphaTheta)     Gauss limitedLinear01 1;
    div(phi,theta)          Gauss limitedLinear01 1;
    div(phi,thetaM)         Gauss limitedLinear01 1;
    div(phi,thetaW)         Gauss limitedLinear01 1;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
""")
    write(os.path.join(case_dir, "system/fvSolution"),
          header(scene, h, "dictionary", "system", "fvSolution") + """
solvers
{
    "alpha.water.*"
    {
        nAlphaCorr      2;
        nAlphaSubCycles 1;
        cAlpha          1;
        MULESCorr       yes;
        nLimiterIter    5;
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-8;
        relTol          0;
    }
    "pcorr.*"
    {
        solver          PCG;
        preconditioner  DIC;
        tolerance       1e-5;
        relTol          0;
    }
    p_rgh
    {
        solver          GAMG;
        smoother        DIC;
        tolerance       1e-7;
        relTol          0.05;
    }
    p_rghFinal
    {
        $p_rgh;
        relTol          0;
    }
    U
    {
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-6;
        relTol          0;
    }
    "(alphaTheta|theta|thetaM|thetaW)"
    {
        solver          PBiCGStab;
        preconditioner  DILU;
        tolerance       1e-12;
        relTol          0;
    }
}

PIMPLE
{
    momentumPredictor   no;
    nOuterCorrectors    1;
    nCorrectors         3;
    nNonOrthogonalCorrectors 0;
    pRefPoint           (%.10g %.10g 0.5);
    pRefValue           0;
}

relaxationFactors { equations { ".*" 1; } }

""" % (tank[0] / 60, tank[1] * 0.975))   # in the air near the top left corner
    write(os.path.join(case_dir, "system/setFieldsDict"),
          header(scene, h, "dictionary", "system", "setFieldsDict") + """
defaultFieldValues ( volScalarFieldValue alpha.water 0 );
regions
(
    boxToCell
    {
        box (-1 -1 -1) (%.10g %.10g 2);
        fieldValues ( volScalarFieldValue alpha.water 1 );
    }
);
""" % column)
    write(os.path.join(case_dir, "constant/transportProperties"),
          header(scene, h, "dictionary", "constant", "transportProperties") + """
phases (water air);
water { transportModel Newtonian; nu %.10g; rho %.10g; }
air   { transportModel Newtonian; nu %.10g; rho %.10g; }
sigma 0;
""" % (NU_W, RHO_W, NU_A, RHO_A))
    write(os.path.join(case_dir, "constant/g"),
          header(scene, h, "uniformDimensionedVectorField", "constant", "g")
          + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 %.10g 0);\n" % (-G))
    write(os.path.join(case_dir, "constant/turbulenceProperties"),
          header(scene, h, "dictionary", "constant", "turbulenceProperties")
          + "simulationType laminar;\n")
    bodies = heated_patches(scene)
    # the mesh's other patches, the same condition for every field
    fb = [("frontAndBack", ["type empty;"])] + ([("sides", ["type symmetry;"])] if pool(scene) else [])
    # the atmosphere of OpenFOAM's damBreak tutorial: air (and water) leave and enter freely
    atm = {"U": [("atmosphere", ["type pressureInletOutletVelocity;", "value uniform (0 0 0);"])],
           "p_rgh": [("atmosphere", ["type totalPressure;", "p0 uniform 0;"])],
           "alpha.water": [("atmosphere", ["type inletOutlet;", "inletValue uniform 0;",
                                           "value uniform 0;"])]}
    if kind(scene) not in OPEN_TOP:
        atm = {"U": [], "p_rgh": [], "alpha.water": []}
    write(os.path.join(case_dir, "0.orig/U"), field_file(
        scene, h, "volVectorField", "U", "[0 1 -1 0 0 0 0]", "uniform (0 0 0)",
        [("walls", ["type noSlip;"])] + [(b, ["type noSlip;"]) for b in bodies] + atm["U"] + fb))
    write(os.path.join(case_dir, "0.orig/p_rgh"), field_file(
        scene, h, "volScalarField", "p_rgh", "[1 -1 -2 0 0 0 0]", "uniform 0",
        [("walls", ["type fixedFluxPressure;", "value uniform 0;"])]
        + [(b, ["type fixedFluxPressure;", "value uniform 0;"]) for b in bodies] + atm["p_rgh"]
        + fb))
    write(os.path.join(case_dir, "0.orig/alpha.water"), field_file(
        scene, h, "volScalarField", "alpha.water", "[0 0 0 0 0 0 0]", "uniform 0",
        [("walls", ["type zeroGradient;"])] + [(b, ["type zeroGradient;"]) for b in bodies]
        + atm["alpha.water"] + fb))
    if not heated(scene):
        return {"scene": scene, "h": h, "a_over_h": column[0] / h, "max_co": max_co,
                "cells_estimate": m.cells_estimate(), "n_bodies": 0, "t_end": t_end,
                "column": list(column)}
    bc = body_bc(wet_alpha)
    for f in TRANSPORTED:
        write(os.path.join(case_dir, "0.orig", f), field_file(
            scene, h, "volScalarField", f, "[0 0 0 0 0 0 0]", "uniform 0",
            [("walls", ["type zeroGradient;"])] + [(b, bc) for b in bodies] + fb))
    if pool(scene):
        nx, nw, na = m.pool_cells()
        return {"scene": scene, "h": h, "max_co": max_co, "max_dt": max_dt, "wet_alpha": wet_alpha,
                "cells_estimate": nx * (nw + na), "n_bodies": 0, "t_end": t_end,
                "floor_width": POOL_WIDTH, "depth": POOL_DEPTH[scene], "tank_height": m.tank[1],
                "cells_across_depth": nw, "cells_across_floor": nx, "cells_in_air": na}
    if scene == SURGE:
        nx, ny = m.nxy()
        return {"scene": scene, "h": h, "max_co": max_co, "max_dt": max_dt, "wet_alpha": wet_alpha,
                "cells_estimate": nx * ny,
                "n_bodies": 0, "t_end": t_end, "tank": list(TANK[SURGE]), "column": list(COLUMN[SURGE]),
                "strip": list(STRIP), "cells_across_depth": int(round(COLUMN[SURGE][1] / h))}
    info = {"scene": scene, "h": h, "h_body": h / 4, "max_co": max_co, "max_dt": max_dt,
            "wet_alpha": wet_alpha,
            "cells_estimate": m.cells_estimate(), "n_bodies": nbody, "refine_boxes": m.boxes(),
            "t_end": t_end}
    return info


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case_dir")
    ap.add_argument("--scene", choices=sorted(SCENES), required=True)
    ap.add_argument("--mesh", default="coarse", help="coarse, medium, fine, smoke (pool: n<N>)")
    ap.add_argument("--t-end", type=float, default=None)
    ap.add_argument("--max-co", type=float, default=0.5)
    ap.add_argument("--max-dt", type=float, default=MAX_DT)
    ap.add_argument("--wet-alpha", type=float, default=WET_ALPHA,
                    help="wet threshold A of the heated faces and the water route's D'")
    a = ap.parse_args(argv)
    try:
        h = mesh_spacing(a.scene, a.mesh)
        check_wet_alpha(a.wet_alpha)
    except ValueError as e:
        ap.error(str(e))
    info = write_case(a.case_dir, a.scene, h, a.t_end, a.max_co, a.max_dt, a.wet_alpha)
    import json
    info["mesh"] = a.mesh
    with open(os.path.join(a.case_dir, "case_info.json"), "w") as f:
        json.dump(info, f, indent=1)
    print(json.dumps(info))


if __name__ == "__main__":
    sys.exit(main())
