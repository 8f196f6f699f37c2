//! Heat at the dam breaks' Péclet numbers against exact answers (analysis/heat_problems.py has
//! the same formulas, with the studies that run the whole ladders): a film on a floor suddenly
//! hot, under a free surface, with the dam breaks' scheme; slug flow along a heated floor
//! segment (`domain.heated_strip`); a free-slip cylinder in potential flow between walls.

mod common;

use common::{column, opts, shipped};
use std::f64::consts::PI;
use thermosph::case::Case;
use thermosph::run::run;

/// (k, ρ c_p) of a case.
fn material(c: &Case) -> (f64, f64) {
    let k = c.material.conductivity.unwrap();
    (k, c.material.rho0 * c.material.cp.unwrap())
}

/// Heat per floor area taken up by a layer of depth `depth` by time t (Dirichlet floor ΔT above
/// the start, adiabatic top): ρ c_p ΔT H [1 − Σ 8/((2n+1)²π²) exp(−κ λ_n² t)], λ_n = (2n+1)π/(2H).
fn layer_heat(t: f64, depth: f64, k: f64, rc: f64, dt: f64) -> f64 {
    let kappa = k / rc;
    let s: f64 = (0..4000)
        .map(|n| {
            let m = (2 * n + 1) as f64;
            8.0 / (m * m * PI * PI) * (-kappa * (m * PI / (2.0 * depth)).powi(2) * t).exp()
        })
        .sum();
    rc * dt * depth * (1.0 - s)
}

/// Runs `c` at `dx`; returns its series.csv text.
fn series_at(c: &Case, dx: f64) -> String {
    let mut c = c.clone();
    c.numerics.dx = dx;
    let dir = tempfile::tempdir().unwrap();
    let rep = run(&c, &opts(&dir)).unwrap();
    std::fs::read_to_string(rep.out.join("series.csv")).unwrap()
}

/// The value of column `name` at time t (a row of the series).
fn at(series: &str, name: &str, t: f64) -> f64 {
    let (tt, v) = (column(series, "t"), column(series, name));
    let i = tt.iter().position(|x| (x - t).abs() < 1e-9).unwrap_or_else(|| panic!("no row at t = {t}"));
    v[i]
}

/// The 2 cm film of cases/heat_film.toml at 4 and 8 spacings across: the heat it has taken up
/// at t = 0.1, 0.25, 0.5 s against the series, within 5% at 4 spacings and 2% at 8, falling at
/// first order or better (the whole ladder, 2–16 spacings: studies/heat_film.toml).
#[test]
fn film_heat_converges_to_the_exact_series() {
    let c = shipped("heat_film");
    let (k, rc) = material(&c);
    let depth = c.fluid[0].max[1] - c.fluid[0].min[1];
    let dt = c.domain.wall_temperature[&thermosph::case::Side::Bottom] - c.fluid[0].temperature.unwrap();
    let width = c.domain.width;
    let runs: Vec<(usize, String)> = [4, 8].iter().map(|&n| (n, series_at(&c, depth / n as f64))).collect();
    for t in [0.1, 0.25, 0.5] {
        let exact = layer_heat(t, depth, k, rc, dt);
        let err: Vec<f64> = runs.iter().map(|(_, s)| at(s, "heat_content", t) / width / exact - 1.0).collect();
        eprintln!("heat_film t = {t}: heat per area against the series: {:+.3}% (H/Δx = 4), {:+.3}% (8)", 100.0 * err[0], 100.0 * err[1]);
        assert!(err[0].abs() < 0.05, "4 spacings, t = {t}: {:+.4}", err[0]);
        assert!(err[1].abs() < 0.02, "8 spacings, t = {t}: {:+.4}", err[1]);
        assert!(err[1].abs() < 0.5 * err[0].abs(), "t = {t}: not converging at first order: {err:?}");
    }
}

