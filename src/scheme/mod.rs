//! The δ-SPH scheme of SPEC §1 as two gather passes over the fluid (ARCHITECTURE):
//! pass 1 — `L_i`, λ_i, normals, ⟨∇ρ⟩ᴸ_i (only when δ, free-surface detection or shifting need
//! them), then the free-surface flags and region; pass 2 — one fused loop for dρ/dt (5, 8–9),
//! du/dt (6, 10–11), dT/dt (7) and the shifting sum (12), composed of the pair-term types of
//! module `pair` (a term a case leaves off is compiled out), then the body loads from the same
//! terms' fluid–ghost reactions.

pub mod continuity;
pub mod energy;
pub mod free_surface;
pub mod lists;
pub mod loads;
pub mod momentum;
pub mod pair;
pub mod shifting;

use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::operators::{invert_or_identity, min_eigenvalue};
use crate::scene::Scene;
use lists::Lists;
use nalgebra::Matrix2;
pub use pair::Rates;
use pair::{with_terms, FluidSide, GhostSide, Pair, PairTerm, Particle, Sums};
use rayon::prelude::*;

/// Which evaluation of a step `Scheme::evaluate` makes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// The start of a midpoint step: pass 1 and free-surface detection run, open-boundary
    /// buffers may be flushed, no shifting sums.
    Start,
    /// The midpoint: pass 1's results of the start are kept (L_i, λ_i, ⟨∇ρ⟩ᴸ lag by dt/2), the
    /// shifting sums (eq. 12) are taken.
    Midpoint,
    /// The one evaluation of a Verlet step: pass 1, free-surface detection and the shifting
    /// sums (no open boundaries, so no flush).
    Whole,
    /// The first evaluation of a position-Verlet step: pass 1's results kept; the momentum and
    /// heat terms and the loads only (`Part::Kick`).
    Kick,
    /// Its second: pass 1, free-surface detection, the density terms and the shifting sums
    /// only (`Part::Drift`); the loads left as `Kick` gave them.
    Drift,
}

/// The part of the rates a pass 2 computes; the other fields keep their values.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Part {
    All,
    /// a, Ṫ (with the loads).
    Kick,
    /// Dρ, the shifting sums, ∇T and the temperature range of a shifted temperature.
    Drift,
}

/// Which terms are on (from `[physics]`).
#[derive(Clone, Copy, Debug)]
pub struct Terms {
    pub viscosity: bool,
    pub delta_sph: bool,
    pub artificial_viscosity: bool,
    pub shifting: bool,
    pub free_surface: bool,
    pub heat: bool,
    pub volume_relaxation: bool,
}

/// Pass-1 results per fluid particle.
#[derive(Clone, Copy, Debug, Default)]
pub struct Geometry {
    /// Correction matrix L_i, row-major.
    pub l: [f64; 4],
    pub lambda: f64,
    /// Kernel sum Γ_i = Σ W V over the fluid (V = m/ρ) and the ghosts (their geometric volume
    /// m/ρ0: a ghost's density follows the extrapolated pressure, not a compression).
    pub gamma: f64,
    /// Whether a ghost lies within the support.
    pub near_wall: bool,
    pub normal: [f64; 2],
    /// Laplacian normaliser of eq. 7, `c_i = max(½, −½ Σ_j F_ij |r_ij|² V_j)` over fluid and
    /// Dirichlet ghosts (1 when the normalisation is off).
    pub lap_norm: f64,
}

/// The sums of pass 1 over the neighbours of one fluid particle.
#[derive(Default)]
struct GeometrySums {
    /// −Σ ∇W ⊗ r V: entries xx, xy, yy of the matrix L⁻¹.
    b: [f64; 3],
    gam: f64,
    sg: [f64; 2],
    gr: [f64; 2],
    lap: f64,
}

