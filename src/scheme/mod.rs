//! The δ-SPH scheme of SPEC §1 as two gather passes over the fluid (ARCHITECTURE):
//! pass 1 — `L_i`, λ_i, normals, ⟨∇ρ⟩ᴸ_i (only when δ, free-surface detection or shifting need
//! them), then the free-surface flags and region; pass 2 — one fused loop for dρ/dt (5, 8–9),
//! du/dt (6, 10–11), dT/dt (7) and the shifting sum (12). Terms a case leaves off are skipped
//! by flags fixed at start-up.

pub mod continuity;
pub mod energy;
pub mod eos;
pub mod free_surface;
pub mod loads;
pub mod momentum;
pub mod shifting;

use crate::kernel::Kernel;
use crate::neighbours::{NeighbourList, SKIN};
use crate::operators::{invert_or_identity, min_eigenvalue};
use crate::scene::Scene;
use nalgebra::Matrix2;
use rayon::prelude::*;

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

/// What pass 2 reads of a neighbour j (fluid particle or ghost), gathered side by side once
/// per evaluation: one cache line per pair instead of a load from each array. For a ghost,
/// `u` is its own velocity (continuity, AV) and `u_visc` the viscous-term velocity.
#[derive(Clone, Copy, Debug, Default)]
#[repr(C, align(64))]
struct PairSide {
    u: [f64; 2],
    p: f64,
    vol: f64,
    rho: f64,
    /// ⟨∇ρ⟩ᴸ_j (fluid), `u_visc` (ghost).
    g: [f64; 2],
    /// In the free-surface region F_s (fluid).
    fs: bool,
}

