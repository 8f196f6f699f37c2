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

/// A parallel reduction in a fixed order: fixed chunks of particles, each folded in sequence,
/// the partial results combined in sequence. Its bits do not depend on the thread count or the
/// schedule (a plain rayon `reduce` adds floats in whatever order work-stealing gives), so a
/// rerun or a resumed run writes the same `series.csv` and `summary.json`.
fn ordered_reduce<T: Copy + Send + Sync>(n: usize, id: T, map: impl Fn(usize) -> T + Sync, op: impl Fn(T, T) -> T + Sync) -> T {
    const CHUNK: usize = 2048;
    let parts: Vec<T> = (0..n.div_ceil(CHUNK)).into_par_iter().map(|c| (c * CHUNK..((c + 1) * CHUNK).min(n)).map(&map).fold(id, &op)).collect();
    parts.into_iter().fold(id, op)
}

/// Sums over the fluid (kind 0; open-boundary buffers are left out).
pub fn totals(s: &Scene) -> Totals {
    let f = &s.fluid;
    let g = s.case.material.gravity;
    let eos = &s.eos;
    ordered_reduce(
        f.len(),
        Totals::default(),
        |i| {
            if f.kind[i] != crate::particles::Kind::Fluid as u8 {
                return Totals::default();
            }
            let [kinetic_energy, potential_energy, elastic_energy] = f.energies(i, g, eos);
            Totals { kinetic_energy, potential_energy, elastic_energy, mass: f.mass[i], max_speed: (f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i]).sqrt() }
        },
        |a, b| Totals {
            kinetic_energy: a.kinetic_energy + b.kinetic_energy,
            potential_energy: a.potential_energy + b.potential_energy,
            elastic_energy: a.elastic_energy + b.elastic_energy,
            mass: a.mass + b.mass,
            max_speed: a.max_speed.max(b.max_speed),
        },
    )
}

/// Mean kernel sum Γ_i of pass 1 (`Geometry::gamma`) over the fluid particles outside the
/// free-surface region F_s: the lattice sum Γ0 (1.0012 at h = 2Δx) while the volumes m/ρ match
/// the space the particles fill, below it when the particle set has diluted (docs/method.md, "Volume
/// relaxation"). None when pass 1 does not run; NaN when no particle is outside F_s.
pub fn interior_kernel_sum(s: &Scene, sc: &crate::scheme::Scheme) -> Option<f64> {
    if !sc.needs_geometry() || sc.geo.len() != s.fluid.len() {
        return None;
    }
    let f = &s.fluid;
    let fs_on = sc.terms.free_surface;
    let fluid = crate::particles::Kind::Fluid as u8;
    let (sum, n) = ordered_reduce(f.len(), (0.0, 0usize), |i| if f.kind[i] == fluid && !(fs_on && sc.fs_region[i]) { (sc.geo[i].gamma, 1) } else { (0.0, 0) }, |a, b| (a.0 + b.0, a.1 + b.1));
    // NaN when every particle is in F_s: the column is there in every row
    Some(if n > 0 { sum / n as f64 } else { f64::NAN })
}

/// Surge-front position from the left wall: the largest x of the fluid particles in the band
/// of one kernel support above the floor, plus half a spacing (the particle's own extent).
pub fn front_x(s: &Scene) -> f64 {
    let band = s.kernel.support();
    let f = &s.fluid;
    let m = (0..f.len()).into_par_iter().filter(|&i| f.y[i] < band).map(|i| f.x[i]).reduce(|| f64::NEG_INFINITY, f64::max);
    if m.is_finite() {
        m + 0.5 * s.dx
    } else {
        f64::NAN
    }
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
            s.t,
            f.x[i],
            f.y[i],
            f.vx[i],
            f.vy[i],
            f.rho[i],
            100.0 * tol
        ));
    }
    let (i, depth) = wall_penetration(s);
    if depth > 0.5 * s.dx {
        let what = if f.kind[i] == crate::particles::Kind::Buffer as u8 { "open-boundary buffer particle" } else { "fluid particle" };
        return Err(format!(
            "unstable at t = {:.6e}: {what} {i} entered a wall or body at ({:.5}, {:.5}), {:.3} Δx behind its surface (past the first ghost layer)",
            s.t,
            f.x[i],
            f.y[i],
            depth / s.dx
        ));
    }
    Ok(())
}

