//! Unit checks of the stabilising terms of the scheme (SPEC §1): the δ-term (eqs. 8–9, with
//! the diffusive sign), particle shifting (eq. 12), free-surface detection (λ criterion) and
//! the volume relaxation (module `scheme::continuity`).

// The checks index several parallel arrays of one particle set in one loop.
#![allow(clippy::needless_range_loop)]

use thermosph::case::Case;
use thermosph::random::Lcg;
use thermosph::scene::Scene;
use thermosph::scheme::{shifting, Scheme};

/// Steps a scene with the solver's integrator and scheme until t reaches `t_end`.
fn advance(s: &mut Scene, t_end: f64) {
    let mut sc = Scheme::new(s);
    let mut it = thermosph::integrator::Integrator::default();
    while s.t < t_end {
        let dt = it.prepare(s, &mut sc).unwrap();
        it.step(s, &mut sc, dt).unwrap();
    }
}

/// A block of fluid at rest, without gravity, with the given physics switches.
fn block(periodic: bool, physics: &str) -> Scene {
    block_h(periodic, physics, 2.0)
}

/// `block` at the given h/Δx.
fn block_h(periodic: bool, physics: &str, h_over_dx: f64) -> Scene {
    let per = if periodic { "periodic = [\"x\", \"y\"]" } else { "" };
    let text = format!(
        r#"
[case]
name = "block"
[domain]
width = 1.0
height = 1.0
{per}
[[fluid]]
min = [{lo}, {lo}]
max = [{hi}, {hi}]
[material]
rho0 = 1000.0
nu = 1.0e-3
[numerics]
dx = 0.025
h_over_dx = {h_over_dx}
c0 = 10.0
[physics]
{physics}
[output]
t_end = 0.0
interval = 1.0
"#,
        lo = if periodic { 0.0 } else { 0.25 },
        hi = if periodic { 1.0 } else { 0.75 },
    );
    Scene::new(&Case::parse(&text).unwrap()).unwrap()
}

/// Uniform in [−½, ½).
fn lcg(s: &mut Lcg) -> f64 {
    s.next() - 0.5
}

/// dρ/dt of the scene at rest with the terms its case switches on (one term at a time here:
/// the δ-term alone gives δ h c0 D_i, the volume relaxation alone its rate).
fn density_rate(s: &mut Scene) -> Vec<f64> {
    let mut sc = Scheme::new(s);
    sc.evaluate(s, thermosph::scheme::Stage::Start).unwrap();
    sc.rates.iter().map(|r| r.drho).collect()
}

#[test]
fn delta_term_damps_noise() {
    let mut s = block(true, "delta_sph = true");
    let mut seed = Lcg(1);
    let rho0 = s.eos.rho0;
    for i in 0..s.fluid.len() {
        s.fluid.rho[i] = rho0 * (1.0 + 1e-3 * lcg(&mut seed));
        s.fluid.p[i] = s.eos.pressure(s.fluid.rho[i]);
    }
    let mean = s.fluid.rho.iter().sum::<f64>() / s.fluid.len() as f64;
    let var = |r: &[f64]| r.iter().map(|x| (x - mean).powi(2)).sum::<f64>();
    let d = density_rate(&mut s);
    // d/dt Σ(ρ − ρ̄)² = 2 Σ (ρ − ρ̄) dρ/dt < 0: the term is diffusive (SPEC §1 sign)
    let production: f64 = s.fluid.rho.iter().zip(&d).map(|(r, dr)| (r - mean) * dr).sum();
    assert!(production < 0.0, "the δ-term must dissipate density noise, got {production}");
    // an explicit step of a tenth of the diffusive limit lowers the variance
    let dt = 0.1 * s.dx * s.dx / (s.case.numerics.delta * s.kernel.h * s.eos.c0);
    let after: Vec<f64> = s.fluid.rho.iter().zip(&d).map(|(r, dr)| r + dt * dr).collect();
    let (v0, v1) = (var(&s.fluid.rho), var(&after));
    assert!(v1 < 0.9 * v0, "variance {v0:e} → {v1:e}");
}

#[test]
fn delta_term_vanishes_for_a_linear_field() {
    let mut s = block(false, "delta_sph = true");
    let rho0 = s.eos.rho0;
    for i in 0..s.fluid.len() {
        s.fluid.rho[i] = rho0 * (1.0 + 0.01 * s.fluid.x[i] - 0.02 * s.fluid.y[i]);
        s.fluid.p[i] = s.eos.pressure(s.fluid.rho[i]);
    }
    let d = density_rate(&mut s);
    let scale = s.case.numerics.delta * s.kernel.h * s.eos.c0 * rho0 * 0.02 / s.kernel.h;
    // ψ_ij vanishes with the renormalised gradient, at the block's edges as well
    let worst = d.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(worst < 1e-9 * scale, "largest δ-rate {worst:e} (scale {scale:e})");
}

/// dρ/dt of a periodic lattice at rest with the volume relaxation alone, with every density
/// set to `rho` and every mass to `mass_factor · ρ0 Δx²`.
fn relaxation_rate(rho: f64, mass_factor: f64) -> (Scene, Vec<f64>) {
    let mut s = block(true, "volume_relaxation = true");
    let m = mass_factor * s.eos.rho0 * s.dx * s.dx;
    for i in 0..s.fluid.len() {
        s.fluid.rho[i] = rho;
        s.fluid.p[i] = s.eos.pressure(rho);
        s.fluid.mass[i] = m;
    }
    let d = density_rate(&mut s);
    (s, d)
}

