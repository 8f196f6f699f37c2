//! Observables of SPEC §5 and the health checks that stop an unstable run.

use crate::scene::Scene;
use rayon::prelude::*;

/// Whole-fluid sums at one time.
#[derive(Clone, Copy, Debug, Default)]
pub struct Totals {
    pub kinetic_energy: f64,
    /// Σ m (−g·r): potential energy relative to the origin.
    pub potential_energy: f64,
    /// Elastic energy stored by compression under eq. 4: Σ m e(ρ), with
    /// e = ∫_{ρ0}^{ρ} p/ρ'² dρ' = c0² [ln(ρ/ρ0) + ρ0/ρ − 1] + p0 (1/ρ0 − 1/ρ). Weak compressibility
    /// turns it into kinetic energy (the released hydrostatic compression of a dam break).
    pub elastic_energy: f64,
    pub mass: f64,
    pub max_speed: f64,
}

pub fn totals(s: &Scene) -> Totals {
    let f = &s.fluid;
    let g = s.case.material.gravity;
    let (rho0, c2, p0) = (s.eos.rho0, s.eos.c0 * s.eos.c0, s.eos.p0);
    (0..f.len())
        .into_par_iter()
        .map(|i| {
            let u2 = f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i];
            let r = f.rho[i] / rho0;
            Totals {
                kinetic_energy: 0.5 * f.mass[i] * u2,
                potential_energy: -f.mass[i] * (g[0] * f.x[i] + g[1] * f.y[i]),
                elastic_energy: f.mass[i] * (c2 * (r.ln() + 1.0 / r - 1.0) + p0 * (1.0 / rho0 - 1.0 / f.rho[i])),
                mass: f.mass[i],
                max_speed: u2.sqrt(),
            }
        })
        .reduce(Totals::default, |a, b| Totals {
            kinetic_energy: a.kinetic_energy + b.kinetic_energy,
            potential_energy: a.potential_energy + b.potential_energy,
            elastic_energy: a.elastic_energy + b.elastic_energy,
            mass: a.mass + b.mass,
            max_speed: a.max_speed.max(b.max_speed),
        })
}

/// Surge-front position from the left wall: the largest x of the fluid particles in the band
/// of one kernel support above the floor, plus half a spacing (the particle's own extent).
pub fn front_x(s: &Scene) -> f64 {
    let band = s.kernel.support();
    let f = &s.fluid;
    let m = (0..f.len()).into_par_iter().filter(|&i| f.y[i] < band).map(|i| f.x[i]).reduce(|| f64::NEG_INFINITY, f64::max);
    if m.is_finite() { m + 0.5 * s.dx } else { f64::NAN }
}

/// Fluid health: Err with a diagnosis for non-finite values, density out of bounds, or fluid
/// inside a wall or body.
pub fn check_health(s: &Scene) -> Result<(), String> {
    let f = &s.fluid;
    let rho0 = s.eos.rho0;
    let tol = s.case.numerics.density_tolerance;
    let bad = (0..f.len()).into_par_iter().find_first(|&i| {
        let finite = f.x[i].is_finite() && f.y[i].is_finite() && f.vx[i].is_finite() && f.vy[i].is_finite() && f.rho[i].is_finite();
        !finite || ((f.rho[i] - rho0) / rho0).abs() > tol
    });
    if let Some(i) = bad {
        return Err(format!(
            "unstable at t = {:.6e}: fluid particle {i} at ({:.5}, {:.5}) has velocity ({:.4e}, {:.4e}) and density {:.6e} (allowed ρ0 ± {:.0}%)",
            s.t, f.x[i], f.y[i], f.vx[i], f.vy[i], f.rho[i], 100.0 * tol
        ));
    }
    let (i, depth) = wall_penetration(s);
    if depth > 0.5 * s.dx {
        return Err(format!(
            "unstable at t = {:.6e}: fluid particle {i} entered a wall or body at ({:.5}, {:.5}), {:.3} Δx behind its surface (past the first ghost layer)",
            s.t, f.x[i], f.y[i], depth / s.dx
        ));
    }
    Ok(())
}

/// The deepest fluid particle behind a wall or body surface: (index, depth ≥ 0). The first
/// ghost layer lies Δx/2 behind the surface; a centre between the surface and that layer is
/// the known slight overshoot of impacts, reported in `max_wall_penetration_dx`.
pub fn wall_penetration(s: &Scene) -> (usize, f64) {
    use crate::case::Side;
    let f = &s.fluid;
    let d = &s.case.domain;
    let per = s.case.periodic();
    let has = |side| d.walls.contains(&side);
    (0..f.len())
        .into_par_iter()
        .map(|i| {
            let (x, y) = (f.x[i], f.y[i]);
            let mut depth: f64 = 0.0;
            if !per[0] {
                if has(Side::Left) {
                    depth = depth.max(-x);
                }
                if has(Side::Right) {
                    depth = depth.max(x - d.width);
                }
            }
            if !per[1] {
                if has(Side::Bottom) {
                    depth = depth.max(-y);
                }
                if has(Side::Top) {
                    depth = depth.max(y - d.height);
                }
            }
            for b in &s.bodies {
                depth = depth.max(-b.signed_distance([x, y]));
            }
            (i, depth)
        })
        .reduce(|| (0, 0.0), |a, b| if b.1 > a.1 { b } else { a })
}

/// Heat content ∫ρ c_p (T − T_ref) dA = Σ m c_p (T − T_ref), mean and largest fluid temperature.
pub fn heat(s: &Scene, t_ref: f64) -> Option<(f64, f64, f64)> {
    let t = s.fluid.temperature.as_ref()?;
    let cp = s.case.material.cp?;
    let f = &s.fluid;
    let (q, mt, m, tmax) = (0..f.len())
        .into_par_iter()
        .map(|i| (f.mass[i] * cp * (t[i] - t_ref), f.mass[i] * t[i], f.mass[i], t[i]))
        .reduce(|| (0.0, 0.0, 0.0, f64::NEG_INFINITY), |a, b| (a.0 + b.0, a.1 + b.1, a.2 + b.2, a.3.max(b.3)));
    Some((q, mt / m, tmax))
}
