//! Open boundaries (src/boundary/open.rs): the buffer mechanics against exact answers.
//! A uniform stream between an inflow and an outflow must stay uniform with a constant particle
//! count and equal mass fluxes; the conveyor of the inflow creates particles on the lattice;
//! the zero-gradient extrapolation is exact for fields that do not vary across the interface;
//! between two refills of the buffers (at the neighbour-list rebuilds) they still cover the
//! fluid's supports and what lies past the outflow's end stays outside them.

mod common;
use common::{opts, shipped};
use thermosph::boundary::open::fluid_count;
use thermosph::integrator::Integrator;
use thermosph::particles::Kind;
use thermosph::run::run_observed;
use thermosph::scene::Scene;
use thermosph::scheme::Scheme;

/// Statistics of a uniform-stream run from `t_stat` on.
#[derive(Debug, Default)]
struct Stream {
    max_dev_vx: f64,
    max_vy: f64,
    rel_l2_vx: f64,
    counts: Vec<usize>,
    mass_at_stat: [f64; 2],
    mass_end: [f64; 2],
    max_nn: f64,
    max_hole: f64,
}

/// Nearest-neighbour distance of each fluid particle within `band` of the interfaces (x = 0, x = W),
/// among all particles of the set (fluid and buffer), and the largest empty circle at sample
/// points within `band − Δx` of them (the outflow's last layer is between band − Δx and band
/// deep; the support of the fluid next to the interface reaches band − Δx/2), away from the
/// side walls. A lattice has empty circles of Δx/√2, a missing column of Δx.
fn gaps(s: &Scene, band: f64) -> (f64, f64) {
    let f = &s.fluid;
    let w = s.case.domain.width;
    let hgt = s.case.domain.height;
    let near = |x: f64| x.abs() < band || (x - w).abs() < band;
    let nearest = |px: f64, py: f64, skip: Option<usize>| (0..f.len()).filter(|&j| Some(j) != skip).map(|j| (f.x[j] - px).hypot(f.y[j] - py)).fold(f64::INFINITY, f64::min);
    let mut nn = 0.0f64;
    for i in 0..f.len() {
        if f.kind[i] == Kind::Fluid as u8 && near(f.x[i]) {
            nn = nn.max(nearest(f.x[i], f.y[i], Some(i)));
        }
    }
    let mut hole = 0.0f64;
    let n = 40;
    for face in [0.0, w] {
        for a in 0..=n {
            for b in 0..=n {
                let px = face + (band - s.dx) * (2.0 * a as f64 / n as f64 - 1.0);
                let py = s.dx + (hgt - 2.0 * s.dx) * b as f64 / n as f64;
                hole = hole.max(nearest(px, py, None));
            }
        }
    }
    (nn, hole)
}

fn stream(case: &thermosph::case::Case, t_stat: f64) -> Stream {
    let u = case.open_boundary[0].velocity.unwrap()[0];
    let dir = tempfile::tempdir().unwrap();
    let mut st = Stream::default();
    run_observed(case, &opts(&dir), &mut |s: &Scene, _: &Scheme| {
        let ob = s.open.as_ref().unwrap();
        if s.t < t_stat - 1e-9 {
            return;
        }
        if st.counts.is_empty() {
            st.mass_at_stat = [ob.mass_in, ob.mass_out];
        }
        st.mass_end = [ob.mass_in, ob.mass_out];
        let f = &s.fluid;
        let (mut num, mut den) = (0.0, 0.0);
        for i in (0..f.len()).filter(|&i| f.kind[i] == Kind::Fluid as u8) {
            st.max_dev_vx = st.max_dev_vx.max((f.vx[i] - u).abs() / u);
            st.max_vy = st.max_vy.max(f.vy[i].abs() / u);
            num += (f.vx[i] - u).powi(2);
            den += u * u;
        }
        st.rel_l2_vx = st.rel_l2_vx.max((num / den).sqrt());
        st.counts.push(fluid_count(f));
        // the inflow conveyor: layers × rows buffer particles, all on one lattice
        let ny = (s.case.domain.height / s.dx).round() as usize;
        let inflow: Vec<usize> = (0..f.len()).filter(|&i| f.kind[i] == Kind::Buffer as u8 && f.x[i] < 0.0).collect();
        assert_eq!(inflow.len(), s.case.buffer_layers(0) * ny, "t = {}: inflow buffer count", s.t);
        let off = |i: usize| (f.x[i] / s.dx).rem_euclid(1.0);
        for &i in &inflow {
            let d = (off(i) - off(inflow[0])).abs();
            assert!(d.min(1.0 - d) < 1e-9, "t = {}: inflow particle {i} off the lattice", s.t);
            let row = f.y[i] / s.dx - 0.5;
            assert!((row - row.round()).abs() < 1e-9, "t = {}: inflow particle {i} off its row", s.t);
        }
        let (nn, hole) = gaps(s, 2.0 * s.kernel.h);
        st.max_nn = st.max_nn.max(nn);
        st.max_hole = st.max_hole.max(hole);
    })
    .unwrap();
    st
}