impl GeometrySums {
    /// One neighbour: volume `vj` (and `vgeo` for Γ_i), `drho = ρ_j − ρ_i`; `conducts` adds it
    /// to the Laplacian normaliser of eq. 7.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn add(&mut self, k: &Kernel, dx: f64, dy: f64, r2: f64, eta2: f64, vj: f64, vgeo: f64, drho: f64, conducts: bool) {
        let (wk, gf) = k.pair(r2.sqrt());
        if conducts {
            self.lap -= 0.5 * gf * r2 * r2 / (r2 + eta2) * vj;
        }
        let c = -gf * vj;
        self.b[0] += c * dx * dx;
        self.b[1] += c * dx * dy;
        self.b[2] += c * dy * dy;
        self.gam += wk * vgeo;
        self.sg[0] += gf * dx * vj;
        self.sg[1] += gf * dy * vj;
        self.gr[0] += drho * gf * dx * vj;
        self.gr[1] += drho * gf * dy * vj;
    }
}

pub struct Scheme {
    pub terms: Terms,
    pub geo: Vec<Geometry>,
    /// ⟨∇ρ⟩ᴸ of pass 1, apart from `geo` for the neighbour reads of the δ-term.
    pub grad_rho: Vec<[f64; 2]>,
    pub rates: Vec<Rates>,
    pub surface: Vec<bool>,
    pub fs_region: Vec<bool>,
    pub vol: Vec<f64>,
    /// Ghost volumes m/ρ of the current evaluation.
    wall_vol: Vec<f64>,
    /// Pass 2's gathered neighbour values of the fluid and the ghosts, and with heat on
    /// `[T_j, c_j]` (fluid) and `[T_w, n_x, n_y, depth]` (ghosts; T_w NaN if adiabatic).
    fluid_side: Vec<FluidSide>,
    wall_side: Vec<GhostSide>,
    fluid_heat: Vec<[f64; 2]>,
    wall_heat: Vec<[f64; 4]>,
    /// Seconds spent in: grid, ghosts, geometry (pass 1), free surface, rates (pass 2).
    pub phase_seconds: [f64; 5],
    /// The neighbour lists of the passes.
    pub lists: Lists,
    /// Loads per ghost (bodies, and walls with a Dirichlet temperature) of the last
    /// evaluation, and their sums per body (index b) with the tank walls last.
    pub ghost_loads: Vec<loads::Load>,
    pub body_loads: Vec<loads::Load>,
    /// ∫ q dt per entry of `body_loads`, accumulated by the integrator from the midpoint loads.
    pub heat_integral: Vec<f64>,
    /// Which ghosts carry loads.
    load_ghost: Vec<bool>,
    /// The terms' constants.
    coef: Coefficients,
    /// The shift's CFL factor per step (`Case::shift_cfl`).
    pub shift_cfl: f64,
    /// Upper bound of the shift coefficient (`shifting::coefficient_limit`).
    pub shift_limit: f64,
    /// What a shift does with the temperature (`numerics.shifting_temperature`); `None` when
    /// shifting or heat is off or the temperature is carried (then `Rates::grad_t` is not summed).
    pub shift_temperature: Option<crate::case::ShiftedTemperature>,
    /// τ/h of `shifting::along_isotherms`: `ISOTHERM_SPAN` of the case's temperature span over h.
    pub isotherm_gradient: f64,
    /// `numerics.contact_line_shift = "hold"` with shifting and a free surface: the guard drops
    /// a free-surface particle's shift into a wall (`shifting::guard_wall_at_surface`).
    pub hold_contact_line: bool,
}

/// The constants of the terms, from the case.
struct Coefficients {
    /// ρ0 ν.
    mu: f64,
    /// Eq. 7 with the normalised Laplacian (`numerics.heat_laplacian`).
    heat_normalised: bool,
    conductivity_over_cp: f64,
    cp: f64,
    delta: f64,
    alpha: f64,
    /// `numerics.wall_av = "normal"`: AV with a ghost on the wall-normal velocity only.
    normal_wall_av: bool,
    /// 1/W(Δx) of eq. 12.
    inv_w_dx: f64,
    /// 1/Γ0, tolerance and 1/τ of the volume relaxation (module `continuity`).
    inv_gamma0: f64,
    volume_tolerance: f64,
    inv_tau_volume: f64,
}

