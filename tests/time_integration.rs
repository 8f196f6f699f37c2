//! Time integration (`numerics.integrator`, module `integrator`): the three rules converge at
//! second order in dt; both Verlets resume bit for bit (with open boundaries too), do not depend
//! on the thread count and close the heat balance to round-off; `position_verlet` conserves the
//! semi-discrete energy at three times the shipped step.

mod common;
use common::{column, opts, series_to, shipped, whole_and_resumed};
use thermosph::case::{Case, TimeIntegration};

/// The Taylor–Green vortex at L/Δx = 20 with a fixed dt to t = 0.2, shifting off (a shift is a
/// forward-Euler step of a diffusion, first order in dt): kinetic and elastic energy at the end.
fn taylor_green_at(integrator: TimeIntegration, delta_sph: bool, dt: f64) -> [f64; 2] {
    let mut c = shipped("taylor_green");
    c.numerics.dx = 0.05;
    c.numerics.dt = Some(dt);
    c.numerics.integrator = integrator;
    c.physics.shifting = false;
    c.physics.delta_sph = delta_sph;
    let s = series_to(c, 0.2);
    [*column(&s, "kinetic_energy").last().unwrap(), *column(&s, "elastic_energy").last().unwrap()]
}

/// Halving dt three times from 0.001 (cfl 0.22): the differences of successive energies fall by
/// 4 (order 2). Verlet with the whole scheme (its second half kick uses rates at a predicted
/// velocity, its one evaluation takes pass 1 anew); the midpoint rule without the δ-term, which
/// reads pass 1's ⟨∇ρ⟩ᴸ and L_i of the step's start at the midpoint, an O(dt) lag (with it the
/// successive differences stay at 2–3·10⁻⁷, E = 0.177).
#[test]
fn both_rules_converge_at_second_order_in_dt() {
    for (integ, delta) in [(TimeIntegration::Verlet, true), (TimeIntegration::PositionVerlet, true), (TimeIntegration::Midpoint, false)] {
        let e: Vec<[f64; 2]> = [0.001, 0.0005, 0.00025, 0.000125].iter().map(|&dt| taylor_green_at(integ, delta, dt)).collect();
        for (k, what) in ["kinetic", "elastic"].iter().enumerate() {
            let d: Vec<f64> = e.windows(2).map(|w| (w[0][k] - w[1][k]).abs()).collect();
            let orders: Vec<f64> = d.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
            eprintln!("{integ:?} (δ-term {delta}) {what} energy: E(dt) − E(dt/2) = {d:?}, orders {orders:?}");
            assert!(orders.iter().all(|&p| p > 1.8), "{integ:?} {what}: orders {orders:?}");
        }
    }
}

/// The dam break at a/Δx = 20 with either Verlet, stopped at a frame time and resumed: the
/// resumed run evaluates the rates anew where the uninterrupted one does too (every
/// reordering), so the two give the same series, bit for bit.
#[test]
fn verlet_resumed_run_matches_uninterrupted_run() {
    for integ in [TimeIntegration::Verlet, TimeIntegration::PositionVerlet] {
        let mut full = shipped("dam_break");
        full.numerics.dx = 0.0073;
        full.numerics.integrator = integ;
        full.numerics.cfl = verlet_cfl(integ, full.numerics.cfl);
        full.output.t_end = 0.1;
        let (_tmp, a, b, _) = whole_and_resumed(&full, 0.05);
        let read = |d: &std::path::Path, f: &str| std::fs::read_to_string(d.join(f)).unwrap();
        assert_eq!(read(&a, "series.csv"), read(&b, "series.csv"), "{integ:?}: series.csv differs");
        assert!(read(&a, "frames/frame_00002.vtu") == read(&b, "frames/frame_00002.vtu"), "{integ:?}: the last frame differs");
    }
}

/// The Courant number a test runs `integ` at: velocity Verlet amplifies the acoustic mode at
/// the shipped cases' 0.75 (module `integrator`), so it runs at the midpoint rule's 0.25.
fn verlet_cfl(integ: TimeIntegration, shipped: f64) -> f64 {
    if integ == TimeIntegration::Verlet {
        0.25
    } else {
        shipped
    }
}

