//! Observables of SPEC §5 and the health checks that stop an unstable run.

use crate::scene::Scene;
use rayon::prelude::*;

/// Whole-fluid sums at one time.
#[derive(Clone, Copy, Debug, Default)]
pub struct Totals {
    pub kinetic_energy: f64,
    /// Σ m (−g·r): potential energy relative to the origin.
    pub potential_energy: f64,
    pub mass: f64,
    pub max_speed: f64,
}

pub fn totals(s: &Scene) -> Totals {
    let f = &s.fluid;
    let g = s.case.material.gravity;
    (0..f.len())
        .into_par_iter()
        .map(|i| {
            let u2 = f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i];
            Totals {
                kinetic_energy: 0.5 * f.mass[i] * u2,
                potential_energy: -f.mass[i] * (g[0] * f.x[i] + g[1] * f.y[i]),
                mass: f.mass[i],
                max_speed: u2.sqrt(),
            }
        })
        .reduce(Totals::default, |a, b| Totals {
            kinetic_energy: a.kinetic_energy + b.kinetic_energy,
            potential_energy: a.potential_energy + b.potential_energy,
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
    let d = &s.case.domain;
    let per = s.case.periodic();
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
    use crate::case::Side;
    let inside_wall = (0..f.len()).into_par_iter().find_first(|&i| {
        let (x, y) = (f.x[i], f.y[i]);
        (!per[0] && ((x < 0.0 && d.walls.contains(&Side::Left)) || (x > d.width && d.walls.contains(&Side::Right))))
            || (!per[1] && ((y < 0.0 && d.walls.contains(&Side::Bottom)) || (y > d.height && d.walls.contains(&Side::Top))))
            || s.bodies.iter().any(|b| b.signed_distance([x, y]) < 0.0)
    });
    if let Some(i) = inside_wall {
        return Err(format!("unstable at t = {:.6e}: fluid particle {i} entered a wall or body at ({:.5}, {:.5})", s.t, f.x[i], f.y[i]));
    }
    Ok(())
}
