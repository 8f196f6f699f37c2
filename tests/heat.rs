//! Heat conduction (eq. 7) with thermal walls against exact answers (SPEC §3): the slab between
//! two walls (series solution) with its order of convergence, the slab with an adiabatic wall,
//! and radial conduction in an annulus (exact steady state, wall heat flux and Nu; transient
//! against a fine 1D radial solve). Every run also checks the heat balance and the maximum
//! principle that `summary.json` reports.

mod common;
use common::{opts, rel_l2, shipped};
use std::f64::consts::PI;
use thermosph::case::{Case, Side};
use thermosph::diagnostics::surface_heat_flux;
use thermosph::run::run_observed;
use thermosph::scene::Scene;
use thermosph::scheme::Scheme;

/// Heat balance to round-off and the maximum principle to round-off, from `summary.json`.
fn check_conservation(summary: &serde_json::Value, what: &str) {
    let m = &summary["metrics"];
    let bal = m["heat_balance_error_relative"].as_f64().unwrap();
    let viol = m["max_temperature_bound_violation"].as_f64().unwrap();
    let b = m["temperature_bounds"].as_array().unwrap();
    let span = b[1].as_f64().unwrap() - b[0].as_f64().unwrap();
    eprintln!("{what}: heat balance error {bal:.2e}, largest bound violation {viol:.2e} (span {span})");
    assert!(bal.abs() < 1e-10, "{what}: heat balance {bal}");
    assert!(viol <= 1e-12 * span, "{what}: temperature left its bounds by {viol}");
}

/// Slab between walls at T1 (x = 0) and T0 (x = L): θ = (T − T0)/(T1 − T0).
fn slab_exact(x: f64, t: f64, l: f64, kappa: f64) -> f64 {
    let s: f64 = (1..400)
        .map(|n| {
            let n = n as f64;
            (n * PI * x / l).sin() * (-n * n * PI * PI * kappa * t / (l * l)).exp() / n
        })
        .sum();
    (1.0 - x / l) - 2.0 / PI * s
}

/// Slab with T1 at x = 0 and an adiabatic wall at x = L, from T0.
fn slab_adiabatic_exact(x: f64, t: f64, l: f64, kappa: f64) -> f64 {
    let s: f64 = (0..400)
        .map(|n| {
            let k = (2 * n + 1) as f64 * PI / (2.0 * l);
            4.0 / ((2 * n + 1) as f64 * PI) * (k * x).sin() * (-k * k * kappa * t).exp()
        })
        .sum();
    1.0 - s
}

/// Relative L2 errors of θ at the given times for a slab case.
fn slab_errors(case: &Case, times: &[f64], exact: &(dyn Fn(f64, f64) -> f64 + Sync)) -> (Vec<f64>, serde_json::Value) {
    let (t1, t0) = (case.domain.wall_temperature[&Side::Left], 300.0);
    let dir = tempfile::tempdir().unwrap();
    let mut errors = Vec::new();
    let rep = run_observed(case, &opts(&dir), &mut |s: &Scene, _: &Scheme| {
        if times.iter().any(|&x| (s.t - x).abs() < 1e-9) {
            let f = &s.fluid;
            let t = f.temperature.as_ref().unwrap();
            errors.push(rel_l2((0..f.len()).map(|i| ((t[i] - t0) / (t1 - t0), exact(f.x[i], s.t)))));
        }
    })
    .unwrap();
    assert_eq!(errors.len(), times.len());
    (errors, rep.summary.json())
}

/// The shipped slab (L/Δx = 40) within 1% of the series solution at t = 1 and 5, and the error
/// falling at second order from L/Δx = 20 to 40 to 80 (a taller slab, so that the periodic
/// length holds three kernel supports at Δx = 0.05). The ignored test below adds L/Δx = 160.
#[test]
fn heat_slab_converges_at_second_order() {
    slab_convergence(&[0.05, 0.025, 0.0125]);
}

