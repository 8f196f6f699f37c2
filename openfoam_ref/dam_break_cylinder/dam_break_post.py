#!/usr/bin/env python3
"""Extract the observables of a dam-break interFoam case (standard library only).

    dam_break_post.py WORK_DIR RESULTS_DIR --case dam_break_cylinder --mesh coarse

Inputs (in WORK_DIR): the function-object output in postProcessing/ (every time step:
forces on each body, int grad(e).n dA over each body, int e dV, int alpha dV), the field
directories (alpha.water, alphaTheta, written about every 0.02 s and exactly at the paper's t*),
cell centres and volumes (0/C, 0/V), the mesh (owner, neighbour) and log.interFoam.

Definitions (SPEC §5 column names; per metre of span; theta = (T - 300)/700 is the
transported field thetaW, carried by the water mass only, see dam_break_case.py; runs made
before that route existed are extracted with the mixture route thetaM, metrics.json
"temperature_route" says which):
  heat_content(t) = rho_w c_p 700 int alpha theta dA        (J/m)   the water's heat
  heat_total(t)   = the conserved quantity: = heat_content for the water route (the air has no
                    heat capacity); c_p 700 int rho theta dA (water + air) for route M
  heat_air_phase  = heat_total - heat_content                 heat carried by the air phase
                    (zero by construction for the water route)
  heat_air        = heat found in cells with alpha < 0.5 (the water of interface cells and
                    splashes; for route M also the air); water_area_alpha_lt_half = the water
                    volume in those cells
  q_b(t)          = c_p 700 rho_w kappa int_body b grad(theta).n dA (W/m), n out of the fluid;
                    the boundary condition makes this the flux through faces whose cell holds water
  t_mean          = 300 + 700 int alpha theta dA / int alpha dA   (K, water)
  t_max           = max over cells with alpha >= 0.5 of 300 + 700 theta
  front_x         = surge front: the largest x_c + (alpha_c - 0.5) dx_c over cells with
                    alpha_c >= 0.5 and centre y_c <= FRONT_BAND (0.05 m, half the gap under the
                    obstacles), dx_c the cell width; the SPH twin is max x over fluid particles
                    with y <= FRONT_BAND, plus dx/2.
  free surface    = alpha = 0.5 points, linearly interpolated on every face between two cells
                    whose alpha lie on either side of 0.5 (an unordered point cloud).
Heat balance: heat_content(t_end) - heat_content(0) against int_0^t_end sum_b q_b dt
(trapezoidal rule over the time steps; the rectangle rule of the implicit step is also given);
the same for heat_total, and for the cross-check routes M (thetaM), A (alphaTheta) and B (theta).

The plain dam break (scene "plain", no bodies, no heat; extract_plain) has only
  front_x         = the same definition with the band y_c <= FRONT_BAND_PLAIN = 0.1 a (14.6 mm:
                    2h of the SPH run at a/dx = 40), capped at the far wall x = 4a
  front_x_any_height = the same over all cells (no band): the furthest water at any height
  water_area, water_area_alpha_lt_half (at every field write, every 0.005 s), and the water
  volume at every step (waterVolume function object) for its conservation.
The open-top PySPH dam break (scene "pysph", the same extraction) has the band
  y_c <= FRONT_BAND_PYSPH = 0.078 m (2h of the SPH run, h = 1.3 x 0.03), the cap x = 4 m, and
  left_height     = water height on the left wall: the highest alpha = 0.5 crossing (linear
                    between cell centres) up the first column of cells next to the wall; the
                    SPH twin is the largest y of the fluid within 2h of the wall, plus dx/2.
  left_depth      = the water's mean depth next to the left wall: the water area (alpha V,
                    cells cut at the band's edge in proportion) within LEFT_DEPTH_BAND =
                    0.2 m (H/10) of it, over the band's width; the SPH twin sums m/rho of the
                    fluid within the band. Both solvers carry a wall ridge a few cells or
                    spacings wide at late times (docs/validation.md, "Water at the left
                    wall") that left_height reads and the band mean averages out.
The heated pool (scenes "pool", "film" of case heat_pool; extract_pool) has, at every field
write (every 0.01 s), heat_content and t_mean as above and
  q_walls         = the heat flow through the floor into the water (W/m), the q_b of the floor
and the heat balance of heat_content against int q_walls dt. The strip surge (scene
"strip_surge", case heat_strip_surge; extract_pool) has the same, q_walls through the floor
strip, front_x as for the heated scenes (band FRONT_BAND, capped at the tank width 2 m), and
  strip_wet_fraction    = the share of the strip's floor cells with alpha >= 0.5 (wet)
  strip_heated_fraction = the share with alpha > A, the wet threshold (0.5 unless set: their
                          faces take heat, the mask)
metrics.json of the heated scenes carries wet_alpha, the threshold A of the run.
"""
import argparse
import csv
import glob
import json
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import dam_break_case as dbc  # noqa: E402

