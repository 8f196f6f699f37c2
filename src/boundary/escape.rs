//! Open sides of the domain (`domain.open_sides`): a side with neither a wall nor a periodic
//! image through which the liquid may leave, as a jet over the top of a tank's walls. A fluid
//! particle past an open side is removed at the end of the step, and its mass, Σ m T and
//! mechanical energy (kinetic, potential and elastic, as in `diagnostics::totals`) are counted,
//! so that the balances of mass, energy and heat still close. On the sides not listed, a
//! particle leaving the domain stops the run ("left the domain").

use crate::case::{Case, Side};
use crate::eos::Eos;
use crate::particles::{Kind, Particles};
use serde::{Deserialize, Serialize};

/// What has left through the open sides since the run started (cumulative).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Escaped {
    pub particles: u64,
    pub mass: f64,
    /// Σ m T (heat on), for the heat carried out, c_p (Σ m T − T_ref Σ m).
    pub mt: f64,
    pub energy: f64,
}

#[derive(Clone, Debug)]
pub struct OpenSides {
    sides: Vec<Side>,
    width: f64,
    height: f64,
    gravity: [f64; 2],
    pub escaped: Escaped,
    remove: Vec<bool>,
}

impl OpenSides {
    /// None when the case declares no open side.
    pub fn from_case(case: &Case) -> Option<OpenSides> {
        let d = &case.domain;
        (!d.open_sides.is_empty()).then(|| OpenSides { sides: d.open_sides.clone(), width: d.width, height: d.height, gravity: case.material.gravity, escaped: Escaped::default(), remove: Vec::new() })
    }

    /// Whether the point lies past one of the open sides.
    pub fn outside(&self, x: f64, y: f64) -> bool {
        self.sides.iter().any(|s| match s {
            Side::Left => x < 0.0,
            Side::Right => x > self.width,
            Side::Bottom => y < 0.0,
            Side::Top => y > self.height,
        })
    }

    /// Removes the fluid particles past an open side and counts them; returns whether any
    /// was removed (the particle set is then renumbered).
    pub fn remove_escaped(&mut self, f: &mut Particles, eos: &Eos) -> bool {
        let fluid = Kind::Fluid as u8;
        let n = f.len();
        let any = (0..n).any(|i| f.kind[i] == fluid && self.outside(f.x[i], f.y[i]));
        if !any {
            return false;
        }
        self.remove.clear();
        self.remove.resize(n, false);
        let g = self.gravity;
        for i in 0..n {
            if f.kind[i] == fluid && self.outside(f.x[i], f.y[i]) {
                self.remove[i] = true;
                let m = f.mass[i];
                let e = &mut self.escaped;
                e.particles += 1;
                e.mass += m;
                if let Some(t) = &f.temperature {
                    e.mt += m * t[i];
                }
                let [ke, pe, ee] = f.energies(i, g, eos);
                e.energy += ke + pe + ee;
            }
        }
        f.remove_where(&self.remove);
        true
    }
}
