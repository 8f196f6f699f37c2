//! Time stepping (`numerics.integrator`), second order for positions, velocities, densities
//! and temperatures alike:
//! - `midpoint`: the explicit midpoint rule (second-order Runge–Kutta), two evaluations of the
//!   rates per step, half the cost of the RK4 of the δ-SPH papers;
//! - `verlet`: velocity Verlet (kick–drift–kick) with one evaluation per step. From the rates
//!   R^n at the step's start, v^{n+½} = v^n + ½dt a^n (ρ, T alike), x^{n+1} = x^n + dt v^{n+½};
//!   the rates R^{n+1} are evaluated at x^{n+1} with the Euler prediction v^{n+½} + ½dt a^n
//!   (error O(dt²), so the step stays second order), and v^{n+1} = v^{n+½} + ½dt a^{n+1}. R^{n+1}
//!   serves as the next step's start (taken before the shift moves the particles by a small
//!   fraction of Δx), so only a reordering, a removal or a resume evaluates again. Open
//!   boundaries: buffer particles take no kicks (they move at their buffer's velocity, renewed
//!   by each evaluation), the buffers are flushed at a step's start where the lists are due
//!   for a rebuild, and a particle that has just crossed into the domain takes its first half
//!   kick without rates (it had none as a buffer particle). Rates of the
//!   positions alone would make it the symplectic leapfrog; the acoustic mode, though, couples
//!   ρ and u directly, and on it the rule amplifies per step more than the midpoint rule
//!   (1 + 2.4·10⁻³ against 1 + 1.0·10⁻³ at ω dt = 0.3): the same answers at `cfl` = 0.25,
//!   unstable at 0.75 (docs/method.md, "Time integration"). On a decaying mode (conduction,
//!   viscosity: z = λ dt real, negative) one step multiplies it by the larger root of
//!   μ² − (1 + 3z/2)μ + z/2 = 0, of modulus ≤ 1 for −1 ≤ z ≤ 0 (the midpoint rule: −2 ≤ z ≤ 0),
//!   so its viscous and thermal limits are half the midpoint rule's (`Case::limits`).
//!
//! - `position_verlet`: drift–kick–drift (Störmer–Verlet) with the density drifted as a
//!   position, the split of SPHinXsys's acoustic step (Zhang, Rezavand & Hu 2020): x^{n+½} =
//!   x^n + ½dt u^n, ρ^{n+½} = ρ^n + ½dt Dρ^n; the momentum and heat terms at x^{n+½}, ρ^{n+½}
//!   (u and T predicted with the last such evaluation's a and Ṫ) give u^{n+1} = u^n + dt a,
//!   T^{n+1} = T^n + dt Ṫ; x^{n+1} = x^{n+½} + ½dt u^{n+1}; the density terms (and the shifting
//!   sums) at x^{n+1}, u^{n+1} and ρ^{n+½} + ½dt Dρ^n give ρ^{n+1} = ρ^{n+½} + ½dt Dρ^{n+1}. Each
//!   evaluation's pass 2 computes its part only (`Stage::Kick`, `Stage::Drift`); a fresh
//!   evaluation (after a reordering) computes both at the current state, O(dt²) from the
//!   lagged ones. On ρ̇ = −ρ0∇·u, u̇ = −∇p/ρ0 a step multiplies a mode by a root of
//!   μ² − (2 − ω²dt²)μ + 1 = 0: |μ| = 1 for ω dt ≤ 2 (the midpoint rule and Verlet amplify at
//!   every ω dt). On a decaying mode of the terms that read u (viscosity, AV) or T the lagged
//!   prediction gives Verlet's μ² − (1 + 3z/2)μ + z/2 = 0, so its diffusive limits are
//!   Verlet's. The loads on the bodies at the first evaluation only, pass 1 at the second
//!   only. Open boundaries as with Verlet: the lists last the whole step, buffer particles
//!   take no kicks.
//!
//! The midpoint rule reads pass 1 (L_i, ⟨∇ρ⟩ᴸ) of the step's start at the midpoint, an O(dt)
//! lag in the δ-term; Verlet takes pass 1 at its one evaluation.
//!
//! Shifting (eq. 12) moves the particles after the step, from the sums of the last evaluation
//! (the midpoint, or R^{n+1}).
//!
//! Time-step limits (SPEC §1): acoustic `cfl h/(c0 + U_max)`, viscous `0.125 h²/ν`,
//! force `0.25 √(h/|a|max)`, thermal `0.125 h²/κ` (the diffusive two halved with either Verlet).