impl Scheme {
    pub fn new(scene: &Scene) -> Scheme {
        let c = &scene.case;
        let p = &c.physics;
        let terms = Terms {
            viscosity: p.viscosity,
            delta_sph: p.delta_sph,
            artificial_viscosity: p.artificial_viscosity,
            shifting: p.shifting,
            free_surface: p.free_surface,
            heat: p.heat,
            volume_relaxation: p.volume_relaxation,
        };
        Scheme {
            terms,
            geo: Vec::new(),
            grad_rho: Vec::new(),
            rates: Vec::new(),
            surface: Vec::new(),
            fs_region: Vec::new(),
            vol: Vec::new(),
            wall_vol: Vec::new(),
            fluid_side: Vec::new(),
            wall_side: Vec::new(),
            fluid_heat: Vec::new(),
            wall_heat: Vec::new(),
            phase_seconds: [0.0; 5],
            lists: Lists::default(),
            ghost_loads: Vec::new(),
            body_loads: vec![loads::Load::default(); c.body.len() + 1],
            heat_integral: vec![0.0; c.body.len() + 1],
            load_ghost: {
                let w = &scene.walls;
                (0..w.len()).map(|j| w.set.body[j] >= 0 || w.wall_temperature.as_ref().is_some_and(|t| !t[j].is_nan())).collect()
            },
            coef: Coefficients {
                mu: c.material.rho0 * c.material.nu,
                heat_normalised: p.heat && c.numerics.heat_laplacian == crate::case::HeatLaplacian::Normalised,
                conductivity_over_cp: match (c.material.conductivity, c.material.cp) {
                    (Some(k), Some(cp)) => k / cp,
                    _ => 0.0,
                },
                cp: c.material.cp.unwrap_or(0.0),
                delta: c.numerics.delta,
                alpha: c.numerics.alpha,
                normal_wall_av: c.numerics.wall_av == crate::case::WallAv::Normal,
                inv_w_dx: 1.0 / scene.kernel.w(scene.dx),
                inv_gamma0: 1.0 / scene.kernel.lattice_sum(scene.dx),
                volume_tolerance: c.numerics.volume_tolerance,
                inv_tau_volume: scene.eos.c0 / (c.numerics.volume_relaxation_time * scene.kernel.h),
            },
            shift_cfl: c.shift_cfl(),
            shift_limit: if p.shifting { shifting::coefficient_limit(&scene.kernel, scene.dx) } else { f64::INFINITY },
            shift_temperature: (p.shifting && p.heat && c.numerics.shifting_temperature != crate::case::ShiftedTemperature::Carried).then_some(c.numerics.shifting_temperature),
            isotherm_gradient: {
                let (lo, hi) = c.temperature_bounds();
                shifting::ISOTHERM_SPAN * (hi - lo) / scene.kernel.h
            },
            hold_contact_line: p.shifting && p.free_surface && c.numerics.contact_line_shift == crate::case::ContactLineShift::Hold,
        }
    }

    /// Whether pass 1 runs (L_i, λ_i, Γ_i, ⟨∇ρ⟩ᴸ are computed).
    pub fn needs_geometry(&self) -> bool {
        let t = &self.terms;
        t.delta_sph || t.free_surface || t.shifting || t.volume_relaxation || self.coef.heat_normalised
    }

