//! Initialisation from another run (`thermosph run CASE --init-from DIR`, module `remap`):
//! the interpolated state against exact answers, the order of the interpolation, the clock,
//! resuming an initialised run, and the errors.

mod common;
use common::shipped;
use std::path::{Path, PathBuf};
use thermosph::case::Case;
use thermosph::eos::Eos;
use thermosph::kernel::Kernel;
use thermosph::neighbours::CellGrid;
use thermosph::particles::{Kind, Particle, Particles};
use thermosph::remap;
use thermosph::run::{init_from, resume, run, RunOptions};
use thermosph::scene::Scene;

fn opts(dir: &Path) -> RunOptions {
    RunOptions { out: dir.to_path_buf(), progress: false, overwrite: false }
}

fn read(d: &Path, f: &str) -> String {
    std::fs::read_to_string(d.join(f)).unwrap()
}

/// The uniform stream run to `t_end` at its Δx = 0.05 into `dir/src`.
fn source(dir: &Path, t_end: f64) -> (Case, PathBuf) {
    let mut c = shipped("uniform_stream");
    c.output.t_end = t_end;
    let src = dir.join("src");
    run(&c, &opts(&src)).unwrap();
    (c, src)
}

/// The same case at half the spacing and a later t_end.
fn finer(c: &Case, t_end: f64) -> Case {
    let mut f = c.clone();
    f.numerics.dx = 0.5 * c.numerics.dx;
    f.output.t_end = t_end;
    f
}

/// Σ f_j W_j V_j / Σ W_j V_j and the range of f over the source particles within the support of
/// (x, y), by brute force.
fn shepard_near(src: &Particles, field: &[f64], k: &Kernel, x: f64, y: f64) -> (f64, f64, f64) {
    let (mut num, mut den, mut lo, mut hi) = (0.0, 0.0, f64::INFINITY, f64::NEG_INFINITY);
    for j in (0..src.len()).filter(|&j| (src.x[j] - x).hypot(src.y[j] - y) < k.support()) {
        let wv = k.w((src.x[j] - x).hypot(src.y[j] - y)) * src.mass[j] / src.rho[j];
        num += field[j] * wv;
        den += wv;
        (lo, hi) = (lo.min(field[j]), hi.max(field[j]));
    }
    (num / den, lo, hi)
}

