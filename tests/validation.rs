//! Validation of the scheme against exact answers (SPEC §3). The fast cases run in CI; the
//! long ones are `#[ignore]`d and run by `cargo test --release --test validation -- --ignored`
//! (docs/validation.md, "Long validations").

mod common;
use common::{opts, rel_l2, shipped};
use std::f64::consts::PI;
use thermosph::run::run_observed;
use thermosph::scene::Scene;

/// Poiseuille start-up, series solution (reference/verification_problems.md).
fn poiseuille_exact(y: f64, t: f64, f: f64, l: f64, nu: f64) -> f64 {
    let mut u = f / (2.0 * nu) * y * (l - y);
    for n in 0..200 {
        let k = (2 * n + 1) as f64;
        u -= 4.0 * f * l * l / (nu * PI.powi(3) * k.powi(3)) * (k * PI * y / l).sin() * (-k * k * PI * PI * nu * t / (l * l)).exp();
    }
    u
}

/// 40 particles across: the velocity profile within 1% (relative L2) of the series solution
/// during start-up (t = 0.05 s, 0.1 s: time constant L²/(π²ν) = 0.1 s) and at steady state.
#[test]
fn poiseuille_profile_matches_series_solution() {
    let case = shipped("poiseuille");
    let (f, l, nu) = (case.material.gravity[0], case.domain.height, case.material.nu);
    let dir = tempfile::tempdir().unwrap();
    let mut errors = Vec::new();
    run_observed(&case, &opts(&dir), &mut |s: &Scene, _| {
        let t = s.t;
        if [0.05, 0.1, 1.0].iter().any(|&x| (t - x).abs() < 1e-9) {
            let fl = &s.fluid;
            let e = rel_l2((0..fl.len()).map(|i| (fl.vx[i], poiseuille_exact(fl.y[i], t, f, l, nu))));
            let vmax = fl.vy.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            errors.push((t, e, vmax));
        }
    })
    .unwrap();
    assert_eq!(errors.len(), 3);
    for (t, e, vmax) in errors {
        eprintln!("poiseuille t = {t}: relative L2 error {e:.3e}, max |v| {vmax:.2e}");
        assert!(e < 0.01, "t = {t}: error {e}");
        // the flow stays parallel
        assert!(vmax < 1e-3 * 2.5e-5, "t = {t}: cross-stream velocity {vmax:e}");
    }
}

/// Kinetic energy at t = 1 relative to exp(−16π²νt), at L/Δx = n.
fn taylor_green_error(n: usize) -> f64 {
    let mut case = shipped("taylor_green");
    case.numerics.dx = 1.0 / n as f64;
    case.output.t_end = 1.0;
    case.output.frame_every = 0;
    let nu = case.material.nu;
    let dir = tempfile::tempdir().unwrap();
    let mut e0 = 0.0;
    let mut err = f64::NAN;
    run_observed(&case, &opts(&dir), &mut |s: &Scene, _| {
        let ke = thermosph::diagnostics::totals(s).kinetic_energy;
        if s.t == 0.0 {
            e0 = ke;
        }
        if (s.t - 1.0).abs() < 1e-9 {
            err = ke / e0 / (-16.0 * PI * PI * nu * s.t).exp() - 1.0;
        }
    })
    .unwrap();
    err
}

/// Re = 100: E(1) within 2% of the exact decay at L/Δx = 50, and the error falling from 25 to 50.
#[test]
fn taylor_green_energy_decay() {
    let e25 = taylor_green_error(25);
    let e50 = taylor_green_error(50);
    eprintln!("taylor_green E(1) relative error: L/dx = 25: {e25:.4e}, 50: {e50:.4e}, order {:.2}", (e25.abs() / e50.abs()).log2());
    assert!(e50.abs() < 0.02, "L/dx = 50: {e50}");
    assert!(e50.abs() < e25.abs());
}

/// The third resolution of the convergence table (about 3 minutes on 2 cores).
#[test]
#[ignore]
fn taylor_green_energy_decay_converges() {
    let e: Vec<f64> = [25, 50, 100].iter().map(|&n| taylor_green_error(n)).collect();
    eprintln!("taylor_green E(1) relative error at L/dx = 25, 50, 100: {e:?}; orders {:.2}, {:.2}", (e[0] / e[1]).abs().log2(), (e[1] / e[2]).abs().log2());
    assert!(e[2].abs() < e[1].abs() && e[1].abs() < e[0].abs());
}