/// Where and when a run's extreme was reached (summary.json `max_wall_penetration_at`,
/// `max_density_deviation_at`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct At {
    pub t: f64,
    pub x: f64,
    pub y: f64,
}

impl At {
    pub fn of(s: &Scene, i: usize) -> At {
        At { t: s.t, x: s.fluid.x[i], y: s.fluid.y[i] }
    }
}

/// A running maximum and where it was reached: `value` replaces `max` (and `at` its place) only
/// when it exceeds it.
#[inline]
pub fn raise(max: &mut f64, at: &mut Option<At>, value: f64, place: impl FnOnce() -> Option<At>) {
    if value > *max {
        *max = value;
        *at = place();
    }
}

/// The largest of `(index, value)` pairs, the first of equal ones (the same for any split of
/// a parallel reduction).
#[inline]
pub fn first_max(a: (usize, f64), b: (usize, f64)) -> (usize, f64) {
    if b.1 > a.1 || (b.1 == a.1 && b.0 < a.0) {
        b
    } else {
        a
    }
}

/// The deepest particle of the fluid set (fluid or open-boundary buffer) behind a wall or body
/// surface: (index, depth ≥ 0). The first ghost layer lies Δx/2 behind the surface; a centre
/// between the surface and that layer is the known slight overshoot of impacts, reported in
/// `max_wall_penetration_dx`.
pub fn wall_penetration(s: &Scene) -> (usize, f64) {
    let f = &s.fluid;
    let (d, bodies) = (&s.case.domain, &s.bodies[..]);
    (0..f.len()).into_par_iter().map(|i| (i, crate::scene::nearest_wall(d, bodies, [f.x[i], f.y[i]]).map_or(0.0, |(dist, _)| (-dist).max(0.0)))).reduce(|| (0, 0.0), first_max)
}

/// Fluid heat at one time.
#[derive(Clone, Copy, Debug)]
pub struct Heat {
    /// ∫ρ c_p (T − T_ref) dA = Σ m c_p (T − T_ref) (J per metre).
    pub content: f64,
    /// Mass-weighted mean temperature.
    pub mean: f64,
    pub min: f64,
    pub max: f64,
}

/// Heat of the fluid (kind 0).
pub fn heat(s: &Scene, t_ref: f64) -> Option<Heat> {
    let t = s.fluid.temperature.as_ref()?;
    let cp = s.case.material.cp?;
    let f = &s.fluid;
    let (q, mt, m, tmin, tmax) = ordered_reduce(
        f.len(),
        (0.0, 0.0, 0.0, f64::INFINITY, f64::NEG_INFINITY),
        |i| {
            if f.kind[i] == crate::particles::Kind::Fluid as u8 {
                (f.mass[i] * cp * (t[i] - t_ref), f.mass[i] * t[i], f.mass[i], t[i], t[i])
            } else {
                (0.0, 0.0, 0.0, f64::INFINITY, f64::NEG_INFINITY)
            }
        },
        |a, b| (a.0 + b.0, a.1 + b.1, a.2 + b.2, a.3.min(b.3), a.4.max(b.4)),
    );
    Some(Heat { content: q, mean: mt / m, min: tmin, max: tmax })
}

/// Smallest and largest fluid temperature.
pub fn temperature_range(s: &Scene) -> Option<(f64, f64)> {
    let t = s.fluid.temperature.as_ref()?;
    Some(t.par_iter().map(|&x| (x, x)).reduce(|| (f64::INFINITY, f64::NEG_INFINITY), |a, b| (a.0.min(b.0), a.1.max(b.1))))
}

