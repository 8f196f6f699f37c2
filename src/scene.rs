//! A scene: the case turned into particles, ghosts and grids, with the run's clock.

use crate::boundary::open::OpenBoundaries;
use crate::boundary::walls::Walls;
use crate::case::{Case, InitialFlow, Side};
use crate::eos::Eos;
use crate::geometry::{lattice, rings, BodyShape};
use crate::kernel::Kernel;
use crate::neighbours::CellGrid;
use crate::particles::{Kind, Particle, Particles};
use std::f64::consts::PI;

pub struct Scene {
    pub case: Case,
    pub dx: f64,
    pub kernel: Kernel,
    pub eos: Eos,
    pub fluid: Particles,
    pub walls: Walls,
    pub fluid_grid: CellGrid,
    pub wall_grid: CellGrid,
    pub bodies: Vec<BodyShape>,
    /// Inflow/outflow buffers (None without open boundaries).
    pub open: Option<OpenBoundaries>,
    /// Open sides of the domain and what left through them (None without open sides).
    pub open_sides: Option<crate::boundary::escape::OpenSides>,
    /// Lower and upper corners of the grid box (domain plus wall layers).
    pub grid_lo: [f64; 2],
    pub grid_hi: [f64; 2],
    pub t: f64,
    pub step: u64,
}

impl Scene {
    /// Builds the scene at spacing `case.numerics.dx`.
    pub fn new(case: &Case) -> Result<Scene, String> {
        let dx = case.numerics.dx;
        let h = case.h();
        let kernel = Kernel::new(h);
        let eos = Eos { rho0: case.material.rho0, c0: case.c0(), p0: case.numerics.p0 };
        let bodies: Vec<BodyShape> = (0..case.body.len()).map(|b| case.body_geometry(b).map_err(|e| e.to_string())).collect::<Result<_, _>>()?;
        let heat = case.physics.heat;
        let mut fluid = Particles::new(heat);
        let g = case.material.gravity;
        let lw = case.domain.width;
        for blk in &case.fluid {
            let points: Vec<([f64; 2], f64)> = match &blk.annulus {
                Some(a) => rings(a.center, 0.5 * a.inner_diameter, 0.5 * a.outer_diameter, dx),
                None => lattice(blk.min, blk.max, dx).into_iter().map(|p| (p, dx * dx)).collect(),
            };
            for (p, vol) in points {
                if bodies.iter().any(|b| b.signed_distance(p) < 0.5 * dx - 1e-9 * dx) {
                    continue;
                }
                let (mut vx, mut vy) = (blk.velocity[0], blk.velocity[1]);
                let mut pr = eos.p0;
                if blk.hydrostatic {
                    pr += case.material.rho0 * (-g[1]) * (blk.max[1] - p[1]);
                }
                if blk.flow == InitialFlow::TaylorGreen {
                    let u = vx.hypot(vy);
                    let (kx, ky) = (2.0 * PI * p[0] / lw, 2.0 * PI * p[1] / lw);
                    vx = -u * kx.cos() * ky.sin();
                    vy = u * kx.sin() * ky.cos();
                    pr += -0.25 * case.material.rho0 * u * u * ((2.0 * kx).cos() + (2.0 * ky).cos());
                }
                let rho = eos.density(pr);
                fluid.push(Particle { x: p[0], y: p[1], vx, vy, rho, p: pr, mass: rho * vol, kind: Kind::Fluid, body: -1, temperature: blk.temperature.unwrap_or(0.0) });
            }
        }
        if fluid.is_empty() {
            return Err("the fluid blocks hold no particle at this spacing".into());
        }
        let open = OpenBoundaries::from_case(case);
        if let Some(ob) = &open {
            ob.fill(&mut fluid, dx, &eos);
        }
        let mut walls = Walls::from_case(case, dx, &eos);
        let periodic = case.periodic();
        let t = case.wall_layers() as f64 * dx;
        let margin = 2.0 * kernel.support();
        let d = &case.domain;
        let lo_pad = |axis: usize, s: Side| {
            if periodic[axis] {
                0.0
            } else if d.walls.contains(&s) {
                t + margin
            } else if open.is_some() && matches!(s, Side::Left | Side::Right) {
                case.buffer_depth(s) + margin
            } else {
                margin
            }
        };
        let grid_lo = [-lo_pad(0, Side::Left), -lo_pad(1, Side::Bottom)];
        let grid_hi = [d.width + lo_pad(0, Side::Right), d.height + lo_pad(1, Side::Top)];
        let fluid_grid = CellGrid::new(grid_lo, grid_hi, case.grid_cell(), periodic)?;
        // ghosts are fixed: sort them by cell once
        let mut wall_grid = fluid_grid.clone();
        wall_grid.build(&walls.set.x, &walls.set.y).map_err(|e| format!("a wall particle lies outside the grid at ({}, {})", e.x, e.y))?;
        let order = wall_grid.cell_order().to_vec();
        walls.permute(&order);
        wall_grid.build(&walls.set.x, &walls.set.y).expect("same points");
        let mut scene = Scene {
            case: case.clone(),
            dx,
            kernel,
            eos,
            fluid,
            walls,
            fluid_grid,
            wall_grid,
            bodies,
            open,
            open_sides: crate::boundary::escape::OpenSides::from_case(case),
            grid_lo,
            grid_hi,
            t: 0.0,
            step: 0,
        };
        scene.sort_fluid()?;
        Ok(scene)
    }