fn check_stream(name: &str, case: &thermosph::case::Case, t_stat: f64) {
    let st = stream(case, t_stat);
    let dx = case.numerics.dx;
    let mean = st.counts.iter().sum::<usize>() as f64 / st.counts.len() as f64;
    let count_dev = st.counts.iter().map(|&c| (c as f64 - mean).abs() / mean).fold(0.0, f64::max);
    let (din, dout) = (st.mass_end[0] - st.mass_at_stat[0], st.mass_end[1] - st.mass_at_stat[1]);
    let flux_dev = (din - dout).abs() / din;
    eprintln!(
        "{name}: from t = {t_stat}: max |vx − U|/U = {:.3e}, relative L2 {:.3e}, max |vy|/U = {:.3e}; fluid count {:.1} ± {:.2e} (relative); \
         mass in {din:.6}, out {dout:.6} (differ by {flux_dev:.2e}); max nearest-neighbour distance {:.3} Δx, largest empty circle {:.3} Δx",
        st.max_dev_vx,
        st.rel_l2_vx,
        st.max_vy,
        mean,
        count_dev,
        st.max_nn / dx,
        st.max_hole / dx
    );
    assert!(st.max_dev_vx < 0.01, "vx deviates by {}", st.max_dev_vx);
    assert!(st.max_vy < 0.01, "vy reaches {}", st.max_vy);
    assert!(count_dev < 0.01, "fluid count varies by {count_dev}");
    assert!(flux_dev < 0.01, "mass fluxes differ by {flux_dev}");
    assert!(st.max_nn < 1.5 * dx, "a gap next to a buffer: nearest neighbour at {} Δx", st.max_nn / dx);
    // a missing lattice column would leave an empty circle of Δx
    assert!(st.max_hole < 0.9 * dx, "a hole next to a buffer: empty circle of {} Δx", st.max_hole / dx);
}

/// The shipped stream (uniform from the start): after one flow-through time, for two more.
#[test]
fn uniform_stream_stays_uniform() {
    check_stream("uniform stream", &shipped("uniform_stream"), 2.0);
}

/// The same channel started from rest, the inflow ramped up over 3 time units: the inflow
/// pressure and the outflow velocity are extrapolated while the whole stream accelerates; one
/// time unit after the ramp it must be the uniform stream again. The ramp spans about four
/// periods of the channel's acoustic mode (velocity inlet, pressure outlet: 4W/c0 = 0.8); a ramp
/// over 1 time unit leaves that mode ringing at ±12% of U at t = 5–7 (it decays only through
/// viscosity and δ: both ends reflect sound).
#[test]
fn stream_started_from_rest_becomes_uniform() {
    let mut case = shipped("uniform_stream");
    case.fluid[0].velocity = [0.0, 0.0];
    case.open_boundary[0].ramp_time = Some(3.0);
    check_stream("stream from rest", &case, 4.0);
}