#[test]
fn volume_relaxation_is_zero_where_volumes_fill_the_space() {
    // any uniform density whose volumes m/ρ are the lattice cells: Γ_i = Γ0 exactly
    for f in [1.0, 1.03] {
        let (s, d) = relaxation_rate(f * 1000.0, f);
        let worst = d.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let scale = s.eos.rho0 * s.eos.c0 / s.kernel.h;
        assert!(worst < 1e-12 * scale, "ρ = {f} ρ0: largest rate {worst:e}");
    }
}

#[test]
fn volume_relaxation_lowers_the_density_of_volumes_too_small() {
    let n = &block(true, "").case.numerics;
    let (tau, tol) = (n.volume_relaxation_time, n.volume_tolerance);
    // ρ = 1.03 ρ0 at the mass of ρ0 cells: V = m/ρ, Γ_i = Γ0/1.03, ε = 1/1.03 − 1
    let rho = 1.03 * 1000.0;
    let (s, d) = relaxation_rate(rho, 1.0);
    let e: f64 = 1.0 / 1.03 - 1.0;
    let exact = rho * -(e.abs() - tol) * s.eos.c0 / (tau * s.kernel.h);
    for x in &d {
        assert!((x - exact).abs() < 1e-9 * exact.abs(), "rate {x:e}, exact {exact:e}");
    }
    // inside the tolerance nothing happens: ε = 1/1.004 − 1
    let (_, d) = relaxation_rate(1.004 * 1000.0, 1.0);
    assert!(d.iter().all(|&x| x == 0.0), "a mismatch within the tolerance {tol} must be left alone");
}

/// Shifting displacement of eq. 12 at the midpoint evaluation, for a flow speed U.
fn shifts(s: &mut Scene, u: f64) -> Vec<[f64; 2]> {
    let mut sc = Scheme::new(s);
    sc.evaluate(s, thermosph::scheme::Stage::Start).unwrap();
    sc.evaluate(s, thermosph::scheme::Stage::Midpoint).unwrap();
    let h = s.kernel.h;
    let scale = shifting::coefficient(sc.shift_cfl, u / s.eos.c0, h, sc.shift_limit);
    (0..s.fluid.len())
        .map(|i| shifting::displacement(sc.rates[i].shift, scale, sc.fs_region.get(i).copied().unwrap_or(false), sc.geo[i].gamma < shifting::ISOLATED_KERNEL_SUM, sc.geo[i].normal))
        .collect()
}

#[test]
fn shifting_keeps_a_regular_lattice_and_spreads_a_clump() {
    let mut s = block(true, "shifting = true");
    let d = shifts(&mut s, 1.0);
    let worst = d.iter().map(|v| v[0].hypot(v[1])).fold(0.0, f64::max);
    assert!(worst < 1e-12 * s.dx, "a regular lattice moved by {worst:e}");
    // clump: move particle 0's neighbour to half a spacing from it
    let i = s.fluid.len() / 2 + 20;
    let (xi, yi) = (s.fluid.x[i], s.fluid.y[i]);
    let j = (0..s.fluid.len()).find(|&j| (s.fluid.x[j] - xi - s.dx).abs() < 1e-9 && (s.fluid.y[j] - yi).abs() < 1e-9).unwrap();
    s.fluid.x[j] = xi + 0.5 * s.dx;
    let d = shifts(&mut s, 1.0);
    let gap0 = s.fluid.x[j] - s.fluid.x[i];
    let gap1 = (s.fluid.x[j] + d[j][0]) - (s.fluid.x[i] + d[i][0]);
    assert!(d[i][0] < 0.0 && d[j][0] > 0.0, "the pair must move apart: {:?} {:?}", d[i], d[j]);
    assert!(gap1 > gap0, "gap {gap0} → {gap1}");
    // the shift stays a small fraction of the spacing
    assert!(d[i][0].abs() < 0.5 * s.dx);
}

#[test]
fn free_surface_flags_the_edge_of_a_block_only() {
    let mut s = block(false, "free_surface = true");
    let mut sc = Scheme::new(&s);
    sc.evaluate(&mut s, thermosph::scheme::Stage::Start).unwrap();
    let (lo, hi) = (0.25, 0.75);
    let dx = s.dx;
    let mut missed = 0;
    let mut wrong = 0;
    for i in 0..s.fluid.len() {
        let (x, y) = (s.fluid.x[i], s.fluid.y[i]);
        let depth = (x - lo).min(hi - x).min(y - lo).min(hi - y);
        if depth < 0.5 * dx + 1e-9 && !sc.surface[i] {
            missed += 1;
        }
        if depth > 2.0 * s.kernel.h && sc.surface[i] {
            wrong += 1;
        }
        // F_s: within 2h of the surface, and nothing deeper
        if depth > 2.0 * s.kernel.h + dx {
            assert!(!sc.fs_region[i], "F_s reaches ({x}, {y})");
        }
    }
    assert_eq!(missed, 0, "outer-row particles not flagged");
    assert_eq!(wrong, 0, "interior particles flagged as surface");
}

/// The wall guard of shifting removes the part of a shift into a wall and keeps the rest.
#[test]
fn shifting_wall_guard_removes_only_the_inward_part() {
    use thermosph::scheme::shifting::guard_wall;
    let n = [0.0, 1.0]; // floor: inward normal up
    assert_eq!(guard_wall([0.3, -0.2], n), [0.3, 0.0]);
    assert_eq!(guard_wall([0.3, 0.2], n), [0.3, 0.2]);
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let d = guard_wall([1.0, 0.0], [-s, -s]);
    assert!((d[0] * -s + d[1] * -s).abs() < 1e-15 && (d[0] - 0.5).abs() < 1e-15);
}

