//! Particle shifting, eq. 12 (Sun et al. 2018):
//! `δr_i = −CFL (U_max/c0) 4h² Σ_j [1 + R (W_ij/W(Δx))ⁿ] ∇_i W_ij m_j/(ρ_i + ρ_j)`, R = 0.2, n = 4,
//! with CFL = `Case::shift_cfl`: `numerics.shifting_cfl` (1.5, the δ⁺-SPH value) at the time-step
//! Courant number 0.25 and in proportion to it, the same shift per unit of time at any step (the
//! Courant number itself, 0.25, gives a shift too weak to stop the tensile clumping of the
//! Taylor–Green vortex at p0 = 0).
//! Near the free surface (region F_s) the normal component is removed; isolated particles
//! (kernel sum below `ISOLATED_KERNEL_SUM`) are not shifted (Sun et al. 2017).
//! Wall guard (our choice): within `WALL_GUARD` spacings of a wall or body surface the part of
//! the shift that points into it is removed; with `numerics.contact_line_shift = "hold"` such a
//! shift of a particle in F_s is dropped whole (`guard_wall_at_surface`). Next to a wall the sum mixes the fluid with ghosts
//! laid out otherwise (rings in a circle), and at the rear of the heated cylinder it walked
//! particles into the body (dam_break_cylinder at Δx = 0.01 stopped at t = 0.40 s with a
//! particle 0.95Δx inside; without shifting 0.18Δx at most). The pressure alone keeps the first
//! fluid layer, Δx/2 from the surface, off the wall.
//!
//! Stability limit (our choice): the shift is an explicit diffusion step of the particle
//! concentration, and like one it over-corrects when its coefficient is too large. Linearised
//! on the square lattice, a displacement mode ε e^{ik·x} is multiplied per step by
//! `I − s A(k)`, `A(k) = Σ_j J(r_j)(1 − cos k·r_j)`, J the Jacobian of the pair sum and s the
//! coefficient `CFL (U_max/c0) 4h²`. The coefficient is limited to `1/max_k λ(A)`
//! (`coefficient_limit`), the largest for which no lattice mode is pushed past its regular
//! position. The limit is 0.667 Δx² at h = 1.3Δx (reached at U_max/c0 = 0.066 with CFL = 1.5)
//! and 2.706 Δx² at h = 2Δx (U_max/c0 = 0.113); beyond 2/λ the particle-scale mode grows each
//! step, which is how PySPH's and SPHinXsys's dam breaks at h = 1.3Δx drove particles through
//! the walls (docs/method.md, "Shifting").

use super::loads::Load;
use super::pair::{FluidSide, GhostSide, Pair, PairTerm, Particle, Sums};
use crate::kernel::Kernel;
use std::f64::consts::PI;

pub const R: f64 = 0.2;
pub const N: i32 = 4;
// `shifting_pair` computes (W_ij/W(Δx))ⁿ as (q²)²
const _: () = assert!(N == 4);
/// A particle whose neighbours fill less than this share of a full support is isolated.
pub const ISOLATED_KERNEL_SUM: f64 = 0.4;

/// Distance from a wall or body surface, in spacings, within which shifting never moves a
/// particle towards it.
pub const WALL_GUARD: f64 = 1.0;

/// Shift coefficient of eq. 12, `CFL Ma 4h²` with `Ma = U_max/c0`, at most `limit`
/// (`coefficient_limit`).
#[inline]
pub fn coefficient(cfl: f64, mach: f64, h: f64, limit: f64) -> f64 {
    (cfl * mach * 4.0 * h * h).min(limit)
}

/// Largest eigenvalue over the wave vectors k ∈ [0, π/Δx]² of `A(k)` (module doc), for the
/// square lattice of spacing `dx` at rest (m = ρ0 Δx², ρ_i = ρ_j = ρ0); J is taken by central
/// differences of `shifting_pair`, the function the scheme sums.
pub fn lattice_stiffness(k: &Kernel, dx: f64) -> f64 {
    let inv_w_dx = 1.0 / k.w(dx);
    let pair = |x: f64, y: f64| {
        let (w, gf) = k.pair(x.hypot(y));
        shifting_pair(w, inv_w_dx, gf, x, y, dx * dx, 1.0, 1.0)
    };
    let n = (k.support() / dx).ceil() as i64;
    let e = 1e-6 * dx;
    // (r_j, J_xx, J_xy, J_yy) of each lattice neighbour inside the support
    let mut jac = Vec::new();
    for a in -n..=n {
        for b in -n..=n {
            let (x, y) = (a as f64 * dx, b as f64 * dx);
            if (a, b) == (0, 0) || x * x + y * y >= k.support2() {
                continue;
            }
            let (px, mx) = (pair(x + e, y), pair(x - e, y));
            let (py, my) = (pair(x, y + e), pair(x, y - e));
            let jxx = (px[0] - mx[0]) / (2.0 * e);
            let jxy = 0.5 * ((px[1] - mx[1]) + (py[0] - my[0])) / (2.0 * e);
            let jyy = (py[1] - my[1]) / (2.0 * e);
            jac.push((x, y, jxx, jxy, jyy));
        }
    }
    let steps = 32;
    let mut worst = 0.0f64;
    for p in 0..=steps {
        for q in 0..=steps {
            let (kx, ky) = (PI * p as f64 / (steps as f64 * dx), PI * q as f64 / (steps as f64 * dx));
            let (mut axx, mut axy, mut ayy) = (0.0, 0.0, 0.0);
            for &(x, y, jxx, jxy, jyy) in &jac {
                let c = 1.0 - (kx * x + ky * y).cos();
                axx += c * jxx;
                axy += c * jxy;
                ayy += c * jyy;
            }
            let lam = 0.5 * (axx + ayy) + (0.25 * (axx - ayy).powi(2) + axy * axy).sqrt();
            worst = worst.max(lam);
        }
    }
    worst
}

