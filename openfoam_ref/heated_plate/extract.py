#!/usr/bin/env python3
"""Extract the heat flow into the water from a heated-plate OpenFOAM run, and check it against
the thin-layer (slug-flow) answer.

    extract.py --work WORKDIR --out RESULTSDIR --u U --wall slip|noslip --mesh MESH

Reads (under WORKDIR): postProcessing/heatFlow/<t0>/surfaceFieldValue.dat (int n.grad(T) dA over
the heated segment, every iteration or time step, restarts merged), the latest
postProcessing/wallSample/<t>/gradT_heated.raw (face centres and grad(T)), log.checkMesh and
log.<application>.* (cells, ExecutionTime).

Writes into RESULTSDIR:
  series.csv    t, q_walls: heat flow through the heated segment into the water (W per metre of
                span, positive into the water); t = iteration for the steady slip runs, time (s)
                for the no-slip runs (thinned to at most MAX_ROWS rows, the last row kept)
  q_local.csv   x, q_wall: the local heat flux (W/m^2) on the heated faces at the final state
  u_profiles.csv  x, y, u, v across the channel at x = 0.05, 0.2, 0.7, 1.2 m (no slip, final state)
  metrics.json  q_total (the final q_walls), the thin-layer answer and the error against it,
                mesh, cells, first_cell_height, execution_time_s, clock_time_s, solver, settings

Heat flux: on a fixed-value patch the Gauss gradient's normal component is snGrad(T), so
q'' = k n.grad(T) (n out of the water) is the discrete flux the solver applies.
Thin-layer answer (slip floor, exact for uniform flow, heated from x0 = 0.2 m):
  q''(x) = k dT / sqrt(pi kappa (x - x0) / U),  Q' = 2 k dT sqrt(L U / (pi kappa)),  dT = 700 K.

Standard library only.
"""
import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

sys.path.insert(0, os.path.join(HERE, ".."))
from case_modules import load  # noqa: E402


hc = load("heated_cylinder/extract.py")
mm = load("heated_plate/make_mesh.py")
sys.path.insert(0, os.path.join(HERE, "..", "dam_break_cylinder"))
import dam_break_case as water  # noqa: E402  (the dam-break scenes' water properties)

K = water.K_W                     # W/(m K)
KAPPA = water.KAPPA               # m^2/s
DT = water.T_BODY - water.T_REF   # 700 K
L_HEATED = mm.X_TRAIL - mm.X_LEAD
MAX_ROWS = 4000
BLASIUS_99 = 4.91                 # delta_99 = 4.91 sqrt(nu x / U) (Blasius)


def q_exact_local(x, u):
    return K * DT / math.sqrt(math.pi * KAPPA * (x - mm.X_LEAD) / u)


def q_exact_total(u):
    return 2.0 * K * DT * math.sqrt(L_HEATED * u / (math.pi * KAPPA))


def read_wall_sample(work):
    """(time, [(x, q''), ...]) of the latest wall sample, sorted by x."""
    tds = hc._time_dirs(os.path.join(work, "postProcessing", "wallSample"))
    for t, d in reversed(tds):
        path = os.path.join(d, "gradT_heated.raw")
        if not os.path.exists(path):
            continue
        # n = (0, -1, 0) out of the water: q'' = -k dT/dy
        return t, sorted((row[0], -K * row[4]) for row in hc.read_raw(path))
    raise RuntimeError("no postProcessing/wallSample/<t>/gradT_heated.raw in " + work)


def max_co(work):
    with open(os.path.join(work, "system", "controlDict")) as fh:
        for line in fh:
            if line.split()[:1] == ["maxCo"]:
                return float(line.split()[1].rstrip(";"))
    return None


def initial_condition(work):
    mapped = os.path.join(work, "mapped_from.txt")
    if os.path.exists(mapped):
        with open(mapped) as fh:
            return "mapFields from " + os.path.basename(fh.read().strip()) + " (latest time)"
    return "rest: uniform U, T = 300 K"