/// Scales of the force and heat coefficients of a cylinder in a stream (SPEC §2.1): for a case
/// with an inflow and a circle as body 0, `cd = fx_0/force`, `cl = fy_0/force` with
/// force = ½ ρ0 U² D, and `nu_mean = q_0/heat` with heat = π k (T_w − T_in) (the mean wall flux
/// q_0/(πD) times D/(k ΔT)). U is the inflow's full speed (not the start-up ramp).
#[derive(Clone, Copy, Debug)]
pub struct CylinderCoefficients {
    pub force: f64,
    pub heat: Option<f64>,
    pub diameter: f64,
    pub speed: f64,
}

impl CylinderCoefficients {
    pub fn of(c: &crate::case::Case) -> Option<CylinderCoefficients> {
        use crate::case::{OpenKind, Shape};
        let inflow = c.open_boundary.iter().find(|o| o.kind == OpenKind::Inflow)?;
        let b = c.body.first().filter(|b| b.shape == Shape::Circle)?;
        let (u, d) = (inflow.velocity?, b.diameter?);
        let speed = u[0].hypot(u[1]);
        let heat = match (c.physics.heat, b.temperature, inflow.temperature, c.material.conductivity) {
            (true, Some(tw), Some(tin), Some(k)) if tw != tin => Some(std::f64::consts::PI * k * (tw - tin)),
            _ => None,
        };
        Some(CylinderCoefficients { force: 0.5 * c.material.rho0 * speed * speed * d, heat, diameter: d, speed })
    }

    /// Start of the statistics window: the second half of the run's own segment [t0, t_end]
    /// (t0 = 0, or the source's time of an initialised run).
    pub fn window_start(t0: f64, t_end: f64) -> f64 {
        t0 + 0.5 * (t_end - t0)
    }
}

/// Largest spread of the shedding periods (standard deviation over mean), `wake_statistics`.
pub const MAX_PERIOD_SPREAD: f64 = 0.1;
/// Hysteresis of the lift up-crossings, as a fraction of the largest excursion.
pub const HYSTERESIS: f64 = 0.3;

