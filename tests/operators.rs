//! The SPH operators as the solver computes them (SPEC §3, first two items): each test builds a
//! scene, sets a field on its particles, runs `Scheme::evaluate` and reads what its passes
//! produced — Γ_i, L_i, λ_i and ⟨∇ρ⟩ᴸ of pass 1, the eq. 7 Laplacian through dT/dt of pass 2 —
//! so a change to the passes fails here. Kernel moments beyond Γ_i are summed from `Kernel`, the
//! scheme's kernel. Each test writes a table of rounded numbers that insta stores, and asserts
//! its physics bound explicitly.
//!
//! Tables round to 3 significant digits (`{:.3e}`); values at round-off level are printed as a
//! class (`<1e-12`) so that snapshots do not depend on the last bit.

// The checks index several parallel arrays of one particle set in one loop.
#![allow(clippy::needless_range_loop)]

mod common;
use common::{e3, order};
use std::f64::consts::PI;
use std::fmt::Write;
use thermosph::case::Case;
use thermosph::kernel::Kernel;
use thermosph::random::Lcg;
use thermosph::scene::Scene;
use thermosph::scheme::Scheme;

/// What surrounds the block of `block_case`.
#[derive(Clone, Copy, PartialEq)]
enum Around {
    /// Nothing: a free edge.
    Nothing,
    /// Periodic in x and y: no edge.
    Periodic,
    /// A Dirichlet floor at this temperature, periodic in x.
    Floor(f64),
}

/// A square block of n × n particles at spacing `dx`, h = `hr`·Δx, ρ0 = c_p = k = 1 (so κ = 1
/// while ρ = ρ0), heat on with the given Laplacian form.
fn block_case(n: usize, dx: f64, hr: f64, laplacian: &str, around: Around) -> Case {
    let side = n as f64 * dx;
    let walls = match around {
        Around::Floor(t) => format!("walls = [\"bottom\"]\nperiodic = [\"x\"]\nwall_temperature = {{ bottom = {t} }}"),
        Around::Periodic => "walls = []\nperiodic = [\"x\", \"y\"]".to_string(),
        Around::Nothing => "walls = []".to_string(),
    };
    let text = format!(
        r#"
[case]
name = "operator_block"

[domain]
width = {side}
height = {side}
{walls}

[[fluid]]
min = [0.0, 0.0]
max = [{side}, {side}]
temperature = 300.0

[material]
rho0 = 1.0
nu = 0.01
cp = 1.0
conductivity = 1.0

[numerics]
dx = {dx}
h_over_dx = {hr}
c0 = 10.0
heat_laplacian = "{laplacian}"

[physics]
heat = true

[output]
t_end = 0.0
interval = 0.1
"#
    );
    Case::parse(&text).unwrap()
}

/// The scene of `case` with every coordinate moved by a uniform random amount in
/// `[−eps, eps]·Δx` (fixed seed), and a scheme for it.
fn scene(case: &Case, eps: f64, seed: u64) -> (Scene, Scheme) {
    let mut s = Scene::new(case).unwrap();
    let mut rng = Lcg(seed);
    let dx = s.dx;
    for i in 0..s.fluid.len() {
        s.fluid.x[i] += eps * dx * (2.0 * rng.next() - 1.0);
        s.fluid.y[i] += eps * dx * (2.0 * rng.next() - 1.0);
    }
    s.rebuild_fluid_grid().unwrap();
    let sc = Scheme::new(&s);
    (s, sc)
}

/// Distance from (x, y) to the edge of the square [0, side]².
fn edge_distance(side: f64, x: f64, y: f64) -> f64 {
    x.min(y).min(side - x).min(side - y)
}

/// ½ ∫ r² W dA by polar midpoint quadrature: the continuous second moment `∫ r⊗r W dA = M I`.
fn continuous_second_moment(k: &Kernel) -> f64 {
    let n = 20000;
    let dr = k.support() / n as f64;
    0.5 * (0..n)
        .map(|i| {
            let r = (i as f64 + 0.5) * dr;
            2.0 * PI * r * r * r * k.w(r) * dr
        })
        .sum::<f64>()
}

// ---------------------------------------------------------------------------------------------
// 1. Kernel moments
// ---------------------------------------------------------------------------------------------