    /// Wraps periodic coordinates into the domain, then rebuilds the fluid grid; Err names a
    /// particle that left the domain.
    pub fn rebuild_fluid_grid(&mut self) -> Result<(), String> {
        self.wrap_periodic();
        self.fluid_grid.build(&self.fluid.x, &self.fluid.y).map_err(|e| format!("fluid particle {} left the domain at ({:.6}, {:.6})", e.index, e.x, e.y))
    }

    /// Reorders the fluid particles by cell (memory follows space), then rebuilds the grid.
    pub fn sort_fluid(&mut self) -> Result<(), String> {
        self.rebuild_fluid_grid()?;
        self.fluid.permute(self.fluid_grid.cell_order());
        self.rebuild_fluid_grid()
    }

    /// Periodic images: coordinates back into `[lo, lo + L)`.
    pub fn wrap_periodic(&mut self) {
        use rayon::prelude::*;
        let per = self.fluid_grid.period();
        let lo = self.grid_lo;
        if let Some(l) = per[0] {
            self.fluid.x.par_iter_mut().for_each(|x| *x = crate::neighbours::wrap_coordinate(*x, lo[0], l));
        }
        if let Some(l) = per[1] {
            self.fluid.y.par_iter_mut().for_each(|y| *y = crate::neighbours::wrap_coordinate(*y, lo[1], l));
        }
    }

    /// Fluid volumes m/ρ into `out`.
    pub fn fluid_volumes(&self, out: &mut Vec<f64>) {
        out.clear();
        out.extend(self.fluid.mass.iter().zip(&self.fluid.rho).map(|(m, r)| m / r));
    }
}

impl Walls {
    /// Reorders every ghost array.
    pub fn permute(&mut self, order: &[u32]) {
        use crate::particles::permute_with;
        self.set.permute(order);
        let mut s = vec![0.0; order.len()];
        for v in [&mut self.nx, &mut self.ny, &mut self.visc_vx, &mut self.visc_vy, &mut self.depth] {
            permute_with(v, &mut s, order);
        }
        if let Some(t) = &mut self.wall_temperature {
            permute_with(t, &mut s, order);
        }
        let mut b = vec![false; order.len()];
        permute_with(&mut self.free_slip, &mut b, order);
    }
}

/// Every tank wall and body surface seen from `p`: (signed distance, positive on the fluid
/// side; unit normal pointing into the fluid).
pub fn surfaces<'a>(d: &'a crate::case::Domain, bodies: &'a [BodyShape], p: [f64; 2]) -> impl Iterator<Item = (f64, [f64; 2])> + Clone + 'a {
    let walls = d.walls.iter().map(move |&side| match side {
        Side::Left => (p[0], [1.0, 0.0]),
        Side::Right => (d.width - p[0], [-1.0, 0.0]),
        Side::Bottom => (p[1], [0.0, 1.0]),
        Side::Top => (d.height - p[1], [0.0, -1.0]),
    });
    walls.chain(bodies.iter().map(move |b| (b.signed_distance(p), b.normal(p))))
}

/// The nearest tank wall or body surface to `p` (`surfaces`; the first of equal distances), or
/// None without walls and bodies.
pub fn nearest_wall(d: &crate::case::Domain, bodies: &[BodyShape], p: [f64; 2]) -> Option<(f64, [f64; 2])> {
    surfaces(d, bodies, p).fold(None, |best: Option<(f64, [f64; 2])>, s| if best.is_none_or(|b| s.0 < b.0) { Some(s) } else { best })
}
