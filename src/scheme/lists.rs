//! The neighbour lists of the scheme's passes: Verlet lists with a skin (module `neighbours`),
//! fluid→fluid, fluid→ghosts and ghosts→fluid, and when they must be rebuilt.

use crate::neighbours::{NeighbourList, SKIN};
use crate::scene::Scene;
use rayon::prelude::*;

#[derive(Default)]
pub struct Lists {
    pub ff: NeighbourList,
    pub fw: NeighbourList,
    pub wf: NeighbourList,
    x_built: Vec<f64>,
    y_built: Vec<f64>,
    valid: bool,
    /// Last rebuilt within a step (open boundaries: rebuild again at the next start, where the
    /// buffers are flushed).
    rebuilt_within_step: bool,
    /// How often the lists were rebuilt.
    pub builds: u64,
}

impl Lists {
    /// Marks the lists stale (after particles were reordered, inserted or removed).
    pub fn invalidate(&mut self) {
        self.valid = false;
    }

    /// Whether the particles are the set, in the order, of the last build: invalidated exactly
    /// where they are reordered, inserted or removed, so also whether per-particle results of
    /// the last evaluation (the rates) still belong to them.
    pub fn valid(&self) -> bool {
        self.valid
    }

    /// Whether some fluid particle moved more than `SKIN·h` since the lists were built (then a
    /// pair may have come within the support unlisted; `(1 + SKIN)·2h` lists allow `SKIN·h` each).
    /// With open boundaries the particle set changes only at a rebuild at the start of a step
    /// (`OpenBoundaries::flush`), so there (`ahead` > 0) the lists must last to the step's later
    /// evaluation as well: a particle's displacement plus its travel `ahead`·dt |u_i| (½ to the
    /// midpoint, 1 to Verlet's evaluation) must stay within SKIN·h, with dt at most the acoustic
    /// limit cfl h/(c0 + |u_i|) (SPEC §1) or the case's fixed dt.
    pub fn stale(&self, s: &Scene, ahead: f64) -> bool {
        let f = &s.fluid;
        if !self.valid || self.x_built.len() != f.len() {
            return true;
        }
        let open = s.open.is_some();
        let look_ahead = open && ahead > 0.0;
        if look_ahead && self.rebuilt_within_step {
            return true;
        }
        let lim = SKIN * s.kernel.h;
        let lim2 = lim.powi(2);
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
                let left = lim - ahead * fixed_dt.unwrap_or(cfl_h / (c0 + u)) * u;
                left < 0.0 || dx * dx + dy * dy > left * left
            } else {
                dx * dx + dy * dy > lim2
            }
        })
    }

    /// Builds the three lists at the scene's positions (its grid rebuilt), with the skin;
    /// `within_step`: at an evaluation after a step's start (no flush there).
    pub fn build(&mut self, s: &Scene, within_step: bool) {
        let r = s.kernel.support() * (1.0 + SKIN);
        let (f, w) = (&s.fluid, &s.walls.set);
        self.ff.build(&s.fluid_grid, &f.x, &f.y, &f.x, &f.y, r);
        self.fw.build(&s.wall_grid, &w.x, &w.y, &f.x, &f.y, r);
        self.wf.build(&s.fluid_grid, &f.x, &f.y, &w.x, &w.y, r);
        self.x_built.clear();
        self.x_built.extend_from_slice(&f.x);
        self.y_built.clear();
        self.y_built.extend_from_slice(&f.y);
        self.valid = true;
        self.rebuilt_within_step = within_step;
        self.builds += 1;
    }
}