/// Zeroth, first and second moments of W at interior particles (full support, at least 2h
/// from the edge) of a regular lattice and of one perturbed by ±10 % of Δx, h/Δx ∈ {1.2, 1.5, 2}.
/// The zeroth is pass 1's kernel sum Γ_i. Columns: max |Γ − 1|, max |Σ (x_j − x_i) W V|/h,
/// max over components of |Σ (r_j − r_i)⊗(r_j − r_i) W V − M I|/M with M = ½ ∫ r² W dA
/// (= 5h²/18 for Wendland C2).
#[test]
fn kernel_moments() {
    let mut t = String::new();
    writeln!(t, "lattice     h/dx   max|M0-1|  max|M1|/h  max|M2-MI|/M").unwrap();
    let mut rows = Vec::new();
    let (n, dx) = (30, 1.0);
    for (label, eps) in [("regular", 0.0), ("perturbed", 0.1)] {
        for hr in [1.2, 1.5, 2.0] {
            let (mut s, mut sc) = scene(&block_case(n, dx, hr, "normalised", Around::Nothing), eps, 12345);
            sc.evaluate(&mut s, thermosph::scheme::Stage::Start).unwrap();
            let k = s.kernel;
            let m2c = continuous_second_moment(&k);
            // the quadrature matches the closed form ∫ r² W dA = 5h²/9
            assert!((m2c / (k.h * k.h) - 5.0 / 18.0).abs() < 1e-8, "M = {m2c}");
            let f = &s.fluid;
            let (mut e0, mut e1, mut e2) = (0.0f64, 0.0f64, 0.0f64);
            let mut count = 0;
            for i in 0..f.len() {
                if edge_distance(n as f64 * dx, f.x[i], f.y[i]) < k.support() + eps * dx {
                    continue;
                }
                count += 1;
                let (mut m1x, mut m1y, mut mxx, mut mxy, mut myy) = (0.0, 0.0, 0.0, 0.0, 0.0);
                sc.lists.ff.for_each(i, &f.x, &f.y, f.x[i], f.y[i], k.support2(), |j, dxij, dyij, r2| {
                    let wv = k.w(r2.sqrt()) * sc.vol[j];
                    // (dxij, dyij) = r_i − r_j
                    let (rx, ry) = (-dxij, -dyij);
                    m1x += rx * wv;
                    m1y += ry * wv;
                    mxx += rx * rx * wv;
                    mxy += rx * ry * wv;
                    myy += ry * ry * wv;
                });
                e0 = e0.max((sc.geo[i].gamma - 1.0).abs());
                e1 = e1.max(m1x.hypot(m1y) / k.h);
                e2 = e2.max(((mxx - m2c).abs()).max((myy - m2c).abs()).max(mxy.abs()) / m2c);
            }
            assert!(count > 300, "too few interior particles: {count}");
            writeln!(t, "{label:<10} {hr:>5.1}   {:>9}  {:>9}  {:>9}", e3(e0, 1e-12), e3(e1, 1e-12), e3(e2, 1e-12)).unwrap();
            rows.push((eps, hr, e0, e1, e2));
        }
    }
    eprintln!("{t}");
    // rows: (eps, h/dx, e0, e1, e2), h/dx ascending within each lattice
    for (eps, hr, e0, e1, e2) in &rows {
        if *eps == 0.0 {
            // symmetry: the first moment vanishes to round-off on a regular lattice
            assert!(*e1 < 1e-12, "regular lattice first moment {e1}");
            // lattice quadrature error of the compact Wendland C2: a few per cent at the
            // smallest support (2h = 2.4Δx), 0.2 % at the standard h = 2Δx
            let bound = if *hr < 1.4 {
                2.5e-2
            } else if *hr < 1.9 {
                1e-2
            } else {
                2e-3
            };
            assert!(*e0 < bound && *e2 < bound, "regular h/dx = {hr}: M0 error {e0}, M2 error {e2} (bound {bound})");
        } else {
            // ±10 % Δx disorder: the error is Σ ∇W·δr V, of order |∇W| 0.1Δx per near neighbour;
            // its maximum over ~500 particles is 13 % at h/dx = 1.2 and falls as the support grows
            assert!(*e0 < 0.2 && *e1 < 0.2 && *e2 < 0.2, "perturbed h/dx = {hr}: {e0} {e1} {e2}");
            if *hr >= 2.0 {
                assert!(*e0 < 0.05 && *e1 < 0.05 && *e2 < 0.1, "perturbed h/dx = 2: {e0} {e1} {e2}");
            }
        }
    }
    // every moment error falls as the support grows (more neighbours), on both lattices
    for w in rows.windows(2) {
        let ((ea, ha, a0, a1, a2), (eb, _, b0, b1, b2)) = (w[0], w[1]);
        if ea == eb {
            assert!(b0 < a0 && b2 < a2, "moment errors should fall with h/dx beyond {ha}");
            if ea > 0.0 {
                assert!(b1 < a1, "first moment should fall with h/dx beyond {ha}");
            }
        }
    }
    insta::assert_snapshot!("kernel_moments", t);
}