/// The stream run briefly at Δx, initialised at Δx/2 (fluid and buffers). (a) As the run left
/// it (acoustic disturbances of 1e-4 in u, 1e-3 in p): every new value is the Shepard mean of
/// the source values in its support (summed here by brute force), so within their range; ρ is
/// eq. 4's and m/ρ the lattice volume (Δx/2)². (b) With the checkpoint's state set to a uniform
/// one unlike the case's initial stream (u = (0.8, 0.1), p = 1.02; positions kept, disordered by
/// the run): exactly that state, ρ = ρ(p) and m = ρ (Δx/2)² everywhere to round-off, and the
/// run starts from it at t_src.
#[test]
fn uniform_stream_initialised_at_half_the_spacing() {
    let tmp = tempfile::tempdir().unwrap();
    let (c, src) = source(tmp.path(), 0.05);
    let fine = finer(&c, 0.1);
    let (st, sp) = thermosph::checkpoint::read(&src).unwrap();
    let k = Kernel::new(c.h());
    let cell = fine.numerics.dx * fine.numerics.dx;
    // (a)
    let mut s = Scene::new(&fine).unwrap();
    let origin = remap::from_run(&src, &fine, &mut s).unwrap();
    assert_eq!(origin, thermosph::checkpoint::Origin { dir: src.display().to_string(), t: st.t, dx: 0.05 });
    assert_eq!(s.t, st.t);
    let f = &s.fluid;
    for i in 0..f.len() {
        let (x, y) = (f.x[i], f.y[i]);
        for (name, new, field) in [("vx", f.vx[i], &sp.vx), ("vy", f.vy[i], &sp.vy), ("p", f.p[i], &sp.p)] {
            let (want, lo, hi) = shepard_near(&sp, field, &k, x, y);
            assert!((new - want).abs() < 1e-13 && new >= lo - 1e-14 && new <= hi + 1e-14, "{name} at ({x}, {y}): {new}, Shepard mean {want}, range [{lo}, {hi}]");
        }
        assert_eq!(f.rho[i], s.eos.density(f.p[i]));
        assert!((f.mass[i] / f.rho[i] / cell - 1.0).abs() < 1e-14, "volume {} at ({x}, {y})", f.mass[i] / f.rho[i]);
    }
    let dev = |v: &[f64], u: f64| v.iter().map(|a| (a - u).abs()).fold(0.0, f64::max);
    eprintln!(
        "source at t = {}: max |vx − U| {:.2e}, |vy| {:.2e}, |p − p0| {:.2e}; initialised at Δx/2: {:.2e}, {:.2e}, {:.2e} ({} particles)",
        st.t,
        dev(&sp.vx, 1.0),
        dev(&sp.vy, 0.0),
        dev(&sp.p, 1.0),
        dev(&f.vx, 1.0),
        dev(&f.vy, 0.0),
        dev(&f.p, 1.0),
        f.len()
    );
    // (b)
    let (u, v, p) = (0.8, 0.1, 1.02);
    let mut uniform = sp.clone();
    uniform.vx.fill(u);
    uniform.vy.fill(v);
    uniform.p.fill(p);
    uniform.rho.fill(s.eos.density(p));
    thermosph::checkpoint::write(&src, &st, &uniform).unwrap();
    let exact = |f: &Particles, i: usize, cell: f64| {
        let at = format!("({}, {}), kind {}", f.x[i], f.y[i], f.kind[i]);
        assert!((f.vx[i] - u).abs() < 1e-14 && (f.vy[i] - v).abs() < 1e-14, "u = ({}, {}) at {at}", f.vx[i], f.vy[i]);
        assert!((f.p[i] - p).abs() < 1e-14 && (f.rho[i] - (1.0 + 0.02 / 100.0)).abs() < 1e-14, "p = {}, ρ = {} at {at}", f.p[i], f.rho[i]);
        assert!((f.mass[i] / (f.rho[i] * cell) - 1.0).abs() < 1e-14, "m = {} at {at}", f.mass[i]);
    };
    let mut s = Scene::new(&fine).unwrap();
    remap::from_run(&src, &fine, &mut s).unwrap();
    (0..s.fluid.len()).for_each(|i| exact(&s.fluid, i, cell));
    let out = tmp.path().join("fine");
    let mut first_t = None;
    let rep = init_from(&fine, &opts(&out), &src, &mut |s: &Scene, _| {
        if first_t.is_none() {
            first_t = Some(s.t);
            // the buffers now hold their boundary values; the fluid is as interpolated
            (0..s.fluid.len()).filter(|&i| s.fluid.kind[i] == Kind::Fluid as u8).for_each(|i| exact(&s.fluid, i, cell));
        }
    })
    .unwrap();
    assert_eq!(first_t, Some(st.t));
    let series = read(&out, "series.csv");
    let t0: f64 = series.lines().nth(1).unwrap().split(',').next().unwrap().parse().unwrap();
    assert_eq!(t0, st.t, "the first row is not at t_src");
    let o = &rep.summary.json()["initialised_from"];
    assert_eq!((o["t"].as_f64(), o["dx"].as_f64(), o["dir"].as_str()), (Some(st.t), Some(0.05), Some(src.to_str().unwrap())));
    assert_eq!(rep.summary.json()["t_end"].as_f64(), Some(0.1));
    assert_eq!(Case::parse(&read(&out, "case.toml")).unwrap().numerics.dx, 0.025);
    // the open boundaries' mass counters start at 0 at t_src
    let head: Vec<&str> = series.lines().next().unwrap().split(',').collect();
    let row: Vec<f64> = series.lines().nth(1).unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    let col = |k: &str| row[head.iter().position(|h| *h == k).unwrap()];
    assert_eq!((col("mass_in"), col("mass_out"), col("steps")), (0.0, 0.0, 0.0));
}

/// A square lattice of spacing L/n on the periodic unit box carrying f = sin(2πx) cos(2πy) in
/// vx, −f in vy, 1 + f in p and 300 + f in T.
fn lattice_with_field(n: usize) -> Particles {
    let d = 1.0 / n as f64;
    let mut p = Particles::new(true);
    for a in 0..n {
        for b in 0..n {
            let (x, y) = ((a as f64 + 0.5) * d, (b as f64 + 0.5) * d);
            let f = field(x, y);
            p.push(Particle { x, y, vx: f, vy: -f, rho: 1.0, p: 1.0 + f, mass: d * d, kind: Kind::Fluid, body: -1, temperature: 300.0 + f });
        }
    }
    p
}