/// Wake statistics from the `series.csv` text over `t ≥ t0` (SPEC §5): `cd_mean`,
/// `cl_amplitude`, `strouhal`, `nu_mean`, `shedding_periods`. Periods are counted between lift
/// up-crossings of the window's mean lift, with a hysteresis of `HYSTERESIS` (30%) of the largest excursion
/// (acoustic noise does not count): an up-crossing is the last interpolated crossing before the
/// lift rises above +30% after having been below −30% (noise of up to 30% of the excursion
/// does not make a period). With at least two up-crossings the
/// statistics cover the whole periods between the first and the last (St = periods D/(U
/// span), Cl amplitude the mean of (max − min)/2 per period and `cl_fundamental` the amplitude
/// of the lift's first harmonic over them (noise does not raise it), Cd and Nu time means over the
/// periods); otherwise (a steady wake) Cd and Nu are means over the window, the Cl amplitude is
/// (max − min)/2 over it and St is None. The up-crossings count as periods only if they
/// repeat: with three or more, the spread of the periods (`period_spread`, standard deviation
/// over mean) must not exceed `MAX_PERIOD_SPREAD`; an irregular lift (noise, a wake that only
/// meanders) is treated as a steady wake.
pub fn wake_statistics(series: &crate::output::Series, t0: f64, c: &CylinderCoefficients) -> Option<WakeStatistics> {
    let col = |n: &str| series.column(n);
    let (Some(it), Some(id), Some(il)) = (col("t"), col("cd"), col("cl")) else { return None };
    let inu = col("nu_mean");
    let (icp, icv) = (col("cd_pressure"), col("cd_viscous"));
    let rows: Vec<&Vec<f64>> = series.rows.iter().filter(|r| r[it] >= t0).collect();
    if rows.len() < 2 {
        return None;
    }
    let t: Vec<f64> = rows.iter().map(|r| r[it]).collect();
    let cl: Vec<f64> = rows.iter().map(|r| r[il]).collect();
    // trapezoidal mean of a column over [t[a], t[b]]
    let mean = |k: usize, a: usize, b: usize| {
        let s: f64 = (a..b).map(|i| 0.5 * (rows[i][k] + rows[i + 1][k]) * (t[i + 1] - t[i])).sum();
        s / (t[b] - t[a])
    };
    let n = rows.len() - 1;
    let cl_mean = mean(il, 0, n);
    let eps = HYSTERESIS * cl.iter().map(|v| (v - cl_mean).abs()).fold(0.0, f64::max);
    let mut ups: Vec<(f64, usize)> = Vec::new();
    let (mut armed, mut cross) = (false, None);
    for i in 1..rows.len() {
        let (a, b) = (cl[i - 1] - cl_mean, cl[i] - cl_mean);
        if b < -eps {
            armed = true;
        }
        if a < 0.0 && b >= 0.0 {
            cross = Some((t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a), i));
        }
        if armed && b > eps {
            if let Some(c) = cross.take() {
                ups.push(c);
            }
            armed = false;
        }
    }
    // spread of the periods (standard deviation over mean): shedding repeats itself, noise
    // that happens to cross the hysteresis band does not
    let spread = (ups.len() >= 3).then(|| {
        let p: Vec<f64> = ups.windows(2).map(|w| w[1].0 - w[0].0).collect();
        let m = p.iter().sum::<f64>() / p.len() as f64;
        (p.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / p.len() as f64).sqrt() / m
    });
    if spread.is_some_and(|s| s > MAX_PERIOD_SPREAD) {
        ups.clear();
    }
    let (a, b, periods) = if ups.len() >= 2 { (ups[0].1, ups[ups.len() - 1].1, ups.len() - 1) } else { (0, n, 0) };
    let amplitude = if periods > 0 {
        let per: Vec<f64> = ups
            .windows(2)
            .map(|w| {
                let s = &cl[w[0].1..=w[1].1];
                0.5 * (s.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - s.iter().cloned().fold(f64::INFINITY, f64::min))
            })
            .collect();
        per.iter().sum::<f64>() / per.len() as f64
    } else {
        0.5 * (cl.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - cl.iter().cloned().fold(f64::INFINITY, f64::min))
    };
    let st = (periods > 0).then(|| periods as f64 * c.diameter / (c.speed * (ups[ups.len() - 1].0 - ups[0].0)));
    // amplitude of the lift's fundamental over the whole periods, 2 |∫ (cl − mean) e^{−iωt} dt| / T:
    // uncorrelated noise, which raises max − min, averages out of it
    let fundamental = (periods > 0).then(|| {
        let (t0, t1) = (ups[0].0, ups[ups.len() - 1].0);
        let w = 2.0 * std::f64::consts::PI * periods as f64 / (t1 - t0);
        let m = mean(il, a, b);
        let (mut re, mut im) = (0.0, 0.0);
        // the crossings lie in the row intervals (a − 1, a) and (b − 1, b): a ≥ 1
        for i in a - 1..b {
            let (ta, tb) = (t[i].max(t0), t[i + 1].min(t1));
            if tb <= ta {
                continue;
            }
            // the lift interpolated linearly in the row interval, clipped to [t0, t1]
            let at = |x: f64| cl[i] + (cl[i + 1] - cl[i]) * (x - t[i]) / (t[i + 1] - t[i]) - m;
            let (fa, fb) = (at(ta), at(tb));
            re += 0.5 * (fa * (w * ta).cos() + fb * (w * tb).cos()) * (tb - ta);
            im += 0.5 * (fa * (w * ta).sin() + fb * (w * tb).sin()) * (tb - ta);
        }
        2.0 * re.hypot(im) / (t1 - t0)
    });
    Some(WakeStatistics {
        cd_mean: mean(id, a, b),
        cl_amplitude: amplitude,
        cl_fundamental: fundamental,
        strouhal: st,
        nu_mean: inu.map(|k| mean(k, a, b)),
        cd_pressure_mean: icp.map(|k| mean(k, a, b)),
        cd_viscous_mean: icv.map(|k| mean(k, a, b)),
        shedding_periods: periods as f64,
        statistics_from: t[a],
        period_spread: spread,
    })
}