// ---------------------------------------------------------------------------------------------
// 2. Laplacian (F_ij form of eq. 7, plain and normalised)
// ---------------------------------------------------------------------------------------------

/// Sets T = `f` on the scene's particles, evaluates, and returns the eq. 7 Laplacian at each
/// particle, dT/dt/κ_i (κ_i = k/(c_p ρ_i) = 1/ρ_i here).
fn scheme_laplacian(s: &mut Scene, sc: &mut Scheme, f: &dyn Fn(f64, f64) -> f64) -> Vec<f64> {
    let temp = s.fluid.temperature.as_mut().unwrap();
    for i in 0..temp.len() {
        temp[i] = f(s.fluid.x[i], s.fluid.y[i]);
    }
    sc.evaluate(s, thermosph::scheme::Stage::Start).unwrap();
    (0..s.fluid.len()).map(|i| sc.rates[i].dtemp * s.fluid.rho[i]).collect()
}

/// f = x² + y² (∇²f = 4) on the unit square, relative L2 error over the particles whose
/// neighbours all have a full support (≥ 2 supports from the edge: the normaliser c_j of each
/// neighbour is then the interior one), and f = sin(kx) sin(ky), k = 2π (∇²f = −2k² f) on the
/// periodic unit square (no edge), at Δx = 1/20, 1/40, 1/80, h = 2Δx, regular and ±10 %-perturbed
/// lattices, with the plain Laplacian and the normalised one (`numerics.heat_laplacian`, the
/// default).
///
/// What the numbers show: for the quadratic field the plain sum is scale-invariant at fixed
/// h/Δx, so its error is a constant (lattice quadrature + the (0.01h)² regularisation), not a
/// truncation error; the normalised form divides exactly that constant out (its c_i is the sum
/// that makes it exact for |r|²). For the sine it is O(h²) smoothing error on top of the
/// constant: order ≈ 2 on the regular lattice. On the perturbed lattice the F_ij Laplacian is
/// inconsistent: its error does not fall with Δx at fixed h/Δx, it grows (≈ |∇f| ε/h); recorded
/// here, not hidden.
#[test]
fn laplacian_accuracy() {
    let kw = 2.0 * PI;
    let quad = |x: f64, y: f64| x * x + y * y;
    let quad_lap = |_: f64, _: f64| 4.0;
    let sine = move |x: f64, y: f64| (kw * x).sin() * (kw * y).sin();
    let sine_lap = move |x: f64, y: f64| -2.0 * kw * kw * (kw * x).sin() * (kw * y).sin();
    let mut t = String::new();
    writeln!(t, "form        lattice    field   1/dx   relL2err   order").unwrap();
    let mut errs = std::collections::BTreeMap::new();
    for form in ["plain", "normalised"] {
        for (label, eps) in [("regular", 0.0), ("perturbed", 0.1)] {
            for (fname, f, lap) in [("x2+y2", &quad as &dyn Fn(f64, f64) -> f64, &quad_lap as &dyn Fn(f64, f64) -> f64), ("sin*sin", &sine, &sine_lap)] {
                let mut prev: Option<f64> = None;
                let mut v = Vec::new();
                for n in [20usize, 40, 80] {
                    let dx = 1.0 / n as f64;
                    let around = if fname == "x2+y2" { Around::Nothing } else { Around::Periodic };
                    let (mut s, mut sc) = scene(&block_case(n, dx, 2.0, form, around), eps, 777);
                    let l = scheme_laplacian(&mut s, &mut sc, f);
                    let (mut num, mut den) = (0.0, 0.0);
                    for i in 0..s.fluid.len() {
                        let (x, y) = (s.fluid.x[i], s.fluid.y[i]);
                        if around == Around::Nothing && edge_distance(1.0, x, y) < 2.0 * s.kernel.support() {
                            continue;
                        }
                        let ex = lap(x, y);
                        num += (l[i] - ex) * (l[i] - ex);
                        den += ex * ex;
                    }
                    let e = (num / den).sqrt();
                    // no order between round-off values
                    let o = prev.filter(|&p| p.min(e) >= 1e-12).map_or("-".to_string(), |p| format!("{:.2}", order(p, e)));
                    writeln!(t, "{form:<11} {label:<10} {fname:<7} {n:>4}   {:>9}   {o:>5}", e3(e, 1e-12)).unwrap();
                    prev = Some(e);
                    v.push(e);
                }
                errs.insert((form, label, fname), v);
            }
        }
    }
    eprintln!("{t}");
    for form in ["plain", "normalised"] {
        let rq = &errs[&(form, "regular", "x2+y2")];
        let rs = &errs[&(form, "regular", "sin*sin")];
        let pq = &errs[&(form, "perturbed", "x2+y2")];
        let ps = &errs[&(form, "perturbed", "sin*sin")];
        if form == "plain" {
            // regular lattice, quadratic: a small constant (scale invariance), below 0.1 %
            for e in rq {
                assert!(*e < 1e-3, "regular quadratic error {e}");
                assert!((e / rq[0] - 1.0).abs() < 1e-6, "quadratic error should be resolution independent: {rq:?}");
            }
        } else {
            // the normaliser makes the sum exact for a quadratic field on the regular lattice
            for e in rq {
                assert!(*e < 1e-12, "normalised regular quadratic error {e}");
            }
        }
        // regular lattice, sine: error = C h² + ε, ε the h/Δx-fixed lattice floor (the quadratic
        // error above, scale invariant). The raw order is ≈ 1.9 then drops as the floor starts to
        // show; with the floor taken off, the order is 2.
        let o1 = order(rs[0], rs[1]);
        assert!(o1 >= 1.8, "{form}: regular sine order {o1} ({rs:?})");
        for w in rs.windows(2) {
            let o = order(w[0] - rq[0], w[1] - rq[0]);
            assert!(o >= 1.9, "{form}: regular sine order with the lattice floor removed: {o} ({rs:?})");
        }
        assert!(rs[2] < 5e-3, "{form}: regular sine error at 1/dx = 80: {}", rs[2]);
        // perturbed lattice: the F_ij Laplacian is not consistent on disordered particles. Its
        // first moment Σ F_ij r_ji V_j does not vanish (≈ ε/h), so a field with a gradient gets
        // an error ≈ |∇f| ε/h, which GROWS like 1/Δx at fixed h/Δx (order ≈ −1; known, not
        // hidden). Asserted as what it is: the error at 1/80 exceeds that at 1/20, for both fields.
        assert!(pq[2] > pq[0] && ps[2] > ps[0], "{form}: perturbed lattice error was expected to grow: {pq:?} {ps:?}");
        for e in pq.iter().chain(ps) {
            assert!(*e > 1e-2, "{form}: perturbed error {e}");
        }
    }
    insta::assert_snapshot!("laplacian_accuracy", t);
}