fn field(x: f64, y: f64) -> f64 {
    use std::f64::consts::PI;
    (2.0 * PI * x).sin() * (2.0 * PI * y).cos()
}

/// Interpolation error (largest over the fields and particles) of a source lattice of n per
/// unit length (h = 2 L/n) onto one of 2n, against the analytic field.
fn remap_error(n: usize) -> f64 {
    let src = lattice_with_field(n);
    let k = Kernel::new(2.0 / n as f64);
    let mut grid = CellGrid::new([0.0, 0.0], [1.0, 1.0], k.support(), [true, true]).unwrap();
    grid.build(&src.x, &src.y).unwrap();
    // the new lattice knows nothing but its volumes
    let mut to = lattice_with_field(2 * n);
    for v in [&mut to.vx, &mut to.vy, &mut to.p, to.temperature.as_mut().unwrap()] {
        v.fill(f64::NAN);
    }
    let eos = Eos { rho0: 1.0, c0: 10.0, p0: 1.0 };
    remap::interpolate(&src, &grid, &k, &mut to, &eos).unwrap();
    let cell = 1.0 / (2 * n * 2 * n) as f64;
    let mut e = 0.0f64;
    for (i, t) in to.temperature.as_ref().unwrap().iter().enumerate() {
        let f = field(to.x[i], to.y[i]);
        e = e.max((to.vx[i] - f).abs()).max((to.vy[i] + f).abs()).max((to.p[i] - 1.0 - f).abs()).max((t - 300.0 - f).abs());
        assert_eq!(to.rho[i], eos.density(to.p[i]));
        assert!((to.mass[i] / to.rho[i] / cell - 1.0).abs() < 1e-12);
    }
    assert!(e.is_finite());
    e
}

/// Shepard interpolation of a smooth field is second order in the spacing at fixed h/Δx
/// (the kernel's smoothing error, ∝ h² ∇²f; the first moment vanishes on the lattice).
#[test]
fn interpolation_is_second_order() {
    let ns = [20, 40, 80];
    let e: Vec<f64> = ns.iter().map(|&n| remap_error(n)).collect();
    let orders: Vec<f64> = e.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    eprintln!("max error, source L/Δx = {ns:?} onto 2 L/Δx: {:?}; orders {orders:.3?}", e.iter().map(|v| format!("{v:.3e}")).collect::<Vec<_>>());
    assert!(e[2] < 7e-3, "{e:?}");
    for o in orders {
        assert!(o > 1.9 && o < 2.1, "order {o}");
    }
}

/// A new particle with no source particle within the support is an error naming its position.
#[test]
fn a_particle_without_source_neighbours_is_an_error() {
    let mut src = lattice_with_field(20);
    let right: Vec<bool> = (0..src.len()).map(|i| src.x[i] > 0.5).collect();
    src.remove_where(&right);
    let k = Kernel::new(0.1);
    let mut grid = CellGrid::new([0.0, 0.0], [1.0, 1.0], k.support(), [false, false]).unwrap();
    grid.build(&src.x, &src.y).unwrap();
    let mut to = lattice_with_field(40);
    let e = remap::interpolate(&src, &grid, &k, &mut to, &Eos { rho0: 1.0, c0: 10.0, p0: 1.0 }).unwrap_err();
    assert!(e.contains("no source particle within the support") && e.contains("(0.6875, 0.0125)"), "{e}");
}

/// A cylinder in the stream (buffers, reordering, Cd statistics): the initialised run stopped at
/// a frame time and resumed gives the uninterrupted initialised run, bit for bit.
#[test]
fn resumed_initialised_run_matches() {
    let tmp = tempfile::tempdir().unwrap();
    let mut c = common::stream_past_cylinder();
    c.output.t_end = 0.3;
    c.output.frame_every = 1;
    let src = tmp.path().join("src");
    run(&c, &opts(&src)).unwrap();
    let full = finer(&c, 0.6);
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    let ra = init_from(&full, &opts(&a), &src, &mut |_, _| {}).unwrap();
    let mut first = full.clone();
    first.output.t_end = 0.5;
    init_from(&first, &opts(&b), &src, &mut |_, _| {}).unwrap();
    let rb = resume(&full, &opts(&b), &mut |_, _| {}).unwrap();
    assert_eq!(read(&a, "series.csv"), read(&b, "series.csv"), "series.csv differs");
    assert_eq!(read(&a, "frames.pvd"), read(&b, "frames.pvd"));
    for k in 0..4 {
        let f = format!("frames/frame_{k:05}.vtu");
        assert!(read(&a, &f) == read(&b, &f), "{f} differs");
    }
    assert_eq!(ra.summary.json()["steps"], rb.summary.json()["steps"]);
    assert_eq!(ra.summary.json()["metrics"], rb.summary.json()["metrics"]);
    assert_eq!(ra.summary.json()["initialised_from"], rb.summary.json()["initialised_from"]);
    // the statistics cover the second half of the run's own segment [0.3, 0.6]: from the first
    // row at or after 0.45 (the rule for a run from t = 0 would start at the row t = 0.3)
    let from = ra.summary.json()["metrics"]["statistics_from"].as_f64().unwrap();
    assert!((from - 0.5).abs() < 1e-9, "statistics from {from}");
}