FRONT_BAND = 0.05
FRONT_BAND_PLAIN = 0.1 * dbc.A_PLAIN     # plain dam break: 2h of the SPH run at a/dx = 40
FRONT_BAND_PYSPH = 2 * 1.3 * 0.03        # PySPH dam break: 2h of the SPH run (h = 1.3 dx)
LEFT_DEPTH_BAND = 0.2                   # PySPH dam break: the band of left_depth, H/10 (m)
FRONT_T_STARS = (0.5, 1.0, 1.5, 2.0)   # before the surge reaches the right wall (t* ~ 2.4)
DT_SCALE = dbc.T_BODY - dbc.T_REF                       # 700 K
HEAT_SCALE = dbc.RHO_W * dbc.CP_W * DT_SCALE / dbc.SPAN   # J/m per unit int e dV
FLUX_SCALE = dbc.RHO_W * dbc.CP_W * dbc.KAPPA * DT_SCALE / dbc.SPAN


# ---------------------------------------------------------------------------- readers
def _strip_header(text):
    i = text.find("FoamFile")
    if i >= 0:
        j = text.find("}", i)
        text = text[j + 1:]
    text = re.sub(r"//[^\n]*", "", text)
    return re.sub(r"/\*.*?\*/", "", text, flags=re.S)


def read_label_list(path):
    text = _strip_header(open(path).read())
    m = re.search(r"(\d+)\s*\(", text)
    n = int(m.group(1))
    vals = text[m.end():].split(None, n)[:n]
    vals[-1] = vals[-1].split(")")[0]
    return [int(v) for v in vals]


def read_field(path, n_cells=None):
    """internalField of a volScalarField (list of floats) or volVectorField (list of tuples)."""
    text = open(path).read()
    i = text.find("internalField")
    rest = text[i + len("internalField"):]
    m = re.match(r"\s*uniform\s+([^;]+);", rest)
    if m:
        v = m.group(1).strip()
        if v.startswith("("):
            val = tuple(float(x) for x in v.strip("()").split())
        else:
            val = float(v)
        return [val] * (n_cells or 0)
    m = re.match(r"\s*nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", rest)
    kind, n = m.group(1), int(m.group(2))
    body = rest[m.end():]
    if kind == "scalar":
        vals = body.split(None, n)[:n]
        vals[-1] = vals[-1].split(")")[0]
        return [float(v) for v in vals]
    vecs = re.findall(r"\(([^()]*)\)", body[: body.find("\n)")] if "\n)" in body else body)[:n]
    return [tuple(float(x) for x in v.split()) for v in vecs]


def read_fo_dat(case_dir, fo_name):
    """Rows (t, [values...]) of a function object's .dat files, restarts merged: data of a later
    start directory replace the earlier rows after its start time (the row at the start time
    itself is the last step of the earlier run: a restart does not execute it again). A second
    restart from the same time writes beside the first file, as `<name>_<start>.dat`; it is the
    later run and replaces that file's rows after the start time in the same way."""
    starts = []
    for d in glob.glob(os.path.join(case_dir, "postProcessing", fo_name, "*")):
        try:
            starts.append((float(os.path.basename(d)), d))
        except ValueError:
            pass
    rows = []
    for t0, d in sorted(starts):
        # (stem without a restart's suffix, written by a restart?, path); forces' moment.dat out;
        # the first stem's files, the first run's before the restart's
        files = []
        for f in glob.glob(os.path.join(d, "*.dat")):
            stem = os.path.basename(f)[:-4]
            m = re.fullmatch(r"(.*)_" + re.escape(os.path.basename(d)), stem)
            files.append((m.group(1) if m else stem, m is not None, f))
        files = sorted(x for x in files if x[0] != "moment")
        for _, _, f in (x for x in files if x[0] == files[0][0]):
            new = []
            for line in open(f):
                if line.startswith("#") or not line.strip():
                    continue
                nums = [float(x) for x in re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?",
                                                      line.replace("(", " ").replace(")", " "))]
                new.append((nums[0], nums[1:]))
            rows = [r for r in rows if r[0] < t0 + 1e-9 * max(1.0, abs(t0))] + new
    return rows


def execution_times(case_dir):
    """Sum over the interFoam runs in log.interFoam of the last ExecutionTime/ClockTime."""
    exe = clock = 0.0
    last = None
    steps = 0
    path = os.path.join(case_dir, "log.interFoam")
    if not os.path.isfile(path):
        return None, None, 0
    for line in open(path):
        if line.startswith("Exec   :"):
            if last:
                exe += last[0]
                clock += last[1]
            last = None
        elif line.startswith("ExecutionTime"):
            m = re.findall(r"[\d.]+", line)
            last = (float(m[0]), float(m[1]))
        elif line.startswith("Time = "):
            steps += 1
    if last:
        exe += last[0]
        clock += last[1]
    return exe, clock, steps


# ---------------------------------------------------------------------------- geometry
class CaseMesh:
    def __init__(self, case_dir, band=FRONT_BAND):
        self.case_dir = case_dir
        self.C = [c[:2] for c in read_field(os.path.join(case_dir, "0/C"))]
        self.n = len(self.C)
        self.V = read_field(os.path.join(case_dir, "0/V"), self.n)
        self.dx = [math.sqrt(v / dbc.SPAN) for v in self.V]
        pm = os.path.join(case_dir, "constant/polyMesh")
        self.owner = read_label_list(os.path.join(pm, "owner"))
        self.neigh = read_label_list(os.path.join(pm, "neighbour"))
        self.band = [i for i, c in enumerate(self.C) if c[1] <= band]


