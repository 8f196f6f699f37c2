//! Snapshot tests that lock the wall interpolation (Adami, Hu & Adams 2012; SPEC §1 eqs. 13–14):
//! the extrapolated ghost pressure of a hydrostatic column at a flat wall and around a
//! cylinder (the sign check of eq. 13: wall pressure rises with depth), the no-slip ghost
//! velocity `2u_w − ũ` and the Dirichlet ghost temperature `2T_w − T̃`. Scenes are built from
//! case text with `Case::parse` and `Scene::new`, and the ghosts are updated with
//! `Walls::update` exactly as `Scheme::evaluate` does.
//!
//! Tables round to 3 significant digits; round-off-level values print as a class (`<1e-12`).

use std::f64::consts::PI;
use std::fmt::Write;
use thermosph::case::Case;
use thermosph::operators::{self, Source};
use thermosph::scene::Scene;

fn e3(v: f64, floor: f64) -> String {
    if v.abs() < floor {
        format!("<{floor:.0e}")
    } else {
        format!("{v:.3e}")
    }
}

fn order(coarse: f64, fine: f64) -> f64 {
    (coarse / fine).log2()
}

/// Builds the scene and updates the ghosts from the fluid, as `Scheme::evaluate` does.
/// Returns the scene and the fluid volumes.
fn scene_with_ghosts(text: &str, edit: impl FnOnce(&mut Scene)) -> (Scene, Vec<f64>) {
    let case = Case::parse(text).unwrap_or_else(|e| panic!("case: {e}"));
    let mut s = Scene::new(&case).unwrap();
    edit(&mut s);
    let mut vol = Vec::new();
    s.fluid_volumes(&mut vol);
    let g = s.case.material.gravity;
    s.walls.update(&s.kernel, &s.fluid, &vol, &s.fluid_grid, g, &s.eos);
    (s, vol)
}

/// Number of fluid particles within the support of ghost w.
fn fluid_neighbours(s: &Scene, w: usize) -> usize {
    let mut n = 0;
    let (x, y) = (s.walls.set.x[w], s.walls.set.y[w]);
    s.fluid_grid.for_each_near(&s.fluid.x, &s.fluid.y, x, y, s.kernel.support2(), |_, _, _, _| n += 1);
    n
}

const RHO0: f64 = 1000.0;
const G: f64 = 9.81;

/// A tank 1 m wide with walls left, right and bottom, water at rest to depth `depth`,
/// hydrostatic, c0 = 10 √(g H), h = 2Δx; optionally a cylinder inside the water.
fn tank_text(dx: f64, depth: f64, cylinder: Option<([f64; 2], f64)>) -> String {
    let body = match cylinder {
        Some((c, d)) => format!("[[body]]\nshape = \"circle\"\ncenter = [{}, {}]\ndiameter = {d}\n", c[0], c[1]),
        None => String::new(),
    };
    format!(
        r#"
[case]
name = "hydrostatic_walls"

[domain]
width = 1.0
height = {height}
walls = ["left", "right", "bottom"]

[[fluid]]
min = [0.0, 0.0]
max = [1.0, {depth}]
hydrostatic = true
exclude_bodies = {excl}

{body}
[material]
rho0 = {RHO0}
nu = 1.0e-6
gravity = [0.0, -{G}]

[numerics]
dx = {dx}
h_over_dx = 2.0
u_ref = {uref}
c0_factor = 10.0

[output]
t_end = 0.0
interval = 0.1
"#,
        height = depth + 0.2,
        excl = cylinder.is_some(),
        uref = (G * depth).sqrt(),
    )
}

// ---------------------------------------------------------------------------------------------
// Hydrostatic pressure at a flat wall (eq. 13)
// ---------------------------------------------------------------------------------------------

