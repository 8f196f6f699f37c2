//! Open boundaries: inflow and outflow buffers outside the domain (Lastiwka, Basa & Quinlan
//! 2009; Federico et al. 2012; Tafuni et al. 2018). A buffer is `layers` lattice layers deep
//! (at least ⌈(2 + SKIN)h/Δx⌉: one kernel support, so that the fluid next to it sees a full
//! support, plus the travel allowed between two neighbour-list rebuilds, see below). Its
//! particles live in the fluid set with kind 2 (`Kind::Buffer`): the fluid sees them in every
//! neighbour sum as fluid neighbours with their own values, and their own rates are cleared, so
//! they move at their set velocity and keep their set values.
//!
//! - Inflow: velocity U(t) prescribed (uniform; optionally ramped as U (1 − cos(π t/T))/2 over a
//!   start-up time T), temperature prescribed, pressure extrapolated from the fluid (zero
//!   normal gradient), as in Tafuni et al. 2018; an optional velocity pulse (a transverse kick
//!   that breaks the symmetry of a wake) is added over a short interval. A buffer particle that
//!   crosses the interface becomes fluid; each lattice row is a conveyor, refilled upstream on
//!   the lattice, with neither gaps nor overlaps (buffer particles move along x only; a
//!   transverse inflow velocity acts through the neighbour sums).
//! - Outflow: velocity and temperature extrapolated from the fluid (zero normal gradient),
//!   the normal velocity held ≥ 0 (no backflow into the buffer's far end, which no particle
//!   refills), pressure fixed at the background p0 (the level of the pressure field); a buffer
//!   particle nearer a side wall than the first lattice row (Δx/2) does not move closer to it
//!   (no wall pressure acts on the buffer). Fluid crossing the interface becomes buffer; buffer
//!   past the far end is removed.
//!
//! When the set changes: a change of kind keeps every index, and the neighbour lists hold all
//! kinds, so the crossings (`exchange`, after every step) leave the lists valid. Removal and
//! creation renumber the set; they wait for the next rebuild of the lists by their skin
//! criterion, always at the start of a step (`flush`, called by `Scheme::evaluate`, whose
//! look-ahead keeps the lists valid through the midpoint). Between two rebuilds no particle
//! moves more than SKIN·h, so with the depth above every inflow row still reaches 2h − Δx deep
//! (the support of the fluid at the interface is filled), and outflow buffer past the far end,
//! more than (2 + SKIN)h from the interface, lies outside the support of all fluid (which is at
//! most half a step past the interface before it changes kind); the wall ghosts under a
//! buffer's end see it, as they saw the end before. Fluid drifting back into an inflow buffer
//! is removed at once (it would overlap the lattice; the lists are then rebuilt). The run
//! rebuilds the lists at an output time where a change is `pending`, so what it writes is
//! flushed; a checkpoint holds the particles just before that flush, which depends on them
//! alone, so a resumed run repeats it exactly.
//!
//! Extrapolation (zero gradient): a buffer particle takes the Shepard mean
//! `Σ_f f_f W V_f / Σ_f W V_f` of the fluid around its mirror point across the interface.
//! Mass crossing each interface is counted as it crosses (`mass_in`, `mass_out`, cumulative),
//! and with it Σ m T (`mt_in`, `mt_out`): the heat carried through the buffers.

use crate::case::{Case, OpenKind, Side};
use crate::eos::Eos;
use crate::kernel::Kernel;
use crate::neighbours::CellGrid;
use crate::particles::{Kind, Particle, Particles};
use rayon::prelude::*;

#[derive(Clone, Debug)]
struct Buffer {
    kind: OpenKind,
    /// x of the interface between fluid and buffer.
    face: f64,
    /// Outward direction along x: −1 on the left, +1 on the right.
    out: f64,
    /// Buffer depth (layers · Δx).
    depth: f64,
    layers: usize,
    velocity: [f64; 2],
    temperature: f64,
    ramp: f64,
    pulse: Option<crate::case::Pulse>,
}