/// Heat carried through the buffers: a warm stream (310) replaced by the inflow's 300 over 1.5
/// flow-through times (W = 2, t = 3). With conduction negligible (k/(ρ c_p U Δx) = 2·10⁻⁵) the
/// fluid's heat changes by exactly what crossed the interfaces, Σ m c_p (T − T_ref) in minus
/// out. With T_ref = 310: in, ρ U H t (−10) = −30; out, the cold front arriving at t = 2,
/// −10 (the warm fluid before it carries 0); the content changes by −20 (the channel at 300).
#[test]
fn heat_carried_through_the_buffers_balances_the_heat_content() {
    let mut case = shipped("uniform_stream");
    case.physics.heat = true;
    case.material.cp = Some(1.0);
    case.material.conductivity = Some(1e-6);
    case.fluid[0].temperature = Some(310.0);
    case.open_boundary[0].temperature = Some(300.0);
    case.output.t_end = 3.0;
    case.validate().unwrap();
    let dir = tempfile::tempdir().unwrap();
    run_observed(&case, &opts(&dir), &mut |_: &Scene, _: &Scheme| {}).unwrap();
    let s: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.path().join("run/summary.json")).unwrap()).unwrap();
    let m = &s["metrics"];
    let (dh, hin, hout) = (m["heat_content_change"].as_f64().unwrap(), m["heat_advected_in"].as_f64().unwrap(), m["heat_advected_out"].as_f64().unwrap());
    let err = m["heat_balance_error_relative"].as_f64().unwrap();
    eprintln!("heat content change {dh:.6}, advected in {hin:.6}, out {hout:.6}, balance error {err:.2e} (of the largest term)");
    assert!((hin + 30.0).abs() < 0.3, "advected in {hin}");
    assert!((hout + 10.0).abs() < 0.3, "advected out {hout}");
    assert!((dh + 20.0).abs() < 0.3, "heat content change {dh}");
    assert!(err.abs() < 1e-4, "heat balance error {err}");
}

/// Zero-gradient extrapolation is exact for fields that vary along the interface only (linear in
/// y): the Shepard mean at the mirror point, a lattice node of the fluid, is symmetric in y.
/// Inflow: velocity prescribed, pressure extrapolated; outflow: velocity extrapolated, p = p0.
#[test]
fn extrapolation_is_exact_for_fields_along_the_interface() {
    let case = shipped("uniform_stream");
    let mut s = Scene::new(&case).unwrap();
    let f = &mut s.fluid;
    for i in 0..f.len() {
        if f.kind[i] == Kind::Fluid as u8 {
            let y = f.y[i];
            f.vx[i] = 1.0 + 0.3 * y;
            f.vy[i] = 0.2 * y;
            // ρ (and so the Shepard weights V = m/ρ) left uniform: the weights stay symmetric
            f.p[i] = 1.0 + 0.5 * y;
        }
    }
    let mut sc = Scheme::new(&s);
    sc.evaluate(&mut s, thermosph::scheme::Stage::Start).unwrap();
    let (f, h, hgt) = (&s.fluid, s.kernel.h, case.domain.height);
    let mut checked = [0, 0];
    for i in (0..f.len()).filter(|&i| f.kind[i] == Kind::Buffer as u8) {
        let y = f.y[i];
        if y < 2.0 * h || y > hgt - 2.0 * h {
            continue; // the fluid's support is cut by the side walls there
        }
        if f.x[i] < 0.0 {
            assert_eq!((f.vx[i], f.vy[i]), (1.0, 0.0));
            assert!((f.p[i] - (1.0 + 0.5 * y)).abs() < 1e-12, "inflow p at y = {y}: {}", f.p[i]);
            checked[0] += 1;
        } else {
            assert!((f.vx[i] - (1.0 + 0.3 * y)).abs() < 1e-12 && (f.vy[i] - 0.2 * y).abs() < 1e-12, "outflow u at y = {y}");
            assert_eq!(f.p[i], case.numerics.p0);
            checked[1] += 1;
        }
        // buffer particles keep their values over the step: their rates are cleared
        let r = &sc.rates[i];
        assert_eq!((r.ax, r.ay, r.drho, r.shift), (0.0, 0.0, 0.0, [0.0, 0.0]));
    }
    assert!(checked[0] > 20 && checked[1] > 20, "{checked:?}");
}

