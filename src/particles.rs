//! Structure-of-arrays particle storage. One `Particles` holds one set (the fluid, or the wall
//! ghosts); optional fields exist only when a case enables the physics that needs them.

/// Particle kinds as written to the `kind` output field (SPEC §5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Kind {
    Fluid = 0,
    Wall = 1,
    Buffer = 2,
}

#[derive(Clone, Debug, Default)]
pub struct Particles {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
    pub rho: Vec<f64>,
    pub p: Vec<f64>,
    pub mass: Vec<f64>,
    pub kind: Vec<u8>,
    /// −1 for fluid and tank walls, else the body index.
    pub body: Vec<i32>,
    /// Present only when heat transfer is on.
    pub temperature: Option<Vec<f64>>,
    /// Scratch for reordering (kept to avoid allocation per step).
    scratch_f: Vec<f64>,
    scratch_i: Vec<i32>,
    scratch_u: Vec<u8>,
}

/// One particle's values, for insertion.
#[derive(Clone, Copy, Debug)]
pub struct Particle {
    pub x: f64,
    pub y: f64,
    pub vx: f64,
    pub vy: f64,
    pub rho: f64,
    pub p: f64,
    pub mass: f64,
    pub kind: Kind,
    pub body: i32,
    pub temperature: f64,
}

impl Particles {
    /// Kinetic, potential (−m g·r) and elastic (eq. 4) energy of particle i: the terms of
    /// `diagnostics::totals`, and of what leaves through an open side.
    #[inline]
    pub fn energies(&self, i: usize, gravity: [f64; 2], eos: &crate::eos::Eos) -> [f64; 3] {
        let m = self.mass[i];
        let u2 = self.vx[i] * self.vx[i] + self.vy[i] * self.vy[i];
        [0.5 * m * u2, -m * (gravity[0] * self.x[i] + gravity[1] * self.y[i]), eos.elastic_energy(m, self.rho[i])]
    }

    pub fn new(with_temperature: bool) -> Self {
        Particles { temperature: with_temperature.then(Vec::new), ..Default::default() }
    }

    pub fn len(&self) -> usize {
        self.x.len()
    }

    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    pub fn push(&mut self, q: Particle) {
        self.x.push(q.x);
        self.y.push(q.y);
        self.vx.push(q.vx);
        self.vy.push(q.vy);
        self.rho.push(q.rho);
        self.p.push(q.p);
        self.mass.push(q.mass);
        self.kind.push(q.kind as u8);
        self.body.push(q.body);
        if let Some(t) = &mut self.temperature {
            t.push(q.temperature);
        }
    }

    /// Removes the particles for which `remove` is true, keeping the order of the others.
    pub fn remove_where(&mut self, remove: &[bool]) {
        assert_eq!(remove.len(), self.len());
        keep_where(&mut self.x, remove);
        keep_where(&mut self.y, remove);
        keep_where(&mut self.vx, remove);
        keep_where(&mut self.vy, remove);
        keep_where(&mut self.rho, remove);
        keep_where(&mut self.p, remove);
        keep_where(&mut self.mass, remove);
        keep_where(&mut self.kind, remove);
        keep_where(&mut self.body, remove);
        if let Some(t) = &mut self.temperature {
            keep_where(t, remove);
        }
    }

    /// Reorders every field so that new index k holds old particle `order[k]`.
    pub fn permute(&mut self, order: &[u32]) {
        assert_eq!(order.len(), self.len());
        let n = self.len();
        self.scratch_f.resize(n, 0.0);
        self.scratch_i.resize(n, 0);
        self.scratch_u.resize(n, 0);
        let s = &mut self.scratch_f;
        for v in [&mut self.x, &mut self.y, &mut self.vx, &mut self.vy, &mut self.rho, &mut self.p, &mut self.mass] {
            permute_with(v, s, order);
        }
        if let Some(t) = &mut self.temperature {
            permute_with(t, s, order);
        }
        permute_with(&mut self.body, &mut self.scratch_i, order);
        permute_with(&mut self.kind, &mut self.scratch_u, order);
    }

    /// Volumes V = m/ρ.
    pub fn volume(&self, i: usize) -> f64 {
        self.mass[i] / self.rho[i]
    }
}

/// Drops the entries of `v` for which `remove` is true, keeping the order of the others (a
/// per-particle array alongside `Particles::remove_where`).
pub fn keep_where<T: Copy>(v: &mut Vec<T>, remove: &[bool]) {
    let mut k = 0;
    for i in 0..v.len() {
        if !remove[i] {
            v[k] = v[i];
            k += 1;
        }
    }
    v.truncate(k);
}

/// `v[k] ← v[order[k]]` through a scratch buffer of the same length.
pub fn permute_with<T: Copy>(v: &mut Vec<T>, scratch: &mut Vec<T>, order: &[u32]) {
    for (k, &o) in order.iter().enumerate() {
        scratch[k] = v[o as usize];
    }
    std::mem::swap(v, scratch);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64) -> Particle {
        Particle { x, y: -x, vx: 0.0, vy: 0.0, rho: 1.0, p: 0.0, mass: 1.0, kind: Kind::Fluid, body: -1, temperature: x }
    }

    #[test]
    fn insert_remove_permute() {
        let mut s = Particles::new(true);
        for i in 0..5 {
            s.push(p(i as f64));
        }
        s.permute(&[4, 3, 2, 1, 0]);
        assert_eq!(s.x, vec![4.0, 3.0, 2.0, 1.0, 0.0]);
        assert_eq!(s.y, vec![-4.0, -3.0, -2.0, -1.0, -0.0]);
        assert_eq!(s.temperature.as_ref().unwrap(), &s.x);
        s.remove_where(&[false, true, false, true, false]);
        assert_eq!(s.x, vec![4.0, 2.0, 0.0]);
        assert_eq!(s.temperature.as_ref().unwrap(), &vec![4.0, 2.0, 0.0]);
        let iso = Particles::new(false);
        assert!(iso.temperature.is_none());
    }
}
