//! Snapshot tests that lock the wall interpolation (Adami, Hu & Adams 2012; SPEC §1 eqs. 13–14):
//! the extrapolated ghost pressure of a hydrostatic column at a flat wall and around a
//! cylinder (the sign check of eq. 13: wall pressure rises with depth), the no-slip ghost
//! velocity `2u_w − ũ` and the Dirichlet ghost temperature, the linear extension through the
//! wall `T_w − (T̃ − T_w) d_g/d̄` (d_g the ghost's depth, d̄ that of the Shepard centroid of the
//! fluid it sees), compared with the former `2T_w − T̃`. Scenes are built from
//! case text with `Case::parse` and `Scene::new`, and the ghosts are updated with
//! `Walls::update` exactly as `Scheme::evaluate` does.
//!
//! Tables round to 3 significant digits; round-off-level values print as a class (`<1e-12`).

// The checks index several parallel arrays of one particle set in one loop.
#![allow(clippy::needless_range_loop)]

mod common;
use common::{e3, order};
use std::f64::consts::PI;
use std::fmt::Write;
use thermosph::case::Case;
use thermosph::operators::{self, Source};
use thermosph::scene::Scene;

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
// No-slip velocity and Dirichlet temperature at a flat wall (eq. 14 with 2u_w − ũ and the
// linear extension T_w − (T̃ − T_w) d_g/d̄)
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

/// Ghost volumes m/ρ.
fn ghost_volumes(s: &Scene) -> Vec<f64> {
    let w = &s.walls.set;
    w.mass.iter().zip(&w.rho).map(|(m, r)| m / r).collect()
}

/// The 20 points along the wall surface y = 0 used below.
fn wall_points() -> impl Iterator<Item = (f64, f64)> {
    (0..20).map(|m| ((m as f64 + 0.3) / 20.0, 0.0))
}

/// Shepard interpolation (fluid + ghosts) at the points `pts`.
fn interpolate(s: &Scene, vol: &[f64], fluid_field: &[f64], ghost_field: &[f64], pts: impl Iterator<Item = (f64, f64)>) -> Vec<f64> {
    let w = &s.walls.set;
    let wvol = ghost_volumes(s);
    let srcs = [Source { x: &s.fluid.x, y: &s.fluid.y, vol, grid: &s.fluid_grid }, Source { x: &w.x, y: &w.y, vol: &wvol, grid: &s.wall_grid }];
    pts.map(|(x, y)| operators::shepard(&s.kernel, x, y, &srcs, &[fluid_field, ghost_field]).unwrap()).collect()
}

/// Shepard interpolation (fluid + ghosts) at the wall surface y = 0, at 20 points along it;
/// returns the largest |value − target|.
fn at_wall(s: &Scene, vol: &[f64], fluid_field: &[f64], ghost_field: &[f64], target: f64) -> f64 {
    interpolate(s, vol, fluid_field, ghost_field, wall_points()).iter().map(|v| (v - target).abs()).fold(0.0, f64::max)
}

/// Σ_j W V_j at a point over the sets `srcs` (the Shepard weight).
fn kernel_sum(k: &thermosph::kernel::Kernel, x: f64, y: f64, srcs: &[Source]) -> f64 {
    let mut s = 0.0;
    for src in srcs {
        src.for_each(k, x, y, |j, _, _, r2| s += k.w(r2.sqrt()) * src.vol[j]);
    }
    s
}

/// Share, at each point of `wall_points`, of the Shepard weight held by ghosts that see no
/// fluid (the deepest layer, at depth 2h − Δx/2: its nearest fluid particle is exactly 2h away,
/// where W = 0). Those ghosts keep the fallback of `Walls::update` (the wall's own velocity, T_w).
fn unreached_shares(s: &Scene, vol: &[f64]) -> Vec<f64> {
    let w = &s.walls.set;
    let wvol = ghost_volumes(s);
    let unreached: Vec<f64> = (0..w.len()).map(|i| if fluid_neighbours(s, i) == 0 { wvol[i] } else { 0.0 }).collect();
    let all = [Source { x: &s.fluid.x, y: &s.fluid.y, vol, grid: &s.fluid_grid }, Source { x: &w.x, y: &w.y, vol: &wvol, grid: &s.wall_grid }];
    let un = [Source { x: &w.x, y: &w.y, vol: &unreached, grid: &s.wall_grid }];
    wall_points().map(|(x, y)| kernel_sum(&s.kernel, x, y, &un) / kernel_sum(&s.kernel, x, y, &all)).collect()
}