/// No wall pressure acts on an outflow buffer particle (its rates are cleared): the
/// extrapolated velocity alone moves it. One nearer a side wall than the first lattice row
/// (Δx/2) must take no velocity toward that wall, else it sinks into the wall (a buffer particle
/// of heated_cylinder_potential at D/Δx = 20 reached 0.58Δx inside the floor); elsewhere the
/// extrapolation is unchanged (exact for a uniform field).
#[test]
fn outflow_buffer_next_to_a_wall_moves_no_closer_to_it() {
    let case = shipped("uniform_stream");
    let (dx, w, hgt) = (case.numerics.dx, case.domain.width, case.domain.height);
    for vy in [-0.3, 0.3] {
        let mut s = Scene::new(&case).unwrap();
        let f = &mut s.fluid;
        for i in 0..f.len() {
            if f.kind[i] == Kind::Fluid as u8 {
                f.vy[i] = vy;
            } else if f.x[i] > w && f.y[i] < dx {
                f.y[i] = 0.3 * dx; // the outflow's first rows, moved towards the floor and ceiling
            } else if f.x[i] > w && f.y[i] > hgt - dx {
                f.y[i] = hgt - 0.3 * dx;
            }
        }
        let mut sc = Scheme::new(&s);
        sc.evaluate(&mut s, thermosph::scheme::Stage::Start).unwrap();
        let f = &s.fluid;
        let mut held = 0;
        for i in (0..f.len()).filter(|&i| f.kind[i] == Kind::Buffer as u8 && f.x[i] > w) {
            let towards_wall = (f.y[i] < 0.5 * dx && vy < 0.0) || (f.y[i] > hgt - 0.5 * dx && vy > 0.0);
            if towards_wall {
                assert_eq!(f.vy[i], 0.0, "vy = {vy}: buffer particle at ({}, {}) moves towards the wall", f.x[i], f.y[i]);
                held += 1;
            } else {
                assert!((f.vy[i] - vy).abs() < 1e-12, "vy = {vy}: buffer particle at ({}, {}) has {}", f.x[i], f.y[i], f.vy[i]);
            }
        }
        assert_eq!(held, case.buffer_layers(1), "vy = {vy}: one row of the outflow held");
    }
}

/// A buffer particle behind a wall stops the run with a diagnosis that names it as a buffer
/// particle, not as fluid.
#[test]
fn a_buffer_particle_inside_a_wall_is_named_as_such() {
    let case = shipped("uniform_stream");
    let mut s = Scene::new(&case).unwrap();
    let (w, dx) = (case.domain.width, case.numerics.dx);
    let f = &mut s.fluid;
    let i = (0..f.len()).find(|&i| f.kind[i] == Kind::Buffer as u8 && f.x[i] > w && f.y[i] < dx).unwrap();
    f.y[i] = -0.6 * dx;
    let e = thermosph::diagnostics::check_health(&s).unwrap_err();
    assert!(e.contains(&format!("open-boundary buffer particle {i} entered a wall")), "{e}");
}

/// The corrected shifted temperature (`numerics.shifting_temperature = "corrected"`) acts on
/// fluid particles only: a buffer particle has no shift and no temperature range (its rates are
/// cleared), and the fluid entering through the inflow must keep the inflow's temperature. The
/// potential-flow cylinder (heat, inflow at 300, body at 1000) at D/Δx = 5 to t = 1: every
/// temperature stays within [300, 1000].
#[test]
fn corrected_shifted_temperature_leaves_the_buffers_alone() {
    let mut c = shipped("heated_cylinder_potential");
    c.numerics.dx = 0.2;
    c.numerics.shifting_temperature = thermosph::case::ShiftedTemperature::Corrected;
    c.output.t_end = 1.0;
    let dir = tempfile::tempdir().unwrap();
    let rep = thermosph::run::run(&c, &opts(&dir)).unwrap();
    let v = rep.summary.metrics.heat.expect("heat metrics").max_temperature_bound_violation;
    assert!(v < 1e-9, "temperatures left [300, 1000] by {v}");
}