use crate::case::{DtLimits, ShiftedTemperature, TimeIntegration};
use crate::scene::{surfaces, Scene};
use crate::scheme::{shifting, Scheme, Stage};
use rayon::prelude::*;

pub fn dt_limits(s: &Scene, u_max: f64, a_max: f64) -> DtLimits {
    s.case.limits(s.kernel.h, s.eos.c0, u_max, a_max)
}

/// Saved state at the start of a step (midpoint), or at its half kick (Verlet).
#[derive(Default)]
pub struct Integrator {
    /// Verlet: the body heat flows of R^n, for the trapezoid of the heat through each body.
    heat_start: Vec<f64>,
    x0: Vec<f64>,
    y0: Vec<f64>,
    vx0: Vec<f64>,
    vy0: Vec<f64>,
    rho0: Vec<f64>,
    t0: Vec<f64>,
    pub last: DtLimits,
    pub u_max: f64,
    pub a_max: f64,
    /// Particle-steps at which the impermeability guard acted (`impermeable`).
    pub wall_corrections: u64,
    /// Deepest fluid particle behind a wall or body surface at the end of any step of this run
    /// segment (`impermeable` measures it), and where.
    pub max_penetration: f64,
    pub max_penetration_at: Option<crate::diagnostics::At>,
}

impl Integrator {
    /// Speed and acceleration maxima of the current rates.
    pub fn maxima(s: &Scene, sc: &Scheme) -> (f64, f64) {
        let f = &s.fluid;
        let u2 = f.vx.par_iter().zip(&f.vy).map(|(u, v)| u * u + v * v).reduce(|| 0.0, f64::max);
        let a2 = sc.rates.par_iter().map(|r| r.ax * r.ax + r.ay * r.ay).reduce(|| 0.0, f64::max);
        (u2.sqrt(), a2.sqrt())
    }

    /// Evaluates the rates at the current state (Verlet: unless the last step's evaluation
    /// holds them, which it does while the particles keep the set and order of its lists,
    /// `Lists::valid`) and returns the stable dt (limits recorded).
    pub fn prepare(&mut self, s: &mut Scene, sc: &mut Scheme) -> Result<f64, String> {
        match s.case.numerics.integrator {
            TimeIntegration::Midpoint => sc.evaluate(s, Stage::Start)?,
            TimeIntegration::Verlet | TimeIntegration::PositionVerlet => {
                let current = sc.lists.valid();
                if s.open.is_some() {
                    // the buffers are flushed where the lists would not last to the step's
                    // evaluation, a full step ahead, as the midpoint rule does at its start
                    sc.refresh_lists(s, 1.0, true)?;
                }
                if !current {
                    sc.evaluate(s, Stage::Whole)?;
                }
            }
        }
        let (u, a) = Self::maxima(s, sc);
        if !u.is_finite() || !a.is_finite() {
            return Err(format!("non-finite velocity or acceleration at t = {:.6e} (max |u| = {u}, max |a| = {a})", s.t));
        }
        self.u_max = u;
        self.a_max = a;
        self.last = dt_limits(s, u, a);
        match s.case.numerics.dt {
            Some(dt) if dt > self.last.min() => {
                let l = &self.last;
                Err(format!(
                    "numerics.dt = {dt} exceeds a stability limit at t = {:.6e} (acoustic {:e}, viscous {:e}, force {:e}, thermal {:e}; max |u| = {u}, max |a| = {a})",
                    s.t, l.acoustic, l.viscous, l.force, l.thermal
                ))
            }
            Some(dt) => Ok(dt),
            None => Ok(self.last.min()),
        }
    }