/// In a corner the guard acts against both walls (`guard_walls`): into both, no shift; into one,
/// the part along it stays; in F_s (`hold`) a shift into either goes whole. Where two walls
/// meet at an acute angle, a shift guarded against one and then the other may point into the
/// first again: it goes.
#[test]
fn shifting_wall_guard_in_a_corner_acts_against_both_walls() {
    use thermosph::scheme::shifting::{guard_wall, guard_walls};
    let corner = [[0.0, 1.0], [1.0, 0.0]]; // floor and left wall
    assert_eq!(guard_walls([-0.3, -0.2], corner.into_iter(), false), [0.0, 0.0]);
    assert_eq!(guard_walls([-0.3, 0.2], corner.into_iter(), false), [0.0, 0.2]);
    assert_eq!(guard_walls([0.3, 0.2], corner.into_iter(), false), [0.3, 0.2]);
    assert_eq!(guard_walls([-0.3, 0.2], corner.into_iter(), true), [0.0, 0.0]);
    assert_eq!(guard_walls([0.3, 0.2], corner.into_iter(), true), [0.3, 0.2]);
    // no wall within reach: the shift stays
    assert_eq!(guard_walls([-0.3, -0.2], std::iter::empty(), false), [-0.3, -0.2]);
    // a floor and a wall leaning over it at 53° (normal (−0.8, −0.6)): (1, 0.1) into the
    // second, guarded against it, points into the floor
    let wedge = [[0.0, 1.0], [-0.8, -0.6]];
    assert_eq!(guard_walls([1.0, 0.1], wedge.into_iter(), false), [0.0, 0.0]);
    // one curved surface (a body's normal, unit to round-off): the guard against it alone, never
    // a shift dropped for the round-off its removal leaves
    let mut kept = 0;
    for k in 0..1000 {
        let a = 0.00628 * k as f64;
        let n = [a.cos(), a.sin()];
        let d = [-0.3 * n[0] + 0.2 * n[1], -0.3 * n[1] - 0.2 * n[0]];
        assert_eq!(guard_walls(d, std::iter::once(n), false), guard_wall(d, n), "angle {a}");
        // and with a second wall it is not the round-off that drops it: the floor, when the
        // guarded shift points up
        let g = guard_wall(d, n);
        if n[1] > 0.1 && g[1] > 1e-3 {
            assert_eq!(guard_walls(d, [n, [0.0, 1.0]].into_iter(), false), g, "angle {a}");
            kept += 1;
        }
    }
    assert!(kept > 100, "{kept} shifts along a body and off a floor");
}

/// In F_s the guard drops a shift into the wall whole: the shift is tangent to the surface, and
/// its part along the wall would move the particle off the surface.
#[test]
fn shifting_wall_guard_at_the_surface_drops_a_shift_into_the_wall() {
    use thermosph::scheme::shifting::guard_wall_at_surface;
    let n = [1.0, 0.0]; // left wall: inward normal +x
                        // the surface falls away from the wall at 30°: its tangent towards the wall points up-left
    let t = [-(30f64.to_radians().cos()), 30f64.to_radians().sin()];
    assert_eq!(guard_wall_at_surface([0.1 * t[0], 0.1 * t[1]], n), [0.0, 0.0]);
    // away from the wall, or along it, the shift stays
    assert_eq!(guard_wall_at_surface([-0.1 * t[0], -0.1 * t[1]], n), [-0.1 * t[0], -0.1 * t[1]]);
    assert_eq!(guard_wall_at_surface([0.0, 0.2], n), [0.0, 0.2]);
}

/// At a contact line, `contact_line_shift = "hold"` keeps the free surface's particles on the
/// surface: PySPH's column (1.03 m × 2.03 m, `dam_break_pysph` with the column PySPH lays out,
/// h = 2Δx) draining along the left wall, at t = 0.2 s. With `"slide"` (the shipped guard) the
/// wall's column of particles stands 1.06Δx (Δx = 0.06) and 1.35Δx (Δx = 0.045) above the next
/// two columns; with `"hold"` the surface there is level within half a spacing.
#[test]
fn shifting_holding_the_contact_line_does_not_climb_the_wall() {
    use thermosph::case::ContactLineShift;
    use thermosph::run::{run_observed, RunOptions};
    for (mode, dx, lo, hi) in [(ContactLineShift::Hold, 0.06, -0.5, 0.5), (ContactLineShift::Hold, 0.045, -0.5, 0.5), (ContactLineShift::Slide, 0.06, 0.9, 2.0)] {
        let mut c = Case::parse(thermosph::cases::shipped("dam_break_pysph").unwrap()).unwrap();
        c.fluid[0].max = [1.03, 2.03];
        c.numerics.dx = dx;
        c.numerics.h_over_dx = 2.0;
        c.numerics.contact_line_shift = mode;
        c.output.t_end = 0.2;
        c.output.frame_every = 0;
        c.validate().unwrap();
        let tmp = tempfile::tempdir().unwrap();
        let opts = RunOptions { out: tmp.path().join("run"), progress: false, overwrite: false };
        // highest fluid particle in the wall's column (x < Δx) and in the next two
        let mut tops = [f64::NAN; 2];
        run_observed(&c, &opts, &mut |s, _| {
            if (s.t - 0.2).abs() < 1e-9 {
                let f = &s.fluid;
                let top = |lo: f64, hi: f64| (0..f.x.len()).filter(|&i| f.kind[i] == 0 && f.x[i] > lo && f.x[i] < hi).map(|i| f.y[i]).fold(f64::MIN, f64::max);
                tops = [top(0.0, dx), top(dx, 3.0 * dx)];
            }
        })
        .unwrap();
        let ridge = (tops[0] - tops[1]) / dx;
        assert!(tops[1] > 1.5 && ridge > lo && ridge < hi, "{mode:?}, Δx = {dx}: the wall's column stands {ridge:.2}Δx above the next ({tops:?})");
    }
}