/// The open boundaries of a scene, their mass counters and reused scratch.
#[derive(Clone, Debug)]
pub struct OpenBoundaries {
    buffers: Vec<Buffer>,
    dx: f64,
    /// Buffer index on the left and right halves of the domain.
    by_half: [Option<usize>; 2],
    mid: f64,
    /// Cumulative mass that entered through inflows and left through outflows.
    pub mass_in: f64,
    pub mass_out: f64,
    /// Σ m T of the same crossings (heat on; else 0).
    pub mt_in: f64,
    pub mt_out: f64,
    /// Lattice rows of a buffer (the domain height over Δx).
    rows: usize,
    /// y of the first lattice row above a floor and below a ceiling wall (±∞ without the wall).
    first_rows: [f64; 2],
    remove: Vec<bool>,
    created: Vec<Particle>,
    /// Most upstream particle (index, depth) of each inflow row, per buffer and row.
    upstream: Vec<Option<(usize, f64)>>,
    /// Indices of the buffer particles and their new values (vx, vy, ρ, p, T).
    idx: Vec<u32>,
    vals: Vec<[f64; 5]>,
}

impl OpenBoundaries {
    /// The case's buffers, or None without open boundaries.
    pub fn from_case(case: &Case) -> Option<OpenBoundaries> {
        if case.open_boundary.is_empty() {
            return None;
        }
        let dx = case.numerics.dx;
        let w = case.domain.width;
        let mut by_half = [None; 2];
        let buffers = case
            .open_boundary
            .iter()
            .enumerate()
            .map(|(i, ob)| {
                let left = ob.side == Side::Left;
                by_half[if left { 0 } else { 1 }] = Some(i);
                let layers = case.buffer_layers(i);
                Buffer {
                    kind: ob.kind,
                    face: if left { 0.0 } else { w },
                    out: if left { -1.0 } else { 1.0 },
                    depth: layers as f64 * dx,
                    layers,
                    velocity: ob.velocity.unwrap_or([0.0; 2]),
                    temperature: ob.temperature.unwrap_or(0.0),
                    ramp: ob.ramp_time.unwrap_or(0.0),
                    pulse: ob.pulse,
                }
            })
            .collect();
        Some(OpenBoundaries {
            buffers,
            dx,
            by_half,
            mid: 0.5 * w,
            mass_in: 0.0,
            mass_out: 0.0,
            mt_in: 0.0,
            mt_out: 0.0,
            rows: (case.domain.height / dx).round() as usize,
            first_rows: [
                if case.domain.walls.contains(&Side::Bottom) { 0.5 * dx } else { f64::NEG_INFINITY },
                if case.domain.walls.contains(&Side::Top) { case.domain.height - 0.5 * dx } else { f64::INFINITY },
            ],
            remove: Vec::new(),
            created: Vec::new(),
            upstream: Vec::new(),
            idx: Vec::new(),
            vals: Vec::new(),
        })
    }

    /// Counts mass m (and m T) crossing an interface of a buffer of `kind`, into the domain or
    /// out of it: `mass_in` is the net mass in through the inflows, `mass_out` the net mass out
    /// through the outflows.
    #[inline]
    fn count(&mut self, kind: OpenKind, into_domain: bool, m: f64, mt: f64) {
        let (mass, heat) = match kind {
            OpenKind::Inflow => (&mut self.mass_in, &mut self.mt_in),
            OpenKind::Outflow => (&mut self.mass_out, &mut self.mt_out),
        };
        let s = if into_domain == (kind == OpenKind::Inflow) { 1.0 } else { -1.0 };
        *mass += s * m;
        *heat += s * mt;
    }

    #[inline]
    fn buffer_at(&self, x: f64) -> Option<usize> {
        self.by_half[if x < self.mid { 0 } else { 1 }]
    }

    /// Inflow velocity at time t: the start-up ramp, then U; plus the pulse while it lasts.
    fn velocity(b: &Buffer, t: f64) -> [f64; 2] {
        use std::f64::consts::PI;
        let s = if b.ramp > 0.0 && t < b.ramp { 0.5 * (1.0 - (PI * t / b.ramp).cos()) } else { 1.0 };
        let mut u = [s * b.velocity[0], s * b.velocity[1]];
        if let Some(p) = b.pulse {
            let a = (t - p.start) / p.duration;
            if (0.0..=1.0).contains(&a) {
                let w = (PI * a).sin().powi(2);
                u[0] += w * p.velocity[0];
                u[1] += w * p.velocity[1];
            }
        }
        u
    }

    /// Fills every buffer with lattice layers of spacing Δx over the domain height, at rest
    /// at p0 (the first `update` sets their values).
    pub fn fill(&self, f: &mut Particles, dx: f64, eos: &Eos) {
        let ny = self.rows;
        let rho = eos.density(eos.p0);
        for b in &self.buffers {
            for k in 0..b.layers {
                let x = b.face + b.out * (k as f64 + 0.5) * dx;
                for j in 0..ny {
                    let (vx, vy) = if b.kind == OpenKind::Inflow { (Self::velocity(b, 0.0)[0], Self::velocity(b, 0.0)[1]) } else { (0.0, 0.0) };
                    f.push(Particle { x, y: (j as f64 + 0.5) * dx, vx, vy, rho, p: eos.p0, mass: rho * dx * dx, kind: Kind::Buffer, body: -1, temperature: b.temperature });
                }
            }
        }
    }