#[test]
#[ignore]
fn heat_slab_converges_at_second_order_long() {
    slab_convergence(&[0.025, 0.0125, 0.00625]);
}

/// Verlet (`numerics.integrator = "verlet"`) at its thermal limit, half the midpoint rule's
/// (module `integrator`: its decaying modes are stable for λ dt ≥ −1, the midpoint rule's for
/// ≥ −2): the slab at L/Δx = 80 bounded, conserving and within 1% of the series solution. At
/// the midpoint rule's limit it diverged (the bounds left by 6·10³¹ by t = 5).
#[test]
fn heat_slab_with_verlet() {
    let mut c = shipped("heat_slab");
    let kappa = c.material.conductivity.unwrap() / (c.material.rho0 * c.material.cp.unwrap());
    let l = c.domain.width;
    c.numerics.integrator = thermosph::case::TimeIntegration::Verlet;
    c.numerics.dx = 0.0125;
    c.domain.height = 0.8;
    c.fluid[0].max[1] = 0.8;
    let (e, summary) = slab_errors(&c, &[1.0, 5.0], &|x, t| slab_exact(x, t, l, kappa));
    check_conservation(&summary, "heat_slab with verlet, L/Δx = 80");
    eprintln!("heat_slab with verlet, L/Δx = 80: relative L2 error {e:?}");
    assert!(e.iter().all(|&x| x < 0.01), "{e:?}");
}

fn slab_convergence(dxs: &[f64]) {
    let base = shipped("heat_slab");
    let kappa = base.material.conductivity.unwrap() / (base.material.rho0 * base.material.cp.unwrap());
    let l = base.domain.width;
    let times = [1.0, 5.0];
    let mut table = Vec::new();
    for &dx in dxs {
        let mut c = base.clone();
        c.numerics.dx = dx;
        c.domain.height = 0.8;
        c.fluid[0].max[1] = 0.8;
        let (e, summary) = slab_errors(&c, &times, &|x, t| slab_exact(x, t, l, kappa));
        check_conservation(&summary, &format!("heat_slab L/Δx = {}", l / dx));
        if (dx - 0.025).abs() < 1e-12 {
            for (t, e) in times.iter().zip(&e) {
                assert!(*e < 0.01, "L/Δx = 40, t = {t}: {e}");
            }
        }
        table.push(e);
    }
    for k in 0..times.len() {
        let errs: Vec<f64> = table.iter().map(|e| e[k]).collect();
        let orders: Vec<f64> = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        eprintln!("heat_slab t = {}: errors {:?} at L/Δx = {:?}, orders {:?}", times[k], errs, dxs.iter().map(|d| l / d).collect::<Vec<_>>(), orders);
        for o in orders {
            assert!(o > 1.9, "t = {}: order {o}", times[k]);
        }
    }
}

/// The slab with its right wall adiabatic (no conduction pairs, module `scheme::energy`): within
/// 1% of the series solution with a zero-flux wall at L/Δx = 40, and no heat through that wall.
#[test]
fn heat_slab_with_adiabatic_wall() {
    let mut c = shipped("heat_slab");
    c.domain.wall_temperature.remove(&Side::Right);
    c.output.t_end = 20.0;
    let kappa = c.material.conductivity.unwrap() / (c.material.rho0 * c.material.cp.unwrap());
    let l = c.domain.width;
    let times = [5.0, 20.0];
    let (e, summary) = slab_errors(&c, &times, &|x, t| slab_adiabatic_exact(x, t, l, kappa));
    for (t, e) in times.iter().zip(&e) {
        eprintln!("heat_slab, adiabatic right wall, t = {t}: relative L2 error of θ {e:.3e}");
        assert!(*e < 0.01, "t = {t}: {e}");
    }
    check_conservation(&summary, "heat_slab adiabatic");
}