    /// One step of length dt; `prepare` must have given the rates at this state.
    pub fn step(&mut self, s: &mut Scene, sc: &mut Scheme, dt: f64) -> Result<(), String> {
        match s.case.numerics.integrator {
            TimeIntegration::Midpoint => self.midpoint(s, sc, dt)?,
            TimeIntegration::Verlet => self.verlet(s, sc, dt)?,
            TimeIntegration::PositionVerlet => self.position_verlet(s, sc, dt)?,
        }
        self.finish_step(s, sc);
        Ok(())
    }

    /// The midpoint rule: the half step with the rates at t, the rates at t + dt/2, the full
    /// step from the saved state with them.
    fn midpoint(&mut self, s: &mut Scene, sc: &mut Scheme, dt: f64) -> Result<(), String> {
        let f = &mut s.fluid;
        for (dst, src) in [(&mut self.x0, &f.x), (&mut self.y0, &f.y), (&mut self.vx0, &f.vx), (&mut self.vy0, &f.vy), (&mut self.rho0, &f.rho)] {
            dst.clear();
            dst.extend_from_slice(src);
        }
        if let Some(t) = &f.temperature {
            self.t0.clear();
            self.t0.extend_from_slice(t);
        }
        // half step with the rates at t
        self.advance(s, sc, 0.5 * dt);
        s.t += 0.5 * dt;
        sc.evaluate(s, Stage::Midpoint)?;
        // heat through each body over the step, from the midpoint flows the step applies
        for (acc, l) in sc.heat_integral.iter_mut().zip(&sc.body_loads) {
            *acc += dt * l.heat;
        }
        // full step from the saved state with the midpoint rates
        self.advance(s, sc, dt);
        s.t += 0.5 * dt;
        Ok(())
    }

    /// Velocity Verlet (module doc): half kick and drift with R^n, R^{n+1} at the predicted
    /// state, the second half kick. The saved arrays hold the half-kicked v, ρ, T.
    fn verlet(&mut self, s: &mut Scene, sc: &mut Scheme, dt: f64) -> Result<(), String> {
        let h = 0.5 * dt;
        let eos = s.eos;
        let f = &mut s.fluid;
        let rates = &sc.rates;
        let n = f.len();
        for v in [&mut self.vx0, &mut self.vy0, &mut self.rho0] {
            v.resize(n, 0.0);
        }
        let (vxh, vyh, rhoh) = (&mut self.vx0, &mut self.vy0, &mut self.rho0);
        // buffer particles (open boundaries) have no rates: they move at the velocity their
        // buffer gave them, which the evaluation renews
        let kind = &f.kind;
        let fluid = crate::particles::Kind::Fluid as u8;
        let none = crate::scheme::Rates::default();
        let rate = |i: usize| if kind[i] == fluid { &rates[i] } else { &none };
        f.x.par_iter_mut()
            .zip(f.y.par_iter_mut())
            .zip(f.vx.par_iter_mut().zip(f.vy.par_iter_mut()))
            .zip(f.rho.par_iter_mut().zip(f.p.par_iter_mut()))
            .zip(vxh.par_iter_mut().zip(vyh.par_iter_mut()).zip(rhoh.par_iter_mut()))
            .enumerate()
            .for_each(|(i, ((((x, y), (vx, vy)), (rho, p)), ((vxh, vyh), rhoh)))| {
                let r = rate(i);
                *vxh = *vx + h * r.ax;
                *vyh = *vy + h * r.ay;
                *rhoh = *rho + h * r.drho;
                *x += dt * *vxh;
                *y += dt * *vyh;
                // the Euler prediction of v, ρ at t + dt, where R^{n+1} is evaluated
                *vx = *vxh + h * r.ax;
                *vy = *vyh + h * r.ay;
                *rho = *rhoh + h * r.drho;
                *p = eos.pressure(*rho);
            });
        if let Some(t) = &mut f.temperature {
            self.t0.resize(n, 0.0);
            t.par_iter_mut().zip(self.t0.par_iter_mut()).enumerate().for_each(|(i, (t, th))| {
                *th = *t + h * rate(i).dtemp;
                *t = *th + h * rate(i).dtemp;
            });
        }
        self.heat_start.clear();
        self.heat_start.extend(sc.body_loads.iter().map(|l| l.heat));
        s.t += dt;
        sc.evaluate(s, Stage::Whole)?;
        // heat through each body over the step: the trapezoid of the flows the kicks apply
        for ((acc, l), q0) in sc.heat_integral.iter_mut().zip(&sc.body_loads).zip(&self.heat_start) {
            *acc += h * (q0 + l.heat);
        }
        let f = &mut s.fluid;
        let rates = &sc.rates;
        let (vxh, vyh, rhoh) = (&self.vx0, &self.vy0, &self.rho0);
        let kind = &f.kind;
        let fluid = crate::particles::Kind::Fluid as u8;
        // buffer particles keep the values the evaluation's buffer update gave them
        f.vx.par_iter_mut().zip(f.vy.par_iter_mut()).zip(f.rho.par_iter_mut().zip(f.p.par_iter_mut())).enumerate().for_each(|(i, ((vx, vy), (rho, p)))| {
            if kind[i] == fluid {
                let r = &rates[i];
                *vx = vxh[i] + h * r.ax;
                *vy = vyh[i] + h * r.ay;
                *rho = rhoh[i] + h * r.drho;
                *p = eos.pressure(*rho);
            }
        });
        if let Some(t) = &mut f.temperature {
            let th = &self.t0;
            t.par_iter_mut().enumerate().filter(|(i, _)| kind[*i] == fluid).for_each(|(i, t)| *t = th[i] + h * rates[i].dtemp);
        }
        Ok(())
    }

