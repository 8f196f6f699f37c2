//! Solid walls by ghost particles (Adami, Hu & Adams 2012), eqs. 13–14 with the sign of SPEC §1:
//! `p_w = [Σ_f p_f W_wf + (g − a_w)·Σ_f ρ_f r_wf W_wf] / Σ_f W_wf`, `f̃_w = Σ_f f_f W_wf V_f / Σ_f W_wf V_f`.
//! Layers are ⌈2h/Δx⌉ deep so that a fluid particle at a wall sees a full support.

use crate::case::{Case, Side, WallCondition};
use crate::eos::Eos;
use crate::geometry::{ring, BodyShape};
use crate::kernel::Kernel;
use crate::neighbours::Neighbours;
use crate::particles::{Kind, Particle, Particles};
use rayon::prelude::*;

/// Ghost particles of all walls and bodies, with their boundary data.
#[derive(Clone, Debug)]
pub struct Walls {
    /// Positions, mass, body id; `vx, vy` hold the wall's own velocity (used by continuity),
    /// `p, rho` the extrapolated pressure and density (eq. 13), `temperature` the ghost value.
    pub set: Particles,
    /// Unit normal of the wall surface nearest each ghost, pointing into the fluid.
    pub nx: Vec<f64>,
    pub ny: Vec<f64>,
    /// Ghost velocity used by the viscous term (no-slip `2u_w − ũ`, free-slip mirrored normal part).
    pub visc_vx: Vec<f64>,
    pub visc_vy: Vec<f64>,
    pub free_slip: Vec<bool>,
    /// Dirichlet wall temperature per ghost (NaN: adiabatic); present when heat is on.
    pub wall_temperature: Option<Vec<f64>>,
    /// Depth of each ghost below the wall surface.
    pub depth: Vec<f64>,
    /// Free-surface flows: ghost pressure floored at the ambient 0 (no wall suction).
    pub no_suction: bool,
    /// Particle spacing Δx.
    pub spacing: f64,
}

/// What a generator returns per ghost: position, volume, inward normal, depth.
struct Ghost {
    p: [f64; 2],
    vol: f64,
    n: [f64; 2],
    depth: f64,
}

/// Ghosts of the tank walls on the listed sides of `[0, w] × [0, hgt]`; corners belong to the
/// left and right walls. Bottom and top walls reach `ext[0]` beyond x = 0 and `ext[1]` beyond
/// x = w (under the buffers of open boundaries, so that a buffer sees the wall as the fluid does).
fn tank_ghosts(side: Side, w: f64, hgt: f64, dx: f64, layers: usize, sides: &[Side], ext: [f64; 2]) -> Vec<Ghost> {
    let t = layers as f64 * dx;
    let mut v = Vec::new();
    let (ylo, yhi) = (if sides.contains(&Side::Bottom) { -t } else { 0.0 }, if sides.contains(&Side::Top) { hgt + t } else { hgt });
    let mut push = |x: f64, y: f64| {
        // nearest point of the fluid box, for the normal and the depth
        let q = [x.clamp(-ext[0], w + ext[1]), y.clamp(0.0, hgt)];
        let (ddx, ddy) = (q[0] - x, q[1] - y);
        let d = ddx.hypot(ddy);
        v.push(Ghost { p: [x, y], vol: dx * dx, n: [ddx / d, ddy / d], depth: d });
    };
    let ny = ((yhi - ylo) / dx).round() as usize;
    let nx = ((w + ext[0] + ext[1]) / dx).round() as usize;
    for k in 0..layers {
        let off = (k as f64 + 0.5) * dx;
        match side {
            Side::Left | Side::Right => {
                let x = if side == Side::Left { -off } else { w + off };
                for j in 0..ny {
                    push(x, ylo + (j as f64 + 0.5) * dx);
                }
            }
            Side::Bottom | Side::Top => {
                let y = if side == Side::Bottom { -off } else { hgt + off };
                for i in 0..nx {
                    push(-ext[0] + (i as f64 + 0.5) * dx, y);
                }
            }
        }
    }
    v
}

/// Ghosts filling a body in layers inward from its surface: concentric rings for a circle,
/// concentric square rings for a square, rings outward from the circle of a ring container.
pub fn body_ghosts(shape: &BodyShape, dx: f64, layers: usize) -> Vec<[f64; 3]> {
    body_ghost_list(shape, dx, layers).into_iter().map(|g| [g.p[0], g.p[1], g.vol]).collect()
}