/// The largest shift coefficient for which no lattice mode overshoots, `1/lattice_stiffness`.
pub fn coefficient_limit(k: &Kernel, dx: f64) -> f64 {
    1.0 / lattice_stiffness(k, dx)
}

/// Temperature of a particle shifted by `d` (`numerics.shifting_temperature = "corrected"`):
/// δ⁺-SPH's Taylor correction `T + d·∇T`, held within `range`, the smallest and largest
/// temperature of the particle and its neighbours (a Barth–Jespersen-type bound). Exact for a
/// linear field, whose value at the shifted position lies within the neighbours' range; where
/// the field is not resolved over the shift (a contact with a wall hundreds of kelvin hotter,
/// one spacing thick) the unbounded correction overshoots: the heated dam break at Δx = 0.01
/// reached 2218 K and −110 K with walls at 1000 K and water at 300 K.
#[inline(always)]
pub fn corrected_temperature(t: f64, d: [f64; 2], grad: [f64; 2], range: [f64; 2]) -> f64 {
    (t + d[0] * grad[0] + d[1] * grad[1]).max(range[0]).min(range[1])
}

/// Share of the case's temperature span (`Case::temperature_bounds`) over a smoothing
/// length below which a gradient leaves the shift alone (`along_isotherms`).
pub const ISOTHERM_SPAN: f64 = 1e-3;

/// The shift `d` moved onto the particle's isotherm (`numerics.shifting_temperature =
/// "isothermal"`): its component along `grad` = ∇T removed with the weight |∇T|²/(|∇T|² + g²),
/// `g_ref` = `ISOTHERM_SPAN` ΔT_span/h. A carried temperature is then right at the new
/// position to first order (d·∇T = 0: no mixing across a thermal layer, no heat made or lost,
/// no bound crossed); the particles are still regularised along the isotherms, and fully where
/// the temperature varies by less than a thousandth of the span over h. The free surface's
/// treatment is the same idea for its normal (Lind et al. 2012). Within the wall guard's reach
/// (`walls` = the inward normals of the walls there, `guard_walls`) the shift's normal part is
/// kept as `d` had it (after the guard: away from the wall or none), and the result guarded
/// again: without that push off the walls particles entered the heated dam breaks' bodies and
/// floor (docs/method.md, "Shifting").
#[inline(always)]
pub fn along_isotherms<I: Iterator<Item = [f64; 2]> + Clone>(d: [f64; 2], grad: [f64; 2], g_ref: f64, walls: I) -> [f64; 2] {
    let g2 = grad[0] * grad[0] + grad[1] * grad[1];
    if g2 == 0.0 {
        return d;
    }
    let c = (d[0] * grad[0] + d[1] * grad[1]) / (g2 + g_ref * g_ref);
    let mut out = [d[0] - c * grad[0], d[1] - c * grad[1]];
    for n in walls.clone() {
        let dn = (d[0] - out[0]) * n[0] + (d[1] - out[1]) * n[1];
        out = [out[0] + dn * n[0], out[1] + dn * n[1]];
    }
    guard_walls(out, walls, false)
}

/// The shift `d` without its component into the wall of inward normal `n` (towards the fluid).
#[inline(always)]
pub fn guard_wall(d: [f64; 2], n: [f64; 2]) -> [f64; 2] {
    let dn = d[0] * n[0] + d[1] * n[1];
    if dn < 0.0 {
        [d[0] - dn * n[0], d[1] - dn * n[1]]
    } else {
        d
    }
}

