#!/usr/bin/env python3
"""Extract the heat transfer of the heated cylinder in potential flow and check it against the
thin-layer answer.

    extract.py --work WORKDIR --out RESULTSDIR --pe PE --mesh MESH

Reads (under WORKDIR/postProcessing): wallGradT/0/surfaceFieldValue.dat (area average of
n.grad(T) on the cylinder, every iteration), heatFlow/0/surfaceFieldValue.dat (its integral),
the latest wallSample/<it>/gradT_cylinder.raw, surfaceSpeed/0/{Phi,U}_cylinder.raw (the
potential flow on the cylinder faces); log.checkMesh, log.potentialFoam,
log.scalarTransportFoam.* and postProcessing/timeInfo (cells, errors, CPU time).

Writes into RESULTSDIR:
  metrics.json       nu_mean, q_0, the thin-layer answers and the errors against them, mesh,
                     cells, first_cell_height, execution_time_s, solver, settings
  nu_local.csv       theta_deg, nu at the final iteration (theta = 0 at the front stagnation
                     point, increasing over the upper side)
  surface_speed.csv  theta_deg, u_t: the tangential speed of the potential flow at the wall,
                     positive in the direction of increasing theta (2 U sin(theta) unbounded),
                     u_t = -(1/R) dPhi/dtheta from the velocity potential's face values
  convergence.csv    iteration, nu_mean

Conventions (rho = c_p = 1, D = U = 1, span 1, T in K): Nu = D n.grad(T) / (T_w - T_inf) with n
out of the fluid; nu_mean = its area average; q_0 = kappa * (integral of n.grad(T) over the
surface) = kappa A (T_w - T_inf) nu_mean / D (A the faces' area, pi D within 2e-4), the heat flow per unit span in units of rho c_p U D K
(times rho c_p U D it is W/m). Thin-layer answer: Nu(theta) = D u_e / sqrt(pi kappa int_0^s u_e
ds'), for u_e = 2 U sin(theta) mean Nu = (8/pi) sqrt(Pe/(2 pi)).

Standard library only.
"""
import argparse
import json
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

sys.path.insert(0, os.path.join(HERE, ".."))
from case_modules import load  # noqa: E402


hc = load("heated_cylinder/extract.py")
mm = load("heated_cylinder/make_mesh.py")
case = load("heated_cylinder_potential/case.py")
DT = case.T_WALL - case.T_INF
# first-order image correction of a doublet between two slip walls: the cylinder sees the
# stream U (1 + pi^2 R^2 / (3 H^2)) (Allen & Vincenti's solid blockage for a circle)
BLOCKAGE = math.pi ** 2 * case.R ** 2 / (3 * case.H ** 2)


def theta_of(x, y):
    """Angle (deg) from the front stagnation point, increasing over the upper side."""
    return math.degrees(math.atan2(y - case.CENTRE[1], -(x - case.CENTRE[0]))) % 360.0


def surface_speed(work):
    """[(theta_deg, u_t from Phi, u_t of the first cell's slip velocity)], sorted by theta."""
    d = os.path.join(work, "postProcessing", "surfaceSpeed", "0")
    phi = sorted((theta_of(r[0], r[1]), r[3]) for r in hc.read_raw(os.path.join(d, "Phi_cylinder.raw")))
    vel = sorted((theta_of(r[0], r[1]), r[3:5]) for r in hc.read_raw(os.path.join(d, "U_cylinder.raw")))
    n = len(phi)
    out = []
    for i in range(n):
        (ta, pa), (tb, pb) = phi[i - 1], phi[(i + 1) % n]
        dth = math.radians((tb - ta) % 360.0)
        th = math.radians(phi[i][0])
        ux, uy = vel[i][1][0], vel[i][1][1]
        # e_theta = d(position)/ds = (sin theta, cos theta) for (xc - R cos, yc + R sin)
        out.append((phi[i][0], -(pb - pa) / (case.R * dth), ux * math.sin(th) + uy * math.cos(th)))
    return out


def thin_layer_nu(thetas, ue, kappa):
    """Nu(theta) = D u_e / sqrt(pi kappa int_0^s u_e ds) on faces sorted by theta, each side
    integrated from the front stagnation point (upper: theta up from 0, lower: down from 360)."""
    n = len(thetas)
    nu = [0.0] * n
    upper = [i for i in range(n) if thetas[i] < 180.0]
    lower = [i for i in reversed(range(n)) if thetas[i] >= 180.0]
    for side, sign in ((upper, 1.0), (lower, -1.0)):
        integral, s_prev, u_prev = 0.0, 0.0, 0.0
        for i in side:
            s = case.R * math.radians(thetas[i] if sign > 0 else 360.0 - thetas[i])
            u = sign * ue[i]
            integral += 0.5 * (u + u_prev) * (s - s_prev)      # u_e = 0 at s = 0
            s_prev, u_prev = s, u
            nu[i] = case.D * u / math.sqrt(math.pi * kappa * integral) if integral > 0 else 0.0
    return nu