/// The Laplacian next to a flat Dirichlet wall as eq. 7 sees it over fluid + ghosts (the
/// ghosts' pair temperatures of `energy::dirichlet_pair_temperature`): f = T_w + sin(kx) sin(ky),
/// k = 2π, so that f = T_w on the wall y = 0 and ∇²f = −2k²(f − T_w), periodic in x. Measured:
/// the error at the fluid particles of the near-wall band y < 2h (those whose support reaches
/// the ghosts), max and RMS, normalised by max|∇²f| = 2k², at Δx = 1/20, 1/40, 1/80, h = 2Δx;
/// and "flux err", the band integral of the error projected on the wall-flux mode sin(kx) over
/// the exact wall flux ∫ k sin²(kx) dx = k/2: the relative error of the heat flux through the
/// wall that the near-wall error implies.
#[test]
fn laplacian_next_to_wall() {
    let kw = 2.0 * PI;
    let tw = 300.0;
    let mut t = String::new();
    writeln!(t, "form        1/dx   max|err|/2k2  rms|err|/2k2  order(max)  flux err").unwrap();
    let mut res = std::collections::BTreeMap::new();
    for form in ["plain", "normalised"] {
        let mut prev: Option<f64> = None;
        let mut v = Vec::new();
        for n in [20usize, 40, 80] {
            let dx = 1.0 / n as f64;
            let (mut s, mut sc) = scene(&block_case(n, dx, 2.0, form, Around::Floor(tw)), 0.0, 1);
            let f = |x: f64, y: f64| tw + (kw * x).sin() * (kw * y).sin();
            let l = scheme_laplacian(&mut s, &mut sc, &f);
            let k = s.kernel;
            let (mut emax, mut e2, mut cnt, mut flux) = (0.0f64, 0.0, 0usize, 0.0);
            for i in 0..s.fluid.len() {
                let (x, y) = (s.fluid.x[i], s.fluid.y[i]);
                if y >= k.support() {
                    continue;
                }
                let ex = -2.0 * kw * kw * (f(x, y) - tw);
                let e = (l[i] - ex).abs() / (2.0 * kw * kw);
                emax = emax.max(e);
                e2 += e * e;
                cnt += 1;
                flux += sc.vol[i] * (l[i] - ex) * (kw * x).sin();
            }
            let rms = (e2 / cnt as f64).sqrt();
            let flux = flux.abs() / (0.5 * kw);
            let o = prev.map_or("-".to_string(), |p| format!("{:.2}", order(p, emax)));
            writeln!(t, "{form:<11} {n:>4}   {:>11}   {:>11}   {o:>6}  {:>9}", e3(emax, 1e-12), e3(rms, 1e-12), e3(flux, 1e-12)).unwrap();
            prev = Some(emax);
            v.push((emax, rms, flux));
        }
        res.insert(form, v);
    }
    eprintln!("{t}");
    for (form, v) in &res {
        // the near-wall error falls at first order (the deepest, unreached ghost layer keeps T_w);
        // the wall-flux error (a signed band integral, so its order is irregular) falls with each
        // halving and is below 0.5 % at 1/dx = 80
        for w in v.windows(2) {
            assert!(order(w[0].0, w[1].0) > 0.9, "{form}: near-wall order: {v:?}");
            assert!(w[1].2 < w[0].2, "{form}: wall-flux error: {v:?}");
        }
        assert!(v[2].2 < 5e-3, "{form}: wall-flux error at 1/dx = 80: {v:?}");
    }
    insta::assert_snapshot!("laplacian_next_to_wall", t);
}