    /// Drift–kick–drift with ρ drifted as a position (module doc); the saved arrays hold u^n,
    /// T^n and ρ^{n+½}. Buffer particles have no rates (the drifts leave their ρ and T).
    fn position_verlet(&mut self, s: &mut Scene, sc: &mut Scheme, dt: f64) -> Result<(), String> {
        let h = 0.5 * dt;
        let eos = s.eos;
        let f = &mut s.fluid;
        for (dst, src) in [(&mut self.vx0, &f.vx), (&mut self.vy0, &f.vy)] {
            dst.clear();
            dst.extend_from_slice(src);
        }
        let rates = &sc.rates;
        f.x.par_iter_mut().zip(f.y.par_iter_mut()).zip(f.vx.par_iter_mut().zip(f.vy.par_iter_mut())).zip(f.rho.par_iter_mut().zip(f.p.par_iter_mut())).enumerate().for_each(
            |(i, (((x, y), (vx, vy)), (rho, p)))| {
                let r = &rates[i];
                *x += h * *vx;
                *y += h * *vy;
                // the terms that read u (viscosity, AV) at u^{n+½} predicted with the last kick's a
                *vx += h * r.ax;
                *vy += h * r.ay;
                *rho += h * r.drho;
                *p = eos.pressure(*rho);
            },
        );
        if let Some(t) = &mut f.temperature {
            self.t0.clear();
            self.t0.extend_from_slice(t);
            t.par_iter_mut().enumerate().for_each(|(i, t)| *t += h * rates[i].dtemp);
        }
        s.t += h;
        sc.evaluate(s, Stage::Kick)?;
        // heat through each body over the step: the flows the kick of T applies
        for (acc, l) in sc.heat_integral.iter_mut().zip(&sc.body_loads) {
            *acc += dt * l.heat;
        }
        let f = &mut s.fluid;
        let rates = &sc.rates;
        let (vx0, vy0) = (&self.vx0, &self.vy0);
        // buffer particles (open boundaries) keep what their buffer's update gave them and
        // move at that velocity
        let kind = &f.kind;
        let fluid = crate::particles::Kind::Fluid as u8;
        f.x.par_iter_mut().zip(f.y.par_iter_mut()).zip(f.vx.par_iter_mut().zip(f.vy.par_iter_mut())).enumerate().for_each(|(i, ((x, y), (vx, vy)))| {
            if kind[i] == fluid {
                *vx = vx0[i] + dt * rates[i].ax;
                *vy = vy0[i] + dt * rates[i].ay;
            }
            *x += h * *vx;
            *y += h * *vy;
        });
        if let Some(t) = &mut f.temperature {
            let t0 = &self.t0;
            t.par_iter_mut().enumerate().filter(|(i, _)| kind[*i] == fluid).for_each(|(i, t)| *t = t0[i] + dt * rates[i].dtemp);
        }
        // ρ^{n+½} kept; the second evaluation at ρ^{n+1} predicted with Dρ^n (`Kick` leaves it)
        self.rho0.clear();
        self.rho0.extend_from_slice(&f.rho);
        f.rho.par_iter_mut().zip(f.p.par_iter_mut()).enumerate().for_each(|(i, (rho, p))| {
            *rho += h * rates[i].drho;
            *p = eos.pressure(*rho);
        });
        s.t += h;
        sc.evaluate(s, Stage::Drift)?;
        let f = &mut s.fluid;
        let (rates, rhoh, kind) = (&sc.rates, &self.rho0, &f.kind);
        f.rho.par_iter_mut().zip(f.p.par_iter_mut()).enumerate().filter(|(i, _)| kind[*i] == fluid).for_each(|(i, (rho, p))| {
            *rho = rhoh[i] + h * rates[i].drho;
            *p = eos.pressure(*rho);
        });
        Ok(())
    }