/// Eq. 14 recomputed here, independently of `Walls::update`: the Shepard mean T̃ of `field` over
/// the fluid seen by ghost w, and the depth into the fluid of the Shepard centroid r̄ of that
/// fluid, d̄ = n·(r̄ − r_w) − d_g (before any floor). None when the ghost sees no fluid.
fn ghost_shepard(s: &Scene, vol: &[f64], w: usize, field: &[f64]) -> Option<(f64, f64)> {
    let g = &s.walls;
    let (x, y, nx, ny) = (g.set.x[w], g.set.y[w], g.nx[w], g.ny[w]);
    let (mut sw, mut st, mut sc) = (0.0, 0.0, 0.0);
    s.fluid_grid.for_each_near(&s.fluid.x, &s.fluid.y, x, y, s.kernel.support2(), |j, dx, dy, r2| {
        let wv = s.kernel.w(r2.sqrt()) * vol[j];
        sw += wv;
        st += field[j] * wv;
        sc -= (dx * nx + dy * ny) * wv; // (r_j − r_w)·n
    });
    (sw > 0.0).then(|| (st / sw, sc / sw - g.depth[w]))
}

/// The ghost temperatures the rule replaced would give, `2T_w − T̃` (T_w where no fluid is
/// seen), for comparison.
fn old_rule_ghosts(s: &Scene, vol: &[f64], field: &[f64]) -> Vec<f64> {
    let tw = s.walls.wall_temperature.as_ref().unwrap();
    (0..s.walls.len()).map(|w| ghost_shepard(s, vol, w, field).map_or(tw[w], |(tt, _)| 2.0 * tw[w] - tt)).collect()
}