// ---------------------------------------------------------------------------------------------
// 3. Renormalised gradient
// ---------------------------------------------------------------------------------------------

/// ρ = ρ0 (1 + ε(1 + 2x − 3y)), ε = 10⁻³, on a ±10 %-perturbed lattice (unit square, Δx = 1/20):
/// pass 1's ⟨∇ρ⟩ᴸ (the δ-term's gradient, eq. 9) is exact to round-off at every particle,
/// including those within 2h of the edge of the block (truncated support, corners included);
/// the plain gradient Σ (ρ_j − ρ_i)∇W V (= L_i⁻¹ ⟨∇ρ⟩ᴸ, the pass's own sum) is shown for
/// comparison (a few per cent in the interior, O(1) at the edge).
#[test]
fn renormalised_gradient_linear() {
    let (a, b, eps): (f64, f64, f64) = (2.0, -3.0, 1e-3);
    let gnorm = eps * (a * a + b * b).sqrt();
    let mut t = String::new();
    writeln!(t, "h/dx  region    renormalised  plain").unwrap();
    for hr in [1.5, 2.0] {
        let dx = 1.0 / 20.0;
        let (mut s, mut sc) = scene(&block_case(20, dx, hr, "normalised", Around::Nothing), 0.1, 4242);
        for i in 0..s.fluid.len() {
            s.fluid.rho[i] = 1.0 + eps * (1.0 + a * s.fluid.x[i] + b * s.fluid.y[i]);
        }
        sc.evaluate(&mut s, thermosph::scheme::Stage::Start).unwrap();
        let mut e = [[0.0f64; 2]; 2]; // [interior, edge][renormalised, plain]
        for i in 0..s.fluid.len() {
            let gr = sc.grad_rho[i];
            let l = nalgebra::Matrix2::from_row_slice(&sc.geo[i].l);
            let gp = l.try_inverse().unwrap() * nalgebra::Vector2::new(gr[0], gr[1]);
            let r = usize::from(edge_distance(1.0, s.fluid.x[i], s.fluid.y[i]) < s.kernel.support());
            e[r][0] = e[r][0].max((gr[0] - eps * a).hypot(gr[1] - eps * b) / gnorm);
            e[r][1] = e[r][1].max((gp.x - eps * a).hypot(gp.y - eps * b) / gnorm);
        }
        for (r, name) in ["interior", "edge"].iter().enumerate() {
            writeln!(t, "{hr:>4.1}  {name:<8}  {:>12}  {:>9}", e3(e[r][0], 1e-10), e3(e[r][1], 1e-10)).unwrap();
            assert!(e[r][0] < 1e-10, "renormalised gradient error {} ({name}, h/dx = {hr})", e[r][0]);
        }
        // the plain gradient is not exact: the comparison shows what the renormalisation buys
        assert!(e[0][1] > 1e-4, "plain gradient unexpectedly exact in the interior");
        assert!(e[1][1] > 0.1, "plain gradient at the edge should be O(1) wrong: {}", e[1][1]);
    }
    insta::assert_snapshot!("renormalised_gradient_linear", t);
}