    /// Sets the buffer values at time t: inflow velocity and temperature prescribed, the rest
    /// extrapolated from the fluid (kind 0) around the mirror point. `grid` must index the
    /// current particles (valid within the skin of the neighbour lists).
    pub fn update(&mut self, f: &mut Particles, grid: &CellGrid, k: &Kernel, eos: &Eos, t: f64) {
        self.idx.clear();
        self.idx.extend((0..f.len() as u32).filter(|&i| f.kind[i as usize] == Kind::Buffer as u8));
        let r2max = k.support2();
        let fr = &*f;
        let heat = fr.temperature.as_deref();
        self.vals.resize(self.idx.len(), [0.0; 5]);
        let (idx, vals, buffers, by_half, mid, first_rows) = (&self.idx, &mut self.vals, &self.buffers, self.by_half, self.mid, self.first_rows);
        vals.par_iter_mut().enumerate().for_each(|(n, out)| {
            let i = idx[n] as usize;
            let ti = heat.map_or(0.0, |t| t[i]);
            let Some(b) = by_half[if fr.x[i] < mid { 0 } else { 1 }].map(|b| &buffers[b]) else {
                *out = [fr.vx[i], fr.vy[i], fr.rho[i], fr.p[i], ti];
                return;
            };
            let xm = 2.0 * b.face - fr.x[i];
            let (mut sw, mut su, mut sv, mut sp, mut st) = (0.0, 0.0, 0.0, 0.0, 0.0);
            grid.for_each_near(&fr.x, &fr.y, xm, fr.y[i], r2max, |j, _, _, r2| {
                if fr.kind[j] == Kind::Fluid as u8 {
                    let wv = k.w(r2.sqrt()) * fr.mass[j] / fr.rho[j];
                    sw += wv;
                    su += fr.vx[j] * wv;
                    sv += fr.vy[j] * wv;
                    sp += fr.p[j] * wv;
                    if let Some(tt) = heat {
                        st += tt[j] * wv;
                    }
                }
            });
            *out = match b.kind {
                OpenKind::Inflow => {
                    let u = Self::velocity(b, t);
                    let p = if sw > 0.0 { sp / sw } else { fr.p[i] };
                    [u[0], u[1], eos.density(p), p, b.temperature]
                }
                OpenKind::Outflow => {
                    let (mut u, mut v, tt) = if sw > 0.0 { (su / sw, sv / sw, st / sw) } else { (fr.vx[i], fr.vy[i], ti) };
                    if u * b.out < 0.0 {
                        u = 0.0;
                    }
                    // no wall pressure holds a buffer particle: past the first lattice row of a
                    // floor or ceiling it moves no closer to the wall
                    if (fr.y[i] < first_rows[0] && v < 0.0) || (fr.y[i] > first_rows[1] && v > 0.0) {
                        v = 0.0;
                    }
                    [u, v, eos.density(eos.p0), eos.p0, tt]
                }
            };
        });
        for (&i, v) in self.idx.iter().zip(&self.vals) {
            let i = i as usize;
            f.vx[i] = v[0];
            f.vy[i] = v[1];
            f.rho[i] = v[2];
            f.p[i] = v[3];
            if let Some(t) = &mut f.temperature {
                t[i] = v[4];
            }
        }
    }