/// One time step of a periodic lattice translating at U = Ma c0 with the displacement mode
/// ε (−1)^row ŷ (wave vector (0, π/Δx), the stiffest lattice mode at h = 1.3Δx): returns the
/// mode's amplitude after the step over ε, and the scheme's shift coefficient limit.
/// Only shifting is on, so the step is the translation plus the shift of `Integrator::step`.
fn lattice_mode_after_one_step(h_over_dx: f64, mach: f64) -> (f64, f64, Scene) {
    let mut s = block_h(true, "shifting = true", h_over_dx);
    let (dx, eps) = (s.dx, 1e-4 * s.dx);
    let u = mach * s.eos.c0;
    let row = |y: f64| ((y / dx - 0.5).round() as i64).rem_euclid(2) as f64 * 2.0 - 1.0;
    let y0: Vec<f64> = s.fluid.y.clone();
    for i in 0..s.fluid.len() {
        s.fluid.y[i] += eps * row(y0[i]);
        s.fluid.vx[i] = u;
    }
    let x0 = s.fluid.x.clone();
    let mut sc = Scheme::new(&s);
    let mut integ = thermosph::integrator::Integrator::default();
    let dt = integ.prepare(&mut s, &mut sc).unwrap();
    integ.step(&mut s, &mut sc, dt).unwrap();
    let l = 1.0; // the period
    let mut amp = 0.0;
    for i in 0..s.fluid.len() {
        // the lattice moved by U dt in x; the mode is the y offset from the row's lattice height
        let mut ddx = s.fluid.x[i] - x0[i] - u * dt;
        ddx -= l * (ddx / l).round();
        assert!(ddx.abs() < 1e-3 * eps, "the mode moved a particle sideways by {ddx:e}");
        let mut dy = s.fluid.y[i] - y0[i];
        dy -= l * (dy / l).round();
        amp += dy * row(y0[i]);
    }
    (amp / (s.fluid.len() as f64 * eps), sc.shift_limit, s)
}

/// The shift coefficient limit (`shifting::coefficient_limit`) is the inverse stiffness of the
/// solver's own shifting step: the lattice mode of wave vector (0, π/Δx), measured through a
/// whole `Integrator::step`, is multiplied by 1 − s λ with λ the stiffness the limit is made
/// from. At h = 1.3Δx and U_max/c0 = 0.14 (the dam breaks of PySPH and SPHinXsys) the
/// unlimited coefficient 1.5·0.14·4h² gives a factor below −1 — the mode grows, the
/// instability that drove their particles through the walls — and the limited one removes
/// the mode without overshooting. At h = 2Δx and U_max/c0 = 0.1 the limit is not reached.
#[test]
fn shifting_limit_keeps_the_stiffest_lattice_mode_from_overshooting() {
    let (g, limit, s) = lattice_mode_after_one_step(1.3, 0.14);
    let (h, dx) = (s.kernel.h, s.dx);
    let raw = s.case.shift_cfl() * 0.14 * 4.0 * h * h;
    assert!(raw > limit, "the case must exercise the limit: {raw:e} ≤ {limit:e}");
    // measured stiffness of the mode under the limited coefficient
    let lam = (1.0 - g) / limit;
    let predicted = shifting::lattice_stiffness(&s.kernel, dx);
    eprintln!("h = 1.3Δx: limit {:.4} Δx², stiffness measured {:.4}/Δx², predicted {:.4}/Δx², factor {g:.4}, unlimited {:.4}", limit / (dx * dx), lam * dx * dx, predicted * dx * dx, 1.0 - raw * lam);
    assert!((lam / predicted - 1.0).abs() < 1e-3, "measured {lam:e}, predicted {predicted:e}");
    assert!(1.0 - raw * lam < -1.0, "unlimited, the mode must grow (the reproducer): factor {}", 1.0 - raw * lam);
    assert!((0.0..1.0).contains(&(g + 1e-3)), "limited, the mode decays without overshoot: factor {g}");
    // at h = 2Δx, Ma = 0.1 the coefficient is the unlimited one and the mode decays
    let (g2, limit2, s2) = lattice_mode_after_one_step(2.0, 0.1);
    let h2 = s2.kernel.h;
    let raw2 = s2.case.shift_cfl() * 0.1 * 4.0 * h2 * h2;
    assert!(raw2 < limit2, "h = 2Δx, Ma = 0.1 must stay below the limit: {raw2:e} ≥ {limit2:e}");
    assert!(g2 > 0.0 && g2 < 1.0, "h = 2Δx: factor {g2}");
}

/// The limit's values at the two supports in use: 1/λ = 0.667 Δx² at h = 1.3Δx and
/// 2.706 Δx² at h = 2Δx (Wendland C2, R = 0.2, n = 4; the numbers of the module doc), and it
/// scales as Δx².
#[test]
fn shifting_limit_values() {
    use thermosph::kernel::Kernel;
    for (hdx, want) in [(1.3, 0.667), (2.0, 2.706)] {
        for dx in [0.01, 0.5] {
            let l = shifting::coefficient_limit(&Kernel::new(hdx * dx), dx) / (dx * dx);
            assert!((l - want).abs() < 5e-4, "h = {hdx}Δx, Δx = {dx}: {l}");
        }
    }
}