/// The strip heats only the ghosts whose nearest wall point lies on it; the rest of that wall
/// is adiabatic (NaN), and the flow's heat comes through the strip alone.
#[test]
fn heated_strip_marks_its_ghosts_only() {
    let c = shipped("heated_plate");
    let s = &c.domain.heated_strip[0];
    let scene = thermosph::scene::Scene::new(&c).unwrap();
    let w = &scene.walls;
    let tw = w.wall_temperature.as_ref().unwrap();
    let (mut heated, mut adiabatic) = (0, 0);
    for ((&x, &y), &t) in w.set.x.iter().zip(&w.set.y).zip(tw) {
        if y < 0.0 && (s.from..=s.to).contains(&x) {
            assert_eq!(t, s.temperature, "ghost at ({x}, {y}) under the strip");
            heated += 1;
        } else {
            assert!(t.is_nan(), "ghost at ({x}, {y}) off the strip has {t}");
            adiabatic += 1;
        }
    }
    // the strip's length in ghost columns, times the wall's layers
    let layers = c.wall_layers();
    assert_eq!(heated, layers * ((s.to - s.from) / c.numerics.dx).round() as usize);
    assert!(adiabatic > heated);
}

/// Slug flow (cases/heated_plate.toml, U = 1 m/s, L = 1 m, free slip): the steady heat flow of
/// the strip against Q' = 2 k ΔT √(L U/(π κ)), within 2% at Δx = 0.01 m (√(πκL/U) = 4.6 Δx).
/// The ladder (Δx = 20, 10, 5, 2.5 mm) is studies/heated_plate.toml.
#[test]
fn slug_flow_heat_matches_the_thin_layer_answer() {
    let c = shipped("heated_plate");
    let (k, rc) = material(&c);
    let s = &c.domain.heated_strip[0];
    let u = c.open_boundary[0].velocity.unwrap()[0];
    let exact = 2.0 * k * (s.temperature - c.fluid[0].temperature.unwrap()) * ((s.to - s.from) * u / (PI * k / rc)).sqrt();
    let series = series_at(&c, 0.01);
    let (t, q) = (column(&series, "t"), column(&series, "q_walls"));
    let t_end = *t.last().unwrap();
    let last: Vec<f64> = t.iter().zip(&q).filter(|(tt, _)| **tt >= t_end - 0.15 + 1e-9).map(|(_, q)| *q).collect();
    let mean = last.iter().sum::<f64>() / last.len() as f64;
    let spread = last.iter().fold(0.0f64, |a, v| a.max((v / mean - 1.0).abs()));
    eprintln!("heated_plate Δx = 0.01: Q' = {mean:.5e} W/m over the last 0.15 s (spread {:.2}%), exact {exact:.5e}: {:+.3}%", 100.0 * spread, 100.0 * (mean / exact - 1.0));
    assert!(spread < 0.01, "not steady: {spread}");
    assert!((mean / exact - 1.0).abs() < 0.02, "{mean} against {exact}");
    // the strip's heat ends in the water or leaves through the outflow; conduction between the
    // fluid and the buffers is not counted (tests/open_boundaries.rs), ≈ 1e-4 of the heat here
    let (hc, supplied) = (column(&series, "heat_content"), column(&series, "heat_supplied"));
    let (hin, hout) = (column(&series, "heat_in"), column(&series, "heat_out"));
    let n = hc.len() - 1;
    let balance = ((hc[n] - hc[0]) - (supplied[n] + hin[n] - hout[n])) / supplied[n];
    eprintln!("heated_plate: heat balance error {balance:.2e} of the heat supplied");
    assert!(balance.abs() < 1e-3, "heat balance {balance}");
}