/// Largest |ghost T − (T_w − (T̃ − T_w) d_g / max(d̄, Δx/2))| over the ghosts that see fluid, with
/// T̃ and d̄ from `ghost_shepard`: `Walls::update` applies the rule as stated.
fn rule_deviation(s: &Scene, vol: &[f64], field: &[f64]) -> f64 {
    let tw = s.walls.wall_temperature.as_ref().unwrap();
    let wt = s.walls.set.temperature.as_ref().unwrap();
    (0..s.walls.len()).filter_map(|w| ghost_shepard(s, vol, w, field).map(|(tt, db)| (wt[w] - (tw[w] - (tt - tw[w]) * s.walls.depth[w] / db.max(0.5 * s.dx))).abs())).fold(0.0, f64::max)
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
///
/// Dirichlet temperature, ghost T = T_w − (T̃ − T_w) d_g/d̄ (linear extension through the wall,
/// d̄ the depth into the fluid of the Shepard centroid of the fluid seen by the ghost, floored
/// at Δx/2). For the linear profile T = T_w + G_T y every ghost that sees fluid carries
/// T_w − G_T d_g to round-off (asserted, column `ghost dev`). The floor: the third ghost layer
/// (depth 2.5Δx) sees only the first fluid row, so its d̄ is Δx/2 exactly, on the floor but not
/// below it (column `dbar on floor`: ghosts with d̄ within 1e-9 of Δx/2 / ghosts with d̄ below
/// it; those below would be excluded from the exactness check — there are none). The wall value
/// T(0) is then exact but for the unreached deepest layer, which keeps T_w instead of
/// T_w − G_T (2h − Δx/2): at each wall point T(0) − T_w = share · G_T (2h − Δx/2) exactly
/// (asserted), i.e. 3.5 · 2.4e-4 = 8.3e-4 G_T Δx, against 0.101 G_T Δx for the old rule
/// 2T_w − T̃ on the same profile (recomputed here from T̃; it equals the shear error of the
/// velocity, which uses the same formula; asserted). Both are first order (self-similar at
/// fixed h/Δx); the new constant is ≈ 120 times smaller (asserted > 100).
/// A step (uniform fluid at T_f next to the wall at T_w) is no linear field: there the rule
/// extrapolates the zero gradient it sees and the wall value is off by a fixed 0.22 of the jump
/// (the old rule gave T_w but for the unreached share). It is tabulated, not bounded; only the
/// rule itself is checked there (`Walls::update` against T̃ and d̄ recomputed here).
#[test]
fn no_slip_and_dirichlet_flat_wall() {
    let grad = 2.0; // 1/s
    let grad_t = 100.0; // K/m
    let mut t = String::new();
    writeln!(t, "velocity (no-slip 2u_w - u~)").unwrap();
    writeln!(t, "1/dx  ghost u+U  unreached share  |u(0)|/U uniform  |u(0)|/(G dx) shear  order").unwrap();
    let mut tt = String::new();
    writeln!(tt, "temperature, linear T = Tw + GT y (new: Tw - (T~-Tw) dg/dbar; old: 2Tw - T~), and a step").unwrap();
    writeln!(tt, "1/dx  ghost dev [K]  dbar on floor  |T(0)-Tw|/(GT dx) new  order  old  order  old/new  step |T(0)-Tw|/(Tf-Tw)").unwrap();
    let (mut pu, mut pn, mut po): (Option<f64>, Option<f64>, Option<f64>) = (None, None, None);
    let (mut eu, mut en) = (Vec::new(), Vec::new());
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
        let shares = unreached_shares(&s, &vol);
        let share = shares.iter().cloned().fold(0.0, f64::max);
        let u_uni = at_wall(&s, &vol, &s.fluid.vx, &s.walls.visc_vx, 0.0) / U;
        let ft = s.fluid.temperature.as_ref().unwrap();
        let t_step = at_wall(&s, &vol, ft, s.walls.set.temperature.as_ref().unwrap(), T_W) / (T_W - T_F).abs();
        let dev_step = rule_deviation(&s, &vol, ft);
        assert!(dev_step < 1e-10, "step: ghost temperatures off the rule by {dev_step} K");
        // linear profiles
        let (s, vol) = scene_with_ghosts(&text, |s| {
            let temp = s.fluid.temperature.as_mut().unwrap();
            for i in 0..s.fluid.x.len() {
                s.fluid.vx[i] = grad * s.fluid.y[i];
                temp[i] = T_W + grad_t * s.fluid.y[i];
            }
        });
        let ft = s.fluid.temperature.as_ref().unwrap();
        let wt = s.walls.set.temperature.as_ref().unwrap();
        let dev_lin = rule_deviation(&s, &vol, ft);
        assert!(dev_lin < 1e-10, "linear T: ghost temperatures off the rule by {dev_lin} K");
        // the ghosts: T_w − G_T d_g, exact
        let (mut tdev, mut on_floor, mut below_floor, mut deep) = (0.0f64, 0usize, 0usize, 0.0f64);
        for i in 0..s.walls.len() {
            let Some((_, dbar)) = ghost_shepard(&s, &vol, i, ft) else {
                deep = deep.max(s.walls.depth[i]);
                continue;
            };
            if (dbar - 0.5 * dx).abs() < 1e-9 * dx {
                on_floor += 1;
            } else if dbar < 0.5 * dx {
                below_floor += 1;
                continue;
            }
            tdev = tdev.max((wt[i] - (T_W - grad_t * s.walls.depth[i])).abs());
        }
        assert!(tdev < 1e-10, "linear T: ghost off T_w − G_T d_g by {tdev} K");
        assert_eq!(below_floor, 0, "ghosts with d̄ below Δx/2 at a flat wall");
        assert!((deep - (s.kernel.support() - 0.5 * dx)).abs() < 1e-12, "unreached layer at depth {deep}");
        // the wall value: T_w but for the unreached layer's share of G_T d_deep, at every point
        let shares = unreached_shares(&s, &vol);
        let tv = interpolate(&s, &vol, ft, wt, wall_points());
        for (v, sh) in tv.iter().zip(&shares) {
            let pred = sh * grad_t * deep;
            assert!((v - T_W - pred).abs() < 1e-9 * grad_t * dx, "wall T − T_w = {} vs share · G_T d_deep = {pred}", v - T_W);
        }
        let t_new = tv.iter().map(|v| (v - T_W).abs()).fold(0.0, f64::max) / (grad_t * dx);
        let old = old_rule_ghosts(&s, &vol, ft);
        let t_old = at_wall(&s, &vol, ft, &old, T_W) / (grad_t * dx);
        let u_lin = at_wall(&s, &vol, &s.fluid.vx, &s.walls.visc_vx, 0.0) / (grad * dx);
        let ou = pu.map_or("-".to_string(), |p| format!("{:.2}", order(p, u_lin * dx)));
        let on = pn.map_or("-".to_string(), |p| format!("{:.2}", order(p, t_new * dx)));
        let oo = po.map_or("-".to_string(), |p| format!("{:.2}", order(p, t_old * dx)));
        writeln!(t, "{n:>4}  {:>9}  {:>15}  {:>16}  {:>19.3}  {ou:>5}", e3(ghost_dev, 1e-12), e3(share, 1e-12), e3(u_uni, 1e-12), u_lin).unwrap();
        writeln!(tt, "{n:>4}  {:>13}  {:>13}  {:>22}  {on:>5}  {t_old:.3}  {oo:>5}  {:>7.0}  {:>25.3}", e3(tdev, 1e-10), format!("{on_floor}/{below_floor}"), e3(t_new, 1e-12), t_old / t_new, t_step)
            .unwrap();
        pu = Some(u_lin * dx);
        pn = Some(t_new * dx);
        po = Some(t_old * dx);
        eu.push(u_lin * dx);
        en.push(t_new * dx);
        // uniform fields: exact at the wall (to round-off) but for the share of the unreached
        // deepest layer, which is small (W(1.75h)/W(0) ≈ 2e-4)
        assert!(share < 1e-3, "unreached ghost share {share}");
        assert!((u_uni - share).abs() < 1e-12, "uniform flow: wall velocity {u_uni} U ≠ share {share}");
        // linear fields: off by less than G h at the wall (h = 2Δx)
        assert!(u_lin < 2.0, "shear: |u(0)| = {u_lin} G Δx");
        // the old rule is the no-slip formula: the same normalised error as the shear
        assert!((u_lin - t_old).abs() < 1e-9 * u_lin, "old rule {t_old} vs shear {u_lin}");
        // the new rule: the unreached share only (asserted pointwise above), far below the old
        assert!(t_new < (s.kernel.support() / dx) * 1e-3, "linear T: |T(0) − T_w| = {t_new} G_T Δx");
        assert!(t_old > 100.0 * t_new, "new rule not much better than the old: {t_new} vs {t_old}");
    }
    for (w, v) in eu.windows(2).zip(en.windows(2)) {
        let (a, b) = (order(w[0], w[1]), order(v[0], v[1]));
        assert!((a - 1.0).abs() < 0.05 && (b - 1.0).abs() < 0.05, "first-order wall error expected: {a}, {b}");
    }
    t.push_str(&tt);
    insta::assert_snapshot!("no_slip_and_dirichlet_flat_wall", t);
}