/// A jittered block translating at U = 0.07 c0 with the linear temperature T = 300 + 50x + 20y
/// and only shifting and (negligible) conduction on: after one `Integrator::step` each
/// particle has been shifted by d (its displacement less U dt). With
/// `numerics.shifting_temperature = "corrected"` its temperature is the linear field at the
/// shifted position, T_old + ∇T·d, to round-off — the renormalised gradient is exact for a
/// linear field (inside the block, where the shifted position lies among the neighbours; at
/// its edges the value is bounded); carried (the default), it keeps T_old, an error of ∇T·d.
/// At a step of 700 K the corrected values stay within the step's range. With `"isothermal"`
/// the temperature is carried and the shift loses its component along ∇T.
#[test]
fn shifted_temperature_follows_a_linear_field_when_corrected() {
    let text = |mode: &str| {
        format!(
            r#"
[case]
name = "shifted_block"
[domain]
width = 1.0
height = 1.0
[[fluid]]
min = [0.25, 0.25]
max = [0.75, 0.75]
velocity = [1.4, 0.0]
temperature = 300.0
[material]
rho0 = 1000.0
nu = 0.0
cp = 1.0
conductivity = 1.0e-12
gravity = [0.0, 0.0]
[numerics]
dx = 0.025
h_over_dx = 2.0
c0 = 20.0
shifting_temperature = "{mode}"
[physics]
shifting = true
heat = true
[output]
t_end = 0.0
interval = 1.0
"#
        )
    };
    let lin = |x: f64, y: f64| 300.0 + 50.0 * x + 20.0 * y;
    // the block jittered by ±0.05Δx (seeded), `field` as its temperature, one step: the scene
    // after it, and the positions and temperatures before it
    let one_step = |mode: &str, seed: u64, field: &dyn Fn(f64, f64) -> f64| {
        let mut s = Scene::new(&Case::parse(&text(mode)).unwrap()).unwrap();
        let mut seed = Lcg(seed);
        let dx = s.dx;
        for i in 0..s.fluid.len() {
            s.fluid.x[i] += 0.1 * dx * lcg(&mut seed);
            s.fluid.y[i] += 0.1 * dx * lcg(&mut seed);
            s.fluid.temperature.as_mut().unwrap()[i] = field(s.fluid.x[i], s.fluid.y[i]);
        }
        let (x0, y0, t0) = (s.fluid.x.clone(), s.fluid.y.clone(), s.fluid.temperature.clone().unwrap());
        let mut sc = Scheme::new(&s);
        let mut integ = thermosph::integrator::Integrator::default();
        let dt = integ.prepare(&mut s, &mut sc).unwrap();
        integ.step(&mut s, &mut sc, dt).unwrap();
        (s, x0, y0, t0, dt)
    };
    // a step of 700 K across x = 0.5: the corrected temperatures stay within [300, 1000] K
    // (the bound of `shifting::corrected_temperature`), and the correction acts
    {
        let (s, _, _, t0, _) = one_step("corrected", 11, &|x, _| if x < 0.5 { 1000.0 } else { 300.0 });
        let t1 = s.fluid.temperature.as_ref().unwrap();
        let (lo, hi) = t1.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, &t| (a.0.min(t), a.1.max(t)));
        let changed = t1.iter().zip(&t0).filter(|(a, b)| (*a - *b).abs() > 1.0).count();
        eprintln!("step: corrected temperatures in [{lo:.3}, {hi:.3}] K, {changed} changed by more than 1 K");
        assert!(lo >= 300.0 - 1e-9 && hi <= 1000.0 + 1e-9, "outside the step's range: [{lo}, {hi}]");
        assert!(changed > 0, "the correction must act at the step");
    }
    for (mode, corrected) in [("corrected", true), ("carried", false)] {
        let (s, x0, y0, t0, dt) = one_step(mode, 7, &lin);
        let t1 = s.fluid.temperature.as_ref().unwrap();
        let (mut worst, mut largest_shift_error) = (0.0f64, 0.0f64);
        let h = s.kernel.h;
        for i in 0..s.fluid.len() {
            // the block's edges (no free-surface treatment here) are shifted outwards, beyond
            // their neighbours: there the bound holds the value, as the step above checks
            let depth = (x0[i] - 0.25).min(0.75 - x0[i]).min(y0[i] - 0.25).min(0.75 - y0[i]);
            if depth < 2.0 * h {
                continue;
            }
            let d = [s.fluid.x[i] - x0[i] - 1.4 * dt, s.fluid.y[i] - y0[i]];
            let want = lin(x0[i] + d[0], y0[i] + d[1]);
            let got = if corrected { t1[i] } else { t0[i] };
            worst = worst.max((t1[i] - if corrected { want } else { t0[i] }).abs());
            largest_shift_error = largest_shift_error.max((got - want).abs());
        }
        eprintln!("{mode}: largest |T − T(x + d)| {largest_shift_error:.3e} K, departure from the mode's own rule {worst:.3e} K");
        assert!(worst < 1e-9, "{mode}: {worst:e} K");
        if !corrected {
            assert!(largest_shift_error > 1e-3, "the jitter must make shifts that matter: {largest_shift_error:e}");
        }
    } // "isothermal": the same shift less its component along ∇T = (50, 20) (the case's span is
      // 0, so the weight is 1): the carried temperature is the field at the new position, and the
      // tangential part of the shift is the carried run's
    let (sc_, x0, y0, _, dt) = one_step("carried", 7, &lin);
    let (si, _, _, ti0, _) = one_step("isothermal", 7, &lin);
    let n = [50.0 / 2900f64.sqrt(), 20.0 / 2900f64.sqrt()];
    let (mut worst_t, mut worst_d, mut moved) = (0.0f64, 0.0f64, 0.0f64);
    let h = si.kernel.h;
    for i in 0..si.fluid.len() {
        let depth = (x0[i] - 0.25).min(0.75 - x0[i]).min(y0[i] - 0.25).min(0.75 - y0[i]);
        if depth < 2.0 * h {
            continue;
        }
        let dc = [sc_.fluid.x[i] - x0[i] - 1.4 * dt, sc_.fluid.y[i] - y0[i]];
        let di = [si.fluid.x[i] - x0[i] - 1.4 * dt, si.fluid.y[i] - y0[i]];
        let dn = dc[0] * n[0] + dc[1] * n[1];
        worst_d = worst_d.max((di[0] - (dc[0] - dn * n[0])).abs().max((di[1] - (dc[1] - dn * n[1])).abs()));
        worst_t = worst_t.max((si.fluid.temperature.as_ref().unwrap()[i] - lin(si.fluid.x[i] - 1.4 * dt, si.fluid.y[i])).abs());
        assert_eq!(si.fluid.temperature.as_ref().unwrap()[i], ti0[i], "isothermal: the temperature is carried");
        moved = moved.max(di[0].hypot(di[1]));
    }
    eprintln!("isothermal: largest |T − T(x + d)| {worst_t:.3e} K, shift against the carried one's tangential part {worst_d:.3e}, largest shift {:.3e} Δx", moved / si.dx);
    assert!(worst_t < 1e-9, "isothermal: {worst_t:e} K");
    assert!(worst_d < 1e-12 * si.dx, "isothermal shift: {worst_d:e}");
    assert!(moved > 1e-3 * si.dx, "the particles must still be shifted: {moved:e}");
}

