//! Heat at the dam breaks' Péclet numbers against exact answers (analysis/heat_problems.py has
//! the same formulas, with the studies that run the whole ladders): a film on a floor suddenly
//! hot, under a free surface, with the dam breaks' scheme; slug flow along a heated floor
//! segment (`domain.heated_strip`).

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