// ---------------------------------------------------------------------------------------------
// Dirichlet temperature on a heated cylinder
// ---------------------------------------------------------------------------------------------

/// Steady radial conduction between r = R_i (at T_i) and r = R_o (at T_o).
fn log_profile(r: f64, ri: f64, ro: f64, ti: f64, to: f64) -> f64 {
    to + (ti - to) * (r / ro).ln() / (ri / ro).ln()
}

/// A heated cylinder (D = 0.2, R_i = 0.1, T_w = T_i = 330) in a periodic box [0, 1]² (no gravity,
/// `exclude_bodies = true`), Δx = D/10, D/20, D/40, h = 2Δx. The fluid carries the steady
/// conduction profile T(r) = T_o + (T_i − T_o) ln(r/R_o)/ln(R_i/R_o), R_o = 0.4, T_o = 300: a
/// field that meets the Dirichlet wall (T(R_i) = T_w), with gradient G = (T_i − T_o)/(R_i
/// ln(R_i/R_o)) = −216 K/m at the surface. All errors are in units of T_i − T_o.
/// Columns: ghosts that see fluid (and those that do not, deep inside), the reached ghosts whose
/// d̄ was below Δx/2 and floored; the largest |ghost − T(r_g)| (the exact profile continued
/// inside, r_g < R_i) over the first ring and over every reached ghost, for the new rule and the
/// old `2T_w − T̃` (recomputed here from T̃); `tangent dev`, the departure of the exact profile
/// from its tangent at the deepest reached ghost depth (2h − 3Δx/2), which is what a linear
/// extension leaves out; the temperature interpolated (fluid + ghosts) at 360 points on the
/// surface, mean and max |T(R) − T_w|, new and old; `dn/dx`, mean and most negative normal offset
/// (into the fluid, in Δx) of the Shepard centroid of fluid + ghosts at those points; `resid`, the
/// largest |T(R) − (T_w + G dn)|; orders between resolutions.
/// What the numbers show. Ghosts: the first ring is 20–50 times closer to the profile than with
/// the old rule; over all reached ghosts the error falls at second order and is about the
/// tangent deviation: it is the log profile's curvature. Surface: with ghosts that continue a
/// linear field, the Shepard value at a surface point is the field at the centroid of fluid +
/// ghosts, T_w + G dn; `resid` (curvature and the Shepard mean of a curved field) falls at about
/// first order or better, and at D/Δx = 40 G dn is most of the error. The centroid offset is the
/// known fluid placement: `Scene::new` leaves out lattice points closer than Δx/2 to the body, so
/// where the surface runs at an angle to the lattice the fluid starts up to ≈ Δx/2 off it while
/// the ghost rings start at the surface: the centroid is pulled into the body (dn < 0, and with
/// G < 0 the surface value comes out above T_w). As R/Δx grows, more of the circle is at a generic
/// angle and dn/Δx grows (−0.018 → −0.046 mean), so the surface error does NOT fall from D/Δx = 20
/// to 40: it is G·dn, O(Δx) with a constant still growing at these resolutions. It stays 2–4 times
/// below the old rule's and far below the |G| Δx/2 that a whole missing half-row would cost.
/// Asserted: the rule as stated (`Walls::update` against T̃ and d̄ recomputed here, round-off);
/// first-ring error below a tenth of the old rule's and falling, all-ghost error below the old
/// rule's and falling at order > 1.8; surface mean and max below the old rule's; dn < 0 on
/// average; max |T(R) − T_w| < |G| Δx/4 (the centroid moves by less than half the gap); `resid`
/// falling at order > 1.
#[test]
fn dirichlet_cylinder() {
    let (c, d) = ([0.5, 0.5], 0.2);
    let (ri, ro, ti, to): (f64, f64, f64, f64) = (0.5 * d, 0.4, 330.0, 300.0);
    let dt = ti - to;
    let grad = (ti - to) / (ri * (ri / ro).ln());
    let mut t = String::new();
    writeln!(t, "log profile, Ri = 0.1, Ro = 0.4, Ti = Tw = 330, To = 300; errors / (Ti - To)").unwrap();
    writeln!(t, "D/dx  reached  unreached  floored | ghost ring1 new  old  order | ghost all new  old  order  tangent dev | surface mean new  order  max new  order | mean old  max old | dn/dx mean  max  resid  order").unwrap();
    let mut rows: Vec<[f64; 8]> = Vec::new();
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
temperature = {to}

[[body]]
shape = "circle"
center = [{cx}, {cy}]
diameter = {d}
temperature = {ti}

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
        let (s, vol) = scene_with_ghosts(&text, |s| {
            let temp = s.fluid.temperature.as_mut().unwrap();
            for i in 0..s.fluid.x.len() {
                temp[i] = log_profile((s.fluid.x[i] - c[0]).hypot(s.fluid.y[i] - c[1]), ri, ro, ti, to);
            }
        });
        let w = &s.walls.set;
        let wt = w.temperature.as_ref().unwrap();
        let ft = s.fluid.temperature.as_ref().unwrap();
        let dev = rule_deviation(&s, &vol, ft);
        assert!(dev < 1e-10, "cylinder ghosts off the rule by {dev} K");
        let old = old_rule_ghosts(&s, &vol, ft);
        let (mut reached, mut unreached, mut floored) = (0usize, 0usize, 0usize);
        let (mut g1n, mut g1o, mut gan, mut gao, mut dreach) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for i in 0..w.len() {
            let Some((_, dbar)) = ghost_shepard(&s, &vol, i, ft) else {
                unreached += 1;
                continue;
            };
            reached += 1;
            dreach = dreach.max(s.walls.depth[i]);
            if dbar < 0.5 * dx {
                floored += 1;
            }
            let exact = log_profile((w.x[i] - c[0]).hypot(w.y[i] - c[1]), ri, ro, ti, to);
            let (en, eo) = ((wt[i] - exact).abs() / dt, (old[i] - exact).abs() / dt);
            gan = gan.max(en);
            gao = gao.max(eo);
            if s.walls.depth[i] < dx {
                g1n = g1n.max(en);
                g1o = g1o.max(eo);
            }
        }
        let pts: Vec<(f64, f64)> = (0..360)
            .map(|m| {
                let a = 2.0 * PI * (m as f64 + 0.25) / 360.0;
                (c[0] + ri * a.cos(), c[1] + ri * a.sin())
            })
            .collect();
        let stats = |v: &[f64]| {
            let e: Vec<f64> = v.iter().map(|x| (x - ti).abs() / dt).collect();
            (e.iter().sum::<f64>() / e.len() as f64, e.iter().cloned().fold(0.0, f64::max))
        };
        let tv = interpolate(&s, &vol, ft, wt, pts.iter().cloned());
        let (mn, mx) = stats(&tv);
        let (mo, xo) = stats(&interpolate(&s, &vol, ft, &old, pts.iter().cloned()));
        // normal offset of the Shepard centroid of fluid + ghosts at each surface point, and what
        // is left of the error once G·dn is taken off
        let wvol = ghost_volumes(&s);
        let (mut dsum, mut dmax, mut resid) = (0.0, 0.0f64, 0.0f64);
        for (&(x, y), v) in pts.iter().zip(&tv) {
            let (nx, ny) = ((x - c[0]) / ri, (y - c[1]) / ri);
            let (mut sw, mut sn) = (0.0, 0.0);
            let mut add = |px: &[f64], py: &[f64], pv: &[f64], grid| {
                Source { x: px, y: py, vol: pv, grid }.for_each(&s.kernel, x, y, |j, dx, dy, r2| {
                    let wv = s.kernel.w(r2.sqrt()) * pv[j];
                    sw += wv;
                    sn -= (dx * nx + dy * ny) * wv;
                })
            };
            add(&s.fluid.x, &s.fluid.y, &vol, &s.fluid_grid);
            add(&w.x, &w.y, &wvol, &s.wall_grid);
            let dn = sn / sw;
            resid = resid.max((v - (ti + grad * dn)).abs() / dt);
            dsum += dn / dx;
            dmax = if (dn / dx).abs() > dmax.abs() { dn / dx } else { dmax };
        }
        let dmean = dsum / pts.len() as f64;
        // the exact profile's departure from its tangent at the deepest reached ghost depth
        let curv = (log_profile(ri - dreach, ri, ro, ti, to) - (ti - grad * dreach)).abs() / dt;
        rows.push([g1n, gan, mn, mx, mo, xo, resid, curv]);
        let k = rows.len();
        let o = |j: usize| if k > 1 { format!("{:.2}", order(rows[k - 2][j], rows[k - 1][j])) } else { "-".to_string() };
        writeln!(
            t,
            "{nd:>4}  {reached:>7}  {unreached:>9}  {floored:>7} | {:>15}  {:>8}  {:>5} | {:>13}  {:>8}  {:>5}  {:>11} | {:>16}  {:>5}  {:>7}  {:>5} | {:>8}  {:>7} | {:>10.3}  {:.3}  {}  {:>5}",
            e3(g1n, 1e-12),
            e3(g1o, 1e-12),
            o(0),
            e3(gan, 1e-12),
            e3(gao, 1e-12),
            o(1),
            e3(curv, 1e-12),
            e3(mn, 1e-12),
            o(2),
            e3(mx, 1e-12),
            o(3),
            e3(mo, 1e-12),
            e3(xo, 1e-12),
            dmean,
            dmax,
            e3(resid, 1e-12),
            o(6)
        )
        .unwrap();
        // the rule is applied as stated, and beats the old one everywhere
        assert!(g1n < 0.1 * g1o && gan < gao, "cylinder ghosts: new {g1n}, {gan} vs old {g1o}, {gao}");
        assert!(mn < mo && mx < xo, "cylinder surface: new {mn}, {mx} vs old {mo}, {xo}");
        // the fluid gap pulls the centroid into the body (dn < 0; with G < 0, T(R) > T_w); a
        // gap of at most Δx/2 moves it by less than half of that: |T(R) − T_w| < |G| Δx/4
        assert!(dmean < 0.0, "centroid offset {dmean} Δx not into the body");
        assert!(mx < grad.abs() * dx / 4.0 / dt, "surface error {mx} above |G| Δx/4 = {}", grad.abs() * dx / 4.0 / dt);
    }
    for r in rows.windows(2) {
        // ghosts: ring 1 falls, all reached ghosts at second order (the curvature of the log
        // profile, which a linear extension cannot follow, over depths up to 2h − 3Δx/2)
        assert!(r[1][0] < r[0][0], "first-ring ghost error not falling: {:?}", rows);
        assert!(order(r[0][1], r[1][1]) > 1.8, "ghost error order: {:?}", rows);
        // surface: what is left after the centroid offset falls at least at first order
        assert!(order(r[0][6], r[1][6]) > 1.0, "surface residual order: {:?}", rows);
    }
    insta::assert_snapshot!("dirichlet_cylinder", t);
}