    /// Ghosts, pass 1 and pass 2 at the scene's current state. The grid and the neighbour
    /// lists are rebuilt when a particle has moved more than the skin allows (Verlet lists);
    /// a rebuild at the start of a step first flushes the open-boundary buffers (the particle
    /// set may change only there). What runs depends on the `Stage`.
    pub fn evaluate(&mut self, s: &mut Scene, stage: Stage) -> Result<(), String> {
        let start = !matches!(stage, Stage::Midpoint | Stage::Kick);
        let mut clock = std::time::Instant::now();
        let mut lap = |k: usize, ps: &mut [f64; 5]| {
            let now = std::time::Instant::now();
            ps[k] += (now - clock).as_secs_f64();
            clock = now;
        };
        // the lists of a midpoint step's start must last to its midpoint (open boundaries)
        self.refresh_lists(s, if stage == Stage::Start { 0.5 } else { 0.0 }, stage == Stage::Start)?;
        let n = s.fluid.len();
        if let Some(ob) = &mut s.open {
            // buffer values (prescribed and extrapolated) before anything reads them
            ob.update(&mut s.fluid, &s.fluid_grid, &s.kernel, &s.eos, s.t);
        }
        s.fluid_volumes(&mut self.vol);
        lap(0, &mut self.phase_seconds);
        s.walls.update(&s.kernel, &s.fluid, &self.vol, &self.lists.wf, s.case.material.gravity, &s.eos);
        let w = &s.walls.set;
        self.wall_vol.clear();
        self.wall_vol.extend(w.mass.iter().zip(&w.rho).map(|(m, r)| m / r));
        lap(1, &mut self.phase_seconds);
        self.geo.resize(n, Geometry::default());
        self.grad_rho.resize(n, [0.0; 2]);
        self.rates.resize(n, Rates::default());
        self.surface.resize(n, false);
        self.fs_region.resize(n, false);
        // at the midpoint the geometry of the step's start is kept (L_i, ⟨∇ρ⟩ᴸ lag by dt/2)
        if self.needs_geometry() && start {
            self.pass_geometry(s);
            lap(2, &mut self.phase_seconds);
            if self.terms.free_surface {
                self.detect_free_surface(s);
                lap(3, &mut self.phase_seconds);
            }
        }
        self.gather_pair_sides(s);
        let part = match stage {
            Stage::Kick => Part::Kick,
            Stage::Drift => Part::Drift,
            _ => Part::All,
        };
        self.pass_rates(s, !matches!(stage, Stage::Start | Stage::Kick), part);
        if let Some(ob) = &s.open {
            // buffer particles keep their values and move at their velocity, unshifted
            for i in ob.buffer_particles() {
                self.rates[i] = Rates::default();
            }
        }
        lap(4, &mut self.phase_seconds);
        Ok(())
    }

    /// The grid and the lists rebuilt if stale (`Lists::stale` with `ahead`). With `flush` (a
    /// step's start) the open-boundary buffers are flushed first, the removal and creation
    /// deferred to a rebuild (the particle set changes only there); the rates of the kept
    /// particles follow them and the new (buffer) particles have none, so that rates still
    /// current stay so (Verlet).
    pub fn refresh_lists(&mut self, s: &mut Scene, ahead: f64, flush: bool) -> Result<(), String> {
        if !self.lists.stale(s, ahead) {
            return Ok(());
        }
        if let (true, Some(ob)) = (flush, &mut s.open) {
            let n0 = s.fluid.len();
            if ob.flush(&mut s.fluid)? {
                self.rates.resize(n0, Rates::default());
                crate::particles::keep_where(&mut self.rates, ob.removed());
                self.rates.resize(s.fluid.len(), Rates::default());
            }
        }
        s.rebuild_fluid_grid()?;
        self.lists.build(s, !flush);
        Ok(())
    }

    /// Pass 1: L_i, λ_i, Γ_i, the normal and ⟨∇ρ⟩ᴸ_i, over fluid and ghosts.
    fn pass_geometry(&mut self, s: &Scene) {
        let k = &s.kernel;
        let f = &s.fluid;
        let w = &s.walls.set;
        let (vol, wvol) = (&self.vol, &self.wall_vol);
        let (ff, fw) = (&self.lists.ff, &self.lists.fw);
        let r2max = k.support2();
        let eta2 = k.eta2();
        let lap_on = self.coef.heat_normalised;
        let dirichlet = s.walls.wall_temperature.as_deref();
        let inv_rho0 = 1.0 / s.eos.rho0;
        self.geo.par_iter_mut().zip(self.grad_rho.par_iter_mut()).enumerate().for_each(|(i, (g, gro))| {
            let (xi, yi, rhoi) = (f.x[i], f.y[i], f.rho[i]);
            let mut a = GeometrySums::default();
            let mut near_wall = false;
            ff.for_each(
                i,
                &f.x,
                &f.y,
                xi,
                yi,
                r2max,
                #[inline(always)]
                |j, dx, dy, r2| a.add(k, dx, dy, r2, eta2, vol[j], vol[j], f.rho[j] - rhoi, lap_on),
            );
            fw.for_each(
                i,
                &w.x,
                &w.y,
                xi,
                yi,
                r2max,
                #[inline(always)]
                |j, dx, dy, r2| {
                    near_wall = true;
                    let conducts = lap_on && dirichlet.is_some_and(|d| !d[j].is_nan());
                    a.add(k, dx, dy, r2, eta2, wvol[j], w.mass[j] * inv_rho0, w.rho[j] - rhoi, conducts)
                },
            );
            let GeometrySums { b, gam, sg, gr, lap } = a;
            g.near_wall = near_wall;
            let bm = Matrix2::new(b[0], b[1], b[1], b[2]);
            let l = invert_or_identity(&bm);
            let nv = l * nalgebra::Vector2::new(sg[0], sg[1]);
            let nn = nv.norm();
            g.l = [l[(0, 0)], l[(0, 1)], l[(1, 0)], l[(1, 1)]];
            g.lambda = min_eigenvalue(&bm);
            g.gamma = gam;
            g.normal = if nn > 0.0 { [-nv.x / nn, -nv.y / nn] } else { [0.0, 0.0] };
            let grv = l * nalgebra::Vector2::new(gr[0], gr[1]);
            *gro = [grv.x, grv.y];
            g.lap_norm = if lap_on { lap.clamp(1.0 - energy::LAPLACIAN_NORM_RANGE, 1.0 + energy::LAPLACIAN_NORM_RANGE) } else { 1.0 };
        });
    }