    /// The buffer particles found by the last `update`: they keep their values and move at
    /// their velocity over the step, unshifted (the scheme gives them no rates).
    pub fn buffer_particles(&self) -> impl Iterator<Item = usize> + '_ {
        self.idx.iter().map(|&i| i as usize)
    }

    /// After a step, the crossings: a buffer particle that entered the domain becomes fluid,
    /// fluid that entered an outflow becomes buffer (kinds change in place, the mass is counted
    /// as it crosses); fluid that drifted back into an inflow buffer is removed (it would
    /// overlap the buffer's lattice). Returns whether a particle was removed (then the
    /// neighbour lists are stale); the rest of the buffers' changes wait for `flush`.
    pub fn exchange(&mut self, f: &mut Particles) -> bool {
        let n = f.len();
        self.remove.clear();
        self.remove.resize(n, false);
        let mut removed = false;
        for i in 0..n {
            let Some(bi) = self.buffer_at(f.x[i]) else { continue };
            let b = &self.buffers[bi];
            let d = (f.x[i] - b.face) * b.out;
            let m = f.mass[i];
            let mt = m * f.temperature.as_ref().map_or(0.0, |t| t[i]);
            if f.kind[i] == Kind::Fluid as u8 {
                if d >= 0.0 {
                    match b.kind {
                        OpenKind::Outflow => f.kind[i] = Kind::Buffer as u8,
                        OpenKind::Inflow => {
                            self.remove[i] = true;
                            removed = true;
                        }
                    }
                    self.count(b.kind, false, m, mt);
                }
            } else if b.kind == OpenKind::Inflow && d >= 0.0 {
                // inflow particles advance along x only: a transverse inflow velocity (a pulse)
                // enters the neighbour sums, the lattice rows stay put
                f.y[i] = ((f.y[i] / self.dx - 0.5).round() + 0.5) * self.dx;
            } else if d < 0.0 {
                f.kind[i] = Kind::Fluid as u8;
                self.count(b.kind, true, m, mt);
            }
        }
        if removed {
            f.remove_where(&self.remove);
        }
        removed
    }

    /// At a rebuild of the neighbour lists (start of a step): outflow buffer past the far end
    /// is removed, and each inflow lattice row is refilled from its most upstream particle
    /// outward in steps of Δx while within the buffer depth (the conveyor: no gap, no overlap).
    /// The order of the kept particles is unchanged; new ones are appended (the run's periodic
    /// sort by cell puts them in place). Returns whether the set changed (`removed` then holds
    /// which of the previous particles went).
    pub fn flush(&mut self, f: &mut Particles) -> Result<bool, String> {
        if !self.pending(f)? {
            return Ok(false);
        }
        if self.remove.iter().any(|&r| r) {
            f.remove_where(&self.remove);
        }
        for q in &self.created {
            f.push(*q);
        }
        Ok(true)
    }

    /// Which particles the last `pending` (or `flush`) marked for removal, over the set before it.
    pub fn removed(&self) -> &[bool] {
        &self.remove
    }

    /// Whether `flush` would change the set: marks the outflow particles past the far end and
    /// lists the particles that refill the inflow rows. Err if an inflow row has emptied (the
    /// buffer is shallower than the travel since the last refill).
    pub fn pending(&mut self, f: &Particles) -> Result<bool, String> {
        let n = f.len();
        let rows = self.rows;
        self.remove.clear();
        self.remove.resize(n, false);
        self.upstream.clear();
        self.upstream.resize(self.buffers.len() * rows, None);
        let mut removed = false;
        for i in (0..n).filter(|&i| f.kind[i] == Kind::Buffer as u8) {
            let Some(bi) = self.buffer_at(f.x[i]) else { continue };
            let b = &self.buffers[bi];
            let d = (f.x[i] - b.face) * b.out;
            match b.kind {
                OpenKind::Outflow => {
                    if d > b.depth {
                        self.remove[i] = true;
                        removed = true;
                    }
                }
                OpenKind::Inflow => {
                    let row = ((f.y[i] / self.dx - 0.5).round().max(0.0) as usize).min(rows.saturating_sub(1));
                    let u = &mut self.upstream[bi * rows + row];
                    if u.is_none_or(|(_, du)| d > du) {
                        *u = Some((i, d));
                    }
                }
            }
        }
        self.created.clear();
        for (bi, b) in self.buffers.iter().enumerate().filter(|(_, b)| b.kind == OpenKind::Inflow) {
            for row in 0..rows {
                let Some((i, d)) = self.upstream[bi * rows + row] else {
                    return Err(format!("inflow row {row} emptied between two refills: the buffer of {} layers is too shallow for the travel", b.layers));
                };
                let mut k = 1.0;
                while d + k * self.dx < b.depth {
                    self.created.push(Particle {
                        x: f.x[i] + b.out * k * self.dx,
                        y: f.y[i],
                        vx: f.vx[i],
                        vy: f.vy[i],
                        rho: f.rho[i],
                        p: f.p[i],
                        mass: f.mass[i],
                        kind: Kind::Buffer,
                        body: -1,
                        temperature: f.temperature.as_ref().map_or(0.0, |t| t[i]),
                    });
                    k += 1.0;
                }
            }
        }
        Ok(removed || !self.created.is_empty())
    }
}

/// Number of fluid particles (kind 0) of a set.
pub fn fluid_count(f: &Particles) -> usize {
    f.kind.iter().filter(|&&k| k == Kind::Fluid as u8).count()
}