// ---------------------------------------------------------------------------------------------
// 4. Free-surface indicator λ
// ---------------------------------------------------------------------------------------------

/// Pass 1's λ, the smallest eigenvalue of B_i = Σ (r_j − r_i)⊗∇_i W_ij V_j, on a square block of
/// 40 × 40 particles (regular lattice): by rows counted from the bottom edge, along the middle
/// column, and at the corner; the interior deviation max |λ − 1| over particles ≥ 2h from the
/// edge.
#[test]
fn lambda_interior_and_edge() {
    let mut t = String::new();
    writeln!(t, "h/dx  where            lambda").unwrap();
    for hr in [1.5, 2.0] {
        let n = 40;
        let dx = 1.0 / n as f64;
        let (mut s, mut sc) = scene(&block_case(n, dx, hr, "normalised", Around::Nothing), 0.0, 1);
        sc.evaluate(&mut s, thermosph::scheme::Stage::Start).unwrap();
        let k = s.kernel;
        let f = &s.fluid;
        // the particle at lattice site (col, row)
        let at = |col: usize, row: usize| {
            let (x, y) = ((col as f64 + 0.5) * dx, (row as f64 + 0.5) * dx);
            (0..f.len()).find(|&i| (f.x[i] - x).abs() < 1e-9 && (f.y[i] - y).abs() < 1e-9).unwrap()
        };
        let lam = |i: usize| sc.geo[i].lambda;
        let mut dev = 0.0f64;
        for i in 0..f.len() {
            if edge_distance(1.0, f.x[i], f.y[i]) >= k.support() {
                dev = dev.max((lam(i) - 1.0).abs());
            }
        }
        writeln!(t, "{hr:>4.1}  interior max|l-1|  {}", e3(dev, 1e-12)).unwrap();
        assert!(dev < 1e-2, "interior λ deviates from 1 by {dev} (h/dx = {hr})");
        let rows = (k.support() / dx).ceil() as usize + 1;
        let mut prev = 0.0;
        for row in 0..rows {
            let l = lam(at(n / 2, row));
            writeln!(t, "{hr:>4.1}  row {row}            {l:.4}").unwrap();
            if row == 0 {
                // the edge row is a free surface by the λ criterion (λ ≤ 0.75: SPEC §1)
                assert!(l < 0.75, "edge row λ = {l}");
            }
            // λ rises into the block until the support is complete, then stays at ≈ 1
            assert!(l > prev - 1e-9, "λ decreasing into the block: row {row} λ = {l}");
            if row == 1 {
                assert!(l > prev + 0.1, "λ should rise clearly from the edge row to the next");
            }
            if (row as f64 + 0.5) * dx >= k.support() - 0.5 * dx {
                assert!((l - 1.0).abs() < 1e-2, "row {row}, full support: λ = {l}");
            }
            prev = l;
        }
        let lc = lam(at(0, 0));
        writeln!(t, "{hr:>4.1}  corner           {lc:.4}").unwrap();
        assert!(lc < lam(at(n / 2, 0)), "the corner should be more exposed than the edge");
    }
    insta::assert_snapshot!("lambda_interior_and_edge", t);
}