/// The buffers are refilled and trimmed only when the neighbour lists are rebuilt (module
/// open). At the start of every step, after the particles changed kind at the interfaces, each
/// inflow row must still be one lattice row (spacing Δx, the first particle within Δx of the
/// interface) reaching at least 2h − Δx deep, so that it fills the support of the fluid next to
/// it; every outflow particle past the buffer's far end must be outside the support of all
/// fluid; the mass counters must match the fluid mass exactly.
#[test]
fn buffers_between_refills_cover_the_support() {
    // the midpoint rule at cfl 0.25: its lists last two or more steps, so the deferred states
    // occur (at the shipped cfl 0.75 the particles move 0.07 h per step, and the lists, of skin
    // 0.1 h, are rebuilt at every step)
    let mut case = shipped("uniform_stream");
    case.numerics.integrator = thermosph::case::TimeIntegration::Midpoint;
    case.numerics.cfl = 0.25;
    let mut s = Scene::new(&case).unwrap();
    let mut sc = Scheme::new(&s);
    let mut integ = Integrator::default();
    let (dx, h, w) = (s.dx, s.kernel.h, case.domain.width);
    let ny = (case.domain.height / dx).round() as usize;
    let (layers, depth) = (case.buffer_layers(0), case.buffer_layers(1) as f64 * dx);
    let fluid_mass = |s: &Scene| (0..s.fluid.len()).filter(|&i| s.fluid.kind[i] == Kind::Fluid as u8).map(|i| s.fluid.mass[i]).sum::<f64>();
    let m0 = fluid_mass(&s);
    let (mut short_rows, mut past_end, mut steps) = (0, 0, 0);
    let mut rows: Vec<Vec<f64>> = vec![Vec::new(); ny];
    while s.t < 1.0 {
        let dt = integ.prepare(&mut s, &mut sc).unwrap();
        let f = &s.fluid;
        rows.iter_mut().for_each(|r| r.clear());
        let mut beyond = Vec::new();
        for i in (0..f.len()).filter(|&i| f.kind[i] == Kind::Buffer as u8) {
            if f.x[i] < 0.0 {
                rows[(f.y[i] / dx - 0.5).round() as usize].push(-f.x[i]);
            } else if f.x[i] - w > depth {
                beyond.push(i);
            }
        }
        for (j, r) in rows.iter_mut().enumerate() {
            r.sort_by(|a, b| a.partial_cmp(b).unwrap());
            assert!(r[0] >= 0.0 && r[0] < dx, "t = {}: row {j} starts {} Δx upstream", s.t, r[0] / dx);
            for p in r.windows(2) {
                assert!((p[1] - p[0] - dx).abs() < 1e-9 * dx, "t = {}: row {j} spaced {} Δx", s.t, (p[1] - p[0]) / dx);
            }
            assert!(r[r.len() - 1] >= 2.0 * h - dx - 1e-9 * dx, "t = {}: row {j} reaches only {} Δx", s.t, r[r.len() - 1] / dx);
            short_rows += (r.len() < layers) as usize;
        }
        past_end += !beyond.is_empty() as usize;
        for i in (0..f.len()).filter(|&i| f.kind[i] == Kind::Fluid as u8) {
            for &b in &beyond {
                let r = (f.x[i] - f.x[b]).hypot(f.y[i] - f.y[b]);
                assert!(r >= 2.0 * h, "t = {}: fluid {i} sees the outflow particle {b} past the end at {} h", s.t, r / h);
            }
        }
        let ob = s.open.as_ref().unwrap();
        let m = fluid_mass(&s);
        assert!((m - m0 - (ob.mass_in - ob.mass_out)).abs() < 1e-12 * m0, "t = {}: fluid mass {m} − {m0} ≠ in − out", s.t);
        integ.step(&mut s, &mut sc, dt).unwrap();
        steps += 1;
    }
    eprintln!("{steps} steps, {} list builds; step starts with rows awaiting their refill: {short_rows} (row·steps), with particles past the outflow's end: {past_end}", sc.lists.builds);
    // the deferred states were met
    assert!(short_rows > 0 && past_end > 0, "rows {short_rows}, past the end {past_end}");
}