    /// After either rule: shifting, the wall guard, periodic images, removals at open sides,
    /// crossings of open boundaries.
    fn finish_step(&mut self, s: &mut Scene, sc: &mut Scheme) {
        if sc.terms.shifting {
            self.shift(s, sc);
        }
        let (corrected, (deepest, depth)) = impermeable(s);
        self.wall_corrections += corrected;
        crate::diagnostics::raise(&mut self.max_penetration, &mut self.max_penetration_at, depth, || Some(crate::diagnostics::At::of(s, deepest)));
        s.wrap_periodic();
        if let Some(os) = &mut s.open_sides {
            if os.remove_escaped(&mut s.fluid, &s.eos) {
                sc.lists.invalidate();
            }
        }
        if let Some(ob) = &mut s.open {
            // crossings change kinds only; a removal renumbers the set
            if ob.exchange(&mut s.fluid) {
                sc.lists.invalidate();
            }
        }
        s.step += 1;
    }

    /// state = saved + dt·rates; positions move with the velocity of the evaluated state
    /// (u at t on the half step, u at t + dt/2 on the full step).
    fn advance(&self, s: &mut Scene, sc: &Scheme, dt: f64) {
        let eos = s.eos;
        let f = &mut s.fluid;
        let rates = &sc.rates;
        let (x0, y0, vx0, vy0, rho0) = (&self.x0, &self.y0, &self.vx0, &self.vy0, &self.rho0);
        f.x.par_iter_mut().zip(f.y.par_iter_mut()).zip(f.vx.par_iter_mut()).zip(f.vy.par_iter_mut()).zip(f.rho.par_iter_mut()).zip(f.p.par_iter_mut()).enumerate().for_each(
            |(i, (((((x, y), vx), vy), rho), p))| {
                let r = &rates[i];
                // positions with the velocity of the evaluated state
                *x = x0[i] + dt * *vx;
                *y = y0[i] + dt * *vy;
                *vx = vx0[i] + dt * r.ax;
                *vy = vy0[i] + dt * r.ay;
                *rho = rho0[i] + dt * r.drho;
                *p = eos.pressure(*rho);
            },
        );
        if let Some(t) = &mut f.temperature {
            let t0 = &self.t0;
            t.par_iter_mut().enumerate().for_each(|(i, t)| *t = t0[i] + dt * rates[i].dtemp);
        }
    }

