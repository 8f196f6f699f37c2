#!/usr/bin/env python3
"""Thin-layer reference for the heated plate: the boundary-layer energy equation
    u dT/dx + v dT/dy = kappa d2T/dy2,   T(x, 0) = 1 for x > x0 (heated from x0 = 0.2 m),
    T = 0 far from the floor and at x = x0,
marched in x (BDF2 with variable steps after one backward-Euler step: L-stable, so no
oscillation where u -> 0 at a no-slip floor; geometric steps from 1e-9 m behind the leading
edge; a non-uniform y grid from 1e-7 m at the floor to 0.25 m).

Flows: `slip`, slug flow u = U, v = 0 (exact answer q'' = k dT / sqrt(pi kappa (x - x0) / U),
a check of the march), `noslip`, the Blasius layer that starts at the inlet x = 0
(u = U f'(eta), v = (1/2) sqrt(nu U / x) (eta f' - f), eta = y sqrt(U / (nu x))), and
`noslip_core`, the same layer in the channel (height H = 0.25 m, slip top) to first order in
delta*/H, delta* = 1.7208 sqrt(nu x / U): the core is accelerated by the layer's displacement,
U_e = U (1 + delta*/H), so u = U_e f'(eta), and by continuity the outward v falls linearly to 0
at the top, v = v_Blasius - y U (d delta*/dx) / H (an estimate of the channel's effect).
Q' = int q'' dx over the heated segment (trapezoidal, the first step analytically with
q'' ~ (x - x0)^(-1/2)).

    boundary_layer.py [--u 1 3] [--steps-per-decade N]

Standard library only.
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "dam_break_cylinder"))
import dam_break_case as water  # noqa: E402

X_LEAD, X_TRAIL = 0.2, 1.2
K, KAPPA, NU = water.K_W, water.KAPPA, water.NU_W
DT = water.T_BODY - water.T_REF
BLASIUS_F2 = 0.332057336215     # f''(0) of the Blasius profile
BLASIUS_DISPLACEMENT = 1.7208   # delta* = 1.7208 sqrt(nu x / U)
HEIGHT = 0.25                   # channel height (m)


def blasius(eta_max=15.0, d_eta=1e-3):
    """Tables eta, f, f' of the Blasius solution f''' + f f''/2 = 0 (RK4)."""
    def rhs(s):
        f, fp, fpp = s
        return (fp, fpp, -0.5 * f * fpp)
    s = (0.0, 0.0, BLASIUS_F2)
    etas, fs, fps = [0.0], [0.0], [0.0]
    n = int(round(eta_max / d_eta))
    for i in range(n):
        k1 = rhs(s)
        k2 = rhs(tuple(a + 0.5 * d_eta * b for a, b in zip(s, k1)))
        k3 = rhs(tuple(a + 0.5 * d_eta * b for a, b in zip(s, k2)))
        k4 = rhs(tuple(a + d_eta * b for a, b in zip(s, k3)))
        s = tuple(a + d_eta / 6.0 * (b + 2 * c + 2 * d + e)
                  for a, b, c, d, e in zip(s, k1, k2, k3, k4))
        etas.append((i + 1) * d_eta)
        fs.append(s[0])
        fps.append(s[1])
    return etas, fs, fps


class Flow:
    def __init__(self, kind, u):
        self.kind, self.u = kind, u
        if kind in ("noslip", "noslip_core"):
            self.eta, self.f, self.fp = blasius()
            self.d_eta = self.eta[1] - self.eta[0]

    def velocity(self, x, ys):
        """u, v at the grid points ys at station x (m from the inlet)."""
        if self.kind == "slip":
            return [self.u] * len(ys), [0.0] * len(ys)
        c = math.sqrt(self.u / (NU * x))
        us, vs = [], []
        n = len(self.eta) - 1
        for y in ys:
            e = y * c
            i = int(e / self.d_eta)
            if i >= n:
                f, fp = self.f[n] + (e - self.eta[n]), 1.0
            else:
                w = e / self.d_eta - i
                f = self.f[i] * (1 - w) + self.f[i + 1] * w
                fp = self.fp[i] * (1 - w) + self.fp[i + 1] * w
            us.append(self.u * fp)
            vs.append(0.5 * math.sqrt(NU * self.u / x) * (e * fp - f))
        if self.kind == "noslip_core":
            d_star = BLASIUS_DISPLACEMENT * math.sqrt(NU * x / self.u)
            core = 1.0 + d_star / HEIGHT
            dv = self.u * 0.5 * d_star / x / HEIGHT          # U (d delta*/dx) / H
            us = [core * v for v in us]
            vs = [v - y * dv for v, y in zip(vs, ys)]
        return us, vs


def y_grid(h0=1e-7, growth=1.02, y_max=0.25):
    ys, h = [0.0], h0
    while ys[-1] < y_max:
        ys.append(ys[-1] + h)
        h = min(h * growth, 2e-3)
    return ys


def x_steps(per_decade, first=1e-9, length=X_TRAIL - X_LEAD, max_step=2e-3):
    """Stations xi = x - x0 behind the leading edge: geometric, per_decade steps per decade,
    at most max_step apart, ending at `length`."""
    r = 10.0 ** (1.0 / per_decade)
    xs = [0.0, first]
    while xs[-1] < length:
        xs.append(min(xs[-1] + min(xs[-1] * (r - 1.0), max_step), length))
    return xs


def solve_tridiagonal(a, b, c, d):
    n = len(d)
    cp, dp = [0.0] * n, [0.0] * n
    cp[0], dp[0] = c[0] / b[0], d[0] / b[0]
    for i in range(1, n):
        m = b[i] - a[i] * cp[i - 1]
        cp[i] = c[i] / m
        dp[i] = (d[i] - a[i] * dp[i - 1]) / m
    x = [0.0] * n
    x[-1] = dp[-1]
    for i in range(n - 2, -1, -1):
        x[i] = dp[i] - cp[i] * x[i + 1]
    return x


def march(kind, u, per_decade=100):
    """[(x, q''), ...] along the heated segment and Q' (W/m)."""
    flow = Flow(kind, u)
    ys = y_grid()
    hs = [b - a for a, b in zip(ys[:-1], ys[1:])]
    n = len(ys)
    # operator L T = -v dT/dy + kappa d2T/dy2 at interior points: lo, di, up coefficients
    d2 = [(0, 0, 0)] + [(2 / (hs[j - 1] * (hs[j - 1] + hs[j])),
                         -2 / (hs[j - 1] * hs[j]),
                         2 / (hs[j] * (hs[j - 1] + hs[j]))) for j in range(1, n - 1)]
    h0, h1 = hs[0], hs[1]
    g = (-(2 * h0 + h1) / (h0 * (h0 + h1)), (h0 + h1) / (h0 * h1), -h0 / (h1 * (h0 + h1)))

    def operator(x):
        us, vs = flow.velocity(X_LEAD + x, ys)
        lo, di, up = [0.0] * n, [0.0] * n, [0.0] * n
        for j in range(1, n - 1):
            c1 = vs[j] / (hs[j - 1] + hs[j])
            lo[j] = KAPPA * d2[j][0] + c1
            di[j] = KAPPA * d2[j][1]
            up[j] = KAPPA * d2[j][2] - c1
        return us, lo, di, up

    xs = x_steps(per_decade)
    T = [0.0] * n
    T[0] = 1.0
    T_old = None
    out = []
    for k in range(1, len(xs)):
        h = xs[k] - xs[k - 1]
        us, lo, di, up = operator(xs[k])
        if k == 1:                              # backward Euler
            a0, a1, a2 = 1.0, 1.0, 0.0
        else:                                   # BDF2, step ratio w
            w = h / (xs[k - 1] - xs[k - 2])
            a0, a1, a2 = (1 + 2 * w) / (1 + w), 1 + w, w * w / (1 + w)
        a, b, c, d = [0.0] * n, [1.0] * n, [0.0] * n, [0.0] * n
        d[0] = 1.0
        for j in range(1, n - 1):
            uh = us[j] / h
            a[j] = -lo[j]
            b[j] = a0 * uh - di[j]
            c[j] = -up[j]
            d[j] = uh * (a1 * T[j] - (a2 * T_old[j] if a2 else 0.0))
        T_old, T = T, solve_tridiagonal(a, b, c, d)
        q = -K * DT * (g[0] * T[0] + g[1] * T[1] + g[2] * T[2])
        out.append((X_LEAD + xs[k], q))
    # Q': the first interval analytically (q ~ xi^-1/2), then trapezoidal
    Q = 2.0 * out[0][1] * xs[1]
    for (x0, q0), (x1, q1) in zip(out[:-1], out[1:]):
        Q += 0.5 * (q0 + q1) * (x1 - x0)
    return out, Q


def exact_total(u):
    return 2.0 * K * DT * math.sqrt((X_TRAIL - X_LEAD) * u / (math.pi * KAPPA))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--u", type=float, nargs="+", default=[1.0, 3.0])
    ap.add_argument("--steps-per-decade", type=int, default=100)
    a = ap.parse_args(argv)
    for u in a.u:
        ex = exact_total(u)
        for kind in ("slip", "noslip", "noslip_core"):
            prof, Q = march(kind, u, a.steps_per_decade)
            print(f"U = {u:g} {kind:11s}: Q' = {Q:.6g} W/m ({100 * (Q / ex - 1):+.3f} % from the "
                  f"slug-flow exact {ex:.6g})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