/// The wake's statistics (`wake_statistics`), keys of summary.json's `metrics`; a quantity that
/// does not exist (no shedding, no heat) is null.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WakeStatistics {
    pub cd_mean: f64,
    pub cl_amplitude: f64,
    pub cl_fundamental: Option<f64>,
    pub strouhal: Option<f64>,
    pub nu_mean: Option<f64>,
    pub cd_pressure_mean: Option<f64>,
    pub cd_viscous_mean: Option<f64>,
    pub shedding_periods: f64,
    pub statistics_from: f64,
    pub period_spread: Option<f64>,
}

/// Wall heat flux along a round body (circle or ring), from the per-ghost heat flows of the
/// last evaluation (`Scheme::ghost_loads`). A ghost stands for the arc `V_w/(Δx r_w)` of its
/// ring (radians); its flow is shared among the angular bins in proportion to their overlap
/// with that arc, every layer of a bin belonging to the same arc of the surface; the flux of a
/// bin is its heat flow over the arc length `R Δθ` (W/m², into the fluid). θ = 0 at the
/// upstream point (−x) and increasing over the upper side (θ = 180° − atan2(y, x), SPEC §5).
/// Returns (θ at the bin centre in degrees, flux) for `bins` equal bins.
pub fn surface_heat_flux(s: &Scene, sc: &crate::scheme::Scheme, body: usize, bins: usize) -> Result<Vec<(f64, f64)>, String> {
    use crate::geometry::BodyShape;
    let (c, r) = match s.bodies.get(body) {
        Some(&BodyShape::Circle { center, radius }) | Some(&BodyShape::Ring { center, radius }) => (center, radius),
        Some(_) => return Err(format!("body {body} is not round: the local flux is defined on circles and rings")),
        None => return Err(format!("no body {body}")),
    };
    if bins == 0 || sc.ghost_loads.len() != s.walls.len() {
        return Err("no bins, or no heat flows evaluated yet".into());
    }
    let w = &s.walls.set;
    let bw = 360.0 / bins as f64;
    let mut q = vec![0.0; bins];
    for j in 0..w.len() {
        let qj = sc.ghost_loads[j].heat;
        if w.body[j] != body as i32 || qj == 0.0 {
            continue;
        }
        let rg = (w.x[j] - c[0]).hypot(w.y[j] - c[1]);
        let th = (180.0 - (w.y[j] - c[1]).atan2(w.x[j] - c[0]).to_degrees()).rem_euclid(360.0);
        let half = if rg > 0.0 { (0.5 * w.mass[j] / (w.rho[j] * s.dx * rg)).to_degrees().min(180.0) } else { 180.0 };
        let (a, b) = (th - half, th + half);
        let k0 = (a / bw).floor() as i64;
        let k1 = (b / bw).floor() as i64;
        for kk in k0..=k1 {
            let (lo, hi) = (kk as f64 * bw, (kk + 1) as f64 * bw);
            let overlap = (hi.min(b) - lo.max(a)).max(0.0);
            q[kk.rem_euclid(bins as i64) as usize] += qj * overlap / (b - a);
        }
    }
    let arc = r * bw.to_radians();
    Ok(q.iter().enumerate().map(|(k, qk)| ((k as f64 + 0.5) * bw, qk / arc)).collect())
}

#[cfg(test)]
mod tests {
    use super::ordered_reduce;
    use crate::output::Series;