    /// Eq. 12 with the free-surface treatment and the wall guard (module `shifting`); with
    /// `numerics.shifting_temperature = "corrected"` the temperature follows the shift to first
    /// order, T_i + δr_i·∇T_i within the neighbours' range (`shifting::corrected_temperature`);
    /// with `"isothermal"` the shift loses its component along ∇T
    /// (`shifting::along_isotherms`). ∇T is from the midpoint evaluation, as the shift.
    fn shift(&self, s: &mut Scene, sc: &Scheme) {
        let h = s.kernel.h;
        let scale = shifting::coefficient(sc.shift_cfl, self.u_max / s.eos.c0, h, sc.shift_limit);
        let (rates, geo, fsr) = (&sc.rates, &sc.geo, &sc.fs_region);
        let fs_on = sc.terms.free_surface;
        let guard = shifting::WALL_GUARD * s.dx;
        let (dom, bodies) = (&s.case.domain, &s.bodies);
        // the inward normals of the walls within the guard's reach
        let near = |x: f64, y: f64| surfaces(dom, bodies, [x, y]).filter(move |s| s.0 < guard).map(|s| s.1);
        let displacement = |i: usize, x: f64, y: f64| {
            let g = &geo[i];
            let isolated = g.gamma < shifting::ISOLATED_KERNEL_SUM;
            let d = shifting::displacement(rates[i].shift, scale, fs_on && fsr[i], isolated, g.normal);
            shifting::guard_walls(d, near(x, y), sc.hold_contact_line && fsr[i])
        };
        let f = &mut s.fluid;
        let g_ref = sc.isotherm_gradient;
        let kind = &f.kind;
        match (&mut f.temperature, sc.shift_temperature) {
            (Some(t), Some(ShiftedTemperature::Corrected)) => f.x.par_iter_mut().zip(f.y.par_iter_mut()).zip(t.par_iter_mut()).enumerate().for_each(|(i, ((x, y), t))| {
                let d = displacement(i, *x, *y);
                *x += d[0];
                *y += d[1];
                // buffer particles: no shift, and cleared rates hold no temperature range
                if kind[i] == crate::particles::Kind::Fluid as u8 {
                    let r = &rates[i];
                    *t = shifting::corrected_temperature(*t, d, r.grad_t, r.t_range);
                }
            }),
            (Some(_), Some(ShiftedTemperature::Isothermal)) => f.x.par_iter_mut().zip(f.y.par_iter_mut()).enumerate().for_each(|(i, (x, y))| {
                let d = shifting::along_isotherms(displacement(i, *x, *y), rates[i].grad_t, g_ref, near(*x, *y));
                *x += d[0];
                *y += d[1];
            }),
            _ => f.x.par_iter_mut().zip(f.y.par_iter_mut()).enumerate().for_each(|(i, (x, y))| {
                let d = displacement(i, *x, *y);
                *x += d[0];
                *y += d[1];
            }),
        }
    }
}

/// Impermeability guard (our choice): a fluid particle whose centre lies behind a wall or body
/// surface loses the part of its velocity that points further in (behind two, as in a corner,
/// into either). Returns how many particles
/// it corrected and the deepest fluid particle behind a surface (index, depth; depth 0 if
/// none), so that the penetration is known at every step. The ghost pressure of eq. 13 cannot carry a
/// film one or two particles thick (the half support of ghosts below a particle with p ≈ 0
/// gives about half its weight), so such films sink slowly into the wall (`dam_break_cylinder`
/// at Δx = 0.01 stopped at t = 1.70 s with a film on the cylinder 0.52Δx inside).
/// Well-resolved flows never trigger it; the count is `wall_velocity_corrections` in
/// summary.json.
pub fn impermeable(s: &mut Scene) -> (u64, (usize, f64)) {
    let (dom, bodies) = (&s.case.domain, &s.bodies);
    if dom.walls.is_empty() && bodies.is_empty() {
        return (0, (0, 0.0));
    }
    let f = &mut s.fluid;
    let fluid = crate::particles::Kind::Fluid as u8;
    let kind = &f.kind;
    f.vx.par_iter_mut()
        .zip(f.vy.par_iter_mut())
        .zip(f.x.par_iter().zip(f.y.par_iter()))
        .enumerate()
        .map(|(i, ((vx, vy), (x, y)))| {
            if kind[i] != fluid {
                return (0, (i, 0.0));
            }
            // every surface it lies behind (in a corner, both walls), the deepest reported
            let (mut hit, mut depth) = (0, 0.0f64);
            for (dist, n) in surfaces(dom, bodies, [*x, *y]).filter(|s| s.0 < 0.0) {
                depth = depth.max(-dist);
                let un = *vx * n[0] + *vy * n[1];
                if un < 0.0 {
                    *vx -= un * n[0];
                    *vy -= un * n[1];
                    hit = 1;
                }
            }
            (hit, (i, depth))
        })
        .reduce(|| (0, (0, 0.0)), |a, b| (a.0 + b.0, crate::diagnostics::first_max(a.1, b.1)))
}