/// Hydrostatic tank: after t √(g/H) = `tau`, fluid pressure within 1% (relative L2) of
/// ρ0 g (H − y), max speed below 5·10⁻³ √(gH), wall pressure rising with depth.
fn hydrostatic(h_over_dx: usize, tau: f64) {
    let mut case = shipped("hydrostatic");
    let (g, depth) = (-case.material.gravity[1], case.fluid[0].max[1]);
    case.numerics.dx = depth / h_over_dx as f64;
    case.output.t_end = tau * (depth / g).sqrt();
    case.output.interval = case.output.t_end / 20.0;
    case.output.frame_every = 0;
    let rho0 = case.material.rho0;
    let dir = tempfile::tempdir().unwrap();
    let mut last = None;
    run_observed(&case, &opts(&dir), &mut |s: &Scene, _| {
        let f = &s.fluid;
        // the free surface may settle by O(Δx): compare with the mean level of the water
        let e = rel_l2((0..f.len()).map(|i| (f.p[i], rho0 * g * (depth - f.y[i]))));
        let umax = thermosph::diagnostics::totals(s).max_speed;
        // wall pressure against depth along the floor's ghosts and the left wall's
        let w = &s.walls.set;
        let mut wall: Vec<(f64, f64)> = (0..w.len()).filter(|&k| w.x[k] < 0.0 && w.y[k] > 0.0 && w.y[k] < depth).map(|k| (w.y[k], w.p[k])).collect();
        wall.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
        last = Some((s.t, e, umax, wall));
    })
    .unwrap();
    let (t, e, umax, wall) = last.unwrap();
    let u_ref = (g * depth).sqrt();
    eprintln!("hydrostatic H/dx = {h_over_dx}, t sqrt(g/H) = {:.2}: pressure error {e:.3e}, max speed {:.3e} sqrt(gH)", t * (g / depth).sqrt(), umax / u_ref);
    assert!(e < 0.01, "pressure error {e}");
    assert!(umax < 5e-3 * u_ref, "max speed {umax}");
    // averaged over rows of the left wall's first ghost layer: pressure rises with depth
    let rows: Vec<f64> = wall.chunks(8).map(|c| c.iter().map(|p| p.1).sum::<f64>() / c.len() as f64).collect();
    assert!(rows.len() > 3);
    assert!(rows.windows(2).all(|w| w[0] > w[1]), "wall pressure must fall with height: {rows:?}");
}

/// H/Δx = 40, t √(g/H) = 20 (about two minutes on 2 cores).
#[test]
fn hydrostatic_tank_at_rest() {
    hydrostatic(40, 20.0);
}

/// The block-onto-pool case (`tests/cases/block_onto_pool.toml`).
fn block_onto_pool_case() -> thermosph::case::Case {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/cases/block_onto_pool.toml")).unwrap();
    thermosph::case::Case::parse(&text).unwrap()
}

/// Mean height of the fluid particles and mean interior kernel sum after `t_end` of the block
/// falling onto a pool, with the volume relaxation on or off.
fn block_onto_pool(relaxation: bool, t_end: f64) -> (f64, f64) {
    let mut case = block_onto_pool_case();
    case.physics.volume_relaxation = relaxation;
    case.output.t_end = t_end;
    case.output.frame_every = 0;
    let dir = tempfile::tempdir().unwrap();
    let mut last = (f64::NAN, f64::NAN);
    run_observed(&case, &opts(&dir), &mut |s: &Scene, sc| {
        let f = &s.fluid;
        let ymean = f.y.iter().sum::<f64>() / f.len() as f64;
        last = (ymean, thermosph::diagnostics::interior_kernel_sum(s, sc).unwrap());
    })
    .unwrap();
    last
}