    /// λ criterion with the scan region, then the region F_s within 2h of a surface particle.
    fn detect_free_surface(&mut self, s: &Scene) {
        use free_surface::*;
        let k = &s.kernel;
        let h = k.h;
        let f = &s.fluid;
        let w = &s.walls.set;
        let geo = &self.geo;
        let (ff, fw) = (&self.lists.ff, &self.lists.fw);
        let r2max = k.support2();
        self.surface.par_iter_mut().enumerate().for_each(|(i, fs)| {
            let g = &geo[i];
            *fs = if g.lambda <= LAMBDA_SURFACE {
                true
            } else if g.lambda > LAMBDA_INTERIOR {
                false
            } else {
                let mut blocked = false;
                let n = g.normal;
                ff.for_each(i, &f.x, &f.y, f.x[i], f.y[i], r2max, |j, dx, dy, r2| {
                    if j != i && in_scan_region(h, n, dx, dy, r2) {
                        blocked = true;
                    }
                });
                if !blocked {
                    fw.for_each(i, &w.x, &w.y, f.x[i], f.y[i], r2max, |_, dx, dy, r2| {
                        if in_scan_region(h, n, dx, dy, r2) {
                            blocked = true;
                        }
                    });
                }
                !blocked
            };
        });
        // F_s from the surface particles outwards (few): a particle is in F_s when it lies within
        // 2h of a surface particle, and the pair relation is symmetric
        self.fs_region.copy_from_slice(&self.surface);
        let region = &mut self.fs_region;
        for i in (0..f.len()).filter(|&i| self.surface[i]) {
            ff.for_each(i, &f.x, &f.y, f.x[i], f.y[i], r2max, |j, _, _, _| region[j] = true);
        }
    }

    /// Fills `fluid_side`, `wall_side` (and the heat values) from the current state.
    fn gather_pair_sides(&mut self, s: &Scene) {
        let (f, wl) = (&s.fluid, &s.walls);
        let w = &wl.set;
        let (vol, wvol, gr, fsr) = (&self.vol, &self.wall_vol, &self.grad_rho, &self.fs_region);
        self.fluid_side.resize(f.len(), FluidSide::default());
        self.fluid_side.par_iter_mut().enumerate().for_each(|(j, o)| {
            *o = FluidSide { u: [f.vx[j], f.vy[j]], p: f.p[j], vol: vol[j], rho: f.rho[j], grad_rho: gr[j], fs: fsr[j] };
        });
        self.wall_side.resize(w.len(), GhostSide::default());
        self.wall_side.par_iter_mut().enumerate().for_each(|(j, o)| {
            *o = GhostSide { u: [w.vx[j], w.vy[j]], p: w.p[j], vol: wvol[j], rho: w.rho[j], u_visc: [wl.visc_vx[j], wl.visc_vy[j]], n: [wl.nx[j] as f32, wl.ny[j] as f32] };
        });
        if let Some(ft) = f.temperature.as_deref() {
            let d = wl.wall_temperature.as_deref();
            let geo = &self.geo;
            let lap_on = self.coef.heat_normalised;
            self.fluid_heat.clear();
            self.fluid_heat.extend((0..f.len()).map(|j| [ft[j], if lap_on { geo[j].lap_norm } else { 1.0 }]));
            self.wall_heat.clear();
            self.wall_heat.extend((0..w.len()).map(|j| [d.map_or(f64::NAN, |d| d[j]), wl.nx[j], wl.ny[j], wl.depth[j]]));
        }
    }