/// 1D radial conduction `T_t = κ (T_rr + T_r/r)` on [r1, r2] with Dirichlet ends, from T = t2
/// with the inner wall at t1 from t = 0 (Crank–Nicolson, `n` cells); returns T on the nodes.
fn radial_reference(r1: f64, r2: f64, t1: f64, t2: f64, kappa: f64, t_end: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let dr = (r2 - r1) / n as f64;
    let r: Vec<f64> = (0..=n).map(|i| r1 + i as f64 * dr).collect();
    let mut u = vec![t2; n + 1];
    u[0] = t1;
    let steps = (t_end / 2e-3).ceil() as usize;
    let dt = t_end / steps as f64;
    // L u_i = κ[(u_{i+1} − 2u_i + u_{i−1})/dr² + (u_{i+1} − u_{i−1})/(2 r_i dr)]
    let coef = |i: usize| {
        let a = kappa * (1.0 / (dr * dr) - 1.0 / (2.0 * r[i] * dr));
        let c = kappa * (1.0 / (dr * dr) + 1.0 / (2.0 * r[i] * dr));
        (a, -2.0 * kappa / (dr * dr), c)
    };
    let (mut lo, mut di, mut up, mut rhs) = (vec![0.0; n + 1], vec![1.0; n + 1], vec![0.0; n + 1], vec![0.0; n + 1]);
    for _ in 0..steps {
        rhs[0] = t1;
        rhs[n] = t2;
        for i in 1..n {
            let (a, b, c) = coef(i);
            rhs[i] = u[i] + 0.5 * dt * (a * u[i - 1] + b * u[i] + c * u[i + 1]);
            lo[i] = -0.5 * dt * a;
            di[i] = 1.0 - 0.5 * dt * b;
            up[i] = -0.5 * dt * c;
        }
        // Thomas algorithm
        let (mut cp, mut dp) = (vec![0.0; n + 1], vec![0.0; n + 1]);
        cp[0] = up[0] / di[0];
        dp[0] = rhs[0] / di[0];
        for i in 1..=n {
            let m = di[i] - lo[i] * cp[i - 1];
            cp[i] = up[i] / m;
            dp[i] = (rhs[i] - lo[i] * dp[i - 1]) / m;
        }
        u[n] = dp[n];
        for i in (0..n).rev() {
            u[i] = dp[i] - cp[i] * u[i + 1];
        }
    }
    (r, u)
}

fn interpolate(r: &[f64], u: &[f64], x: f64) -> f64 {
    let dr = r[1] - r[0];
    let k = (((x - r[0]) / dr) as usize).min(r.len() - 2);
    let a = (x - r[k]) / dr;
    (1.0 - a) * u[k] + a * u[k + 1]
}