/// Water at rest, depth H = 1 m, in a tank with walls left, right and bottom, Δx = H/20, H/40,
/// H/80. Eq. 13 reproduces a linear pressure exactly when the fluid density is ρ0; the fluid
/// here is weakly compressible (ρ_f = ρ0 + p_f/c0²), and that difference is the whole error:
/// `g·Σ (ρ_f − ρ0) r_wf W / Σ W`, bounded by `ρ0 g H · g 2h/c0²`, i.e. first order in h.
/// Columns: the largest |p_ghost − ρ0 g (H − y)| / ρ0 g (H − y) at the floor ghosts, the largest
/// |p_ghost − ρ0 g (H − y)| / ρ0 g H over every ghost that sees fluid (side walls and corners
/// included, also above the free surface where the extrapolation is negative), the bound
/// g 2h/c0², and the order. Sign check of SPEC §1: each floor ghost is above the floor
/// pressure ρ0 g H, each ghost layer is above the one over it, and the side-wall pressure
/// falls with height.
#[test]
fn hydrostatic_flat_wall() {
    let depth = 1.0;
    let mut t = String::new();
    writeln!(t, "H/dx  floor max rel err  all max err/rho0gH  bound g2h/c0^2  order").unwrap();
    let mut prev: Option<f64> = None;
    let mut errs = Vec::new();
    for n in [20usize, 40, 80] {
        let dx = depth / n as f64;
        let (s, _) = scene_with_ghosts(&tank_text(dx, depth, None), |_| {});
        let c0 = s.eos.c0;
        let bound = G * s.kernel.support() / (c0 * c0);
        let w = &s.walls.set;
        let p_floor = RHO0 * G * depth;
        let (mut efloor, mut eall) = (0.0f64, 0.0f64);
        // mean ghost pressure per floor layer, and the first side-wall layer (x = −Δx/2)
        let layers = s.case.wall_layers();
        let mut layer_p = vec![(0.0, 0usize); layers];
        let mut left: Vec<(f64, f64)> = Vec::new();
        let mut seen = 0;
        for i in 0..w.len() {
            if fluid_neighbours(&s, i) == 0 {
                continue; // deep corner ghosts: out of reach of the fluid
            }
            seen += 1;
            let (x, y, p) = (w.x[i], w.y[i], w.p[i]);
            let exact = RHO0 * G * (depth - y);
            eall = eall.max((p - exact).abs() / p_floor);
            if y < 0.0 && x > 0.0 && x < 1.0 {
                efloor = efloor.max((p - exact).abs() / exact);
                assert!(p > p_floor, "floor ghost at ({x}, {y}): p = {p} not above the floor pressure {p_floor}");
                let k = ((-y / dx) - 0.5).round() as usize;
                layer_p[k].0 += p;
                layer_p[k].1 += 1;
            }
            if (x + 0.5 * dx).abs() < 1e-9 && y > 0.0 && y < depth {
                left.push((y, p));
            }
        }
        assert!(seen > 0 && left.len() > 10);
        let o = prev.map_or("-".to_string(), |p| format!("{:.2}", order(p, eall)));
        writeln!(t, "{n:>4}  {:>17}  {:>18}  {:>14}  {o:>5}", e3(efloor, 1e-12), e3(eall, 1e-12), e3(bound, 1e-12)).unwrap();
                prev = Some(eall);
        errs.push(eall);
        // the bound of the weakly compressible fluid (derived above)
        assert!(efloor < bound, "floor ghost error {efloor} above g 2h/c0² = {bound}");
        assert!(eall < bound, "ghost error {eall} above g 2h/c0² = {bound}");
        // wall pressure rises with depth: deeper floor layers carry more pressure ...
        let means: Vec<f64> = layer_p.iter().filter(|l| l.1 > 0).map(|l| l.0 / l.1 as f64).collect();
        assert!(means.len() >= 3);
        for m in means.windows(2) {
            assert!(m[1] > m[0], "floor layer pressures not rising with depth: {means:?}");
        }
        // ... and the side-wall pressure falls with height
        left.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
        for q in left.windows(2) {
            assert!(q[1].1 < q[0].1, "left-wall pressure not falling with height at y = {}", q[1].0);
        }
    }
    // first order: the error is ∝ h (the ghost–fluid distances)
    for w in errs.windows(2) {
        assert!(order(w[0], w[1]) > 0.9, "hydrostatic ghost error order: {errs:?}");
    }
    insta::assert_snapshot!("hydrostatic_flat_wall", t);
}

// ---------------------------------------------------------------------------------------------
// Hydrostatic pressure around a cylinder (eq. 13)
// ---------------------------------------------------------------------------------------------