def front_x(mesh, alpha, x_max=dbc.TANK["heated"][0], cells=None):
    """The largest x_c + (alpha_c - 0.5) dx_c over the cells (default: the floor band) with
    alpha_c >= 0.5, at most x_max."""
    best = 0.0
    for i in (mesh.band if cells is None else cells):
        a = alpha[i]
        if a >= 0.5:
            x = mesh.C[i][0] + (min(a, 1.0) - 0.5) * mesh.dx[i]
            if x > best:
                best = x
    return min(best, x_max)


def left_height(mesh, alpha, level=0.5):
    """The highest alpha = level crossing, linear between cell centres, up the first column
    of cells next to the left wall x = 0 (the cells whose centre lies within one cell width of
    it: the centres and volumes are written to 8 digits); 0 if the column holds no crossing and
    no water, the top cell's face if it is all water."""
    col = sorted((mesh.C[i][1], alpha[i], mesh.dx[i]) for i in range(mesh.n)
                 if mesh.C[i][0] < mesh.dx[i])
    if not col:
        raise ValueError("left_height: no cells on the wall x = 0")
    best = col[-1][0] + 0.5 * col[-1][2] if col[-1][1] >= level else 0.0
    for (y0, a0, _), (y1, a1, _) in zip(col[:-1], col[1:]):
        if (a0 - level) * (a1 - level) < 0.0:
            best = max(best, y0 + (a0 - level) / (a0 - a1) * (y1 - y0))
    return best


def left_depth(mesh, alpha, band=LEFT_DEPTH_BAND):
    """Mean water depth within `band` of the left wall x = 0: the sum of alpha V over the
    cells, each cut at x = band in proportion to its width inside, divided by the band's
    width (and the span)."""
    area = 0.0
    for (cx, _), a, h, v in zip(mesh.C, alpha, mesh.dx, mesh.V):
        inside = min(cx + 0.5 * h, band) - max(cx - 0.5 * h, 0.0)
        if inside > 0.0:
            area += a * v * min(1.0, inside / h)
    return area / (dbc.SPAN * band)


def surface_points(mesh, alpha, level=0.5):
    pts = []
    C = mesh.C
    for f, (o, nb) in enumerate(zip(mesh.owner, mesh.neigh)):
        ao, an = alpha[o] - level, alpha[nb] - level
        if ao * an < 0.0:
            s = ao / (ao - an)
            pts.append((C[o][0] + s * (C[nb][0] - C[o][0]), C[o][1] + s * (C[nb][1] - C[o][1])))
    return pts


def field_stats(mesh, alpha, theta, rho_air=dbc.RHO_A):
    """water area, heat in cells with alpha < 0.5 (rho_air = 0 for the water route, whose
    air has no heat capacity), t_max over cells with alpha >= 0.5."""
    water = air_heat = water_low = 0.0
    tmax = dbc.T_REF
    ra, rw = rho_air, dbc.RHO_W
    for i in range(mesh.n):
        a, v, t = alpha[i], mesh.V[i], theta[i]
        water += a * v
        if a < 0.5:
            air_heat += (rw * a + ra * (1.0 - a)) * t * v
            water_low += a * v
        else:
            tmax = max(tmax, dbc.T_REF + DT_SCALE * t)
    return {"water_area": water / dbc.SPAN, "heat_air": air_heat * HEAT_SCALE / rw, "t_max": tmax,
            "water_area_alpha_lt_half": water_low / dbc.SPAN}


# ---------------------------------------------------------------------------- extraction
def time_dirs(case_dir):
    """(t, dirname) of the field directories holding alpha.water, in time order."""
    out = []
    for d in os.listdir(case_dir):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(case_dir, d, "alpha.water")):
            out.append((t, d))
    return sorted(out)


def snapshot_dirs(case_dir, scene):
    """(t*, t, dirname) of the field directories at the paper's t* values present."""
    td = time_dirs(case_dir)
    out = []
    for ts in dbc.T_STARS[scene]:
        t = dbc.t_of_tstar(ts, scene)
        for tt, d in td:
            if abs(tt - t) < 1e-6:
                out.append((ts, tt, d))
    return out


def interp_rows(rows, t):
    """Linear interpolation of per-step rows [(t, vals)] at time t (rows sorted by t)."""
    lo, hi = 0, len(rows) - 1
    if t <= rows[0][0]:
        return rows[0][1]
    if t >= rows[-1][0]:
        return rows[-1][1]
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if rows[mid][0] <= t:
            lo = mid
        else:
            hi = mid
    (t0, v0), (t1, v1) = rows[lo], rows[hi]
    w = (t - t0) / (t1 - t0) if t1 > t0 else 0.0
    return [a + w * (b - a) for a, b in zip(v0, v1)]


def _by_time(rows):
    return dict((round(t, 12), v) for t, v in rows)