def velocity_profiles(work, u):
    """Rows (x, y, u, v) of the latest uProfiles sample (no slip), and per station the largest
    u outside the floor layer (y > delta_99) with its height, and the share of the displaced
    flow, int (u - U) dy over y > delta_99, that lies within 5 cm of the floor."""
    tds = hc._time_dirs(os.path.join(work, "postProcessing", "uProfiles"))
    if not tds:
        return [], {}
    rows, stats = [], {}
    for name in sorted(os.listdir(tds[-1][1])):
        x = float(name[1:].split("_")[0])
        pts = [(r[0], r[1], r[2]) for r in hc.read_raw(os.path.join(tds[-1][1], name))]
        rows += [(x, y, ux, uy) for y, ux, uy in pts]
        d99 = BLASIUS_99 * math.sqrt(water.NU_W * x / u)
        outer = [(y, ux) for y, ux, _ in pts if y > d99]
        y_max, u_max = max(outer, key=lambda p: p[1])
        seg = list(zip(outer[:-1], outer[1:]))
        excess = sum(0.5 * (a[1] + b[1] - 2 * u) * (b[0] - a[0]) for a, b in seg)
        near = sum(0.5 * (a[1] + b[1] - 2 * u) * (b[0] - a[0]) for a, b in seg if b[0] <= 0.05)
        stats["x=%g" % x] = dict(u_max_outside_layer=u_max / u, y_of_u_max=y_max,
                                 u_at_y_2cm=min(outer, key=lambda p: abs(p[0] - 0.02))[1] / u,
                                 displaced_flow=excess, displaced_flow_below_5cm=near,
                                 blasius_delta_star=1.7208 * math.sqrt(water.NU_W * x / u))
    return sorted(rows), stats


def thinned(n, most):
    step = max(1, int(math.ceil(n / most)))
    idx = list(range(0, n, step))
    if idx[-1] != n - 1:
        idx.append(n - 1)
    return idx