/// A cylinder (D = 0.2 m, centre (0.5, 0.35) m) inside a block of water of depth H = 0.8 m at
/// hydrostatic pressure (`exclude_bodies = true`), Δx = 1/40, 1/80, 1/160. Each body ghost that
/// sees fluid is compared with ρ0 g (H − y_ghost): the same bound g 2h/c0² holds as at the flat
/// wall (eq. 13 is exact for a linear field, whatever the geometry, up to ρ_f − ρ0). Columns: body
/// ghosts compared (and those out of reach of the fluid, deep inside the body), the largest
/// relative error, the bound, the order; then the sign check: the pressure of the lowest ghost
/// ring point exceeds that of the highest by about ρ0 g D.
#[test]
fn hydrostatic_cylinder() {
    let depth = 0.8;
    let (c, d) = ([0.5, 0.35], 0.2);
    let mut t = String::new();
    writeln!(t, "1/dx  ghosts  unreached  max rel err  bound g2h/c0^2  order  (p_bottom-p_top)/rho0gD").unwrap();
    let mut prev: Option<f64> = None;
    let mut errs = Vec::new();
    for n in [40usize, 80, 160] {
        let dx = 1.0 / n as f64;
        let (s, _) = scene_with_ghosts(&tank_text(dx, depth, Some((c, d))), |_| {});
        let c0 = s.eos.c0;
        let bound = G * s.kernel.support() / (c0 * c0);
        let w = &s.walls.set;
        let (mut e, mut cnt, mut unreached) = (0.0f64, 0usize, 0usize);
        let (mut top, mut bottom) = ((f64::NEG_INFINITY, 0.0), (f64::INFINITY, 0.0));
        for i in 0..w.len() {
            if w.body[i] != 0 {
                continue;
            }
            if fluid_neighbours(&s, i) == 0 {
                unreached += 1;
                continue;
            }
            cnt += 1;
            let (y, p) = (w.y[i], w.p[i]);
            let exact = RHO0 * G * (depth - y);
            e = e.max((p - exact).abs() / exact);
            if y > top.0 {
                top = (y, p);
            }
            if y < bottom.0 {
                bottom = (y, p);
            }
        }
        // every ghost within 2h of the surface sees fluid
        for i in 0..w.len() {
            if w.body[i] == 0 && s.walls.depth[i] < s.kernel.support() - 0.5 * dx {
                assert!(fluid_neighbours(&s, i) > 0, "a body ghost at depth {} sees no fluid", s.walls.depth[i]);
            }
        }
        let rise = (bottom.1 - top.1) / (RHO0 * G * d);
        let o = prev.map_or("-".to_string(), |p| format!("{:.2}", order(p, e)));
        writeln!(t, "{n:>4}  {cnt:>6}  {unreached:>9}  {:>11}  {:>14}  {o:>5}  {rise:.4}", e3(e, 1e-12), e3(bound, 1e-12)).unwrap();
                prev = Some(e);
        errs.push(e);
        assert!(e < bound, "cylinder ghost error {e} above g 2h/c0² = {bound}");
        // the wall pressure under the cylinder exceeds that on top by ρ0 g (y_top − y_bottom)
        let span = (top.0 - bottom.0) / d;
        assert!(rise > 0.0 && (rise - span).abs() < bound * depth / d, "cylinder pressure rise {rise} vs {span}");
    }
    for w in errs.windows(2) {
        assert!(order(w[0], w[1]) > 0.9, "cylinder ghost error order: {errs:?}");
    }
    insta::assert_snapshot!("hydrostatic_cylinder", t);
}

// ---------------------------------------------------------------------------------------------
// No-slip velocity and Dirichlet temperature at a flat wall (eq. 14 with 2u_w − ũ, 2T_w − T̃)
// ---------------------------------------------------------------------------------------------

const U: f64 = 0.7;
const T_F: f64 = 300.0;
const T_W: f64 = 350.0;

/// A flat wall at rest below y = 0 (periodic in x), fluid [0, 1] × [0, 0.5] moving at U along
/// it, at temperature T_f, wall at T_w; h = 2Δx.
fn flat_wall_text(dx: f64) -> String {
    format!(
        r#"
[case]
name = "flat_wall"

[domain]
width = 1.0
height = 0.5
walls = ["bottom"]
periodic = ["x"]
wall_condition = "no_slip"
wall_temperature = {{ bottom = {T_W} }}

[[fluid]]
min = [0.0, 0.0]
max = [1.0, 0.5]
velocity = [{U}, 0.0]
temperature = {T_F}

[material]
rho0 = 1.0
nu = 0.01
cp = 1.0
conductivity = 0.01

[numerics]
dx = {dx}
h_over_dx = 2.0
c0 = 10.0

[physics]
viscosity = true
heat = true

[output]
t_end = 0.0
interval = 0.1
"#
    )
}