/// The heated dam break past the cylinder with either Verlet on 1 and 3 threads: the same
/// series to the bit, and the heat balance closed to round-off (the body's heat flows the
/// integrator integrates are what its updates of T give the water).
#[test]
fn verlet_heat_balance_and_thread_count() {
    for integ in [TimeIntegration::Verlet, TimeIntegration::PositionVerlet] {
        verlet_heat_balance_and_thread_count_with(integ);
    }
}

fn verlet_heat_balance_and_thread_count_with(integ: TimeIntegration) {
    let mut case = thermosph::run::load_case("dam_break_cylinder").unwrap();
    case.numerics.dx = 0.04;
    case.numerics.integrator = integ;
    case.numerics.cfl = verlet_cfl(integ, case.numerics.cfl);
    // the water reaches the hot cylinder at t ≈ 0.35 s
    case.output.t_end = 0.6;
    let run_on = |threads: usize| {
        let dir = tempfile::tempdir().unwrap();
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        let rep = pool.install(|| thermosph::run::run(&case, &opts(&dir))).unwrap();
        (std::fs::read(dir.path().join("run/series.csv")).unwrap(), rep.summary.json())
    };
    let (s1, j1) = run_on(1);
    let (s3, _) = run_on(3);
    assert!(s1 == s3, "{integ:?}: series.csv differs between 1 and 3 threads");
    let m = &j1["metrics"];
    let bal = m["heat_balance_error_relative"].as_f64().unwrap();
    eprintln!("{integ:?} heat balance {bal:.2e}, heat supplied {}", m["heat_supplied"]);
    assert!(m["heat_supplied"].as_f64().unwrap() > 0.0);
    assert!(bal.abs() < 1e-10, "heat balance {bal}");
}

/// Either Verlet with open boundaries (the uniform stream past a cylinder: buffers filled and
/// emptied, crossings, reordering): resumed bit for bit, and the particles through the inflow
/// and the outflow those of the midpoint rule to within one particle (the counters'
/// granularity). The drag of this start-up (t ≤ 0.6, 748 particles) is printed, not compared:
/// its samples jump by 10% from one to the next under either rule.
#[test]
fn verlet_with_open_boundaries() {
    let mut mid = common::stream_past_cylinder();
    mid.numerics.integrator = TimeIntegration::Midpoint;
    mid.numerics.cfl = 0.25;
    mid.output.t_end = 0.6;
    mid.output.frame_every = 3;
    let dir = tempfile::tempdir().unwrap();
    thermosph::run::run(&mid, &opts(&dir)).unwrap();
    let read = |d: &std::path::Path| std::fs::read_to_string(d.join("series.csv")).unwrap();
    let reference = read(&dir.path().join("run"));
    let last = |s: &str, name: &str| *column(s, name).last().unwrap();
    for integ in [TimeIntegration::Verlet, TimeIntegration::PositionVerlet] {
        let mut full = mid.clone();
        full.numerics.integrator = integ;
        let (_tmp, a, b, _) = whole_and_resumed(&full, 0.3);
        let series = read(&a);
        assert_eq!(series, read(&b), "{integ:?}: series.csv differs");
        let m = full.material.rho0 * full.numerics.dx * full.numerics.dx;
        for name in ["mass_in", "mass_out"] {
            let (v, r) = (last(&series, name), last(&reference, name));
            assert!((v - r).abs() <= m * (1.0 + 1e-9), "{integ:?} {name}: {v}, midpoint {r}");
        }
        assert!((last(&series, "n_fluid") - last(&reference, "n_fluid")).abs() <= 1.0, "{integ:?}: particle count");
        eprintln!("cd at t = 0.6: {integ:?} {:.4}, midpoint {:.4}", last(&series, "cd"), last(&reference, "cd"));
    }
}

/// The inviscid Taylor–Green vortex at L/Δx = 25 (viscosity, δ-term and shifting off: the
/// semi-discrete continuity and pressure gradient conserve E_k + elastic energy) to t = 0.5, a
/// step at `cfl`: the relative change of that energy.
fn inviscid_energy_change(integrator: TimeIntegration, cfl: f64) -> f64 {
    let mut c = shipped("taylor_green");
    c.numerics.dx = 0.04;
    c.numerics.cfl = cfl;
    c.numerics.integrator = integrator;
    c.physics.viscosity = false;
    c.physics.delta_sph = false;
    c.physics.shifting = false;
    let s = series_to(c, 0.5);
    let e: Vec<f64> = column(&s, "kinetic_energy").iter().zip(column(&s, "elastic_energy")).map(|(k, el)| k + el).collect();
    e[e.len() - 1] / e[0] - 1.0
}