def potential_errors(work):
    """potentialFoam's continuity and interpolated-velocity errors (log), and the difference
    between its reconstructed U and -grad(Phi) (potential_velocity.py)."""
    out = {}
    path = os.path.join(work, "log.potentialFoam.1")
    if os.path.exists(path):
        for line in open(path):
            m = re.match(r"\s*(Continuity error|Interpolated velocity error)\s*=\s*(\S+)", line)
            if m:
                out[m.group(1).lower().replace(" ", "_")] = float(m.group(2))
    path = os.path.join(work, "potential_velocity.json")
    if os.path.exists(path):
        with open(path) as fh:
            out.update(json.load(fh))
    return out


def max_non_orthogonality(work):
    for line in open(os.path.join(work, "log.checkMesh")):
        m = re.search(r"Mesh non-orthogonality Max:\s*(\S+)", line)
        if m:
            return float(m.group(1))
    return None


def cells_within(p, depth, length):
    """Radial cells whose centre lies within `depth` of the wall along a radial line of
    `length` (the O-grid's geometric grading of expansion g_r over n_r cells)."""
    n, g = p["n_r"], p["g_r"]
    r = g ** (1.0 / (n - 1))
    h = length * (r - 1.0) / (r ** n - 1.0)
    y, count = 0.0, 0
    for _ in range(n):
        if y + 0.5 * h < depth:
            count += 1
        y += h
        h *= r
    return count