/// Pass-2 results per fluid particle.
#[derive(Clone, Copy, Debug, Default)]
pub struct Rates {
    pub drho: f64,
    pub ax: f64,
    pub ay: f64,
    pub dtemp: f64,
    /// Shifting sum of eq. 12 (before scaling).
    pub shift: [f64; 2],
    /// ∇T_i = L_i Σ_j (T_j − T_i) ∇_i W_ij V_j, for the temperature correction of shifted
    /// particles (`numerics.shifting_temperature = "corrected"`; zero otherwise).
    pub grad_t: [f64; 2],
    /// Smallest and largest temperature of i, its fluid neighbours and the Dirichlet walls it
    /// sees: the bounds of the corrected temperature (module `shifting`).
    pub t_range: [f64; 2],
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
    fluid_side: Vec<PairSide>,
    wall_side: Vec<PairSide>,
    fluid_heat: Vec<[f64; 2]>,
    wall_heat: Vec<[f64; 4]>,
    /// Seconds spent in: grid, ghosts, geometry (pass 1), free surface, rates (pass 2).
    pub phase_seconds: [f64; 5],
    /// Neighbour lists: fluid→fluid, fluid→ghosts, ghosts→fluid (built with a skin).
    pub ff: NeighbourList,
    pub fw: NeighbourList,
    pub wf: NeighbourList,
    x_built: Vec<f64>,
    y_built: Vec<f64>,
    lists_valid: bool,
    /// The lists were last rebuilt at a midpoint (open boundaries: rebuild again at the next
    /// start, where the buffers are flushed).
    rebuilt_at_midpoint: bool,
    /// How often the lists were rebuilt.
    pub list_builds: u64,
    /// Loads per ghost (bodies, and walls with a Dirichlet temperature) of the last
    /// evaluation, and their sums per body (index b) with the tank walls last.
    pub ghost_loads: Vec<loads::Load>,
    pub body_loads: Vec<loads::Load>,
    /// ∫ q dt per entry of `body_loads`, accumulated by the integrator from the midpoint loads.
    pub heat_integral: Vec<f64>,
    /// Which ghosts carry loads.
    load_ghost: Vec<bool>,
    mu: f64,
    conductivity: f64,
    /// Eq. 7 with the normalised Laplacian (`numerics.heat_laplacian`).
    heat_normalised: bool,
    conductivity_over_cp: f64,
    delta: f64,
    alpha: f64,
    inv_w_dx: f64,
    /// Upper bound of the shift coefficient (`shifting::coefficient_limit`).
    pub shift_limit: f64,
    /// What a shift does with the temperature (`numerics.shifting_temperature`); `None` when
    /// shifting or heat is off or the temperature is carried (then `Rates::grad_t` is not summed).
    pub shift_temperature: Option<crate::case::ShiftedTemperature>,
    /// τ/h of `shifting::along_isotherms`: `ISOTHERM_SPAN` of the case's temperature span over h.
    pub isotherm_gradient: f64,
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
            ff: NeighbourList::default(),
            fw: NeighbourList::default(),
            wf: NeighbourList::default(),
            x_built: Vec::new(),
            y_built: Vec::new(),
            lists_valid: false,
            rebuilt_at_midpoint: false,
            list_builds: 0,
            ghost_loads: Vec::new(),
            body_loads: vec![loads::Load::default(); c.body.len() + 1],
            heat_integral: vec![0.0; c.body.len() + 1],
            load_ghost: {
                let w = &scene.walls;
                (0..w.len()).map(|j| w.set.body[j] >= 0 || w.wall_temperature.as_ref().is_some_and(|t| !t[j].is_nan())).collect()
            },
            mu: c.material.rho0 * c.material.nu,
            conductivity: if p.heat { c.material.conductivity.unwrap_or(0.0) } else { 0.0 },
            heat_normalised: p.heat && c.numerics.heat_laplacian == crate::case::HeatLaplacian::Normalised,
            conductivity_over_cp: match (c.material.conductivity, c.material.cp) {
                (Some(k), Some(cp)) => k / cp,
                _ => 0.0,
            },
            delta: c.numerics.delta,
            alpha: c.numerics.alpha,
            inv_w_dx: 1.0 / scene.kernel.w(scene.dx),
            shift_limit: if p.shifting { shifting::coefficient_limit(&scene.kernel, scene.dx) } else { f64::INFINITY },
            shift_temperature: (p.shifting && p.heat && c.numerics.shifting_temperature != crate::case::ShiftedTemperature::Carried).then_some(c.numerics.shifting_temperature),
            isotherm_gradient: {
                let (lo, hi) = crate::diagnostics::temperature_bounds(c);
                shifting::ISOTHERM_SPAN * (hi - lo) / scene.kernel.h
            },
            inv_gamma0: 1.0 / scene.kernel.lattice_sum(scene.dx),
            volume_tolerance: c.numerics.volume_tolerance,
            inv_tau_volume: scene.eos.c0 / (c.numerics.volume_relaxation_time * scene.kernel.h),
        }
    }

    /// Whether pass 1 runs (L_i, λ_i, Γ_i, ⟨∇ρ⟩ᴸ are computed).
    pub fn needs_geometry(&self) -> bool {
        let t = &self.terms;
        t.delta_sph || t.free_surface || t.shifting || t.volume_relaxation || self.heat_normalised
    }

    /// Marks the neighbour lists stale (after particles were reordered, inserted or removed).
    pub fn invalidate_lists(&mut self) {
        self.lists_valid = false;
    }

    /// Whether some fluid particle moved more than `SKIN·h` since the lists were built (then a
    /// pair may have come within the support unlisted; `(1 + SKIN)·2h` lists allow `SKIN·h` each).
    /// With open boundaries the particle set changes only at a rebuild at the start of a step
    /// (`OpenBoundaries::flush`), so there the lists must last through the midpoint as well:
    /// a particle's displacement plus its half-step travel ½ dt |u_i| must stay within SKIN·h,
    /// with dt at most the acoustic limit cfl h/(c0 + |u_i|) (SPEC §1) or the case's fixed dt.
    fn lists_stale(&self, s: &Scene, start: bool) -> bool {
        let f = &s.fluid;
        if !self.lists_valid || self.x_built.len() != f.len() {
            return true;
        }
        let open = s.open.is_some();
        if open && start && self.rebuilt_at_midpoint {
            return true;
        }
        let lim = SKIN * s.kernel.h;
        let lim2 = lim.powi(2);
        let look_ahead = open && start;
        let (cfl_h, c0, fixed_dt) = (s.case.numerics.cfl * s.kernel.h, s.eos.c0, s.case.numerics.dt);
        let per = s.fluid_grid.period();
        (0..f.len()).into_par_iter().any(|i| {
            let mut dx = f.x[i] - self.x_built[i];
            let mut dy = f.y[i] - self.y_built[i];
            if let Some(l) = per[0] {
                dx -= l * (dx / l).round();
            }
            if let Some(l) = per[1] {
                dy -= l * (dy / l).round();
            }
            if look_ahead {
                let u = f.vx[i].hypot(f.vy[i]);
                let left = lim - 0.5 * fixed_dt.unwrap_or(cfl_h / (c0 + u)) * u;
                left < 0.0 || dx * dx + dy * dy > left * left
            } else {
                dx * dx + dy * dy > lim2
            }
        })
    }

    /// Ghosts, pass 1 and pass 2 at the scene's current state. The grid and the neighbour
    /// lists are rebuilt when a particle has moved more than the skin allows (Verlet lists);
    /// a rebuild at the start of a step first flushes the open-boundary buffers (the particle
    /// set may change only there).
    /// `start`: the start of a step, where pass 1 and free-surface detection run; at the
    /// midpoint their results are kept (L_i, λ_i, ⟨∇ρ⟩ᴸ lag by dt/2).
    pub fn evaluate(&mut self, s: &mut Scene, start: bool) -> Result<(), String> {
        let fresh = self.lists_stale(s, start);
        let mut clock = std::time::Instant::now();
        let mut lap = |k: usize, ps: &mut [f64; 5]| {
            let now = std::time::Instant::now();
            ps[k] += (now - clock).as_secs_f64();
            clock = now;
        };
        if fresh && start {
            if let Some(ob) = &mut s.open {
                // removal and creation in the buffers, deferred to this rebuild
                ob.flush(&mut s.fluid)?;
            }
        }
        let n = s.fluid.len();
        if fresh {
            s.rebuild_fluid_grid()?;
            let r = s.kernel.support() * (1.0 + SKIN);
            let (f, w) = (&s.fluid, &s.walls.set);
            self.ff.build(&s.fluid_grid, &f.x, &f.y, &f.x, &f.y, r);
            self.fw.build(&s.wall_grid, &w.x, &w.y, &f.x, &f.y, r);
            self.wf.build(&s.fluid_grid, &f.x, &f.y, &w.x, &w.y, r);
            self.x_built.clear();
            self.x_built.extend_from_slice(&f.x);
            self.y_built.clear();
            self.y_built.extend_from_slice(&f.y);
            self.lists_valid = true;
            self.rebuilt_at_midpoint = !start;
            self.list_builds += 1;
        }
        if let Some(ob) = &mut s.open {
            // buffer values (prescribed and extrapolated) before anything reads them
            ob.update(&mut s.fluid, &s.fluid_grid, &s.kernel, &s.eos, s.t);
        }
        s.fluid_volumes(&mut self.vol);
        lap(0, &mut self.phase_seconds);
        s.walls.update(&s.kernel, &s.fluid, &self.vol, &self.wf, s.case.material.gravity, &s.eos);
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
        self.pass_rates(s, !start);
        if let Some(ob) = &s.open {
            ob.clear_rates(&mut self.rates);
        }
        if self.load_ghost.iter().any(|&b| b) {
            self.pass_loads(s);
        }
        lap(4, &mut self.phase_seconds);
        Ok(())
    }

    /// Loads on the ghosts that carry them (module `loads`), then their sums per body.
    fn pass_loads(&mut self, s: &Scene) {
        let k = &s.kernel;
        let f = &s.fluid;
        let wl = &s.walls;
        let w = &wl.set;
        let (vol, wvol) = (&self.vol, &self.wall_vol);
        let r2max = k.support2();
        let eta2 = k.eta2();
        let (mu, cond, visc) = (self.mu, self.conductivity, self.terms.viscosity);
        let (av, alpha, c0, rho0) = (self.terms.artificial_viscosity, self.alpha, s.eos.c0, s.eos.rho0);
        let fsr = &self.fs_region;
        let ft = f.temperature.as_deref();
        let dirichlet = wl.wall_temperature.as_deref();
        let on = &self.load_ghost;
        let wf = &self.wf;
        let geo = &self.geo;
        let lap_on = self.heat_normalised;
        self.ghost_loads.resize(w.len(), loads::Load::default());
        self.ghost_loads.par_iter_mut().enumerate().for_each(|(j, out)| {
            let mut l = loads::Load::default();
            if on[j] {
                let vw = wvol[j];
                let (pw, uvx, uvy) = (w.p[j], wl.visc_vx[j], wl.visc_vy[j]);
                let heat = match (ft, dirichlet) {
                    (Some(ft), Some(d)) if !d[j].is_nan() => Some((ft, d[j])),
                    _ => None,
                };
                wf.for_each(
                    j,
                    &f.x,
                    &f.y,
                    w.x[j],
                    w.y[j],
                    r2max,
                    #[inline(always)]
                    |i, dx, dy, r2| {
                        let gf = k.pair(r2.sqrt()).1;
                        let vf = vol[i];
                        let fp = loads::pressure_pair(vf, vw, f.p[i] + pw, gf, dx, dy);
                        l.fx_pressure += fp[0];
                        l.fy_pressure += fp[1];
                        let fij = gf * r2 / (r2 + eta2);
                        if visc {
                            let fv = loads::viscous_pair(mu, vf, vw, fij, [f.vx[i] - uvx, f.vy[i] - uvy]);
                            l.fx_viscous += fv[0];
                            l.fy_viscous += fv[1];
                        }
                        // approaching pairs only, as in pass_rates: (u_w − u_f)·(r_f − r_w) > 0
                        if av && fsr[i] && -((w.vx[j] - f.vx[i]) * dx + (w.vy[j] - f.vy[i]) * dy) > 0.0 {
                            // reaction of eq. 11's fluid–ghost pair (counted with the viscous part)
                            let coef = alpha * c0 * k.h * rho0 / f.rho[i];
                            let a = momentum::artificial_viscosity_pair(coef, [w.vx[j] - f.vx[i], w.vy[j] - f.vy[i]], gf, -dx, -dy, r2, eta2, vw);
                            l.fx_viscous -= f.mass[i] * a[0];
                            l.fy_viscous -= f.mass[i] * a[1];
                        }
                        if let Some((ft, tw)) = heat {
                            let ci = if lap_on { geo[i].lap_norm } else { 1.0 };
                            let di = -(dx * wl.nx[j] + dy * wl.ny[j]) - wl.depth[j];
                            let tg = energy::dirichlet_pair_temperature(ft[i], tw, wl.depth[j], di, wl.spacing);
                            l.heat += loads::heat_pair(cond, vf, vw, fij, ft[i], tg) / ci;
                        }
                    },
                );
            }
            *out = l;
        });
        let nb = self.body_loads.len();
        for b in self.body_loads.iter_mut() {
            *b = loads::Load::default();
        }
        for (j, l) in self.ghost_loads.iter().enumerate() {
            if on[j] {
                let b = if w.body[j] >= 0 { w.body[j] as usize } else { nb - 1 };
                self.body_loads[b].add(l);
            }
        }
    }

    /// Pass 1: L_i, λ_i, Γ_i, the normal and ⟨∇ρ⟩ᴸ_i, over fluid and ghosts.
    fn pass_geometry(&mut self, s: &Scene) {
        let k = &s.kernel;
        let f = &s.fluid;
        let w = &s.walls.set;
        let (vol, wvol) = (&self.vol, &self.wall_vol);
        let (ff, fw) = (&self.ff, &self.fw);
        let r2max = k.support2();
        let eta2 = k.eta2();
        let lap_on = self.heat_normalised;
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
        let (ff, fw) = (&self.ff, &self.fw);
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
        self.fluid_side.resize(f.len(), PairSide::default());
        self.fluid_side.par_iter_mut().enumerate().for_each(|(j, o)| {
            *o = PairSide { u: [f.vx[j], f.vy[j]], p: f.p[j], vol: vol[j], rho: f.rho[j], g: gr[j], fs: fsr[j] };
        });
        self.wall_side.resize(w.len(), PairSide::default());
        self.wall_side.par_iter_mut().enumerate().for_each(|(j, o)| {
            *o = PairSide { u: [w.vx[j], w.vy[j]], p: w.p[j], vol: wvol[j], rho: w.rho[j], g: [wl.visc_vx[j], wl.visc_vy[j]], fs: false };
        });
        if let Some(ft) = f.temperature.as_deref() {
            let d = wl.wall_temperature.as_deref();
            let geo = &self.geo;
            let lap_on = self.heat_normalised;
            self.fluid_heat.clear();
            self.fluid_heat.extend((0..f.len()).map(|j| [ft[j], if lap_on { geo[j].lap_norm } else { 1.0 }]));
            self.wall_heat.clear();
            self.wall_heat.extend((0..w.len()).map(|j| [d.map_or(f64::NAN, |d| d[j]), wl.nx[j], wl.ny[j], wl.depth[j]]));
        }
    }

    /// Pass 2: the fused rates; the shifting sums only where they are used (the midpoint).
    fn pass_rates(&mut self, s: &Scene, with_shifting: bool) {
        match (self.terms.shifting && with_shifting, s.fluid.temperature.is_some()) {
            (false, false) => self.rates_with::<false, false>(s),
            (true, false) => self.rates_with::<true, false>(s),
            (false, true) => self.rates_with::<false, true>(s),
            (true, true) => self.rates_with::<true, true>(s),
        }
    }

    /// Pass 2 with the shifting sums (eq. 12) and the heat (eq. 7) on or off at compile time,
    /// so that the pair loops do not test them.
    fn rates_with<const SHIFT: bool, const HEAT: bool>(&mut self, s: &Scene) {
        let t = self.terms;
        let k = &s.kernel;
        let h = k.h;
        let f = &s.fluid;
        let wl = &s.walls;
        let w = &wl.set;
        let (fs, ws) = (&self.fluid_side, &self.wall_side);
        let (fheat, wheat) = (&self.fluid_heat, &self.wall_heat);
        let grad_rho = &self.grad_rho;
        let fsr = &self.fs_region;
        let (ff, fw) = (&self.ff, &self.fw);
        let r2max = k.support2();
        let c0 = s.eos.c0;
        let rho0 = s.eos.rho0;
        let eta2 = k.eta2();
        let g = s.case.material.gravity;
        let (mu, kcp, delta, alpha, inv_w_dx) = (self.mu, self.conductivity_over_cp, self.delta, self.alpha, self.inv_w_dx);
        let (inv_gamma0, vol_tol, inv_tau_volume) = (self.inv_gamma0, self.volume_tolerance, self.inv_tau_volume);
        let ft: &[f64] = f.temperature.as_deref().unwrap_or(&[]);
        let spacing = wl.spacing;
        let geo = &self.geo;
        let lap_on = self.heat_normalised;
        let grad_t_on = SHIFT && HEAT && self.shift_temperature.is_some();
        self.rates.par_iter_mut().enumerate().for_each(|(i, out)| {
            let (xi, yi, rhoi, pi) = (f.x[i], f.y[i], f.rho[i], f.p[i]);
            let ui = [f.vx[i], f.vy[i]];
            let inv_rho = 1.0 / rhoi;
            let nu_i = mu * inv_rho;
            let av_coef = alpha * c0 * h * rho0 * inv_rho;
            let kappa_i = kcp * inv_rho;
            let ti = if HEAT { ft[i] } else { 0.0 };
            let ci = if lap_on { geo[i].lap_norm } else { 1.0 };
            let gi = grad_rho[i];
            let fs_i = fsr[i];
            let mut r = Rates::default();
            let mut dsum = 0.0;
            let mut ts = shifting::TemperatureSums::new(ti);
            // the self pair (j = i) contributes nothing: every term carries r_ij or u_j − u_i
            ff.for_each(
                i,
                &f.x,
                &f.y,
                xi,
                yi,
                r2max,
                #[inline(always)]
                |j, dx, dy, r2| {
                    let (wk, gf) = k.pair(r2.sqrt());
                    let sj = &fs[j];
                    let vj = sj.vol;
                    let du = [sj.u[0] - ui[0], sj.u[1] - ui[1]];
                    r.drho += continuity::divergence_pair(rhoi, du, gf, dx, dy, vj);
                    let a = momentum::pressure_pair(inv_rho, pi + sj.p, gf, dx, dy, vj);
                    r.ax += a[0];
                    r.ay += a[1];
                    let fij = gf * r2 / (r2 + eta2);
                    if t.delta_sph {
                        dsum += continuity::delta_pair(rhoi, sj.rho, gi, sj.g, fij, dx, dy, vj);
                    }
                    if t.viscosity {
                        let a = momentum::viscous_pair(nu_i, fij, [-du[0], -du[1]], vj);
                        r.ax += a[0];
                        r.ay += a[1];
                    }
                    if t.artificial_viscosity && (fs_i || sj.fs) {
                        let a = momentum::artificial_viscosity_pair(av_coef, du, gf, dx, dy, r2, eta2, vj);
                        r.ax += a[0];
                        r.ay += a[1];
                    }
                    if HEAT {
                        let [tj, cj] = fheat[j];
                        let norm = if lap_on { 2.0 / (ci + cj) } else { 1.0 };
                        r.dtemp += norm * energy::conduction_pair(kappa_i, fij, ti, tj, vj);
                        if grad_t_on {
                            ts.add(tj - ti, tj, gf, dx, dy, vj);
                        }
                    }
                    if SHIFT {
                        let sp = shifting::shifting_pair(wk, inv_w_dx, gf, dx, dy, f.mass[j], rhoi, sj.rho);
                        r.shift[0] += sp[0];
                        r.shift[1] += sp[1];
                    }
                },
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
                    let (wk, gf) = k.pair(r2.sqrt());
                    let sj = &ws[j];
                    let vj = sj.vol;
                    // continuity sees the wall's own velocity (Adami 2012)
                    let du = [sj.u[0] - ui[0], sj.u[1] - ui[1]];
                    r.drho += continuity::divergence_pair(rhoi, du, gf, dx, dy, vj);
                    let a = momentum::pressure_pair(inv_rho, pi + sj.p, gf, dx, dy, vj);
                    r.ax += a[0];
                    r.ay += a[1];
                    let fij = gf * r2 / (r2 + eta2);
                    if t.viscosity {
                        let a = momentum::viscous_pair(nu_i, fij, [ui[0] - sj.g[0], ui[1] - sj.g[1]], vj);
                        r.ax += a[0];
                        r.ay += a[1];
                    }
                    // eq. 11 with a ghost: i in F_s and approaching the wall (du·r_iw > 0), against
                    // the wall's own velocity (as continuity); a receding pair would pull i back in
                    if t.artificial_viscosity && fs_i && du[0] * dx + du[1] * dy > 0.0 {
                        let a = momentum::artificial_viscosity_pair(av_coef, du, gf, dx, dy, r2, eta2, vj);
                        r.ax += a[0];
                        r.ay += a[1];
                    }
                    // adiabatic ghosts (T_w NaN) exchange no heat: no conduction pairs, as at the
                    // free surface (a zero normal flux, and heat conserved exactly)
                    if HEAT {
                        let [tw, nx, ny, depth] = wheat[j];
                        if !tw.is_nan() {
                            let di = dx * nx + dy * ny - depth;
                            let tg = energy::dirichlet_pair_temperature(ti, tw, depth, di, spacing);
                            r.dtemp += energy::conduction_pair(kappa_i, fij, ti, tg, vj) / ci;
                            if grad_t_on {
                                ts.add(tg - ti, tw, gf, dx, dy, vj);
                            }
                        }
                    }
                    if SHIFT {
                        let sp = shifting::shifting_pair(wk, inv_w_dx, gf, dx, dy, w.mass[j], rhoi, sj.rho);
                        r.shift[0] += sp[0];
                        r.shift[1] += sp[1];
                    }
                },
            );
            r.drho += delta * h * c0 * dsum;
            if grad_t_on {
                // renormalised as ⟨∇ρ⟩ᴸ: Σ (T_j − T_i) F_ij r_ij V_j = L_i⁻¹ ∇T for a linear field
                let (l, gt) = (geo[i].l, ts.grad);
                r.grad_t = [l[0] * gt[0] + l[1] * gt[1], l[2] * gt[0] + l[3] * gt[1]];
                r.t_range = ts.range;
            }
            if t.volume_relaxation && !fs_i && !geo[i].near_wall {
                r.drho += continuity::volume_relaxation(rhoi, geo[i].gamma, inv_gamma0, vol_tol, inv_tau_volume);
            }
            r.ax += g[0];
            r.ay += g[1];
            *out = r;
        });
    }
}
