//! Cell-linked list (cell size ≥ support radius 2h) with periodic images. A query visits the
//! 3×3 block of cells around a point and reports every particle within the support, with the
//! minimum-image separation. This is the one neighbour loop of the solver: every pass is a
//! parallel gather over i that calls `for_each_near` (i writes only its own outputs, so rayon
//! needs no atomics and results do not depend on the thread count).

use rayon::prelude::*;

#[derive(Clone, Debug)]
pub struct CellGrid {
    lo: [f64; 2],
    cell: [f64; 2],
    inv_cell: [f64; 2],
    n: [usize; 2],
    /// Period lengths, where periodic.
    period: [Option<f64>; 2],
    cell_start: Vec<u32>,
    order: Vec<u32>,
    cell_of: Vec<u32>,
    cursor: Vec<u32>,
}

/// A particle outside the grid of a non-periodic direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutOfGrid {
    pub index: usize,
    pub x: f64,
    pub y: f64,
}

impl CellGrid {
    /// A grid over the box `lo..hi` with cells no smaller than `min_cell`. Periodic directions
    /// have period `hi − lo` and need at least 3 cells.
    pub fn new(lo: [f64; 2], hi: [f64; 2], min_cell: f64, periodic: [bool; 2]) -> Result<Self, String> {
        let mut n = [0usize; 2];
        let mut cell = [0.0; 2];
        let mut period = [None; 2];
        for d in 0..2 {
            let len = hi[d] - lo[d];
            if !(len > 0.0) || !(min_cell > 0.0) {
                return Err(format!("grid box must have positive size (axis {d}: {len})"));
            }
            let k = ((len / min_cell).floor() as usize).max(1);
            if periodic[d] {
                if k < 3 {
                    return Err(format!(
                        "periodic length {len} along axis {d} is shorter than 3 kernel supports ({})",
                        3.0 * min_cell
                    ));
                }
                period[d] = Some(len);
            }
            n[d] = k;
            cell[d] = len / k as f64;
        }
        Ok(CellGrid {
            lo,
            cell,
            inv_cell: [1.0 / cell[0], 1.0 / cell[1]],
            n,
            period,
            cell_start: vec![0; n[0] * n[1] + 1],
            order: Vec::new(),
            cell_of: Vec::new(),
            cursor: Vec::new(),
        })
    }

    pub fn period(&self) -> [Option<f64>; 2] {
        self.period
    }

    pub fn dims(&self) -> [usize; 2] {
        self.n
    }

    #[inline(always)]
    fn coord(&self, d: usize, v: f64) -> i64 {
        ((v - self.lo[d]) * self.inv_cell[d]).floor() as i64
    }

    /// Cell index of a point inside the grid, None outside a non-periodic direction.
    #[inline(always)]
    fn cell_index(&self, x: f64, y: f64) -> Option<usize> {
        let mut c = [0usize; 2];
        for (d, v) in [x, y].into_iter().enumerate() {
            let k = self.coord(d, v);
            let n = self.n[d] as i64;
            c[d] = if let Some(l) = self.period[d] {
                // periodic coordinates must be wrapped into [lo, lo + L)
                if v < self.lo[d] || v >= self.lo[d] + l {
                    return None;
                }
                k.clamp(0, n - 1) as usize
            } else if (0..n).contains(&k) {
                k as usize
            } else if v == self.lo[d] + self.n[d] as f64 * self.cell[d] {
                (n - 1) as usize // on the upper edge
            } else {
                return None;
            };
        }
        Some(c[1] * self.n[0] + c[0])
    }

    /// Sorts particle indices by cell (counting sort, stable).
    pub fn build(&mut self, x: &[f64], y: &[f64]) -> Result<(), OutOfGrid> {
        let np = x.len();
        self.cell_of.resize(np, 0);
        let mut cell_of = std::mem::take(&mut self.cell_of);
        let me = &*self;
        let bad = cell_of
            .par_iter_mut()
            .enumerate()
            .map(|(i, c)| match me.cell_index(x[i], y[i]) {
                Some(k) => {
                    *c = k as u32;
                    usize::MAX
                }
                None => i,
            })
            .min()
            .unwrap_or(usize::MAX);
        self.cell_of = cell_of;
        if bad != usize::MAX {
            return Err(OutOfGrid { index: bad, x: x[bad], y: y[bad] });
        }
        let nc = self.n[0] * self.n[1];
        self.cell_start.clear();
        self.cell_start.resize(nc + 1, 0);
        for &c in &self.cell_of {
            self.cell_start[c as usize + 1] += 1;
        }
        for c in 0..nc {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.order.resize(np, 0);
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.cell_start[..nc]);
        for (i, &c) in self.cell_of.iter().enumerate() {
            let k = &mut self.cursor[c as usize];
            self.order[*k as usize] = i as u32;
            *k += 1;
        }
        Ok(())
    }

    /// Particle indices in cell order: permuting the particles by this makes memory follow space.
    pub fn cell_order(&self) -> &[u32] {
        &self.order
    }