def step_series(case_dir, nbody, route="water"):
    """Per-time-step observables from the function objects: list of dicts.
    route: "water" (thetaW, the reference: theta carried by the water mass only), "M"
    (thetaM, mixture mass flux rhoPhi), "A" (alphaTheta), "B" (theta)."""
    vol = _by_time(read_fo_dat(case_dir, "heatIntegrals"))     # int alphaTheta dV, int alpha dV
    if route == "water":
        hw = _by_time(read_fo_dat(case_dir, "heatWaterIntegrals"))  # int alpha thetaW dV
        ht = hw                                                     # the air holds none
        qn = "heatFluxWater%d"
    elif route == "M":
        hw = _by_time(read_fo_dat(case_dir, "heatMassWater"))  # int alpha thetaM dV
        ht = _by_time(read_fo_dat(case_dir, "heatMassIntegrals"))  # int rho thetaM dV
        qn = "heatFluxMass%d"
    elif route == "A":
        hw = dict((k, [v[0]]) for k, v in vol.items())
        ht = hw
        qn = "heatFlux%d"
    else:
        hw = _by_time(read_fo_dat(case_dir, "heatPhaseIntegrals"))
        ht = hw
        qn = "heatFluxPhase%d"
    fi = [_by_time(read_fo_dat(case_dir, "forces%d" % b)) for b in range(nbody)]
    qi = [_by_time(read_fo_dat(case_dir, qn % b)) for b in range(nbody)]
    out = []
    for key in sorted(hw):
        if key not in vol or key not in ht or any(key not in f for f in fi) \
                or any(key not in q for q in qi):
            continue
        ia = vol[key][1]
        row = {"t": key, "t_star": dbc.tstar_of_t(key)}
        for b in range(nbody):
            row["fx_%d" % b] = fi[b][key][0] / dbc.SPAN
            row["fy_%d" % b] = fi[b][key][1] / dbc.SPAN
            row["q_%d" % b] = qi[b][key][0] * FLUX_SCALE
        row["heat_content"] = hw[key][0] * HEAT_SCALE
        row["heat_total"] = (ht[key][0] * HEAT_SCALE / dbc.RHO_W if route == "M"
                             else row["heat_content"])
        row["heat_air_phase"] = row["heat_total"] - row["heat_content"]
        row["t_mean"] = dbc.T_REF + DT_SCALE * hw[key][0] / ia if ia > 0 else dbc.T_REF
        row["water_area"] = ia / dbc.SPAN
        out.append(row)
    return out


def heat_balance(steps, nbody, t0=0.0, key="heat_content"):
    """Gained heat vs time integral of sum q_b (trapezoid and right-rectangle rules)."""
    trap = rect = 0.0
    prev_t, prev_q = t0, 0.0
    for r in steps:
        q = sum(r["q_%d" % b] for b in range(nbody))
        dt = r["t"] - prev_t
        trap += 0.5 * (q + prev_q) * dt
        rect += q * dt
        prev_t, prev_q = r["t"], q
    gained = steps[-1][key] - 0.0 if steps else 0.0
    return gained, trap, rect


def route_balances(case_dir, nbody, ref_route):
    """Heat balances of the cross-check temperature routes (all but ref_route) of a run."""
    routes = {}
    for route, label in (("M", "thetaM: theta with the mixture mass flux rhoPhi, D = rho_w kappa "
                               "everywhere (the air has rho_a c_p and conducts)"),
                         ("A", "alphaTheta: e = alpha theta, mixture flux phi, phase mode"),
                         ("B", "theta: water flux alphaPhi0.water, phase mode")):
        if route == ref_route:
            continue
        try:
            rs = step_series(case_dir, nbody, route)
        except (OSError, IndexError, KeyError):
            rs = []
        if rs:
            g, tq, tr = heat_balance(rs, nbody)
            routes[route] = {"what": label, "heat_gained_J_per_m": g, "heat_in_J_per_m": tq,
                             "heat_balance_error": (g - tq) / tq if tq else None,
                             "heat_balance_error_rect": (g - tr) / tr if tr else None}
            if route == "M":
                g2, tq2, _ = heat_balance(rs, nbody, key="heat_total")
                routes[route]["heat_balance_error_total"] = (g2 - tq2) / tq2 if tq2 else None
                routes[route]["heat_air_phase_max_fraction"] = max(
                    (r["heat_air_phase"] / r["heat_total"] for r in rs
                     if r["heat_total"] > 0.01 * max(1e-30, rs[-1]["heat_total"])), default=0.0)
    return routes


def write_csv(path, cols, rows, fmt="%.8g"):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow([(fmt % r[c]) if isinstance(r.get(c), float) else r.get(c, "") for c in cols])


def write_surfaces(res_dir, surfaces):
    """free_surface_tstar_<t*>.csv (x, y) for {t*: [(x, y)]}."""
    for ts, pts in surfaces.items():
        with open(os.path.join(res_dir, "free_surface_tstar_%.2f.csv" % ts), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["x", "y"])
            for x, y in pts:
                w.writerow(["%.6g" % x, "%.6g" % y])


def front_at_t_stars(rows, t_stars, key="front_x", tkey="t_star"):
    """{"%.1f" % t*: rows' key interpolated linearly in t*} for the t* inside the rows (tkey "t":
    in t)."""
    fr = {}
    for ts in t_stars:
        for r0, r1 in zip(rows[:-1], rows[1:]):
            if r0[tkey] <= ts <= r1[tkey]:
                w = (ts - r0[tkey]) / (r1[tkey] - r0[tkey])
                fr["%.1f" % ts] = r0[key] + w * (r1[key] - r0[key])
                break
    return fr


def temperature(route, wet_alpha):
    """metrics.json "temperature": the reference route of a run, wet threshold wet_alpha."""
    a = "%g" % wet_alpha
    if route == "water":
        return ("scalarTransport of theta = (T-300)/700 carried by the water mass only: "
                "d((rho_w - rho_a) alpha theta)/dt + div((rho_w - rho_a) alphaPhi theta) "
                "= div(D grad theta), D = (rho_w - rho_a) kappa min(1, alpha/%s) "
                "(floor %g of it in the air); heated-body faces Dirichlet only where "
                "alpha > %s; the air holds no heat" % (a, dbc.DAIR_FRACTION, a))
    return ("scalarTransport of theta = (T-300)/700 with the mass flux rhoPhi, "
            "D = rho_w kappa; heated-body faces Dirichlet only where alpha > %s" % a)


