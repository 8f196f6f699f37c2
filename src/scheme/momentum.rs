//! Momentum, eq. 6: pressure gradient `−(1/ρ_i) Σ (p_i + p_j) ∇_i W_ij V_j`, the Morris viscous
//! term `2(μ/ρ_i) Σ F_ij (u_i − u_j) V_j`, and the artificial viscosity of eqs. 10–11
//! `(α c0 h ρ0/ρ_i) Σ π_ij ∇_i W_ij V_j`, `π_ij = (u_j − u_i)·(r_j − r_i)/|r_ij|²`.

use super::loads::Load;
use super::pair::{FluidSide, GhostSide, Pair, PairTerm, Particle, Sums};

/// Pressure-gradient acceleration of one pair (`∇_i W_ij = gf·r_ij`), with the pair's pressure
/// sum `psum = p_i + p_j`.
#[inline(always)]
pub fn pressure_pair(inv_rho_i: f64, psum: f64, gf: f64, dx: f64, dy: f64, vj: f64) -> [f64; 2] {
    let c = -inv_rho_i * psum * gf * vj;
    [c * dx, c * dy]
}

/// Viscous acceleration of one pair, `nu_i = μ/ρ_i`.
#[inline(always)]
pub fn viscous_pair(nu_i: f64, fij: f64, du_ij: [f64; 2], vj: f64) -> [f64; 2] {
    let c = 2.0 * nu_i * fij * vj;
    [c * du_ij[0], c * du_ij[1]]
}

/// Artificial-viscosity acceleration of one pair: `coef = α c0 h ρ0/ρ_i`, `du = u_j − u_i`;
/// `|r_ij|²` is regularised by `eta2 = (0.01h)²` as in `F_ij` (Monaghan's usual form).
#[inline(always)]
pub fn artificial_viscosity_pair(coef: f64, du: [f64; 2], gf: f64, dx: f64, dy: f64, r2: f64, eta2: f64, vj: f64) -> [f64; 2] {
    // (r_j − r_i) = −(dx, dy)
    let pi = -(du[0] * dx + du[1] * dy) / (r2 + eta2);
    let c = coef * pi * gf * vj;
    [c * dx, c * dy]
}

/// The pressure gradient of eq. 6 (always on); its reaction is the pressure load on a body.
#[derive(Clone, Copy, Debug)]
pub struct PressureGradient;

impl PairTerm for PressureGradient {
    type Own = ();
    #[inline(always)]
    fn own(&self, _i: &Particle) {}
    #[inline(always)]
    fn fluid(&self, i: &Particle, _o: &(), _j: usize, nj: &FluidSide, p: &Pair, s: &mut Sums) {
        let a = pressure_pair(i.inv_rho, i.p + nj.p, p.gf, p.dx, p.dy, nj.vol);
        s.rates.ax += a[0];
        s.rates.ay += a[1];
    }
    #[inline(always)]
    fn ghost(&self, i: &Particle, _o: &(), _j: usize, nj: &GhostSide, p: &Pair, s: &mut Sums, load: &mut Load) {
        let a = pressure_pair(i.inv_rho, i.p + nj.p, p.gf, p.dx, p.dy, nj.vol);
        s.rates.ax += a[0];
        s.rates.ay += a[1];
        load.fx_pressure -= i.mass * a[0];
        load.fy_pressure -= i.mass * a[1];
    }
}

/// The Morris viscous term of eq. 6 (`mu` = ρ0 ν); a ghost enters with `u_visc`.
#[derive(Clone, Copy, Debug)]
pub struct Viscosity {
    pub mu: f64,
}

impl PairTerm for Viscosity {
    /// ν_i = μ/ρ_i.
    type Own = f64;
    #[inline(always)]
    fn own(&self, i: &Particle) -> f64 {
        self.mu * i.inv_rho
    }
    #[inline(always)]
    fn fluid(&self, i: &Particle, nu_i: &f64, _j: usize, nj: &FluidSide, p: &Pair, s: &mut Sums) {
        let du = [nj.u[0] - i.u[0], nj.u[1] - i.u[1]];
        let a = viscous_pair(*nu_i, p.fij, [-du[0], -du[1]], nj.vol);
        s.rates.ax += a[0];
        s.rates.ay += a[1];
    }
    #[inline(always)]
    fn ghost(&self, i: &Particle, nu_i: &f64, _j: usize, nj: &GhostSide, p: &Pair, s: &mut Sums, load: &mut Load) {
        let a = viscous_pair(*nu_i, p.fij, [i.u[0] - nj.u_visc[0], i.u[1] - nj.u_visc[1]], nj.vol);
        s.rates.ax += a[0];
        s.rates.ay += a[1];
        load.fx_viscous -= i.mass * a[0];
        load.fy_viscous -= i.mass * a[1];
    }
}

/// The artificial viscosity of eqs. 10–11 (`base` = α c0 h ρ0): on pairs with a particle in the
/// free-surface region F_s; with a ghost, only where i is in F_s and approaches the wall,
/// against the wall's own velocity (as continuity): a receding pair would pull i back in. With
/// `normal` (`numerics.wall_av = "normal"`) a ghost pair takes the wall-normal part of the
/// relative velocity alone, `du = ((u_w − u_i)·n) n` with `(u_w − u_i)·n > 0`; otherwise the
/// whole of it, whose tangential part brakes a particle sliding along the wall like a wall
/// friction of the order of AV's viscosity α c0 h/8. Its reaction counts with the viscous load.
#[derive(Clone, Copy, Debug)]
pub struct ArtificialViscosity {
    pub base: f64,
    pub eta2: f64,
    pub normal: bool,
}

impl PairTerm for ArtificialViscosity {
    /// α c0 h ρ0/ρ_i.
    type Own = f64;
    #[inline(always)]
    fn own(&self, i: &Particle) -> f64 {
        self.base * i.inv_rho
    }
    #[inline(always)]
    fn fluid(&self, i: &Particle, coef: &f64, _j: usize, nj: &FluidSide, p: &Pair, s: &mut Sums) {
        if i.fs || nj.fs {
            let du = [nj.u[0] - i.u[0], nj.u[1] - i.u[1]];
            let a = artificial_viscosity_pair(*coef, du, p.gf, p.dx, p.dy, p.r2, self.eta2, nj.vol);
            s.rates.ax += a[0];
            s.rates.ay += a[1];
        }
    }
    #[inline(always)]
    fn ghost(&self, i: &Particle, coef: &f64, _j: usize, nj: &GhostSide, p: &Pair, s: &mut Sums, load: &mut Load) {
        let mut du = [nj.u[0] - i.u[0], nj.u[1] - i.u[1]];
        if self.normal {
            let n = [nj.n[0] as f64, nj.n[1] as f64];
            let w = (du[0] * n[0] + du[1] * n[1]).max(0.0);
            du = [w * n[0], w * n[1]];
        }
        if i.fs && du[0] * p.dx + du[1] * p.dy > 0.0 {
            let a = artificial_viscosity_pair(*coef, du, p.gf, p.dx, p.dy, p.r2, self.eta2, nj.vol);
            s.rates.ax += a[0];
            s.rates.ay += a[1];
            load.fx_viscous -= i.mass * a[0];
            load.fy_viscous -= i.mass * a[1];
        }
    }
}