    /// Calls `f(j, dx, dy, r²)` for every indexed particle j with `r² = dx² + dy² < r2max`,
    /// `(dx, dy) = r_i − r_j` (minimum image). `r2max` must not exceed the cell size squared.
    #[inline(always)]
    pub fn for_each_near<F: FnMut(usize, f64, f64, f64)>(
        &self,
        x: &[f64],
        y: &[f64],
        xi: f64,
        yi: f64,
        r2max: f64,
        mut f: F,
    ) {
        let cx = self.coord(0, xi);
        let cy = self.coord(1, yi);
        let nx = self.n[0] as i64;
        let ny = self.n[1] as i64;
        for oy in -1..=1 {
            let Some((ky, sy)) = wrap(cy + oy, ny, self.period[1]) else { continue };
            for ox in -1..=1 {
                let Some((kx, sx)) = wrap(cx + ox, nx, self.period[0]) else { continue };
                let c = (ky * nx + kx) as usize;
                let (a, b) = (self.cell_start[c] as usize, self.cell_start[c + 1] as usize);
                for &j in &self.order[a..b] {
                    let j = j as usize;
                    let dx = xi - (x[j] + sx);
                    let dy = yi - (y[j] + sy);
                    let r2 = dx * dx + dy * dy;
                    if r2 < r2max {
                        f(j, dx, dy, r2);
                    }
                }
            }
        }
    }
}

/// Cell coordinate k of a neighbour cell: wrapped (with the image shift) where periodic,
/// None outside a non-periodic grid. Query points outside the grid see the nearest cells.
#[inline(always)]
fn wrap(k: i64, n: i64, period: Option<f64>) -> Option<(i64, f64)> {
    match period {
        Some(l) => {
            if k < 0 {
                Some((k + n, -l))
            } else if k >= n {
                Some((k - n, l))
            } else {
                Some((k, 0.0))
            }
        }
        None => (0..n).contains(&k).then_some((k, 0.0)),
    }
}

/// Wraps a coordinate into `[lo, lo + period)`.
#[inline(always)]
pub fn wrap_coordinate(v: f64, lo: f64, period: f64) -> f64 {
    let mut w = v;
    if w < lo {
        w += period;
    } else if w >= lo + period {
        w -= period;
    }
    if w >= lo + period || w < lo {
        // rounding at the seam, or a jump of more than one period
        w = lo + (w - lo).rem_euclid(period);
        if w >= lo + period {
            w = lo;
        }
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(s: &mut u64) -> f64 {
        *s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (*s >> 11) as f64 / (1u64 << 53) as f64
    }

    fn brute(x: &[f64], y: &[f64], xi: f64, yi: f64, r2max: f64, per: [Option<f64>; 2]) -> Vec<usize> {
        let mut v = Vec::new();
        for j in 0..x.len() {
            let mut dx = xi - x[j];
            let mut dy = yi - y[j];
            if let Some(l) = per[0] {
                dx -= l * (dx / l).round();
            }
            if let Some(l) = per[1] {
                dy -= l * (dy / l).round();
            }
            if dx * dx + dy * dy < r2max {
                v.push(j);
            }
        }
        v
    }

    fn check(periodic: [bool; 2]) {
        let mut s = 7u64;
        let (lo, hi) = ([-0.3, 0.0], [1.7, 1.2]);
        let support = 0.2;
        let mut g = CellGrid::new(lo, hi, support, periodic).unwrap();
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for _ in 0..3000 {
            x.push(lo[0] + (hi[0] - lo[0]) * lcg(&mut s));
            y.push(lo[1] + (hi[1] - lo[1]) * lcg(&mut s));
        }
        // particles exactly on cell edges and on the box edges
        for k in 0..=10 {
            x.push(lo[0] + k as f64 * 0.2);
            y.push(lo[1] + k as f64 * 0.12);
        }
        let period = g.period();
        for (v, d) in [(&mut x, 0), (&mut y, 1)] {
            if let Some(l) = period[d] {
                v.iter_mut().for_each(|c| *c = wrap_coordinate(*c, lo[d], l));
            }
        }
        g.build(&x, &y).unwrap();
        for i in 0..x.len() {
            let mut got = Vec::new();
            g.for_each_near(&x, &y, x[i], y[i], support * support, |j, _, _, _| got.push(j));
            got.sort();
            assert_eq!(got, brute(&x, &y, x[i], y[i], support * support, period), "particle {i}");
        }
        // query points that are not indexed (as a wall particle querying fluid)
        for _ in 0..500 {
            let (qx, qy) = (lo[0] + (hi[0] - lo[0]) * lcg(&mut s), lo[1] + (hi[1] - lo[1]) * lcg(&mut s));
            let mut got = Vec::new();
            g.for_each_near(&x, &y, qx, qy, support * support, |j, _, _, _| got.push(j));
            got.sort();
            assert_eq!(got, brute(&x, &y, qx, qy, support * support, period));
        }
    }

    #[test]
    fn matches_brute_force() {
        check([false, false]);
        check([true, false]);
        check([true, true]);
    }

    #[test]
    fn outside_is_reported() {
        let mut g = CellGrid::new([0.0, 0.0], [1.0, 1.0], 0.1, [false, false]).unwrap();
        let e = g.build(&[0.5, 1.5], &[0.5, 0.5]).unwrap_err();
        assert_eq!(e.index, 1);
        assert!(CellGrid::new([0.0, 0.0], [0.25, 1.0], 0.1, [true, false]).is_err());
    }
}
