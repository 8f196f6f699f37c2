#!/usr/bin/env python3
"""Exact answers of the heat problems at the dam breaks' Péclet numbers, and their metrics.

    python3 analysis/heat_problems.py exact       # the exact values of the shipped cases
    python3 analysis/heat_problems.py local RUN_DIR...   # a cylinder run's nu_local.csv against the thin layer

Problems (cases/ and openfoam_ref/ of the same names):
- `heat_pool`, `heat_film`: still water of depth H on a floor suddenly at T_w, free adiabatic
  surface. Heat per metre of floor Q(t)/W = ρ c_p ΔT H [1 − Σ_n 8/((2n+1)²π²) e^(−κ λ_n² t)],
  λ_n = (2n+1)π/(2H) (separation of variables, Carslaw & Jaeger §3.3); for √(κt) ≪ H the
  semi-infinite 2 k ΔT √(t/(πκ)).
- `heated_plate`, `heated_plate_u3`: slug flow U over a floor segment of length L at T_w,
  thin layer (x ≪ U H²/κ): q''(x) = k ΔT/√(πκx/U), Q' = 2 k ΔT √(L U/(πκ)).
- `heated_cylinder_potential`: a cylinder of radius R in potential flow at large Pe. A thin
  layer on a slip surface with outer speed u_e(s) obeys u_e ∂T/∂s = κ ∂²T/∂n² (Boussinesq);
  with Φ = ∫₀ˢ u_e ds' as the streamwise variable it is 1D conduction in the time Φ, so
  q''(s) = k ΔT u_e/√(πκΦ(s)), and each side takes ∫ q'' ds = 2 k ΔT √(Δφ/(πκ)), Δφ the
  velocity potential between the front and rear stagnation points. Unbounded, u_e = 2U sin θ:
  Δφ = 4UR and mean Nu = Q/(π k ΔT) = (8/π)√(Pe/2π). Between free-slip walls a distance H apart
  the potential is that of a row of doublets, w = U (z + (πa²/H) coth(πz/H)), whose zero
  streamline is a circle of radius R to O((R/H)⁴) when sinh(πR/H) = πa/H (the stagnation
  points at ±R); then Δφ = 2U (R + (H/2π) sinh(2πR/H)).
"""
from __future__ import annotations

import math
import os
import sys
import tomllib

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)


def case(name: str) -> dict:
    """A shipped case (cases/<name>.toml)."""
    with open(os.path.join(REPO, "cases", name + ".toml"), "rb") as fh:
        return tomllib.load(fh)


def material(c: dict):
    """(k, ρ c_p, κ) of a case."""
    m = c["material"]
    k, rc = float(m["conductivity"]), float(m["rho0"]) * float(m["cp"])
    return k, rc, k / rc


# --- sudden contact: pool and film ----------------------------------------------------------

def layer_heat(t, depth: float, k: float, rc: float, dt: float, terms: int = 2000):
    """Heat per unit floor area taken up by a layer of depth H (Dirichlet floor at ΔT above the
    initial temperature, adiabatic top) by time t: the separation-of-variables series."""
    kappa = k / rc
    n = np.arange(terms)[:, None]
    lam = (2 * n + 1) * np.pi / (2.0 * depth)
    t = np.atleast_1d(np.asarray(t, float))[None, :]
    s = (8.0 / ((2 * n + 1) ** 2 * np.pi ** 2) * np.exp(-kappa * lam ** 2 * t)).sum(axis=0)
    out = rc * dt * depth * (1.0 - s)
    return out if out.size > 1 else float(out[0])


def semi_infinite_heat(t, k: float, rc: float, dt: float):
    """2 k ΔT √(t/(πκ)): the heat per unit area into a half-space whose face jumps by ΔT."""
    return 2.0 * k * dt * np.sqrt(np.asarray(t, float) * rc / (np.pi * k))


def contact_setup(name: str):
    """(depth, floor width, k, ρ c_p, ΔT) of heat_pool / heat_film."""
    c = case(name)
    k, rc, _ = material(c)
    depth = float(c["fluid"][0]["max"][1]) - float(c["fluid"][0]["min"][1])
    dt = float(c["domain"]["wall_temperature"]["bottom"]) - float(c["fluid"][0]["temperature"])
    return depth, float(c["domain"]["width"]), k, rc, dt