/// The merge of two free surfaces keeps the water's volume: after the block has fallen onto
/// the pool the water is 0.4 m deep (mean particle height 0.2 m, exact up to the hydrostatic
/// compression of ≈ 0.1%), and the interior volumes fill the space (kernel sum within the
/// relaxation's tolerance of the lattice sum). Without the volume relaxation the water swells.
#[test]
fn merging_free_surfaces_keep_the_water_volume() {
    let (ymean, ks) = block_onto_pool(true, 2.0);
    let case = block_onto_pool_case();
    let gamma0 = thermosph::kernel::Kernel::new(case.numerics.h_over_dx * case.numerics.dx).lattice_sum(case.numerics.dx);
    let tol = case.numerics.volume_tolerance;
    eprintln!("block onto pool, t = 2 s: mean height {ymean:.4} m (exact 0.2), interior kernel sum {ks:.4} (lattice {gamma0:.4})");
    assert!((ymean - 0.2).abs() < 0.002, "mean height {ymean}");
    assert!((ks / gamma0 - 1.0).abs() < tol + 1e-3, "kernel sum {ks}");
    let (ymean_off, ks_off) = block_onto_pool(false, 0.6);
    eprintln!("without the volume relaxation, t = 0.6 s: mean height {ymean_off:.4} m, kernel sum {ks_off:.4}");
    assert!(ymean_off > 0.25, "the reproducer no longer swells without the relaxation: {ymean_off}");
}

/// PySPH's `dam_break_2d` set-up at h = 1.3Δx (`dam_break_pysph`, coarsened to Δx = 0.06)
/// past the surge's impact on the far wall: with the shift coefficient unlimited it stopped at
/// t = 0.70 s with a particle 0.9Δx inside the floor (shifting over-corrected the particle-scale
/// mode, module `scheme::shifting`); now no particle lies more than 0.1Δx behind a wall surface
/// at any step. The summary says where and when the deepest and the densest particle were.
#[test]
fn pysph_dam_break_at_h_1_3_keeps_the_particles_out_of_the_walls() {
    let mut case = shipped("dam_break_pysph");
    case.numerics.dx = 0.06;
    case.output.t_end = 1.0;
    case.output.frame_every = 0;
    let dir = tempfile::tempdir().unwrap();
    let report = run_observed(&case, &opts(&dir), &mut |_, _| {}).unwrap();
    let m = &report.summary.json()["metrics"];
    let depth = m["max_wall_penetration_dx"].as_f64().unwrap();
    eprintln!("dam_break_pysph, Δx = 0.06, h = 1.3Δx, t = 1 s: deepest particle {depth:.4} Δx behind a wall");
    assert_eq!(report.summary.json()["status"], "ok");
    assert!(depth <= 0.1, "a particle reached {depth} Δx behind a wall");
    let at = |k: &str| ["t", "x", "y"].map(|c| m[k][c].as_f64().unwrap_or_else(|| panic!("{k}.{c} missing: {m}")));
    let scene = Scene::new(&case).unwrap();
    if depth > 0.0 {
        // the particle's recorded position lies exactly that deep behind the nearest surface
        let [t, x, y] = at("max_wall_penetration_at");
        let (dist, _) = thermosph::scene::nearest_wall(&case.domain, &scene.bodies, [x, y]).unwrap();
        eprintln!("deepest at t = {t:.4} s, ({x:.4}, {y:.4})");
        assert!(t > 0.0 && t <= 1.0 + 1e-9, "t = {t}");
        assert!((-dist / case.numerics.dx - depth).abs() < 1e-9, "({x}, {y}) is {} Δx behind, the metric says {depth}", -dist / case.numerics.dx);
    } else {
        assert!(m.get("max_wall_penetration_at").is_none(), "a location without a penetration: {m}");
    }
    // the densest particle: at the output row whose column holds the metric
    let series = std::fs::read_to_string(report.out.join("series.csv")).unwrap();
    let (ts, dev) = (common::column(&series, "t"), common::column(&series, "max_density_deviation"));
    let [t, x, y] = at("max_density_deviation_at");
    let k = ts.iter().position(|&s| s == t).expect("an output time");
    assert_eq!(dev[k], m["max_density_deviation"].as_f64().unwrap());
    assert!(dev.iter().all(|&d| d <= dev[k]));
    assert!((0.0..=4.0).contains(&x) && y >= 0.0, "({x}, {y})");
}