/// Each refusal, with what it says; none leaves an output directory.
#[test]
fn initialisation_errors() {
    let tmp = tempfile::tempdir().unwrap();
    let (c, src) = source(tmp.path(), 0.05);
    let out = tmp.path().join("out");
    let fails = |case: &Case, dir: &Path| init_from(case, &opts(&out), dir, &mut |_, _| {}).unwrap_err();
    let fine = finer(&c, 0.2);
    // no run there
    let e = fails(&fine, &tmp.path().join("none"));
    assert!(e.contains("cannot initialise from") && e.contains("no case.toml"), "{e}");
    // a case.toml but no checkpoint
    let bare = tmp.path().join("bare");
    std::fs::create_dir(&bare).unwrap();
    std::fs::copy(src.join("case.toml"), bare.join("case.toml")).unwrap();
    let e = fails(&fine, &bare);
    assert!(e.contains("no checkpoint"), "{e}");
    // another case (δ differs)
    let mut other = fine.clone();
    other.numerics.delta = 0.05;
    let e = fails(&other, &src);
    assert!(e.contains("differs from the case in more than numerics.dx and [output]"), "{e}");
    // rows and frames at other times are accepted for a new run, not for a resumed one
    let mut other_output = fine.clone();
    other_output.output.frame_every += 3;
    other_output.output.interval *= 0.5;
    assert!(other_output.same_setup(&c, true) && !other_output.same_setup(&c, false));
    // heat on against a source without heat
    let mut hot = fine.clone();
    hot.physics.heat = true;
    hot.material.cp = Some(1.0);
    hot.material.conductivity = Some(0.01);
    hot.fluid[0].temperature = Some(300.0);
    hot.open_boundary[0].temperature = Some(300.0);
    hot.validate().unwrap();
    let e = fails(&hot, &src);
    assert!(e.contains("heat is off in the source run and on in the case"), "{e}");
    // t_end not after the source's time
    let t_src = thermosph::checkpoint::read(&src).unwrap().0.t;
    for t_end in [t_src, 0.02] {
        let e = fails(&finer(&c, t_end), &src);
        assert!(e.contains("does not exceed the source's time"), "{e}");
    }
    assert!(!out.exists(), "a refused initialisation left {}", out.display());
    // the source as the output directory (the default out/<case> of both runs)
    let e = init_from(&fine, &opts(&src), &src, &mut |_, _| {}).unwrap_err();
    assert!(e.contains("it is the output directory"), "{e}");
    assert_eq!(thermosph::checkpoint::read(&src).unwrap().0.t, t_src);
}

/// The command line: --init-from runs; with --resume it is refused (exit code 2).
#[test]
fn command_line() {
    let tmp = tempfile::tempdir().unwrap();
    let (_, src) = source(tmp.path(), 0.05);
    let exe = env!("CARGO_BIN_EXE_thermosph");
    let out = tmp.path().join("fine");
    let (s, o) = (src.to_str().unwrap(), out.to_str().unwrap());
    let ok = std::process::Command::new(exe).args(["run", "uniform_stream", "--dx", "0.025", "--t-end", "0.1", "--quiet", "--init-from", s, "--out", o]).output().unwrap();
    assert!(ok.status.success(), "{}", String::from_utf8_lossy(&ok.stderr));
    let summary: serde_json::Value = serde_json::from_str(&read(&out, "summary.json")).unwrap();
    assert_eq!(summary["initialised_from"]["dx"].as_f64(), Some(0.05));
    let both = std::process::Command::new(exe).args(["run", "uniform_stream", "--init-from", s, "--resume", o]).output().unwrap();
    assert_eq!(both.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&both.stderr);
    assert!(msg.contains("--init-from") && msg.contains("cannot be used with"), "{msg}");
}