/// Shepard interpolation (fluid + ghosts) at the wall surface y = 0, at 20 points along it;
/// returns the largest |value − target|.
fn at_wall(s: &Scene, vol: &[f64], fluid_field: &[f64], ghost_field: &[f64], target: f64) -> f64 {
    let w = &s.walls.set;
    let wvol: Vec<f64> = w.mass.iter().zip(&w.rho).map(|(m, r)| m / r).collect();
    let srcs = [
        Source { x: &s.fluid.x, y: &s.fluid.y, vol, grid: &s.fluid_grid },
        Source { x: &w.x, y: &w.y, vol: &wvol, grid: &s.wall_grid },
    ];
    (0..20)
        .map(|m| {
            let x = (m as f64 + 0.3) / 20.0;
            let v = operators::shepard(&s.kernel, x, 0.0, &srcs, &[fluid_field, ghost_field]).unwrap();
            (v - target).abs()
        })
        .fold(0.0, f64::max)
}

/// Largest share, over the points of `at_wall`, of the Shepard weight held by ghosts that see no
/// fluid (the deepest layer, at depth 2h − Δx/2: its nearest fluid particle is exactly 2h away,
/// where W = 0). Those ghosts keep the fallback of `Walls::update` (the wall's own velocity, T_w).
fn unreached_share(s: &Scene, vol: &[f64]) -> f64 {
    let w = &s.walls.set;
    let wvol: Vec<f64> = w.mass.iter().zip(&w.rho).map(|(m, r)| m / r).collect();
    let unreached: Vec<f64> = (0..w.len()).map(|i| if fluid_neighbours(s, i) == 0 { wvol[i] } else { 0.0 }).collect();
    let all = [
        Source { x: &s.fluid.x, y: &s.fluid.y, vol, grid: &s.fluid_grid },
        Source { x: &w.x, y: &w.y, vol: &wvol, grid: &s.wall_grid },
    ];
    let un = [Source { x: &w.x, y: &w.y, vol: &unreached, grid: &s.wall_grid }];
    (0..20)
        .map(|m| {
            let x = (m as f64 + 0.3) / 20.0;
            operators::kernel_sum(&s.kernel, x, 0.0, &un) / operators::kernel_sum(&s.kernel, x, 0.0, &all)
        })
        .fold(0.0, f64::max)
}