/// The wall guard of a particle in F_s with `numerics.contact_line_shift = "hold"`: its shift,
/// tangent to the free surface, is dropped if it points into the wall of inward normal `n`.
/// Removing only the inward part (`guard_wall`, `"slide"`) leaves a shift along the wall, off
/// the surface where the two meet at an angle: it walks a contact line along the wall, by
/// O(Δx) (at h = 2Δx the wall's column of particles climbed the left wall of PySPH's dam break
/// by 1–2 spacings within 0.2 s, and the surge's tip ran ahead on the floor; docs/method.md,
/// "Shifting").
#[inline(always)]
pub fn guard_wall_at_surface(d: [f64; 2], n: [f64; 2]) -> [f64; 2] {
    if d[0] * n[0] + d[1] * n[1] < 0.0 {
        [0.0, 0.0]
    } else {
        d
    }
}

/// The wall guard against every wall within its reach (inward normals `walls`; in a corner,
/// both): `guard_wall` against each in turn, or with `hold` (a particle in F_s,
/// `guard_wall_at_surface`) the shift dropped if it points into any. Guarding against one wall
/// alone, the nearest, left the other's inward part: in the bottom-right corner of
/// `heat_strip_surge` at Δx = 0.0025 with `wall_av = "normal"` it walked particles 1.3Δx into
/// the corner, 0.01–0.04Δx a step against their own velocity's 10⁻⁴Δx (docs/method.md,
/// "Shifting"). Should the walls meet at an acute angle, a shift still pointing into one of
/// them after the turns is dropped.
#[inline(always)]
pub fn guard_walls<I: Iterator<Item = [f64; 2]> + Clone>(d: [f64; 2], walls: I, hold: bool) -> [f64; 2] {
    let (mut out, mut seen) = (d, 0);
    for n in walls.clone() {
        out = if hold { guard_wall_at_surface(out, n) } else { guard_wall(out, n) };
        seen += 1;
    }
    // one wall: its own guard leaves nothing into it; of several, a part into one beyond the
    // round-off of the turns (a normal's |n| = 1 to round-off) drops the shift
    let tol = -1e-9 * out[0].hypot(out[1]);
    if seen > 1 && walls.into_iter().any(|n| out[0] * n[0] + out[1] * n[1] < tol) {
        [0.0, 0.0]
    } else {
        out
    }
}

/// `[1 + R (W_ij/W(Δx))ⁿ] ∇_i W_ij m_j/(ρ_i + ρ_j)` of one pair.
#[inline(always)]
pub fn shifting_pair(w: f64, inv_w_dx: f64, gf: f64, dx: f64, dy: f64, mj: f64, rho_i: f64, rho_j: f64) -> [f64; 2] {
    let q = w * inv_w_dx;
    let q2 = q * q;
    let c = (1.0 + R * q2 * q2) * gf * mj / (rho_i + rho_j);
    [c * dx, c * dy]
}

/// Final displacement from the summed pairs: scale, then the free-surface treatment.
#[inline(always)]
pub fn displacement(sum: [f64; 2], scale: f64, in_fs: bool, isolated: bool, normal: [f64; 2]) -> [f64; 2] {
    if isolated {
        return [0.0, 0.0];
    }
    let mut d = [-scale * sum[0], -scale * sum[1]];
    if in_fs {
        let dn = d[0] * normal[0] + d[1] * normal[1];
        d[0] -= dn * normal[0];
        d[1] -= dn * normal[1];
    }
    d
}

/// The pair sum of eq. 12 over fluid neighbours and ghosts (scaled and limited by the
/// integrator, `displacement`).
#[derive(Clone, Copy, Debug)]
pub struct ShiftingSum<'a> {
    /// 1/W(Δx).
    pub inv_w_dx: f64,
    pub fluid_mass: &'a [f64],
    pub ghost_mass: &'a [f64],
}

impl PairTerm for ShiftingSum<'_> {
    type Own = ();
    #[inline(always)]
    fn own(&self, _i: &Particle) {}
    #[inline(always)]
    fn fluid(&self, i: &Particle, _o: &(), j: usize, nj: &FluidSide, p: &Pair, s: &mut Sums) {
        let d = shifting_pair(p.w, self.inv_w_dx, p.gf, p.dx, p.dy, self.fluid_mass[j], i.rho, nj.rho);
        s.rates.shift[0] += d[0];
        s.rates.shift[1] += d[1];
    }
    #[inline(always)]
    fn ghost(&self, i: &Particle, _o: &(), j: usize, nj: &GhostSide, p: &Pair, s: &mut Sums, _load: &mut Load) {
        let d = shifting_pair(p.w, self.inv_w_dx, p.gf, p.dx, p.dy, self.ghost_mass[j], i.rho, nj.rho);
        s.rates.shift[0] += d[0];
        s.rates.shift[1] += d[1];
    }
}
