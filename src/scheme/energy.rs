//! Energy, eq. 7 (passive temperature): `dT_i/dt = 2 (k/(c_p ρ_i)) Σ_j F_ij (T_i − T_j) V_j`.
//!
//! Normalised form (`numerics.heat_laplacian = "normalised"`, the default): each pair is divided
//! by `c_ij = ½(c_i + c_j)` (by `c_i` for a ghost), `c_i = −½ Σ_j F_ij |r_ij|² V_j`, the value
//! of the sum that makes eq. 7 exact for `T = |r|²` (c_i → 1 on a full support). On a regular
//! lattice at fixed h/Δx the plain sum misses 1 by a constant (≈ 1e-3 at h = 2Δx), a relative
//! error of κ that does not shrink with Δx; the normalised form is exact for quadratic fields
//! there. The pair factor is symmetric, so the fluid–fluid exchange still conserves heat.
//! `c_i` is held within `1 ± LAPLACIAN_NORM_RANGE`: it corrects the bias of a full support only.
//! Where the support is cut (free surface, adiabatic wall: no conduction pairs, c_i → ½) the
//! plain sum is the right zero-flux exchange; dividing by c_i there would double the wall's
//! pull on a thin film (as if an image wall lay across the film's surface): in
//! dam_break_two_cylinders at Δx = 0.02 the water's mean temperature at t* = 5.82 rose from
//! 328.9 K (plain) to 334.5 K, against 324.1 K in OpenFOAM.

use super::loads::Load;
use super::pair::{FluidSide, GhostSide, Pair, PairTerm, Particle, Sums};
use super::Geometry;

/// Range of the Laplacian normaliser about 1.
pub const LAPLACIAN_NORM_RANGE: f64 = 0.05;

/// Dirichlet wall (Morris et al. 1997's extension, pair by pair): the ghost at depth `depth`
/// behind the surface seen from a fluid particle at distance `d_i` in front of it carries
/// `T_w − (T_i − T_w) depth/d_i`, the linear profile through the particle and the wall value
/// (exact for a linear field at a flat wall). The pair then drives T_i towards T_w alone, with a
/// positive weight, so no ghost value can push a fluid temperature outside [T_i, T_w]: the
/// maximum principle holds. `d_i` is floored at Δx/2 (the first fluid layer's distance).
#[inline(always)]
pub fn dirichlet_pair_temperature(t_i: f64, t_w: f64, depth: f64, d_i: f64, spacing: f64) -> f64 {
    t_w - (t_i - t_w) * depth / d_i.max(0.5 * spacing)
}

/// One pair, with `kappa_i = k/(c_p ρ_i)`.
#[inline(always)]
pub fn conduction_pair(kappa_i: f64, fij: f64, ti: f64, tj: f64, vj: f64) -> f64 {
    2.0 * kappa_i * fij * (ti - tj) * vj
}

/// Eq. 7 over fluid pairs (each divided by `c_ij`) and Dirichlet ghosts (divided by `c_i`;
/// adiabatic ghosts exchange no heat: no conduction pairs, a zero normal flux, as at the free
/// surface, and heat conserved exactly). The reaction of a ghost pair is the heat into the
/// fluid, `m_i c_p` times its rate. `GRAD` also sums ∇T and the temperature range for a
/// shifted particle's temperature (module `shifting`).
#[derive(Clone, Copy, Debug)]
pub struct Conduction<'a, const GRAD: bool> {
    /// k/c_p and c_p.
    pub k_over_cp: f64,
    pub cp: f64,
    /// Fluid `[T_j, c_j]` (c_j = 1 with the plain Laplacian: then every pair's factor is 1).
    pub fluid: &'a [[f64; 2]],
    /// Ghost `[T_w, n_x, n_y, depth]`, T_w NaN where adiabatic.
    pub wall: &'a [[f64; 4]],
    /// Wall-layer spacing (`dirichlet_pair_temperature`).
    pub spacing: f64,
    /// L_i of pass 1, for ∇T (`GRAD`).
    pub geo: &'a [Geometry],
}

impl<'a> Conduction<'a, false> {
    /// The same term, also summing ∇T and the temperature range.
    pub fn with_gradient(self) -> Conduction<'a, true> {
        Conduction { k_over_cp: self.k_over_cp, cp: self.cp, fluid: self.fluid, wall: self.wall, spacing: self.spacing, geo: self.geo }
    }
}

impl<const GRAD: bool> PairTerm for Conduction<'_, GRAD> {
    /// T_i, c_i and κ_i = k/(c_p ρ_i).
    type Own = [f64; 3];
    #[inline(always)]
    fn own(&self, i: &Particle) -> [f64; 3] {
        let [t, c] = self.fluid[i.i];
        [t, c, self.k_over_cp * i.inv_rho]
    }
    #[inline(always)]
    fn fluid(&self, _i: &Particle, o: &[f64; 3], j: usize, nj: &FluidSide, p: &Pair, s: &mut Sums) {
        let [ti, ci, kappa_i] = *o;
        let [tj, cj] = self.fluid[j];
        s.rates.dtemp += 2.0 / (ci + cj) * conduction_pair(kappa_i, p.fij, ti, tj, nj.vol);
        if GRAD {
            s.temperature.add(tj - ti, tj, p.gf, p.dx, p.dy, nj.vol);
        }
    }
    #[inline(always)]
    fn ghost(&self, i: &Particle, o: &[f64; 3], j: usize, nj: &GhostSide, p: &Pair, s: &mut Sums, load: &mut Load) {
        let [ti, ci, kappa_i] = *o;
        let [tw, nx, ny, depth] = self.wall[j];
        if !tw.is_nan() {
            let di = p.dx * nx + p.dy * ny - depth;
            let tg = dirichlet_pair_temperature(ti, tw, depth, di, self.spacing);
            let dt = conduction_pair(kappa_i, p.fij, ti, tg, nj.vol) / ci;
            s.rates.dtemp += dt;
            load.heat += i.mass * self.cp * dt;
            if GRAD {
                s.temperature.add(tg - ti, tw, p.gf, p.dx, p.dy, nj.vol);
            }
        }
    }
    #[inline(always)]
    fn finish(&self, i: &Particle, o: &[f64; 3], s: &mut Sums) {
        if GRAD {
            // renormalised as ⟨∇ρ⟩ᴸ: Σ (T_j − T_i) F_ij r_ij V_j = L_i⁻¹ ∇T for a linear field
            let (l, gt) = (self.geo[i.i].l, s.temperature.grad);
            s.rates.grad_t = [l[0] * gt[0] + l[1] * gt[1], l[2] * gt[0] + l[3] * gt[1]];
            let r = s.temperature.range;
            s.rates.t_range = [r[0].min(o[0]), r[1].max(o[0])];
        }
    }
}