def contact_exact(name: str, t: float) -> float:
    depth, _, k, rc, dt = contact_setup(name)
    return layer_heat(t, depth, k, rc, dt)


# --- slug flow along a hot plate ------------------------------------------------------------

def plate_setup(name: str):
    """(L, U, k, κ, ΔT) of heated_plate*."""
    c = case(name)
    k, _, kappa = material(c)
    s = c["domain"]["heated_strip"][0]
    u = float(c["open_boundary"][0]["velocity"][0])
    return float(s["to"]) - float(s["from"]), u, k, kappa, float(s["temperature"]) - float(c["fluid"][0]["temperature"])


def plate_heat(length: float, u: float, k: float, kappa: float, dt: float) -> float:
    """Q' = 2 k ΔT √(L U/(πκ)), the slug-flow heat flow per metre of span."""
    return 2.0 * k * dt * math.sqrt(length * u / (math.pi * kappa))


def plate_exact(name: str) -> float:
    return plate_heat(*plate_setup(name))


# --- cylinder in potential flow -------------------------------------------------------------

def channel_potential_drop(radius: float, height: float, u: float = 1.0) -> float:
    """Δφ between the stagnation points of a cylinder of radius R midway between walls H apart:
    2U (R + (H/2π) sinh(2πR/H)); → 4UR as H → ∞."""
    if not math.isfinite(height):
        return 4.0 * u * radius
    return 2.0 * u * (radius + height / (2.0 * math.pi) * math.sinh(2.0 * math.pi * radius / height))


def thin_layer_nu(pe: float, radius: float = 0.5, height: float = math.inf) -> float:
    """Mean Nu = Q/(π k ΔT) of the thin layer, D = 2R = 1 units (Pe = U D/κ, U = 1):
    two sides of 2 k ΔT √(Δφ/(πκ))."""
    d = 2.0 * radius
    kappa = d / pe
    return 2.0 * 2.0 * math.sqrt(channel_potential_drop(radius, height) / (math.pi * kappa)) / math.pi


def doublet_row_surface(radius: float, height: float, n: int = 4001):
    """The zero streamline of w = U(z + (πa²/H) coth(πz/H)), U = 1, over the upper side from the
    front stagnation point to the rear: (θ, s, u_e), from a root in r of ψ(r, θ) = 0 per θ."""
    a = height / math.pi * math.sinh(math.pi * radius / height)
    c = math.pi * a * a / height

    def psi(z):
        return (z + c / np.tanh(math.pi * z / height)).imag

    theta = np.linspace(math.pi, 0.0, n)  # front (θ = 0 at x = −R) is polar angle π
    e = np.exp(1j * theta[1:-1])
    lo, hi = np.full(n - 2, 0.5 * radius), np.full(n - 2, 1.5 * radius)
    for _ in range(100):  # bisection for every θ at once: ψ < 0 inside the body
        mid = 0.5 * (lo + hi)
        inside = psi(mid * e) < 0.0
        lo, hi = np.where(inside, mid, lo), np.where(inside, hi, mid)
    r = np.concatenate([[radius], 0.5 * (lo + hi), [radius]])  # the stagnation points at ±R
    z = r * np.exp(1j * theta)
    dw = 1.0 - (math.pi * c / height) / np.sinh(math.pi * z / height) ** 2
    ue = np.abs(dw)
    s = np.concatenate([[0.0], np.cumsum(np.abs(np.diff(z)))])
    return math.pi - theta, s, ue


def thin_layer_nu_by_quadrature(pe: float, radius: float, height: float, n: int = 4001) -> float:
    """The same mean Nu by integrating q''/(kΔT) = u_e/√(πκΦ) over the computed surface."""
    _, s, ue = doublet_row_surface(radius, height, n)
    phi = np.concatenate([[0.0], np.cumsum(0.5 * (ue[1:] + ue[:-1]) * np.diff(s))])
    kappa = 2.0 * radius / pe
    # ∫ u_e/√Φ ds over the first interval is 2√Φ₁ (u_e ∝ s there), then the trapezoidal rule
    side = np.trapezoid(ue[1:] / np.sqrt(phi[1:]), s[1:]) + 2.0 * math.sqrt(phi[1])
    return 2.0 * side / math.sqrt(math.pi * kappa) / math.pi