    #[test]
    fn wake_statistics_of_a_sine_lift() {
        let c = super::CylinderCoefficients { force: 0.5, heat: None, diameter: 1.0, speed: 1.0 };
        let f = 0.2;
        let mut text = String::from("t,cd,cl\n");
        for k in 0..=2000 {
            let t = 0.05 * k as f64;
            let w = 2.0 * std::f64::consts::PI * f * t;
            // the lift's phase is off the samples; a drag oscillating at twice the frequency
            text.push_str(&format!("{t},{},{}\n", 1.4 + 0.05 * (2.0 * w).sin(), 0.1 + 0.3 * (w + 0.3).sin()));
        }
        let m = super::wake_statistics(&Series::parse(&text), 50.0, &c).unwrap();
        assert!((m.strouhal.unwrap() - f).abs() < 1e-4, "{m:?}");
        assert!((m.cl_amplitude - 0.3).abs() < 1e-3, "{m:?}");
        assert!((m.cd_mean - 1.4).abs() < 1e-4, "{m:?}");
        assert!((m.cl_fundamental.unwrap() - 0.3).abs() < 1e-3, "{m:?}");
        // up-crossings at 5k − 0.24: 54.76 … 94.76 (99.76 rises to +30% only after t = 100)
        assert_eq!(m.shedding_periods, 8.0);
        // a steady wake: no period, means over the window
        let steady: String = std::iter::once("t,cd,cl\n".to_string()).chain((0..=100).map(|k| format!("{},2.0,0.0\n", k as f64 * 0.1))).collect();
        let m = super::wake_statistics(&Series::parse(&steady), 5.0, &c).unwrap();
        assert_eq!((m.strouhal, m.cd_mean, m.cl_amplitude), (None, 2.0, 0.0));
        // a sine under noise of a fifth of its amplitude still sheds; noise alone does not
        let mut seed = crate::random::Lcg(12345);
        let mut noise = move || seed.next() - 0.5;
        let (mut noisy, mut pure_noise) = (String::from("t,cd,cl\n"), String::from("t,cd,cl\n"));
        for k in 0..=2000 {
            let t = 0.05 * k as f64;
            let e = 0.12 * noise();
            noisy.push_str(&format!("{t},1.4,{}\n", 0.3 * (2.0 * std::f64::consts::PI * f * t).sin() + e));
            pure_noise.push_str(&format!("{t},1.4,{}\n", e));
        }
        let m = super::wake_statistics(&Series::parse(&noisy), 50.0, &c).unwrap();
        assert!((m.strouhal.unwrap() - f).abs() < 0.01 * f && m.period_spread.unwrap() < super::MAX_PERIOD_SPREAD, "{m:?}");
        // max − min is raised by the noise (±0.06), the fundamental is not
        assert!(m.cl_amplitude > 0.33, "{m:?}");
        assert!((m.cl_fundamental.unwrap() - 0.3).abs() < 0.006, "{m:?}");
        let m = super::wake_statistics(&Series::parse(&pure_noise), 50.0, &c).unwrap();
        assert!(m.period_spread.unwrap() > super::MAX_PERIOD_SPREAD, "{m:?}");
        assert_eq!((m.strouhal, m.shedding_periods), (None, 0.0), "{m:?}");
    }

    #[test]
    fn ordered_reduce_gives_the_same_bits_on_any_thread_count() {
        // terms of very different size, so that the float sum depends on the order of additions
        let x: Vec<f64> = (0..100_003).map(|i| ((i as f64) * 0.618).sin() * 10f64.powi(i % 17 - 8)).collect();
        let sum = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| ordered_reduce(x.len(), 0.0, |i| x[i], |a, b| a + b))
        };
        let one = sum(1);
        for threads in [2, 3, 5] {
            for _ in 0..5 {
                assert_eq!(sum(threads).to_bits(), one.to_bits());
            }
        }
        let plain: f64 = x.iter().sum();
        assert!((one - plain).abs() <= 1e-12 * x.iter().map(|v| v.abs()).sum::<f64>());
    }
}