def wet_alpha_of(info):
    """The wet threshold A of a case (case_info.json; cases written before the option: 0.99)."""
    return info.get("wet_alpha", dbc.LEGACY_WET_ALPHA)
SOLVER = ("interFoam (OpenFOAM v1912), laminar, PISO 3 correctors, MULES, "
          "maxCo = maxAlphaCo = %s")


# The scenes without bodies or heat (extract_plain): front band, the front's cap, whether
# left_height is measured (then also at PYSPH_TIMES in metrics.json), wall description.
UNHEATED = {
    "plain": {"band": FRONT_BAND_PLAIN, "cap": "4a", "left_height": False,
              "walls": "closed, noSlip, fixedFluxPressure, alpha zeroGradient"},
    "pysph": {"band": FRONT_BAND_PYSPH, "cap": "the tank width 4 m", "left_height": True,
              "walls": "left, right, bottom: noSlip, fixedFluxPressure, alpha zeroGradient; "
                       "top: atmosphere (p_rgh totalPressure p0 = 0, U "
                       "pressureInletOutletVelocity, alpha inletOutlet with inflow alpha = 0)"},
}
PYSPH_TIMES = (0.4, 0.6, 0.8, 1.0)      # the comparison times of the PySPH dam break (s)


def extract_plain(case_dir, res_dir, scene, case, mesh_name):
    """A dam break without bodies or heat (scenes "plain", "pysph"): series.csv (t, t_star = T,
    front_x, front_x_any_height, water_area, water_area_alpha_lt_half, and for "pysph"
    left_height) at every field write (and the alpha = 0.5 points at each t* of T_STARS, if
    any), metrics.json."""
    os.makedirs(res_dir, exist_ok=True)
    info = json.load(open(os.path.join(case_dir, "case_info.json")))
    kind = dbc.kind(scene)
    column = list(info.get("column", dbc.COLUMN[kind]))
    spec = UNHEATED[kind]
    m = CaseMesh(case_dir, spec["band"])
    x_max = dbc.TANK[kind][0]
    every = range(m.n)
    rows, surfaces = [], {}
    snaps = dict((d, ts) for ts, _, d in snapshot_dirs(case_dir, scene))
    for t, d in time_dirs(case_dir):
        alpha = read_field(os.path.join(case_dir, d, "alpha.water"), m.n)
        st = field_stats(m, alpha, [0.0] * m.n)
        rows.append({"t": t, "t_star": dbc.tstar_of_t(t, scene), "front_x": front_x(m, alpha, x_max),
                     "front_x_any_height": front_x(m, alpha, x_max, every),
                     "water_area": st["water_area"],
                     "water_area_alpha_lt_half": st["water_area_alpha_lt_half"]})
        if spec["left_height"]:
            rows[-1]["left_height"] = left_height(m, alpha)
            rows[-1]["left_depth"] = left_depth(m, alpha)
        if d in snaps:
            surfaces[snaps[d]] = surface_points(m, alpha)
    if not rows:
        raise SystemExit("dam_break_post: no field directories in %s" % case_dir)
    write_csv(os.path.join(res_dir, "series.csv"), list(rows[0]), rows)
    write_surfaces(res_dir, surfaces)
    vol = [v[0] for _, v in read_fo_dat(case_dir, "waterVolume")]
    exe, clock, nsteps = execution_times(case_dir)
    t_end = rows[-1]["t"]
    metrics = {
        "case": case, "scene": scene, "mesh": mesh_name, "h": info.get("h"),
        "a_over_h": info.get("a_over_h"), "cells": m.n,
        "execution_time_s": exe, "clock_time_s": clock, "time_steps": nsteps,
        "t_end": t_end, "t_star_end": dbc.tstar_of_t(t_end, scene),
        "solver": "interFoam (OpenFOAM v1912), laminar, Euler, PISO (1 outer, 3 correctors, "
                  "no momentum predictor), MULES with interface compression cAlpha 1 "
                  "(vanLeer alpha, linearUpwind U), adjustable time step at maxCo = maxAlphaCo "
                  "= %s; no surface tension" % info.get("max_co", 0.5),
        "fluids": {"water": {"rho": dbc.RHO_W, "nu": dbc.NU_W},
                   "air": {"rho": dbc.RHO_A, "nu": dbc.NU_A}, "g": dbc.G},
        "geometry": {"a": column[0], "tank": dbc.TANK[kind], "column": column,
                     "walls": spec["walls"]},
        "front": "largest x_c + (alpha_c - 0.5) dx_c over cells with alpha_c >= 0.5 and centre "
                 "y_c <= front_band_m, at most %s" % spec["cap"],
        "front_band_m": spec["band"],
        "water_volume_change": (vol[-1] - vol[0]) / vol[0] if vol else None,
        "front_x_at_t_star": front_at_t_stars(rows, (1.0, 2.0, 3.0)),
    }
    if spec["left_height"]:
        metrics["left_height"] = ("the highest alpha = 0.5 crossing (linear between cell "
                                  "centres) up the first column of cells next to the left wall")
        metrics["left_depth"] = ("the water area (alpha V, cells cut at the band's edge in "
                                 "proportion) within left_depth_band_m of the left wall, over "
                                 "the band's width")
        metrics["left_depth_band_m"] = LEFT_DEPTH_BAND
        fx = front_at_t_stars(rows, PYSPH_TIMES, tkey="t")
        lh = front_at_t_stars(rows, PYSPH_TIMES, "left_height", tkey="t")
        ld = front_at_t_stars(rows, PYSPH_TIMES, "left_depth", tkey="t")
        metrics["at_t"] = dict((k, {"front_x": fx[k], "left_height": lh[k], "left_depth": ld[k]})
                               for k in fx)
    json.dump(metrics, open(os.path.join(res_dir, "metrics.json"), "w"), indent=1)
    return metrics