def main(argv=None):
    ap = argparse.ArgumentParser(description="extract heated-plate observables")
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--u", type=float, required=True)
    ap.add_argument("--wall", choices=("slip", "noslip"), required=True)
    ap.add_argument("--mesh", required=True)
    a = ap.parse_args(argv)
    work, out, u = a.work, a.out, a.u
    os.makedirs(out, exist_ok=True)
    steady = a.wall == "slip"

    hf = hc.read_fo_table(work, "heatFlow", "surfaceFieldValue.dat")
    ts = hf["Time"]
    key = [k for k in hf if k != "Time"][0]
    q = [K * g for g in hf[key]]
    with open(os.path.join(out, "series.csv"), "w") as fh:
        fh.write("t,q_walls\n")
        for i in thinned(len(ts), MAX_ROWS):
            fh.write(f"{hc.fmt(ts[i])},{hc.fmt(q[i])}\n")

    t_wall, pts = read_wall_sample(work)
    with open(os.path.join(out, "q_local.csv"), "w") as fh:
        fh.write("x,q_wall\n")
        for x, qw in pts:
            fh.write(f"{hc.fmt(x)},{hc.fmt(qw)}\n")

    q_total = q[-1]
    exact = q_exact_total(u)
    p = mm.mesh_parameters(mm.LEVELS[a.mesh])
    delta_t = math.sqrt(math.pi * KAPPA * L_HEATED / u)
    # drift of q_walls over the last 10 % of the iterations (slip) or the last 0.5 s (no slip)
    t_ref = ts[-1] - (0.1 * ts[-1] if steady else 0.5)
    q_ref = hc.interp(ts, q, t_ref)
    cpu, clock = hc.execution_times(work)
    metrics = dict(
        case="heated_plate", u=u, wall=a.wall, mesh=a.mesh, cells=hc.cell_count(work),
        q_total=q_total, q_total_thin_layer=exact, q_total_error=q_total / exact - 1.0,
        q_walls_change_last=abs(q_total - q_ref) / abs(q_total), change_window=[t_ref, ts[-1]],
        first_cell_height=p["first_cell_height"], first_cell_width=p["first_cell_width"],
        cells_x_heated=p["n_heat"], cells_y=p["n_y"],
        thermal_layer_thickness=delta_t, cells_in_thermal_layer=mm.cells_within(p, delta_t),
        execution_time_s=cpu, clock_time_s=clock,
        timing_note="ExecutionTime is CPU time of one serial process on a shared 2-core "
                    "machine; clock time includes contention",
        heated_segment=[mm.X_LEAD, mm.X_TRAIL], q_local_time=t_wall,
        fluid=dict(rho=water.RHO_W, c_p=water.CP_W, k=K, kappa=KAPPA, nu=water.NU_W,
                   T_inlet=water.T_REF, T_wall=water.T_BODY),
        thin_layer="q''(x) = k dT / sqrt(pi kappa (x - 0.2) / U), "
                   "Q' = 2 k dT sqrt(L U / (pi kappa)), dT = 700 K, L = 1 m",
        heat_flux="k n.grad(T) on the heated faces (the patch snGrad of T)")
    if steady:
        metrics.update(
            solver="scalarTransportFoam (OpenFOAM v1912), steady (ddt steadyState), "
                   "prescribed uniform U",
            settings=dict(convection="Gauss linearUpwind grad(T)",
                          laplacian="Gauss linear corrected",
                          T_solver="PBiCGStab DILU, tolerance 1e-12 per iteration",
                          residual_control_T=1e-10),
            t_meaning="iteration (steady-state solve; each iteration updates the deferred "
                      "correction of linearUpwind)",
            iterations=int(ts[-1]), t_end=None)
    else:
        d99 = {x: BLASIUS_99 * math.sqrt(water.NU_W * x / u) for x in (mm.X_LEAD, 1.0, mm.X_TRAIL)}
        bl = load("heated_plate/boundary_layer.py")
        prof_rows, prof_stats = velocity_profiles(work, u)
        if prof_rows:
            with open(os.path.join(out, "u_profiles.csv"), "w") as fh:
                fh.write("x,y,u,v\n")
                for row in prof_rows:
                    fh.write(",".join(hc.fmt(v) for v in row) + "\n")
            metrics["velocity_profiles"] = prof_stats
        _profile, q_bl = bl.march("noslip", u)
        _profile, q_core = bl.march("noslip_core", u)
        metrics.update(
            q_total_boundary_layer=q_bl, q_total_error_boundary_layer=q_total / q_bl - 1.0,
            q_total_boundary_layer_core=q_core,
            boundary_layer="the boundary-layer energy equation in the Blasius layer from x = 0, "
                           "marched in x (boundary_layer.py); _core: its speeds scaled by "
                           "H / (H - delta*), the core flow accelerated by the layer's "
                           "displacement (an estimate)",
            solver="pimpleFoam (laminar, OpenFOAM v1912) + scalarTransport function object",
            settings=dict(ddt="backward", convection="Gauss linearUpwind (U and T)",
                          laplacian="Gauss linear corrected", max_co=max_co(work),
                          pimple="1 outer, 2 correctors, momentum predictor"),
            t_meaning="time (s)",
            initial_condition=initial_condition(work),
            t_end=ts[-1],
            blasius_delta99={("x=%g" % x): d for x, d in d99.items()},
            cells_in_viscous_layer={("x=%g" % x): mm.cells_within(p, d) for x, d in d99.items()})
    with open(os.path.join(out, "metrics.json"), "w") as fh:
        json.dump(metrics, fh, indent=2, sort_keys=True)
        fh.write("\n")

    # check against the thin-layer answer (printed, not a test)
    print(f"heated_plate u={u:g} {a.wall} {a.mesh}: Q' = {q_total:.6g} W/m, thin-layer "
          f"{exact:.6g} W/m, error {100 * (q_total / exact - 1):+.3f} %")
    if not steady:
        print(f"  boundary layer (Blasius): {q_bl:.6g} W/m ({100 * (q_bl / exact - 1):+.3f} % from "
              f"slug flow), error {100 * metrics['q_total_error_boundary_layer']:+.3f} %; with the "
              f"core acceleration {q_core:.6g} W/m ({100 * (q_core / exact - 1):+.3f} %)")
    for xs in (0.25, 0.4, 0.7, 1.0, 1.15):
        x, qw = min(pts, key=lambda pt: abs(pt[0] - xs))
        print(f"  q''({x:.4f}) = {qw:.5g} W/m^2, thin-layer {q_exact_local(x, u):.5g} "
              f"({100 * (qw / q_exact_local(x, u) - 1):+.2f} %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