/// The impermeability guard (`integrator::impermeable`): a particle behind the cylinder's surface
/// loses the inward part of its velocity and keeps the tangential part; one moving out, and
/// one in the fluid, are left alone; the deepest is returned (the first of equal depths).
#[test]
fn impermeability_guard_removes_only_inward_velocity_behind_a_surface() {
    let mut s = Scene::new(&Case::parse(&tank_text(0.05, 1.0, Some(([0.5, 0.5], 0.4)))).unwrap()).unwrap();
    let (c, r) = ([0.5, 0.5], 0.2);
    // three particles: behind the top of the surface moving in and sideways, behind it moving
    // out, and in the fluid moving towards the body
    let cases = [([c[0], c[1] + r - 0.01], [0.3, -1.0]), ([c[0], c[1] + r - 0.01], [0.3, 1.0]), ([c[0], c[1] + r + 0.05], [0.0, -1.0])];
    for (k, (p, v)) in cases.iter().enumerate() {
        s.fluid.x[k] = p[0];
        s.fluid.y[k] = p[1];
        s.fluid.vx[k] = v[0];
        s.fluid.vy[k] = v[1];
    }
    let moved: Vec<[f64; 2]> = (0..s.fluid.len()).map(|i| [s.fluid.vx[i], s.fluid.vy[i]]).collect();
    let (n, (deepest, depth)) = thermosph::integrator::impermeable(&mut s);
    assert_eq!(n, 1, "exactly the inward particle behind the surface is corrected");
    assert!((depth - 0.01).abs() < 1e-12, "the deepest particle lies 0.01 behind the surface, not {depth}");
    assert_eq!(deepest, 0, "particles 0 and 1 lie equally deep: the first is reported");
    assert!((s.fluid.vx[0] - 0.3).abs() < 1e-12 && s.fluid.vy[0].abs() < 1e-12, "({}, {})", s.fluid.vx[0], s.fluid.vy[0]);
    for i in 1..s.fluid.len() {
        assert_eq!([s.fluid.vx[i], s.fluid.vy[i]], moved[i], "particle {i} changed");
    }
}