def main(argv=None):
    ap = argparse.ArgumentParser(description="extract heated-cylinder-potential observables")
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--pe", type=float, required=True)
    ap.add_argument("--mesh", required=True)
    a = ap.parse_args(argv)
    work, out, pe = a.work, a.out, a.pe
    kappa = case.U * case.D / pe
    os.makedirs(out, exist_ok=True)

    wg = hc.read_fo_table(work, "wallGradT", "surfaceFieldValue.dat")
    hf = hc.read_fo_table(work, "heatFlow", "surfaceFieldValue.dat")
    its = wg["Time"]
    nu_it = [case.D * g / DT for g in wg[[k for k in wg if k != "Time"][0]]]
    q_0 = kappa * hf[[k for k in hf if k != "Time"][0]][-1]
    with open(os.path.join(out, "convergence.csv"), "w") as fh:
        fh.write("iteration,nu_mean\n")
        for it, nu in zip(its, nu_it):
            fh.write(f"{int(it)},{hc.fmt(nu)}\n")

    samples = hc.read_wall_samples(work, centre=case.CENTRE, delta_t=DT)
    t_last = max(samples)
    local = samples[t_last]
    with open(os.path.join(out, "nu_local.csv"), "w") as fh:
        fh.write("theta_deg,nu\n")
        for th, nu in local:
            fh.write(f"{hc.fmt(th)},{hc.fmt(nu)}\n")

    speed = surface_speed(work)
    with open(os.path.join(out, "surface_speed.csv"), "w") as fh:
        fh.write("theta_deg,u_t\n")
        for th, ut, _ in speed:
            fh.write(f"{hc.fmt(th)},{hc.fmt(ut)}\n")
    if [round(th, 6) for th, _ in local] != [round(th, 6) for th, _, _ in speed]:
        raise RuntimeError("wall sample and surface speed faces differ")

    thetas = [th for th, _ in local]
    nu_ue = thin_layer_nu(thetas, [ut for _, ut, _ in speed], kappa)
    nu_mean = nu_it[-1]
    nu_thin = 8.0 / math.pi * math.sqrt(pe / (2.0 * math.pi))
    nu_thin_blockage = nu_thin * math.sqrt(1.0 + BLOCKAGE)
    nu_thin_ue = sum(nu_ue) / len(nu_ue)
    # tangential speed against 2 U (1 + blockage) sin(theta)
    ratio = [ut / (2.0 * case.U * math.sin(math.radians(th))) for th, ut, _ in speed
             if abs(math.sin(math.radians(th))) > 0.5]
    ratio_cell = [uc / ut for th, ut, uc in speed if abs(math.sin(math.radians(th))) > 0.5]
    n_quarter = mm.LEVELS[a.mesh]
    p = mm.mesh_parameters(n_quarter, case.channel(pe))
    l_diag = mm.A * math.sqrt(2.0) - mm.R
    d0 = case.delta0(pe)
    cpu_pot, clock_pot = hc.execution_times(work, "potentialFoam")
    cpu_t, clock_t = hc.execution_times(work)
    metrics = dict(
        case="heated_cylinder_potential", pe=pe, kappa=kappa, mesh=a.mesh,
        cells=hc.cell_count(work), cells_around_cylinder=4 * n_quarter, radial_cells=p["n_r"],
        first_cell_height=p["h_wall"], first_cell_height_min=p["h_wall_min"],
        first_cell_height_note="O-grid block diagonals (theta = 45, 135, ... deg); at the middle "
                               "of a block side (theta = 0, 90, ...) first_cell_height_min",
        thermal_layer_front=d0,
        cells_in_thermal_layer_front=dict(block_diagonal=cells_within(p, d0, l_diag),
                                          block_middle=cells_within(p, d0, mm.A - mm.R)),
        max_non_orthogonality=max_non_orthogonality(work),
        nu_mean=nu_mean, nu_mean_from_local=sum(nu for _, nu in local) / len(local),
        q_0=q_0, q_0_convention="kappa * int n.grad(T) ds over the cylinder, rho c_p = 1, T in K "
                                "(= kappa A (T_w - T_inf) nu_mean / D, A the faces' area; times rho c_p U D: W/m)",
        nu_thin_layer=nu_thin, nu_thin_layer_blockage=nu_thin_blockage,
        nu_thin_layer_surface_speed=nu_thin_ue,
        nu_error_thin_layer=nu_mean / nu_thin - 1.0,
        nu_error_thin_layer_blockage=nu_mean / nu_thin_blockage - 1.0,
        nu_error_thin_layer_surface_speed=nu_mean / nu_thin_ue - 1.0,
        thin_layer="Nu(theta) = D u_e / sqrt(pi kappa int_0^s u_e ds'); u_e = 2 U sin(theta): "
                   "mean Nu = (8/pi) sqrt(Pe/(2 pi)); _blockage: times sqrt(1 + pi^2 R^2/(3 H^2)); "
                   "_surface_speed: with u_e = the OpenFOAM u_t (surface_speed.csv)",
        surface_speed_ratio_mean=sum(ratio) / len(ratio),
        surface_speed_ratio_range=[min(ratio), max(ratio)],
        surface_speed_ratio_note="u_t / (2 U sin theta) over |sin theta| > 0.5; first-order "
                                 "image correction 1 + pi^2 R^2/(3 H^2) = %.5f" % (1 + BLOCKAGE),
        first_cell_speed_ratio_mean=sum(ratio_cell) / len(ratio_cell),
        first_cell_speed_note="u_t of U = -grad(Phi) at the first cell centres (slip face "
                              "values) / u_t from Phi, over |sin theta| > 0.5",
        potential_flow=potential_errors(work),
        iterations=int(its[-1]), nu_change_last_10pct=abs(nu_mean - hc.interp(
            its, nu_it, 0.9 * its[-1])) / nu_mean,
        execution_time_s=cpu_pot + cpu_t, clock_time_s=clock_pot + clock_t,
        execution_time_parts=dict(potentialFoam=cpu_pot, scalarTransportFoam=cpu_t),
        timing_note="CPU time of serial processes on a shared 2-core machine (potentialFoam's "
                    "ExecutionTime, scalarTransportFoam's from the timeInfo function object)",
        solver="potentialFoam (10 non-orthogonal correctors; its flux phi carries T, U = "
               "-grad(Phi), Gauss linear) + scalarTransportFoam (steady), OpenFOAM v1912",
        settings=dict(convection="Gauss linearUpwind grad(T)", laplacian="Gauss linear corrected",
                      T_solver="PBiCGStab DILU, tolerance 1e-12 per iteration",
                      residual_control_T=1e-10, cylinder="slip, T = 1000",
                      sides="symmetry (slip, adiabatic)", inlet="U = (1, 0), T = 300",
                      outlet="Phi = 0 (potentialFoam), zero-gradient T"),
        domain=dict(x=[case.X_MIN, case.X_MAX], y=[case.Y_MIN, case.Y_MAX], centre=case.CENTRE,
                    D=case.D, blockage=case.D / case.H),
        t_end=None)
    with open(os.path.join(out, "metrics.json"), "w") as fh:
        json.dump(metrics, fh, indent=2, sort_keys=True)
        fh.write("\n")

    print(f"heated_cylinder_potential Pe={pe:g} {a.mesh}: Nu = {nu_mean:.5f}; thin layer "
          f"{nu_thin:.5f} ({100 * metrics['nu_error_thin_layer']:+.2f} %), with blockage "
          f"{nu_thin_blockage:.5f} ({100 * metrics['nu_error_thin_layer_blockage']:+.2f} %), with "
          f"the OpenFOAM u_e {nu_thin_ue:.5f} ({100 * metrics['nu_error_thin_layer_surface_speed']:+.2f} %)")
    print(f"  u_t / (2 U sin theta) = {metrics['surface_speed_ratio_mean']:.5f} "
          f"(range {min(ratio):.5f} .. {max(ratio):.5f}; image correction {1 + BLOCKAGE:.5f})")
    for target in (0, 45, 90, 135, 160):
        i = min(range(len(thetas)), key=lambda k: abs(thetas[k] - target))
        th = thetas[i]
        ex = 2.0 * math.sqrt(pe / math.pi) * math.sqrt(1.0 + math.cos(math.radians(th)))
        print(f"  Nu({th:6.2f}) = {local[i][1]:.4f}; thin layer {ex:.4f} (u_e = 2U sin), "
              f"{nu_ue[i]:.4f} (OpenFOAM u_e)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