    /// Pass 2 with the terms the case declares, the shifting sums (eq. 12) only where they are
    /// used (the midpoint), the temperature gradient only for a shifted particle's temperature;
    /// then the loads on the ghosts that carry them (`with_loads`) from the same terms.
    fn pass_rates(&mut self, s: &Scene, with_shifting: bool, part: Part) {
        let with_loads = part != Part::Drift && self.load_ghost.iter().any(|&b| b);
        let t = self.terms;
        let (k, f, w) = (&s.kernel, &s.fluid, &s.walls.set);
        let heat = f.temperature.is_some();
        let shift = t.shifting && with_shifting;
        let lp = PairLoop {
            kernel: k,
            eta2: k.eta2(),
            scene: s,
            fsr: &self.fs_region,
            ff: &self.lists.ff,
            fw: &self.lists.fw,
            wf: &self.lists.wf,
            fluid_side: &self.fluid_side,
            wall_side: &self.wall_side,
            gravity: s.case.material.gravity,
        };
        let continuity = continuity::Continuity;
        let pressure = momentum::PressureGradient;
        let diffusion = continuity::DensityDiffusion { coef: self.coef.delta * k.h * s.eos.c0, grad_rho: &self.grad_rho };
        let viscosity = momentum::Viscosity { mu: self.coef.mu };
        let av = momentum::ArtificialViscosity { base: self.coef.alpha * s.eos.c0 * k.h * s.eos.rho0, eta2: k.eta2(), normal: self.coef.normal_wall_av };
        let conduction =
            energy::Conduction::<false> { k_over_cp: self.coef.conductivity_over_cp, cp: self.coef.cp, fluid: &self.fluid_heat, wall: &self.wall_heat, spacing: s.walls.spacing, geo: &self.geo };
        let shifting = shifting::ShiftingSum { inv_w_dx: self.coef.inv_w_dx, fluid_mass: &f.mass, ghost_mass: &w.mass };
        let relaxation = continuity::VolumeRelaxation { geo: &self.geo, inv_gamma0: self.coef.inv_gamma0, tolerance: self.coef.volume_tolerance, inv_tau: self.coef.inv_tau_volume };
        let grad_t = shift && heat && self.shift_temperature.is_some();
        match part {
            Part::All => with_terms!(lp.rates(&mut self.rates, part);
                always continuity;
                always pressure;
                t.delta_sph => diffusion;
                t.viscosity => viscosity;
                t.artificial_viscosity => av;
                heat => { grad_t => conduction.with_gradient(), _ => conduction };
                shift => shifting;
                t.volume_relaxation => relaxation;
            ),
            Part::Kick => with_terms!(lp.rates(&mut self.rates, part);
                always pressure;
                t.viscosity => viscosity;
                t.artificial_viscosity => av;
                heat => conduction;
            ),
            Part::Drift => with_terms!(lp.rates(&mut self.rates, part);
                always continuity;
                t.delta_sph => diffusion;
                grad_t => conduction.with_gradient();
                shift => shifting;
                t.volume_relaxation => relaxation;
            ),
        }
        if with_loads {
            // the loads' reactions come from the momentum and heat terms alone
            self.ghost_loads.resize(w.len(), loads::Load::default());
            with_terms!(lp.loads(&self.load_ghost, &mut self.ghost_loads);
                always pressure;
                t.viscosity => viscosity;
                t.artificial_viscosity => av;
                heat => conduction;
            );
            let nb = self.body_loads.len();
            for b in self.body_loads.iter_mut() {
                *b = loads::Load::default();
            }
            for (j, l) in self.ghost_loads.iter().enumerate() {
                if self.load_ghost[j] {
                    let b = if w.body[j] >= 0 { w.body[j] as usize } else { nb - 1 };
                    self.body_loads[b].add(l);
                }
            }
        }
    }
}