fn body_ghost_list(shape: &BodyShape, dx: f64, layers: usize) -> Vec<Ghost> {
    use std::f64::consts::PI;
    let mut v = Vec::new();
    match *shape {
        BodyShape::Circle { center, radius } => {
            for k in 0..layers {
                let depth = (k as f64 + 0.5) * dx;
                let r = radius - depth;
                if r < 0.25 * dx {
                    if r > -0.5 * dx {
                        // the centre: one particle holds what is left of the disk
                        let rem = (radius - k as f64 * dx).max(0.0);
                        v.push(Ghost { p: center, vol: PI * rem * rem, n: [1.0, 0.0], depth: radius });
                    }
                    break;
                }
                for (p, vol, a) in ring(center, r, dx, k % 2 == 1) {
                    v.push(Ghost { p, vol, n: [a.cos(), a.sin()], depth });
                }
            }
        }
        BodyShape::Ring { center, radius } => {
            for k in 0..layers {
                let depth = (k as f64 + 0.5) * dx;
                for (p, vol, a) in ring(center, radius + depth, dx, k % 2 == 1) {
                    v.push(Ghost { p, vol, n: [-a.cos(), -a.sin()], depth });
                }
            }
        }
        BodyShape::Square { center, half } => {
            for k in 0..layers {
                let depth = (k as f64 + 0.5) * dx;
                let a = half - depth;
                if a < 0.25 * dx {
                    if a > -0.5 * dx {
                        let rem = (half - k as f64 * dx).max(0.0);
                        v.push(Ghost { p: center, vol: 4.0 * rem * rem, n: [1.0, 0.0], depth: half });
                    }
                    break;
                }
                let ns = ((2.0 * a / dx).round() as usize).max(1);
                let step = 2.0 * a / ns as f64;
                let vol = step * dx;
                // each side owns its first corner: (−a,−a)→(a,−a)→(a,a)→(−a,a)
                let sides = [([-a, -a], [1.0, 0.0], [0.0, -1.0]), ([a, -a], [0.0, 1.0], [1.0, 0.0]), ([a, a], [-1.0, 0.0], [0.0, 1.0]), ([-a, a], [0.0, -1.0], [-1.0, 0.0])];
                for (start, dir, nrm) in sides {
                    for i in 0..ns {
                        let s = i as f64 * step;
                        let p = [center[0] + start[0] + s * dir[0], center[1] + start[1] + s * dir[1]];
                        let n = if i == 0 { shape.normal(p) } else { nrm };
                        v.push(Ghost { p, vol, n, depth });
                    }
                }
            }
        }
    }
    v
}

impl Walls {
    /// Builds every ghost of the case: tank walls first, then bodies in case order.
    pub fn from_case(case: &Case, dx: f64, eos: &Eos) -> Walls {
        let heat = case.physics.heat;
        let layers = case.wall_layers();
        let d = &case.domain;
        let rho0 = case.material.rho0;
        let mut w = Walls {
            set: Particles::new(heat),
            nx: vec![],
            ny: vec![],
            visc_vx: vec![],
            visc_vy: vec![],
            free_slip: vec![],
            wall_temperature: heat.then(Vec::new),
            depth: vec![],
            no_suction: case.physics.free_surface,
            spacing: dx,
        };
        let add = |w: &mut Walls, g: Ghost, body: i32, vel: [f64; 2], cond: WallCondition, tw: Option<f64>| {
            w.set.push(Particle { x: g.p[0], y: g.p[1], vx: vel[0], vy: vel[1], rho: rho0, p: eos.p0, mass: rho0 * g.vol, kind: Kind::Wall, body, temperature: tw.unwrap_or(0.0) });
            w.nx.push(g.n[0]);
            w.ny.push(g.n[1]);
            w.visc_vx.push(vel[0]);
            w.visc_vy.push(vel[1]);
            w.free_slip.push(cond == WallCondition::FreeSlip);
            w.depth.push(g.depth);
            if let Some(t) = &mut w.wall_temperature {
                t.push(tw.unwrap_or(f64::NAN));
            }
        };
        for &side in &d.walls {
            let vel = d.wall_velocity.get(&side).copied().unwrap_or([0.0; 2]);
            let ext = [case.buffer_depth(Side::Left), case.buffer_depth(Side::Right)];
            for g in tank_ghosts(side, d.width, d.height, dx, layers, &d.walls, ext) {
                // the ghost's nearest wall point, g.p + depth·n, along the wall
                let along = if matches!(side, Side::Bottom | Side::Top) { g.p[0] + g.depth * g.n[0] } else { g.p[1] + g.depth * g.n[1] };
                let tw = d.wall_temperature_at(side, along);
                add(&mut w, g, -1, vel, d.wall_condition, tw);
            }
        }
        for (b, body) in case.body.iter().enumerate() {
            let shape = case.body_geometry(b).expect("validated case");
            for g in body_ghost_list(&shape, dx, layers) {
                add(&mut w, g, b as i32, [0.0; 2], body.condition, body.temperature);
            }
        }
        w
    }

    pub fn len(&self) -> usize {
        self.set.len()
    }

    pub fn is_empty(&self) -> bool {
        self.set.is_empty()
    }