/// `shifting::along_isotherms`, the function the isothermal shift calls: the component along
/// ∇T goes with the weight |∇T|²/(|∇T|² + g²); next to a wall the shift keeps its normal part
/// (the push off the wall), and only that.
#[test]
fn isothermal_shift_keeps_the_push_off_a_wall() {
    let d = [0.3, 0.5];
    let grad = [0.0, 100.0];
    let close = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs() < 1e-15 && (a[1] - b[1]).abs() < 1e-15;
    assert!(close(shifting::along_isotherms(d, grad, 0.0, std::iter::empty()), [0.3, 0.0]));
    // g = |∇T|: half the component along ∇T goes
    assert!(close(shifting::along_isotherms(d, grad, 100.0, std::iter::empty()), [0.3, 0.25]));
    // a wall below (normal +y, along ∇T): the push off it stays
    assert!(close(shifting::along_isotherms(d, grad, 0.0, std::iter::once([0.0, 1.0])), d));
    // a wall to the left (normal +x, across ∇T): the component along ∇T still goes
    assert!(close(shifting::along_isotherms(d, grad, 0.0, std::iter::once([1.0, 0.0])), [0.3, 0.0]));
    // no gradient, no change
    assert!(close(shifting::along_isotherms(d, [0.0, 0.0], 1.0, std::iter::empty()), d));
    // in the corner of the floor and a right wall (normal −x) both pushes off stay
    let walls = [[0.0, 1.0], [-1.0, 0.0]];
    assert!(close(shifting::along_isotherms([-0.3, 0.5], grad, 0.0, walls.into_iter()), [-0.3, 0.5]));
}

// ---------------------------------------------------------------------------------------------
// Artificial viscosity, eqs. 10–11, through the term the scheme composes
// ---------------------------------------------------------------------------------------------

mod artificial_viscosity {
    use thermosph::kernel::Kernel;
    use thermosph::scheme::loads::Load;
    use thermosph::scheme::momentum::ArtificialViscosity;
    use thermosph::scheme::pair::{FluidSide, GhostSide, Pair, PairTerm, Particle, Sums};

    const ALPHA: f64 = 0.03;
    const C0: f64 = 20.0;
    const RHO0: f64 = 1000.0;

    fn particle(i: usize, rho: f64, u: [f64; 2], mass: f64, fs: bool) -> Particle {
        Particle { i, rho, inv_rho: 1.0 / rho, p: 0.0, u, mass, fs }
    }

    /// The acceleration the term gives i from j (fluid pair), `(dx, dy) = r_i − r_j`.
    fn fluid_pair(av: &ArtificialViscosity, k: &Kernel, i: &Particle, j: &Particle, r: [f64; 2]) -> [f64; 2] {
        let side = FluidSide { u: j.u, p: 0.0, vol: j.mass / j.rho, rho: j.rho, grad_rho: [0.0; 2], fs: j.fs };
        let mut s = Sums::default();
        let pair = Pair::new(k, k.eta2(), r[0], r[1], r[0] * r[0] + r[1] * r[1]);
        av.fluid(i, &av.own(i), j.i, &side, &pair, &mut s);
        [s.rates.ax, s.rates.ay]
    }