/// Annulus R1 = 0.5 (330) – R2 = 2 (300), D/Δx = 20: the transient within 1% of a fine 1D
/// radial solve at t = 10 and 40, the steady profile within 1% of the logarithmic one, the heat
/// flows of both walls and the mean Nu within 3% of the exact values, and the local Nu along
/// the cylinder uniform within 3% (RMS over 36 bins).
#[test]
fn heat_disk_matches_radial_conduction() {
    let c = shipped("heat_disk");
    let (r1, r2) = (0.5 * c.body[0].diameter.unwrap(), 0.5 * c.body[1].diameter.unwrap());
    let (t1, t2) = (c.body[0].temperature.unwrap(), c.body[1].temperature.unwrap());
    let k = c.material.conductivity.unwrap();
    let kappa = k / (c.material.rho0 * c.material.cp.unwrap());
    let centre = c.body[0].center;
    type Profile = (Vec<f64>, Vec<f64>);
    let refs: Vec<(f64, Profile)> = [10.0, 40.0].iter().map(|&t| (t, radial_reference(r1, r2, t1, t2, kappa, t, 3000))).collect();
    let steady = |r: f64| 1.0 - (r / r1).ln() / (r2 / r1).ln();
    let q_exact = 2.0 * PI * k * (t1 - t2) / (r2 / r1).ln();
    let nu_exact = 2.0 / (r2 / r1).ln();
    let dir = tempfile::tempdir().unwrap();
    let t_end = c.output.t_end;
    let mut checked = 0;
    let rep = run_observed(&c, &opts(&dir), &mut |s: &Scene, sc: &Scheme| {
        let f = &s.fluid;
        let tt = f.temperature.as_ref().unwrap();
        let radius = |i: usize| (f.x[i] - centre[0]).hypot(f.y[i] - centre[1]);
        let theta = |i: usize| (tt[i] - t2) / (t1 - t2);
        for (t, (rr, uu)) in &refs {
            if (s.t - t).abs() < 1e-9 {
                let e = rel_l2((0..f.len()).map(|i| (theta(i), (interpolate(rr, uu, radius(i)) - t2) / (t1 - t2))));
                eprintln!("heat_disk t = {t}: relative L2 error of θ against the 1D radial solve {e:.3e}");
                assert!(e < 0.01, "t = {t}: {e}");
                checked += 1;
            }
        }
        if (s.t - t_end).abs() < 1e-9 {
            let e = rel_l2((0..f.len()).map(|i| (theta(i), steady(radius(i)))));
            let (q0, q1) = (sc.body_loads[0].heat, sc.body_loads[1].heat);
            let nu_mean = q0 / (PI * k * (t1 - t2));
            let local = surface_heat_flux(s, sc, 0, 36).unwrap();
            let nus: Vec<f64> = local.iter().map(|(_, q)| q * 2.0 * r1 / (k * (t1 - t2))).collect();
            let rms = (nus.iter().map(|n| (n / nu_exact - 1.0).powi(2)).sum::<f64>() / nus.len() as f64).sqrt();
            eprintln!(
                "heat_disk steady: profile error {e:.3e}; q_0 = {q0:.6} (exact {q_exact:.6}, {:+.2e}), q_1 = {q1:.6} ({:+.2e}); Nu = {nu_mean:.5} (exact {nu_exact:.5}); local Nu RMS deviation {rms:.3e}",
                q0 / q_exact - 1.0,
                -q1 / q_exact - 1.0
            );
            assert!(e < 0.01, "steady profile {e}");
            assert!((q0 / q_exact - 1.0).abs() < 0.03 && (-q1 / q_exact - 1.0).abs() < 0.03);
            assert!((nu_mean / nu_exact - 1.0).abs() < 0.03);
            assert!(rms < 0.03, "local Nu RMS {rms}");
            checked += 1;
        }
    })
    .unwrap();
    assert_eq!(checked, 3);
    check_conservation(&rep.summary.json(), "heat_disk");
}

/// The steady linear profile between two Dirichlet walls is a fixed point of eq. 7 with the
/// pairwise wall rule and the normalised Laplacian: after 50 steps no temperature has moved by
/// more than round-off (1e-9 of the jump), at L/Δx = 40.
#[test]
fn linear_profile_between_dirichlet_walls_is_steady() {
    let mut c = shipped("heat_slab");
    c.output.t_end = 50.0 * 0.03125;
    c.output.interval = c.output.t_end;
    let (t1, t0) = (c.domain.wall_temperature[&Side::Left], c.domain.wall_temperature[&Side::Right]);
    let l = c.domain.width;
    let mut s = Scene::new(&c).unwrap();
    let x = s.fluid.x.clone();
    for (t, x) in s.fluid.temperature.as_mut().unwrap().iter_mut().zip(&x) {
        *t = t1 + (t0 - t1) * x / l;
    }
    let mut sc = Scheme::new(&s);
    let mut integ = thermosph::integrator::Integrator::default();
    for _ in 0..50 {
        let dt = integ.prepare(&mut s, &mut sc).unwrap();
        integ.step(&mut s, &mut sc, dt).unwrap();
    }
    let dev = s.fluid.temperature.as_ref().unwrap().iter().zip(&s.fluid.x).map(|(t, x)| (t - (t1 + (t0 - t1) * x / l)).abs()).fold(0.0, f64::max);
    eprintln!("linear profile after 50 steps: largest change {dev:.2e} K");
    assert!(dev < 1e-9 * (t1 - t0), "{dev}");
}