/// A step records where and when its deepest particle was (summary.json
/// `max_wall_penetration_at`): a particle put 0.01 behind the cylinder's surface is found
/// there, at the step's end time.
#[test]
fn the_step_records_where_the_deepest_particle_was() {
    let mut s = Scene::new(&Case::parse(&tank_text(0.05, 1.0, Some(([0.5, 0.5], 0.4)))).unwrap()).unwrap();
    let (c, r) = ([0.5, 0.5], 0.2);
    s.fluid.x[0] = c[0];
    s.fluid.y[0] = c[1] + r - 0.01;
    let mut sc = thermosph::scheme::Scheme::new(&s);
    let mut integ = thermosph::integrator::Integrator::default();
    let dt = integ.prepare(&mut s, &mut sc).unwrap();
    integ.step(&mut s, &mut sc, dt).unwrap();
    let at = integ.max_penetration_at.expect("a particle behind the surface");
    let (dist, _) = thermosph::scene::nearest_wall(&s.case.domain, &s.bodies, [at.x, at.y]).unwrap();
    eprintln!("deepest {:.3e} at ({:.4}, {:.4}), t = {:.3e}", integ.max_penetration, at.x, at.y, at.t);
    assert_eq!(at.t, s.t);
    assert!((-dist - integ.max_penetration).abs() < 1e-14, "({}, {}) lies {} behind, recorded {}", at.x, at.y, -dist, integ.max_penetration);
    assert!((integ.max_penetration - 0.01).abs() < 1e-3 && (at.x - c[0]).abs() < 1e-3, "{at:?}");
}