/// No-slip: with fluid moving uniformly at U the ghosts carry 2·0 − U = −U and the velocity
/// interpolated at the wall surface would be 0 to round-off (the ghost lattice mirrors the fluid
/// lattice), but for the deepest ghost layer: at depth 2h − Δx/2 it sees no fluid (the nearest
/// fluid particle is exactly 2h away) and keeps the wall's own velocity 0 (T_w for the
/// temperature). No fluid particle on the lattice sees that layer either, but the wall point
/// y = 0 does, with a weight share of 2.4e-4 at h = 2Δx: the uniform-field error equals that
/// share exactly (asserted), at every Δx. With a linear shear u = G y the ghosts carry −ũ, ũ the Shepard mean of the fluid
/// around each ghost, which is G at the centroid of the fluid it sees, not G at the mirror point:
/// the wall velocity is then off by a fixed fraction of G Δx (first order; the setup is
/// self-similar at fixed h/Δx, so |u(0)|/(G Δx) is the same at every Δx).
/// Dirichlet temperature: the same with T (ghost T = 2T_w − T̃): uniform T_f gives T_w at the
/// wall to round-off; the linear profile T = T_w + G_T y has the same first-order error.
#[test]
fn no_slip_and_dirichlet_flat_wall() {
    let grad = 2.0; // 1/s
    let grad_t = 100.0; // K/m
    let mut t = String::new();
    writeln!(t, "1/dx  ghost u+U  unreached share  |u(0)|/U uniform  |u(0)|/(G dx) shear  order  |T(0)-Tw|/(Tf-Tw) uniform  |T(0)-Tw|/(GT dx) linear  order").unwrap();
    let (mut pu, mut pt): (Option<f64>, Option<f64>) = (None, None);
    let (mut eu, mut et) = (Vec::new(), Vec::new());
    for n in [20usize, 40, 80] {
        let dx = 1.0 / n as f64;
        let text = flat_wall_text(dx);
        // uniform fluid
        let (s, vol) = scene_with_ghosts(&text, |_| {});
        let mut ghost_dev = 0.0f64;
        for i in 0..s.walls.len() {
            if fluid_neighbours(&s, i) > 0 {
                ghost_dev = ghost_dev.max((s.walls.visc_vx[i] + U).abs().max(s.walls.visc_vy[i].abs()));
            }
        }
        assert!(ghost_dev < 1e-12, "no-slip ghost velocity is not −U: deviation {ghost_dev}");
        let share = unreached_share(&s, &vol);
        let u_uni = at_wall(&s, &vol, &s.fluid.vx, &s.walls.visc_vx, 0.0) / U;
        let t_uni = at_wall(&s, &vol, s.fluid.temperature.as_ref().unwrap(), s.walls.set.temperature.as_ref().unwrap(), T_W) / (T_W - T_F).abs();
        // linear profiles
        let (s, vol) = scene_with_ghosts(&text, |s| {
            let temp = s.fluid.temperature.as_mut().unwrap();
            for i in 0..s.fluid.x.len() {
                s.fluid.vx[i] = grad * s.fluid.y[i];
                temp[i] = T_W + grad_t * s.fluid.y[i];
            }
        });
        let u_lin = at_wall(&s, &vol, &s.fluid.vx, &s.walls.visc_vx, 0.0) / (grad * dx);
        let t_lin = at_wall(&s, &vol, s.fluid.temperature.as_ref().unwrap(), s.walls.set.temperature.as_ref().unwrap(), T_W) / (grad_t * dx);
        let ou = pu.map_or("-".to_string(), |p| format!("{:.2}", order(p, u_lin * dx)));
        let ot = pt.map_or("-".to_string(), |p| format!("{:.2}", order(p, t_lin * dx)));
        writeln!(
            t,
            "{n:>4}  {:>9}  {:>15}  {:>16}  {:>19.3}  {ou:>5}  {:>25}  {:>24.3}  {ot:>5}",
            e3(ghost_dev, 1e-12),
            e3(share, 1e-12),
            e3(u_uni, 1e-12),
            u_lin,
            e3(t_uni, 1e-12),
            t_lin
        )
        .unwrap();
                pu = Some(u_lin * dx);
        pt = Some(t_lin * dx);
        eu.push(u_lin * dx);
        et.push(t_lin * dx);
        // uniform fields: exact at the wall (to round-off) but for the share of the unreached
        // deepest layer, which is small (W(1.75h)/W(0) ≈ 2e-4)
        assert!(share < 1e-3, "unreached ghost share {share}");
        assert!((u_uni - share).abs() < 1e-12, "uniform flow: wall velocity {u_uni} U ≠ share {share}");
        assert!((t_uni - share).abs() < 1e-12, "uniform temperature: wall value off by {t_uni} (T_f − T_w) ≠ share {share}");
        // linear fields: off by less than G h at the wall (h = 2Δx)
        assert!(u_lin < 2.0, "shear: |u(0)| = {u_lin} G Δx");
        assert!(t_lin < 2.0, "linear T: |T(0) − T_w| = {t_lin} G_T Δx");
        // the same Shepard weights build ũ and T̃: the normalised errors agree
        assert!((u_lin - t_lin).abs() < 1e-9 * u_lin.max(1e-300) + 1e-12, "{u_lin} vs {t_lin}");
    }
    for (w, v) in eu.windows(2).zip(et.windows(2)) {
        let (a, b) = (order(w[0], w[1]), order(v[0], v[1]));
        assert!((a - 1.0).abs() < 0.05 && (b - 1.0).abs() < 0.05, "first-order wall error expected: {a}, {b}");
    }
    insta::assert_snapshot!("no_slip_and_dirichlet_flat_wall", t);
}

// ---------------------------------------------------------------------------------------------
// Dirichlet temperature on a heated cylinder
// ---------------------------------------------------------------------------------------------