/// `position_verlet` is symplectic on the acoustic pair (ρ drifted as a position, module
/// `integrator`): the energy the semi-discrete system conserves changes by an error of order 2
/// in dt (from cfl 0.125 to 0.25) that stays small at three times the shipped step, where the
/// midpoint rule gains energy (measured: `position_verlet` −2.4·10⁻⁵, −8.5·10⁻⁵, −3.9·10⁻⁴ at cfl
/// 0.125, 0.25, 0.75, order 1.8; midpoint +18% at 0.75).
#[test]
fn position_verlet_conserves_energy_at_three_times_the_step() {
    let pv = [0.125, 0.25, 0.75].map(|c| inviscid_energy_change(TimeIntegration::PositionVerlet, c));
    let mid = inviscid_energy_change(TimeIntegration::Midpoint, 0.75);
    let order = (pv[1] / pv[0]).abs().log2();
    eprintln!("inviscid Taylor–Green, E(0.5)/E(0) − 1: position_verlet cfl 0.125, 0.25, 0.75 {:.2e} {:.2e} {:.2e} (order {order:.2}); midpoint 0.75 {mid:.2e}", pv[0], pv[1], pv[2]);
    assert!((1.6..2.4).contains(&order), "position_verlet: {pv:?}, order {order}");
    assert!(pv[2].abs() < 1e-3, "position_verlet at cfl 0.75: {}", pv[2]);
    assert!(mid > 10.0 * pv[2].abs(), "midpoint at cfl 0.75: {mid}");
}

/// An unknown integrator is refused, naming the key.
#[test]
fn unknown_integrator_is_named() {
    let text = thermosph::cases::shipped("taylor_green").unwrap().replace("cfl = 0.25", "cfl = 0.25\nintegrator = \"leapfrog\"");
    let e = Case::parse(&text).unwrap_err().to_string();
    assert!(e.contains("integrator"), "{e}");
}

/// The dam break at a/Δx = 20 to t = 0.15 s (just before the far wall), front position.
fn dam_break_front(cfl: f64, shifting_cfl: f64) -> f64 {
    let mut c = shipped("dam_break");
    c.numerics.dx = 0.0073;
    c.numerics.cfl = cfl;
    c.numerics.shifting_cfl = shifting_cfl;
    *column(&series_to(c, 0.15), "front_x").last().unwrap()
}

/// The shift per unit of time does not depend on the step (`Case::shift_cfl`): at cfl = 0.5
/// the dam-break front is where it is at 0.25. The same run with `shifting_cfl` halved, which
/// is the per-step shift of cfl = 0.25 (half the shift per unit of time), puts it elsewhere:
/// the shift decides the front at this resolution, so the comparison tests the scaling.
#[test]
fn shift_per_unit_time_does_not_depend_on_the_step() {
    let reference = dam_break_front(0.25, 1.5);
    let doubled = dam_break_front(0.5, 1.5);
    let per_step = dam_break_front(0.5, 0.75);
    let rel = |x: f64| x / reference - 1.0;
    eprintln!(
        "front at t = 0.15 s: cfl 0.25 {reference:.4}, cfl 0.5 {doubled:.4} ({:+.2}%), cfl 0.5 with the per-step shift of 0.25 {per_step:.4} ({:+.2}%)",
        100.0 * rel(doubled),
        100.0 * rel(per_step)
    );
    assert!(rel(doubled).abs() < 2e-3, "cfl 0.5: front {doubled} against {reference}");
    assert!(rel(per_step).abs() > 5e-3, "half the shift per unit time must move the front: {per_step} against {reference}");
}

/// A fixed `dt` shifts as the Courant number it amounts to: the acoustic limit of cfl = 0.5
/// given as `dt` under cfl = 0.25 gives the factor of cfl = 0.5, twice the reference's.
#[test]
fn fixed_step_shifts_as_its_courant_number() {
    let mut c = shipped("dam_break");
    c.numerics.cfl = 0.5;
    let (name, dt) = c.dt_limits()[0];
    assert!(name.starts_with("acoustic"), "{name}");
    c.numerics.cfl = 0.25;
    c.numerics.dt = Some(dt);
    assert!((c.shift_cfl() / (2.0 * c.numerics.shifting_cfl) - 1.0).abs() < 1e-12, "factor {}", c.shift_cfl());
}