    /// Eq. 10–11 by hand: `(α c0 h ρ0/ρ_i) π_ij ∇_i W_ij V_j`, `π_ij = (u_j − u_i)·(r_j − r_i)/(r² + η²)`.
    fn formula(k: &Kernel, i: &Particle, j: &Particle, r: [f64; 2]) -> [f64; 2] {
        let r2 = r[0] * r[0] + r[1] * r[1];
        let gf = k.grad_factor(r2.sqrt());
        let pi = -((j.u[0] - i.u[0]) * r[0] + (j.u[1] - i.u[1]) * r[1]) / (r2 + k.eta2());
        let c = ALPHA * C0 * k.h * RHO0 / i.rho * pi * gf * j.mass / j.rho;
        [c * r[0], c * r[1]]
    }

    fn setup() -> (Kernel, ArtificialViscosity) {
        let k = Kernel::new(0.02);
        (k, ArtificialViscosity { base: ALPHA * C0 * k.h * RHO0, eta2: k.eta2(), normal: false })
    }

    /// A fluid pair: the formula of eqs. 10–11 where i or j is in F_s and zero where neither is;
    /// equal and opposite forces (momentum kept); and the pair's power Σ m u·a equal to
    /// `α c0 h ρ0 V_i V_j gf ((u_i − u_j)·r_ij)²/(r² + η²)` ≤ 0 — it removes kinetic energy,
    /// on approaching and receding pairs alike (SPEC's form has no switch on fluid pairs).
    #[test]
    fn fluid_pairs_follow_the_formula_and_dissipate() {
        let (k, av) = setup();
        let r = [0.013, -0.007]; // r_i − r_j
        for (ui, uj) in [([0.4, 0.1], [-0.6, 0.3]), ([-0.4, 0.1], [0.6, -0.3])] {
            let approaching = (uj[0] - ui[0]) * r[0] + (uj[1] - ui[1]) * r[1] > 0.0;
            let (vi, vj) = (4.1e-4, 3.9e-4);
            for (fs_i, fs_j) in [(true, false), (false, true), (false, false)] {
                let i = particle(0, 1003.0, ui, 1003.0 * vi, fs_i);
                let j = particle(1, 998.0, uj, 998.0 * vj, fs_j);
                let ai = fluid_pair(&av, &k, &i, &j, r);
                let aj = fluid_pair(&av, &k, &j, &i, [-r[0], -r[1]]);
                if !fs_i && !fs_j {
                    assert_eq!((ai, aj), ([0.0; 2], [0.0; 2]), "AV acts away from F_s");
                    continue;
                }
                let want = formula(&k, &i, &j, r);
                for c in 0..2 {
                    assert!((ai[c] - want[c]).abs() <= 1e-12 * want[c].abs(), "a_i {ai:?} against the formula {want:?}");
                    assert!((i.mass * ai[c] + j.mass * aj[c]).abs() <= 1e-12 * (i.mass * ai[c]).abs(), "forces not opposite: {ai:?} {aj:?}");
                }
                let power = i.mass * (ui[0] * ai[0] + ui[1] * ai[1]) + j.mass * (uj[0] * aj[0] + uj[1] * aj[1]);
                let r2 = r[0] * r[0] + r[1] * r[1];
                let un = (ui[0] - uj[0]) * r[0] + (ui[1] - uj[1]) * r[1];
                let expected = ALPHA * C0 * k.h * RHO0 * vi * vj * k.grad_factor(r2.sqrt()) * un * un / (r2 + k.eta2());
                assert!(power < 0.0 && (power - expected).abs() <= 1e-10 * expected.abs(), "power {power} against {expected} (approaching: {approaching})");
            }
        }
    }

    /// A ghost pair: only a particle of F_s approaching the wall (its velocity against the wall's
    /// own) is braked, by the fluid pair's formula, and the ghost's load is the reaction −m_i a_i;
    /// a receding particle, or one outside F_s, gets nothing and leaves no load. `approach` takes
    /// the whole relative velocity, so it also brakes a particle sliding along the wall (it
    /// approaches the ghost ahead of it); `normal` takes its wall-normal part alone, and leaves
    /// the sliding particle alone.
    #[test]
    fn ghost_pairs_act_on_approach_only_and_load_the_wall() {
        let k = Kernel::new(0.02);
        let r = [0.004, 0.011]; // the particle above the ghost
        let n = [0.0, 1.0]; // the floor's normal, into the fluid
        let ghost = GhostSide { u: [0.1, 0.0], p: 0.0, vol: 4.0e-4, rho: 1000.0, u_visc: [0.0; 2], n: [0.0, 1.0] };
        let pair = Pair::new(&k, k.eta2(), r[0], r[1], r[0] * r[0] + r[1] * r[1]);
        for normal in [false, true] {
            let av = ArtificialViscosity { base: ALPHA * C0 * k.h * RHO0, eta2: k.eta2(), normal };
            // approaching with a tangential slip; receding; sliding towards the ghost; approaching
            // outside F_s
            for (u, fs) in [([0.2, -0.5], true), ([0.2, 0.5], true), ([-0.7, 0.0], true), ([0.2, -0.5], false)] {
                let i = particle(0, 1001.0, u, 0.4, fs);
                let (mut s, mut load) = (Sums::default(), Load::default());
                av.ghost(&i, &av.own(&i), 0, &ghost, &pair, &mut s, &mut load);
                let a = [s.rates.ax, s.rates.ay];
                // the velocity j is taken to move with
                let uj = if normal {
                    let w = ((ghost.u[0] - u[0]) * n[0] + (ghost.u[1] - u[1]) * n[1]).max(0.0);
                    [u[0] + w * n[0], u[1] + w * n[1]]
                } else {
                    ghost.u
                };
                let approaching = (uj[0] - u[0]) * r[0] + (uj[1] - u[1]) * r[1] > 0.0;
                if u == [-0.7, 0.0] {
                    assert_eq!(approaching, !normal, "the sliding particle");
                }
                if fs && approaching {
                    let j = particle(1, ghost.rho, uj, ghost.vol * ghost.rho, false);
                    let want = formula(&k, &i, &j, r);
                    for c in 0..2 {
                        assert!((a[c] - want[c]).abs() <= 1e-12 * want[c].abs(), "a {a:?} against {want:?} (normal: {normal})");
                    }
                    // braked: the relative velocity along r loses
                    assert!((a[0] * r[0] + a[1] * r[1]) * ((uj[0] - u[0]) * r[0] + (uj[1] - u[1]) * r[1]) > 0.0, "not braked: {a:?}");
                    assert_eq!([load.fx_viscous, load.fy_viscous], [-i.mass * a[0], -i.mass * a[1]]);
                } else {
                    assert_eq!(a, [0.0; 2], "u = {u:?}, in F_s: {fs}, normal: {normal}");
                    assert_eq!(load, Load::default());
                }
            }
        }
    }
}