/// A closed 0.2 m square tank filled with water at rest, no gravity, shifting on (its wall
/// guard reaches one spacing); Δx = 0.01, h = 2Δx.
fn corner_tank() -> Scene {
    let text = r#"
[case]
name = "corner"

[domain]
width = 0.2
height = 0.2
walls = ["left", "right", "bottom", "top"]

[[fluid]]
min = [0.0, 0.0]
max = [0.2, 0.2]

[material]
rho0 = 1000.0
nu = 1.0e-6
gravity = [0.0, 0.0]

[numerics]
dx = 0.01
h_over_dx = 2.0
u_ref = 1.0
c0_factor = 10.0

[physics]
shifting = true

[output]
t_end = 0.0
interval = 0.1
"#;
    Scene::new(&Case::parse(text).unwrap()).unwrap()
}

/// The shifting wall guard in a corner (`shifting::guard_walls`, within one spacing of two
/// walls): the particle in the bottom-left corner, drawn out of it to (0.85Δx, 0.85Δx), is
/// shifted back towards the corner, along the diagonal, yet moves towards neither wall in a
/// step (at rest, with the flow's speed set by one particle far off). Guarded against the
/// nearest wall alone, the left, it moved down by the shift's whole vertical part: in the
/// bottom-right corner of `heat_strip_surge` at Δx = 0.0025 that walked particles 1.3Δx into
/// the corner.
#[test]
fn shifting_in_a_corner_moves_a_particle_towards_neither_wall() {
    let mut s = corner_tank();
    let dx = s.dx;
    let corner = (0..s.fluid.len()).find(|&i| s.fluid.x[i] < dx && s.fluid.y[i] < dx).unwrap();
    let far = (0..s.fluid.len()).find(|&i| (s.fluid.x[i] - 0.105).abs() < 1e-9 && (s.fluid.y[i] - 0.105).abs() < 1e-9).unwrap();
    s.fluid.x[corner] = 0.85 * dx;
    s.fluid.y[corner] = 0.85 * dx;
    s.fluid.vx[far] = 1.0;
    let mut sc = thermosph::scheme::Scheme::new(&s);
    let mut integ = thermosph::integrator::Integrator::default();
    let dt = integ.prepare(&mut s, &mut sc).unwrap();
    integ.step(&mut s, &mut sc, dt).unwrap();
    // the step's shift sum (of its last evaluation) points into the corner, along the diagonal
    let r = sc.rates[corner].shift;
    assert!(r[0] > 0.0 && r[1] > 0.0 && (r[0] - r[1]).abs() < 1e-6 * r[0].abs(), "shift sum {r:?} (δr ∝ −sum)");
    let moved = [s.fluid.x[corner] / dx - 0.85, s.fluid.y[corner] / dx - 0.85];
    eprintln!("corner particle moved by ({:.3e}, {:.3e}) Δx", moved[0], moved[1]);
    // its own speed moves it by dt²·a, below 10⁻⁶Δx here; guarded against the left wall
    // alone, the shift moved it 0.074Δx down
    assert!(moved[0] > -1e-6 && moved[1] > -1e-6, "moved towards a wall by ({:.3e}, {:.3e}) Δx", moved[0], moved[1]);
}

/// The impermeability guard behind two walls at once (a corner): a particle behind both, moving
/// into the corner, loses both inward parts; the depth reported is the deeper of the two.
#[test]
fn impermeability_guard_in_a_corner_removes_the_velocity_into_both_walls() {
    let mut s = corner_tank();
    let dx = s.dx;
    s.fluid.x[0] = 0.2 + 0.1 * dx;
    s.fluid.y[0] = -0.2 * dx;
    s.fluid.vx[0] = 0.5;
    s.fluid.vy[0] = -0.3;
    let (n, (deepest, depth)) = thermosph::integrator::impermeable(&mut s);
    assert_eq!((n, deepest), (1, 0));
    assert!((depth - 0.2 * dx).abs() < 1e-15, "depth {depth}");
    assert_eq!([s.fluid.vx[0], s.fluid.vy[0]], [0.0, 0.0]);
}