/// Mean Nu = Q/(π k ΔT) of the thin layer on a cylinder of radius R midway between free-slip
/// walls H apart in a stream U: (4/π)√(Δφ/(πκ)), Δφ = 2U(R + (H/2π) sinh(2πR/H)) the potential
/// between the stagnation points (analysis/heat_problems.py, `thin_layer_nu`; 17.798 for
/// cases/heated_cylinder_potential.toml: `analysis/heat_problems.py exact`).
fn thin_layer_nu(radius: f64, height: f64, u: f64, kappa: f64) -> f64 {
    let dphi = 2.0 * u * (radius + height / (2.0 * PI) * (2.0 * PI * radius / height).sinh());
    4.0 / PI * (dphi / (PI * kappa)).sqrt()
}

/// cases/heated_cylinder_potential.toml (Pe = 300) shortened to a 5 × 6 channel, the cylinder
/// 2 D behind the inflow: the walls' images, and so the exact answer, are those of the
/// shipped case (the inflow's uniform stream sits where the cylinder's disturbance has decayed
/// to e^(−2π·2/6) ≈ 0.12 of its near value, itself R²/x² ≈ 0.06 U). The inflow ramp is 1.5
/// quarter-wave periods 4W/c0 of the shorter channel (the case's reason), the mean Nu over the
/// last 1.5 time units from 1.5 after the ramp. At D/Δx = 5 and 10 both lie below the exact
/// answer (SPH's layer spans under a spacing here), the error shrinks with refinement
/// (measured: −65.6% and −41.8%, order 0.65; the shipped case's ladder, D/Δx = 10, 20, falls
/// at order 1.8: studies/heated_cylinder_potential), and the heat balance closes.
#[test]
fn cylinder_heat_approaches_the_thin_layer_answer() {
    let mut c = shipped("heated_cylinder_potential");
    let (k, rc) = material(&c);
    let b = c.body[0].clone();
    let u = c.open_boundary[0].velocity.unwrap()[0];
    let exact = thin_layer_nu(0.5 * b.diameter.unwrap(), c.domain.height, u, k / rc);
    let width = 5.0;
    c.domain.width = width;
    c.fluid[0].max[0] = width;
    c.body[0].center = [2.0, b.center[1]];
    let c0 = c.numerics.c0_factor * c.numerics.u_ref.unwrap();
    let ramp = 1.5 * 4.0 * width / c0;
    c.open_boundary[0].ramp_time = Some(ramp);
    let t_stat = ramp + 1.5;
    c.output.t_end = t_stat + 1.5;
    let err: Vec<f64> = [5.0, 10.0]
        .iter()
        .map(|&n| {
            let s = series_at(&c, b.diameter.unwrap() / n);
            let (t, nu) = (column(&s, "t"), column(&s, "nu_mean"));
            let last: Vec<f64> = t.iter().zip(&nu).filter(|(tt, _)| **tt >= t_stat - 1e-9).map(|(_, v)| *v).collect();
            let mean = last.iter().sum::<f64>() / last.len() as f64;
            let (hc, supplied, hin, hout) = (column(&s, "heat_content"), column(&s, "heat_supplied"), column(&s, "heat_in"), column(&s, "heat_out"));
            let m = hc.len() - 1;
            let balance = ((hc[m] - hc[0]) - (supplied[m] + hin[m] - hout[m])) / supplied[m];
            eprintln!("heated_cylinder_potential, 5 × 6 channel, D/Δx = {n}: mean Nu {mean:.4} over t ≥ {t_stat}, exact {exact:.4}: {:+.2}%; heat balance {balance:.1e}", 100.0 * (mean / exact - 1.0));
            assert!(balance.abs() < 1e-3, "D/Δx = {n}: heat balance {balance}");
            mean / exact - 1.0
        })
        .collect();
    let order = (err[0].abs() / err[1].abs()).log2();
    eprintln!("heated_cylinder_potential: observed order {order:.2} between D/Δx = 5 and 10");
    assert!(err[0] < 0.0 && err[1] < 0.0, "{err:?}");
    assert!(order > 0.0, "the error does not shrink with refinement: {err:?}, order {order:.2}");
}