/// A layer of water four spacings deep sliding at 1 m/s over a free-slip floor, periodic along
/// it, without gravity or viscosity: every particle is in F_s and the exact answer is the
/// uniform slide. With `numerics.wall_av = "normal"` the artificial viscosity against the floor
/// acts on the normal approach alone and the mean velocity stays 1 m/s; with `"approach"` (the
/// whole velocity against the wall's: a sliding particle approaches the ghosts ahead of it) it
/// brakes the layer like a wall friction of the order of AV's viscosity α c0 h/8: 12% of the
/// speed by t = 0.1 s.
#[test]
fn wall_artificial_viscosity_on_the_normal_part_leaves_a_sliding_layer_alone() {
    let run = |wall_av: &str| {
        let text = format!(
            r#"
[case]
name = "sliding_layer"
[domain]
width = 0.4
height = 0.2
walls = ["bottom"]
periodic = ["x"]
wall_condition = "free_slip"
[[fluid]]
min = [0.0, 0.0]
max = [0.4, 0.04]
velocity = [1.0, 0.0]
[material]
rho0 = 1000.0
nu = 1.0e-6
gravity = [0.0, 0.0]
[numerics]
dx = 0.01
h_over_dx = 2.0
c0 = 20.0
wall_av = "{wall_av}"
[physics]
viscosity = false
artificial_viscosity = true
shifting = false
delta_sph = false
free_surface = true
[output]
t_end = 0.1
interval = 0.1
"#
        );
        let mut s = Scene::new(&Case::parse(&text).unwrap()).unwrap();
        advance(&mut s, 0.1);
        let f = &s.fluid;
        let n = f.len() as f64;
        (f.vx.iter().sum::<f64>() / n, f.vy.iter().sum::<f64>() / n)
    };
    let (normal, approach) = (run("normal"), run("approach"));
    eprintln!("mean velocity at t = 0.1 s: normal {normal:?}, approach {approach:?} m/s");
    assert!((normal.0 - 1.0).abs() < 1e-3, "the layer's slide changed: mean u = {}", normal.0);
    assert!(normal.1.abs() < 1e-3, "the layer moved off the floor: mean v = {}", normal.1);
    assert!(approach.0 < 0.95, "the whole-velocity form no longer brakes the slide: mean u = {}", approach.0);
}

/// Two blocks of water meeting head on at ±1 m/s without gravity or viscosity: the
/// mechanical energy (kinetic + elastic) the artificial viscosity removes. Without it the
/// pair forces of eq. 6 are conservative, so the energy changes by the time integration's error
/// alone; with α = 0.03 (eqs. 10–11: on pairs in F_s) the impact loses more than that, and more
/// again when α is doubled.
#[test]
fn artificial_viscosity_removes_energy_from_colliding_blocks() {
    let run = |alpha: f64| {
        let text = format!(
            r#"
[case]
name = "colliding_blocks"
[domain]
width = 1.0
height = 0.5
[[fluid]]
min = [0.1, 0.15]
max = [0.45, 0.35]
velocity = [1.0, 0.0]
[[fluid]]
min = [0.55, 0.15]
max = [0.9, 0.35]
velocity = [-1.0, 0.0]
[material]
rho0 = 1000.0
nu = 1.0e-6
gravity = [0.0, 0.0]
[numerics]
dx = 0.01
h_over_dx = 2.0
c0 = 20.0
alpha = {alpha}
[physics]
viscosity = false
artificial_viscosity = {av}
shifting = false
delta_sph = false
free_surface = true
[output]
t_end = 0.1
interval = 0.1
"#,
            av = alpha > 0.0
        );
        let mut s = Scene::new(&Case::parse(&text).unwrap()).unwrap();
        let energy = |s: &Scene| {
            let t = thermosph::diagnostics::totals(s);
            t.kinetic_energy + t.elastic_energy
        };
        let e0 = energy(&s);
        advance(&mut s, 0.1);
        (energy(&s) - e0) / e0
    };
    let (off, on, twice) = (run(0.0), run(0.03), run(0.06));
    eprintln!("relative change of mechanical energy to t = 0.1 s: α = 0: {off:.3e}, 0.03: {on:.3e}, 0.06: {twice:.3e}");
    // what AV removes stands out from the energy error of the run without it
    assert!(off - on > off.abs(), "AV removed no energy beyond the integration's error: {on} against {off}");
    assert!(twice < on, "doubling α should remove more: {twice} against {on}");
}