POOL_TIMES = (0.1, 0.25, 0.5, 1.0)      # the heated pool's comparison times (s)
SURGE_TIMES = (0.25, 0.5, 0.75, 1.0, 1.5)   # the strip surge's comparison times (s)
POOL_STEP_ROWS = 500                    # series_steps.csv after the first write


def extract_pool(case_dir, res_dir, scene, case, mesh_name):
    """The scenes with one heated floor patch (patch 0, the water route thetaW): the heated
    pool ("pool", "film") and the strip surge (SURGE). series.csv (t, heat_content, q_walls,
    t_mean; the surge also t_star = t and front_x) at every field write (every 0.01 s; time
    steps end there, so the values are those of the step; the pool's q_walls is empty at t = 0,
    where the exact flux is unbounded; the surge's is 0: no water on the strip),
    series_steps.csv (the same with dt at every time step up to the first write, then thinned
    to about POOL_STEP_ROWS rows), metrics.json."""
    os.makedirs(res_dir, exist_ok=True)
    surge = scene == dbc.SURGE
    info = json.load(open(os.path.join(case_dir, "case_info.json")))
    wet = wet_alpha_of(info)
    steps = step_series(case_dir, 1, "water")
    if not steps:
        raise SystemExit("dam_break_post: no function-object output in %s" % case_dir)
    for r, prev in zip(steps, [{"t": 0.0}] + steps[:-1]):
        r["q_walls"] = r["q_0"]
        r["dt"] = r["t"] - prev["t"]
        r["t_star"] = r["t"]
    cols = ["t", "heat_content", "q_walls", "t_mean"]
    if surge:
        cols = ["t", "t_star", "heat_content", "q_walls", "t_mean", "front_x",
                "strip_wet_fraction", "strip_heated_fraction"]
        mesh = CaseMesh(case_dir)
        x0, x1 = dbc.STRIP
        strip = [i for i, c in enumerate(mesh.C) if c[1] < mesh.dx[i] and x0 < c[0] < x1]
    vcols = [c for c in cols if c not in ("t", "t_star", "front_x") and not c.startswith("strip_")]
    step_rows = [(r["t"], [r[c] for c in vcols]) for r in steps]
    rows = []
    for t, d in time_dirs(case_dir):
        row = ({"t": 0.0, "heat_content": 0.0, "t_mean": dbc.T_REF} if t == 0
               else dict(zip(["t"] + vcols, [t] + interp_rows(step_rows, t))))
        if surge:
            row["t_star"] = t
            row.setdefault("q_walls", 0.0)
            alpha = read_field(os.path.join(case_dir, d, "alpha.water"), mesh.n)
            row["front_x"] = front_x(mesh, alpha, dbc.TANK[scene][0])
            row["strip_wet_fraction"] = sum(alpha[i] >= 0.5 for i in strip) / len(strip)
            row["strip_heated_fraction"] = sum(alpha[i] > wet for i in strip) / len(strip)
        rows.append(row)
    write_csv(os.path.join(res_dir, "series.csv"), cols, rows)
    k = max(1, len(steps) // POOL_STEP_ROWS)
    first = dbc.WRITE_DT[scene] + 1e-9
    write_csv(os.path.join(res_dir, "series_steps.csv"), ["t"] + vcols + ["dt"],
              [r for i, r in enumerate(steps) if r["t"] <= first or i % k == 0 or i == len(steps) - 1])
    gained, trap, rect = heat_balance(steps, 1)
    exe, clock, nsteps = execution_times(case_dir)
    at_t = {}
    for tc in (SURGE_TIMES if surge else POOL_TIMES):
        hit = [r for r in rows if abs(r["t"] - tc) < 1e-9]
        if hit:
            at_t["%g" % tc] = dict((c, hit[0].get(c)) for c in cols[1:] if c != "t_star")
    schemes = ("Euler; limitedLinear01 for theta, vanLeer alpha, linearUpwind U; "
               "Gauss linear corrected Laplacians")
    metrics = {
        "case": case, "mesh": mesh_name, "h": info["h"],
        "cells": len(read_field(os.path.join(case_dir, "0/C"))),
        "execution_time_s": exe, "clock_time_s": clock, "time_steps": nsteps,
        "t_end": steps[-1]["t"], "dt_max_used": max(r["dt"] for r in steps),
        "solver": SOLVER % info["max_co"] + ", maxDeltaT = %g s" % info["max_dt"],
        "settings": {"max_co": info["max_co"], "max_delta_t": info["max_dt"], "schemes": schemes},
        "temperature_route": "water",
        "temperature": temperature("water", wet),
        "wet_alpha": wet,
        "heat_gained_J_per_m": gained,
    }
    if surge:
        metrics.update({
            "scene": scene, "tank": info["tank"], "column": info["column"], "strip": info["strip"],
            "cells_across_depth": info["cells_across_depth"],
            "heat_in_through_strip_J_per_m": trap, "heat_in_through_strip_rect_J_per_m": rect,
            "front": "largest x_c + (alpha_c - 0.5) dx_c over cells with alpha_c >= 0.5 and "
                     "centre y_c <= front_band_m, at most the tank width",
            "front_band_m": FRONT_BAND})
        metrics["settings"].update({
            "walls": "all noSlip, fixedFluxPressure, alpha zeroGradient; theta adiabatic except "
                     "the floor strip %g <= x <= %g m: exprMixed (1 where alpha > %g, else "
                     "adiabatic)" % (tuple(info["strip"]) + (wet,)),
            "initial": "water column x <= %g, y <= %g m at rest (alpha 1), air elsewhere, "
                       "theta 0, p_rgh 0" % tuple(info["column"])})
    else:
        metrics.update({
            "variant": scene, "floor_width": info["floor_width"], "depth": info["depth"],
            "tank_height": info["tank_height"], "cells_across_depth": info["cells_across_depth"],
            "cells_across_floor": info["cells_across_floor"], "cells_in_air": info["cells_in_air"],
            "heat_in_through_floor_J_per_m": trap, "heat_in_through_floor_rect_J_per_m": rect})
        metrics["settings"].update({
            "walls": "floor: noSlip, theta exprMixed (1 where alpha > %g, else "
                     "adiabatic); top (closed): noSlip, adiabatic; sides: symmetry" % wet,
            "initial": "water at rest below y = depth (alpha 1), air above, theta 0, "
                       "p_rgh 0 (hydrostatic)"})
    metrics.update({
        "heat_balance_error": (gained - trap) / trap if trap else None,
        "heat_balance_error_rect": (gained - rect) / rect if rect else None,
        "temperature_routes": route_balances(case_dir, 1, "water"),
        "water_area_change": (steps[-1]["water_area"] - steps[0]["water_area"])
                             / steps[0]["water_area"],
        "at_t": at_t,
    })
    json.dump(metrics, open(os.path.join(res_dir, "metrics.json"), "w"), indent=1)
    return metrics


def extract(case_dir, res_dir, scene, case, mesh_name):
    if not dbc.heated(scene):
        return extract_plain(case_dir, res_dir, scene, case, mesh_name)
    if dbc.pool(scene) or scene == dbc.SURGE:
        return extract_pool(case_dir, res_dir, scene, case, mesh_name)
    os.makedirs(res_dir, exist_ok=True)
    nbody = len(dbc.SCENES[scene])
    info = json.load(open(os.path.join(case_dir, "case_info.json")))
    m = CaseMesh(case_dir)
    # reference temperature route: the water route (thetaW) where the run has it; runs made
    # before it was added carry only the mixture mass-flux route (thetaM)
    ref_route = "water" if read_fo_dat(case_dir, "heatWaterIntegrals") else "M"
    steps = step_series(case_dir, nbody, ref_route)
    if not steps:
        raise SystemExit("dam_break_post: no function-object output in %s" % case_dir)
    step_rows = [(r["t"], [r[k] for k in sorted(r)]) for r in steps]
    keys = sorted(steps[0])

    bcols = (["fx_%d" % b for b in range(nbody)], ["fy_%d" % b for b in range(nbody)],
             ["q_%d" % b for b in range(nbody)])
    force_cols = [c for b in range(nbody) for c in ("fx_%d" % b, "fy_%d" % b)]
    cols = (["t", "t_star", "front_x"] + force_cols + bcols[2]
            + ["heat_content", "t_mean", "t_max", "heat_total", "heat_air_phase", "heat_air",
               "water_area", "water_area_alpha_lt_half"])

    rows = []
    surfaces = {}
    snaps = dict((d, ts) for ts, _, d in snapshot_dirs(case_dir, scene))
    for t, d in time_dirs(case_dir):
        alpha = read_field(os.path.join(case_dir, d, "alpha.water"), m.n)
        ef = os.path.join(case_dir, d, "thetaW" if ref_route == "water" else "thetaM")
        if os.path.isfile(ef + "End"):
            ef += "End"     # the values after the step's transport (the solver's write is stale)
        e = read_field(ef, m.n) if os.path.isfile(ef) else [0.0] * m.n
        st = field_stats(m, alpha, e, 0.0 if ref_route == "water" else dbc.RHO_A)
        vals = dict(zip(keys, interp_rows(step_rows, t)))
        row = {"t": t, "t_star": dbc.tstar_of_t(t), "front_x": front_x(m, alpha)}
        for c in force_cols + bcols[2] + ["heat_content", "t_mean", "heat_total", "heat_air_phase"]:
            row[c] = vals[c] if t > 0 else 0.0
        if t == 0:
            row["t_mean"] = dbc.T_REF
        row["t_max"] = st["t_max"]
        row["heat_air"] = st["heat_air"]
        row["water_area"] = st["water_area"]
        row["water_area_alpha_lt_half"] = st["water_area_alpha_lt_half"]
        rows.append(row)
        if d in snaps:
            surfaces[snaps[d]] = surface_points(m, alpha)
    write_csv(os.path.join(res_dir, "series.csv"), cols, rows)

    # per-step series, thinned to at most ~4000 rows (peaks kept: every step where |fx| or q
    # is a running maximum is kept as well)
    k = max(1, len(steps) // 4000)
    keep = set(range(0, len(steps), k)) | {len(steps) - 1}
    for c in bcols[0] + bcols[2]:
        i_max = max(range(len(steps)), key=lambda i: abs(steps[i][c]))
        keep.add(i_max)
    step_cols = (["t", "t_star"] + force_cols + bcols[2]
                 + ["heat_content", "t_mean", "heat_total", "heat_air_phase", "water_area"])
    write_csv(os.path.join(res_dir, "series_steps.csv"), step_cols,
              [steps[i] for i in sorted(keep)])

    write_surfaces(res_dir, surfaces)

    gained, trap, rect = heat_balance(steps, nbody)
    gained_tot, trap_tot, _ = heat_balance(steps, nbody, key="heat_total")
    exe, clock, nsteps = execution_times(case_dir)
    t_end = steps[-1]["t"]
    routes = route_balances(case_dir, nbody, ref_route)
    metrics = {
        "case": case, "scene": scene, "mesh": mesh_name, "h": info.get("h"),
        "h_body": info.get("h_body"), "cells": m.n,
        "execution_time_s": exe, "clock_time_s": clock, "time_steps": nsteps,
        "t_end": t_end, "t_star_end": dbc.tstar_of_t(t_end),
        "solver": SOLVER % info.get("max_co", 0.5),
        "temperature_route": ref_route,
        "temperature": temperature(ref_route, wet_alpha_of(info)),
        "wet_alpha": wet_alpha_of(info),
        "heat_gained_J_per_m": gained,
        "heat_in_through_bodies_J_per_m": trap,
        "heat_in_through_bodies_rect_J_per_m": rect,
        "heat_balance_error": (gained - trap) / trap if trap else None,
        "heat_balance_error_rect": (gained - rect) / rect if rect else None,
        "heat_balance_error_total": (gained_tot - trap_tot) / trap_tot if trap_tot else None,
        "heat_air_phase_fraction_end": (steps[-1]["heat_air_phase"] / steps[-1]["heat_total"]
                                        if steps[-1]["heat_total"] else 0.0),
        "heat_air_phase_max_fraction": max((r["heat_air_phase"] / r["heat_total"] for r in steps
                                            if r["heat_total"] > 0.01 * max(1e-30, steps[-1]["heat_total"])),
                                           default=0.0),
        "heat_air_max_fraction": max((r["heat_air"] / r["heat_total"] for r in rows
                                      if r["heat_total"] > 0), default=0.0),
        "water_alpha_lt_half_max_fraction": max((r["water_area_alpha_lt_half"] / r["water_area"]
                                                 for r in rows if r["water_area"] > 0), default=0.0),
        "temperature_routes": routes,
        "water_area_change": (steps[-1]["water_area"] - steps[0]["water_area"])
                             / steps[0]["water_area"],
        "front_band_m": FRONT_BAND,
    }
    for b in range(nbody):
        i = max(range(len(steps)), key=lambda j: abs(steps[j]["fx_%d" % b]))
        metrics["peak_fx_%d" % b] = steps[i]["fx_%d" % b]
        metrics["peak_fx_%d_t_star" % b] = steps[i]["t_star"]
        i = max(range(len(steps)), key=lambda j: abs(steps[j]["fy_%d" % b]))
        metrics["peak_fy_%d" % b] = steps[i]["fy_%d" % b]
        metrics["q_%d_mean" % b] = (sum(0.5 * (steps[j]["q_%d" % b] + steps[j - 1]["q_%d" % b])
                                        * (steps[j]["t"] - steps[j - 1]["t"])
                                        for j in range(1, len(steps))) / t_end)
    snap = {}
    for r in rows:
        for ts in dbc.T_STARS[scene]:
            if abs(r["t_star"] - ts) < 1e-5:
                snap["%.2f" % ts] = {"front_x": r["front_x"], "t_mean": r["t_mean"],
                                     "t_max": r["t_max"], "heat_content": r["heat_content"]}
    metrics["at_t_star"] = snap
    metrics["front_x_at_t_star"] = front_at_t_stars(rows, FRONT_T_STARS)
    json.dump(metrics, open(os.path.join(res_dir, "metrics.json"), "w"), indent=1)
    return metrics


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("work_dir")
    ap.add_argument("results_dir")
    ap.add_argument("--case", required=True, choices=sorted(dbc.CASE_NAMES) + [dbc.POOL_CASE])
    ap.add_argument("--variant", default=None, help="heat_pool: %s" % "|".join(dbc.POOL_SCENES))
    ap.add_argument("--mesh", required=True)
    a = ap.parse_args(argv)
    try:
        scene = dbc.scene_of(a.case, a.variant)
    except ValueError as e:
        ap.error(str(e))
    m = extract(a.work_dir, a.results_dir, scene, a.case, a.mesh)
    print(json.dumps({k: m.get(k) for k in ("cells", "execution_time_s", "heat_balance_error",
                                            "heat_air_max_fraction")}))


if __name__ == "__main__":
    main()
