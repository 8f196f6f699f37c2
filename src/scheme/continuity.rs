//! Continuity, eq. 5, with the δ-SPH density diffusion of eqs. 8–9 (Antuono et al. 2010) in
//! the diffusive sign of SPEC §1, and the volume relaxation (our addition, off unless a case
//! declares `physics.volume_relaxation`).
//!
//! Volume relaxation: where a particle's support holds fluid only (outside the free-surface
//! region F_s, and no ghost within 2h), `dρ_i/dt += ρ_i ε_d/τ`, ε = Γ_i/Γ0 − 1 less a tolerance d, with Γ_i = Σ_j W_ij V_j (fluid and ghosts, V = m/ρ), Γ0 the
//! lattice sum of the kernel (`Kernel::lattice_sum`) and τ = `numerics.volume_relaxation_time`
//! · h/c0. It relaxes ρ towards the normalised summation density ρ_i Γ_i/Γ0 (the density the
//! particles' positions give, as in the free-surface density summation of Zhang, Hu & Adams
//! 2017 with its reference sum σ0). It vanishes wherever continuity and the geometry agree
//! (a lattice at any uniform density: Γ_i = Γ0 exactly). It acts where they drift apart:
//! shifting (eq. 12) moves particles without changing their density, and where two free
//! surfaces merge continuity raises ρ across the closing gap before the particles touch; both
//! leave volumes m/ρ smaller than the space the particles fill, so the water swells (docs/method.md,
//! "Volume relaxation"). τ = 100 h/c0 (≈ 430 steps at the acoustic limit): slow against the
//! acoustic time of a support, so pressure waves keep their continuity density. Tolerance
//! d = 5·10⁻³ (`numerics.volume_tolerance`): Γ_i is a noisy volume estimate particle by particle
//! (positions jittered by 0.05Δx scatter it by 1·10⁻² about Γ0) and depends on the arrangement;
//! without the tolerance the relaxation acts on that noise (hydrostatic tank at H/Δx = 20:
//! pressure error 1.19% against 0.89% without the term; with d = 5·10⁻³, 0.91%). Next to a
//! wall or body it stays off (a choice: there Γ_i mixes the fluid with ghosts laid out
//! otherwise, rings on bodies, a poorer volume measure; the dilution sits in the bulk).

use super::pair::{FluidSide, GhostSide, Pair, PairTerm, Particle, Sums};
use super::{loads::Load, Geometry};

/// `ρ_i ε_d/τ` with ε = Γ_i/Γ0 − 1 less the tolerance d (ε_d = sign ε · max(|ε| − d, 0)), with
/// `inv_tau = 1/τ` and `inv_gamma0 = 1/Γ0`.
#[inline(always)]
pub fn volume_relaxation(rho_i: f64, gamma_i: f64, inv_gamma0: f64, tolerance: f64, inv_tau: f64) -> f64 {
    let e = gamma_i * inv_gamma0 - 1.0;
    rho_i * e.signum() * (e.abs() - tolerance).max(0.0) * inv_tau
}

/// `−ρ_i (u_j − u_i)·∇_i W_ij V_j` with `∇_i W_ij = gf·r_ij`.
#[inline(always)]
pub fn divergence_pair(rho_i: f64, du: [f64; 2], gf: f64, dx: f64, dy: f64, vj: f64) -> f64 {
    -rho_i * gf * (du[0] * dx + du[1] * dy) * vj
}

/// One pair of `D_i = 2 Σ_j ψ_ij F̃_ij V_j`, `ψ_ij = (ρ_j − ρ_i) − ½(⟨∇ρ⟩ᴸ_i + ⟨∇ρ⟩ᴸ_j)·(r_j − r_i)`,
/// `F̃_ij = −F_ij ≥ 0`; `(dx, dy) = r_i − r_j`. Multiplied by δ h c0 outside.
#[inline(always)]
pub fn delta_pair(rho_i: f64, rho_j: f64, gi: [f64; 2], gj: [f64; 2], fij: f64, dx: f64, dy: f64, vj: f64) -> f64 {
    let psi = (rho_j - rho_i) + 0.5 * ((gi[0] + gj[0]) * dx + (gi[1] + gj[1]) * dy);
    -2.0 * psi * fij * vj
}

/// Eq. 5, `dρ_i/dt = −ρ_i Σ_j (u_j − u_i)·∇_i W_ij V_j`; a ghost enters with its own velocity
/// (Adami et al. 2012).
#[derive(Clone, Copy, Debug)]
pub struct Continuity;

impl PairTerm for Continuity {
    type Own = ();
    #[inline(always)]
    fn own(&self, _i: &Particle) {}
    #[inline(always)]
    fn fluid(&self, i: &Particle, _o: &(), _j: usize, nj: &FluidSide, p: &Pair, s: &mut Sums) {
        let du = [nj.u[0] - i.u[0], nj.u[1] - i.u[1]];
        s.rates.drho += divergence_pair(i.rho, du, p.gf, p.dx, p.dy, nj.vol);
    }
    #[inline(always)]
    fn ghost(&self, i: &Particle, _o: &(), _j: usize, nj: &GhostSide, p: &Pair, s: &mut Sums, _load: &mut Load) {
        let du = [nj.u[0] - i.u[0], nj.u[1] - i.u[1]];
        s.rates.drho += divergence_pair(i.rho, du, p.gf, p.dx, p.dy, nj.vol);
    }
}

/// The δ-SPH density diffusion of eqs. 8–9, `δ h c0 D_i`, over fluid pairs (`coef` = δ h c0).
#[derive(Clone, Copy, Debug)]
pub struct DensityDiffusion<'a> {
    pub coef: f64,
    pub grad_rho: &'a [[f64; 2]],
}

impl PairTerm for DensityDiffusion<'_> {
    type Own = [f64; 2];
    #[inline(always)]
    fn own(&self, i: &Particle) -> [f64; 2] {
        self.grad_rho[i.i]
    }
    #[inline(always)]
    fn fluid(&self, i: &Particle, gi: &[f64; 2], _j: usize, nj: &FluidSide, p: &Pair, s: &mut Sums) {
        s.delta += delta_pair(i.rho, nj.rho, *gi, nj.grad_rho, p.fij, p.dx, p.dy, nj.vol);
    }
    #[inline(always)]
    fn finish(&self, _i: &Particle, _o: &[f64; 2], s: &mut Sums) {
        s.rates.drho += self.coef * s.delta;
    }
}

/// The volume relaxation (module doc), once per particle whose support holds fluid only.
#[derive(Clone, Copy, Debug)]
pub struct VolumeRelaxation<'a> {
    pub geo: &'a [Geometry],
    pub inv_gamma0: f64,
    pub tolerance: f64,
    pub inv_tau: f64,
}

impl PairTerm for VolumeRelaxation<'_> {
    type Own = ();
    #[inline(always)]
    fn own(&self, _i: &Particle) {}
    #[inline(always)]
    fn finish(&self, i: &Particle, _o: &(), s: &mut Sums) {
        let g = &self.geo[i.i];
        if !i.fs && !g.near_wall {
            s.rates.drho += volume_relaxation(i.rho, g.gamma, self.inv_gamma0, self.tolerance, self.inv_tau);
        }
    }
}