    /// Eqs. 13–14: ghost pressure (→ density by eq. 4), viscous velocity and temperature from
    /// the fluid around each ghost. `fluid_vol` are the fluid volumes m/ρ; `near` finds the
    /// fluid around each ghost (the fluid grid, or lists built for the ghosts).
    pub fn update<N: Neighbours>(&mut self, k: &Kernel, fluid: &Particles, fluid_vol: &[f64], near: &N, gravity: [f64; 2], eos: &Eos) {
        let no_suction = self.no_suction;
        let (fx, fy, fvx, fvy, fp, frho) = (&fluid.x, &fluid.y, &fluid.vx, &fluid.vy, &fluid.p, &fluid.rho);
        let ft = fluid.temperature.as_deref();
        let s = &mut self.set;
        let (wx, wy, wvx, wvy) = (&s.x, &s.y, &s.vx, &s.vy);
        let (nx, ny, slip) = (&self.nx, &self.ny, &self.free_slip);
        let twall = self.wall_temperature.as_deref();
        let (depth, spacing) = (&self.depth, self.spacing);
        let mut tout = s.temperature.take();
        let r2max = k.support2();
        let update_one = |w: usize, p: &mut f64, rho: &mut f64, uvx: &mut f64, uvy: &mut f64, t: Option<&mut f64>| {
            let (mut sw, mut sp, mut srx, mut sry, mut swv, mut sux, mut suy, mut st) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
            let (mut scx, mut scy) = (0.0, 0.0);
            near.visit(
                w,
                fx,
                fy,
                wx[w],
                wy[w],
                r2max,
                #[inline(always)]
                |f, dx, dy, r2| {
                    let wk = k.pair(r2.sqrt()).0;
                    sw += wk;
                    sp += fp[f] * wk;
                    srx += frho[f] * dx * wk;
                    sry += frho[f] * dy * wk;
                    let wv = wk * fluid_vol[f];
                    swv += wv;
                    sux += fvx[f] * wv;
                    suy += fvy[f] * wv;
                    if let Some(ft) = ft {
                        st += ft[f] * wv;
                        scx -= dx * wv;
                        scy -= dy * wv;
                    }
                },
            );
            let (uw, vw) = (wvx[w], wvy[w]);
            if sw > 0.0 {
                // fixed walls: a_w = 0
                *p = (sp + gravity[0] * srx + gravity[1] * sry) / sw;
                if no_suction {
                    // free-surface flow: the ambient pressure is 0 and a wall cannot pull on the
                    // liquid (the tension of thin jets along a wall would draw particles into it)
                    *p = p.max(0.0);
                }
                let (ut, vt) = (sux / swv, suy / swv);
                if slip[w] {
                    let un = (ut - uw) * nx[w] + (vt - vw) * ny[w];
                    *uvx = ut - 2.0 * un * nx[w];
                    *uvy = vt - 2.0 * un * ny[w];
                } else {
                    *uvx = 2.0 * uw - ut;
                    *uvy = 2.0 * vw - vt;
                }
            } else {
                *p = eos.p0;
                *uvx = uw;
                *uvy = vw;
            }
            *rho = eos.density(*p);
            if let (Some(t), Some(tw)) = (t, twall) {
                let tt = if swv > 0.0 { st / swv } else { tw[w] };
                *t = if tw[w].is_nan() {
                    tt // adiabatic: T̃ (eq. 14), no normal gradient
                } else if swv > 0.0 {
                    // Dirichlet, the value shown in the frames (eq. 7 itself extends the wall
                    // value pair by pair, `scheme::energy::dirichlet_pair_temperature`): linear
                    // extension through the wall. For a linear field T̃ is the
                    // value at the Shepard centroid of the fluid seen by the ghost, at depth d̄ into
                    // the fluid; the ghost at depth d_g takes T_w − (T̃ − T_w) d_g/d̄ (Morris et al.
                    // 1997's distance ratio; 2T_w − T̃ assumes d̄ = d_g).
                    let dbar = ((scx * nx[w] + scy * ny[w]) / swv - depth[w]).max(0.5 * spacing);
                    tw[w] - (tt - tw[w]) * depth[w] / dbar
                } else {
                    tw[w]
                };
            }
        };
        let it = (&mut s.p, &mut s.rho, &mut self.visc_vx, &mut self.visc_vy);
        match &mut tout {
            Some(t) => {
                it.0.par_iter_mut()
                    .zip(it.1.par_iter_mut())
                    .zip(it.2.par_iter_mut())
                    .zip(it.3.par_iter_mut())
                    .zip(t.par_iter_mut())
                    .enumerate()
                    .for_each(|(w, ((((p, rho), ux), uy), t))| update_one(w, p, rho, ux, uy, Some(t)))
            }
            None => {
                it.0.par_iter_mut().zip(it.1.par_iter_mut()).zip(it.2.par_iter_mut()).zip(it.3.par_iter_mut()).enumerate().for_each(|(w, (((p, rho), ux), uy))| update_one(w, p, rho, ux, uy, None))
            }
        }
        s.temperature = tout;
    }
}