def thin_layer_local_nu(pe: float, radius: float, height: float, bins: int = 18, n: int = 4001):
    """The thin layer's local Nu = q'' D/(k ΔT) averaged over `bins` equal angles of one side, from
    the front stagnation point (θ = 0) to the rear (180°): (bin centres in degrees, Nu). The heat
    from the front to s is 2 k ΔT √(Φ(s)/(πκ)), so a bin's mean is exact in Φ at its edges."""
    theta, s, ue = doublet_row_surface(radius, height, n)
    phi = np.concatenate([[0.0], np.cumsum(0.5 * (ue[1:] + ue[:-1]) * np.diff(s))])
    kappa = 2.0 * radius / pe
    edges = np.linspace(0.0, math.pi, bins + 1)
    se, pe_ = np.interp(edges, theta, s), np.interp(edges, theta, phi)
    heat = 2.0 * np.sqrt(pe_ / (math.pi * kappa))
    return np.degrees(0.5 * (edges[1:] + edges[:-1])), 2.0 * radius * np.diff(heat) / np.diff(se)


def local_table(run_dirs, name: str = "heated_cylinder_potential") -> str:
    """The runs' nu_local.csv (10° bins over 0–360°, θ from the front over the upper side), the
    two sides averaged, against the thin layer's local Nu, bin by bin (Markdown)."""
    pe, r, h = cylinder_setup(name)
    centres, exact = thin_layer_local_nu(pe, r, h, bins=18)
    head = "| θ | thin layer | " + " | ".join(os.path.basename(os.path.normpath(d)) for d in run_dirs) + " |"
    rows = [head, "|" + "---|" * (2 + len(run_dirs))]
    sides = []
    for d in run_dirs:
        a = np.genfromtxt(os.path.join(d, "nu_local.csv"), delimiter=",", names=True)
        nu = a["nu"]
        if len(nu) != 36:
            raise ValueError(f"{d}/nu_local.csv: {len(nu)} bins, not 36 of 10°")
        sides.append(0.5 * (nu[:18] + nu[::-1][:18]))
    for b, (c, e) in enumerate(zip(centres, exact)):
        cells = [f"{v[b]:.2f} ({100.0 * (v[b] / e - 1.0):+.1f}%)" for v in sides]
        rows.append(f"| {c - 5:.0f}–{c + 5:.0f}° | {e:.2f} | " + " | ".join(cells) + " |")
    return "\n".join(rows)


def cylinder_setup(name: str = "heated_cylinder_potential"):
    """(Pe, R, H) of the case."""
    c = case(name)
    k, rc, kappa = material(c)
    b = c["body"][0]
    u = float(c["open_boundary"][0]["velocity"][0])
    d = float(b["diameter"])
    return u * d / kappa, 0.5 * d, float(c["domain"]["height"])


def cylinder_exact(name: str = "heated_cylinder_potential") -> float:
    pe, r, h = cylinder_setup(name)
    return thin_layer_nu(pe, r, h)


def main(argv=None) -> int:
    args = argv if argv is not None else sys.argv[1:]
    if args[:1] == ["local"] and len(args) > 1:
        print(local_table(args[1:]))
        return 0
    if args[:1] != ["exact"]:
        print(__doc__.split("\n\n")[1])
        return 2
    for name in ("heat_pool", "heat_film"):
        depth, w, k, rc, dt = contact_setup(name)
        for t in (0.1, 0.25, 0.5, 1.0):
            print(f"{name}: Q/W at t = {t}: {layer_heat(t, depth, k, rc, dt):.6e} J/m² (semi-infinite {semi_infinite_heat(t, k, rc, dt):.6e})")
    for name in ("heated_plate", "heated_plate_u3"):
        print(f"{name}: Q' = {plate_exact(name):.6e} W/m")
    pe, r, h = cylinder_setup()
    print(f"heated_cylinder_potential: Pe = {pe:g}, mean Nu = {thin_layer_nu(pe, r, h):.5f} (unbounded {thin_layer_nu(pe, r):.5f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