/// A heated cylinder (D = 0.2, T_w = 330) in a periodic box of fluid at T_f = 300 (no gravity,
/// `exclude_bodies = true`), Δx = D/10, D/20, D/40. The temperature interpolated (fluid + ghosts)
/// at 360 points on the cylinder surface is compared with T_w; at each point it is
/// `T_w + (T_f − T_w)(a − b)/(a + b)` with a, b the fluid and ghost Shepard weights.
/// What the numbers show (not what one might expect): the error does NOT fall with Δx; it
/// rises towards ≈ 0.13. The ghost rings give b ≈ ½ (→ ½ as h/R → 0, the curvature part does
/// fall), but the fluid is a Cartesian lattice with the points closer than Δx/2 to the surface
/// left out (`Scene::new`). Where the surface runs along a lattice row the first row sits at
/// Δx/2 and a ≈ ½ (the flat-wall case above, exact); where it runs at a generic angle the kept
/// points are spread uniformly beyond Δx/2, so the fluid effectively starts Δx/2 off the surface
/// and a ≈ 0.39 at h = 2Δx. As R/Δx grows, more of the circle is "generic", and the error tends
/// to that Δx-scale constant at fixed h/Δx. The ghost values themselves are exact
/// (2T_w − T_f, asserted); the error is the initial fluid placement next to a curved body.
/// Asserted as what is true: bounded by the loss of one fluid row (|error| < 1/3 of the jump)
/// and a mean below 0.2.
#[test]
fn dirichlet_cylinder() {
    let (c, d, tw) = ([0.5, 0.5], 0.2, 330.0);
    let mut t = String::new();
    writeln!(t, "D/dx  mean|T(R)-Tw|/(Tw-Tf)  max|T(R)-Tw|/(Tw-Tf)").unwrap();
    for nd in [10usize, 20, 40] {
        let dx = d / nd as f64;
        let text = format!(
            r#"
[case]
name = "heated_cylinder_walls"

[domain]
width = 1.0
height = 1.0
periodic = ["x", "y"]

[[fluid]]
min = [0.0, 0.0]
max = [1.0, 1.0]
exclude_bodies = true
temperature = {T_F}

[[body]]
shape = "circle"
center = [{cx}, {cy}]
diameter = {d}
temperature = {tw}

[material]
rho0 = 1.0
nu = 0.01
cp = 1.0
conductivity = 0.01

[numerics]
dx = {dx}
h_over_dx = 2.0
c0 = 10.0

[physics]
heat = true

[output]
t_end = 0.0
interval = 0.1
"#,
            cx = c[0],
            cy = c[1]
        );
        let (s, vol) = scene_with_ghosts(&text, |_| {});
        let w = &s.walls.set;
        let wt = w.temperature.as_ref().unwrap();
        // ghosts within reach of the fluid carry 2T_w − T̃ with T̃ = T_f (uniform fluid)
        for i in 0..w.len() {
            if fluid_neighbours(&s, i) > 0 {
                assert!((wt[i] - (2.0 * tw - T_F)).abs() < 1e-9, "ghost T {} ≠ 2T_w − T_f", wt[i]);
            }
        }
        let wvol: Vec<f64> = w.mass.iter().zip(&w.rho).map(|(m, r)| m / r).collect();
        let srcs = [
            Source { x: &s.fluid.x, y: &s.fluid.y, vol: &vol, grid: &s.fluid_grid },
            Source { x: &w.x, y: &w.y, vol: &wvol, grid: &s.wall_grid },
        ];
        let ft = s.fluid.temperature.as_ref().unwrap();
        let errs: Vec<f64> = (0..360)
            .map(|m| {
                let a = 2.0 * PI * (m as f64 + 0.25) / 360.0;
                let (x, y) = (c[0] + 0.5 * d * a.cos(), c[1] + 0.5 * d * a.sin());
                let v = operators::shepard(&s.kernel, x, y, &srcs, &[ft, wt]).unwrap();
                (v - tw).abs() / (tw - T_F)
            })
            .collect();
        let mean = errs.iter().sum::<f64>() / errs.len() as f64;
        let max = errs.iter().cloned().fold(0.0, f64::max);
        writeln!(t, "{nd:>4}  {:>24}  {:>23}", e3(mean, 1e-12), e3(max, 1e-12)).unwrap();
        assert!(max < 1.0 / 3.0, "cylinder wall temperature error {max} (D/dx = {nd})");
        assert!(mean < 0.2, "cylinder mean wall temperature error {mean} (D/dx = {nd})");
    }
    insta::assert_snapshot!("dirichlet_cylinder", t);
}