/// What the pair loops of pass 2 walk: the lists, the gathered neighbour values, and the
/// state particle i is read from.
struct PairLoop<'a> {
    kernel: &'a Kernel,
    eta2: f64,
    scene: &'a Scene,
    fsr: &'a [bool],
    ff: &'a NeighbourList,
    fw: &'a NeighbourList,
    wf: &'a NeighbourList,
    fluid_side: &'a [FluidSide],
    wall_side: &'a [GhostSide],
    gravity: [f64; 2],
}

impl PairLoop<'_> {
    #[inline(always)]
    fn particle(&self, i: usize) -> Particle {
        let f = &self.scene.fluid;
        let rho = f.rho[i];
        Particle { i, rho, inv_rho: 1.0 / rho, p: f.p[i], u: [f.vx[i], f.vy[i]], mass: f.mass[i], fs: self.fsr[i] }
    }

    /// The rates of every fluid particle: its fluid pairs, its ghost pairs, the terms' own
    /// per-particle parts, and gravity. The self pair (j = i) contributes nothing: every term
    /// carries r_ij or u_j − u_i.
    fn rates<T: PairTerm>(&self, terms: &T, out: &mut [Rates], part: Part) {
        let (k, eta2) = (self.kernel, self.eta2);
        let (f, w) = (&self.scene.fluid, &self.scene.walls.set);
        let r2max = k.support2();
        let g = self.gravity;
        out.par_iter_mut().enumerate().for_each(|(i, out)| {
            let pi = self.particle(i);
            let o = terms.own(&pi);
            let mut sums = Sums::default();
            self.ff.for_each(
                i,
                &f.x,
                &f.y,
                f.x[i],
                f.y[i],
                r2max,
                #[inline(always)]
                |j, dx, dy, r2| terms.fluid(&pi, &o, j, &self.fluid_side[j], &Pair::new(k, eta2, dx, dy, r2), &mut sums),
            );
            self.fw.for_each(
                i,
                &w.x,
                &w.y,
                f.x[i],
                f.y[i],
                r2max,
                #[inline(always)]
                |j, dx, dy, r2| terms.ghost(&pi, &o, j, &self.wall_side[j], &Pair::new(k, eta2, dx, dy, r2), &mut sums, &mut loads::Load::default()),
            );
            terms.finish(&pi, &o, &mut sums);
            let mut r = sums.rates;
            r.ax += g[0];
            r.ay += g[1];
            match part {
                Part::All => *out = r,
                Part::Kick => (out.ax, out.ay, out.dtemp) = (r.ax, r.ay, r.dtemp),
                Part::Drift => (out.drho, out.shift, out.grad_t, out.t_range) = (r.drho, r.shift, r.grad_t, r.t_range),
            }
        });
    }

    /// The loads on the ghosts marked `on`: the reactions of their fluid pairs (module `loads`).
    fn loads<T: PairTerm>(&self, terms: &T, on: &[bool], out: &mut [loads::Load]) {
        let (k, eta2) = (self.kernel, self.eta2);
        let (f, w) = (&self.scene.fluid, &self.scene.walls.set);
        let r2max = k.support2();
        out.par_iter_mut().enumerate().for_each(|(j, out)| {
            let mut l = loads::Load::default();
            if on[j] {
                self.wf.for_each(
                    j,
                    &f.x,
                    &f.y,
                    w.x[j],
                    w.y[j],
                    r2max,
                    #[inline(always)]
                    |i, dx, dy, r2| {
                        // seen from the fluid particle: r_i − r_j = −(dx, dy)
                        let pi = self.particle(i);
                        terms.ghost(&pi, &terms.own(&pi), j, &self.wall_side[j], &Pair::new(k, eta2, -dx, -dy, r2), &mut Sums::default(), &mut l);
                    },
                );
            }
            *out = l;
        });
    }
}
