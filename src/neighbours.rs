//! Cell-linked list (cell size ≥ support radius 2h) with periodic images. A query visits the
//! 3×3 block of cells around a point and reports every particle within the support, with the
//! minimum-image separation. This is the one neighbour loop of the solver: every pass is a
//! parallel gather over i that calls `for_each_near` (i writes only its own outputs, so rayon
//! needs no atomics and results do not depend on the thread count).

use rayon::prelude::*;

/// Skin of the neighbour lists, as a fraction of the support radius: lists built with radius
/// `(1 + SKIN)·2h` stay valid while no particle moves more than `SKIN·h` (a few steps at the
/// acoustic limit, where a particle moves at most `cfl·h·U/c0 ≈ 0.025h` a step).
pub const SKIN: f64 = 0.1;

/// The neighbour loop: `visit(i, x, y, xi, yi, r2max, f)` calls `f(j, dx, dy, r²)` for each
/// particle j of the indexed set (positions `x, y`) with `r² < r2max` around query i at
/// `(xi, yi)`, `(dx, dy) = r_i − r_j` (minimum image). A `CellGrid` answers any point;
/// a `NeighbourList` answers the queries it was built for.
pub trait Neighbours: Sync {
    fn visit<F: FnMut(usize, f64, f64, f64)>(&self, i: usize, x: &[f64], y: &[f64], xi: f64, yi: f64, r2max: f64, f: F);
}

impl Neighbours for CellGrid {
    #[inline(always)]
    fn visit<F: FnMut(usize, f64, f64, f64)>(&self, _i: usize, x: &[f64], y: &[f64], xi: f64, yi: f64, r2max: f64, f: F) {
        self.for_each_near(x, y, xi, yi, r2max, f)
    }
}

impl Neighbours for NeighbourList {
    #[inline(always)]
    fn visit<F: FnMut(usize, f64, f64, f64)>(&self, i: usize, x: &[f64], y: &[f64], xi: f64, yi: f64, r2max: f64, f: F) {
        self.for_each(i, x, y, xi, yi, r2max, f)
    }
}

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

/// Cells of a grid along a length `len` with cells no smaller than `min_cell`.
pub fn cells_along(len: f64, min_cell: f64) -> usize {
    ((len / min_cell).floor() as usize).max(1)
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
            let k = cells_along(len, min_cell);
            if periodic[d] {
                if k < 3 {
                    return Err(format!("periodic length {len} along axis {d} is shorter than 3 kernel supports ({})", 3.0 * min_cell));
                }
                period[d] = Some(len);
            }
            n[d] = k;
            cell[d] = len / k as f64;
        }
        Ok(CellGrid { lo, cell, inv_cell: [1.0 / cell[0], 1.0 / cell[1]], n, period, cell_start: vec![0; n[0] * n[1] + 1], order: Vec::new(), cell_of: Vec::new(), cursor: Vec::new() })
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
    pub fn for_each_near<F: FnMut(usize, f64, f64, f64)>(&self, x: &[f64], y: &[f64], xi: f64, yi: f64, r2max: f64, mut f: F) {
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
        let mut s = crate::random::Lcg(7);
        let (lo, hi) = ([-0.3, 0.0], [1.7, 1.2]);
        let support = 0.2;
        let mut g = CellGrid::new(lo, hi, support, periodic).unwrap();
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for _ in 0..3000 {
            x.push(lo[0] + (hi[0] - lo[0]) * s.next());
            y.push(lo[1] + (hi[1] - lo[1]) * s.next());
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
            let (qx, qy) = (lo[0] + (hi[0] - lo[0]) * s.next(), lo[1] + (hi[1] - lo[1]) * s.next());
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

/// Neighbour lists of a set of query points against an indexed set, built by one sweep of a
/// `CellGrid` with the radius `r_list` (support plus a skin, so that a list stays valid while
/// particles move less than half the skin). Stored as one compressed row block per chunk of
/// `CHUNK` queries, so that rayon builds it without atomics and buffers are reused step to step.
#[derive(Clone, Debug, Default)]
pub struct NeighbourList {
    chunks: Vec<ListChunk>,
    period: [Option<f64>; 2],
    len: usize,
    /// Size of the indexed set the lists point into.
    indexed: usize,
}

#[derive(Clone, Debug, Default)]
struct ListChunk {
    start: Vec<u32>,
    j: Vec<u32>,
}

const CHUNK: usize = 128;

#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn visit_list<F: FnMut(usize, f64, f64, f64)>(js: &[u32], x: &[f64], y: &[f64], xi: f64, yi: f64, r2max: f64, period: [Option<f64>; 2], mut f: F) {
    if period == [None, None] {
        // no image to take: the loop without the per-pair periodic tests (a tenth of the
        // instructions of dam_break_pysph)
        for &j in js {
            let j = j as usize;
            // SAFETY: as in the loop below (listed j < the checked length of x and y)
            let (xj, yj) = unsafe { (*x.get_unchecked(j), *y.get_unchecked(j)) };
            let (dx, dy) = (xi - xj, yi - yj);
            let r2 = dx * dx + dy * dy;
            if r2 < r2max {
                f(j, dx, dy, r2);
            }
        }
        return;
    }
    for &j in js {
        let j = j as usize;
        // SAFETY: every listed j indexes the set the list was built on, whose length
        // `for_each` has checked against x and y.
        let (xj, yj) = unsafe { (*x.get_unchecked(j), *y.get_unchecked(j)) };
        let mut dx = xi - xj;
        let mut dy = yi - yj;
        if let Some(l) = period[0] {
            dx -= l * (dx / l).round();
        }
        if let Some(l) = period[1] {
            dy -= l * (dy / l).round();
        }
        let r2 = dx * dx + dy * dy;
        if r2 < r2max {
            f(j, dx, dy, r2);
        }
    }
}

impl NeighbourList {
    /// Lists, for each query point q, the indexed particles of `grid` within `r_list`.
    pub fn build(&mut self, grid: &CellGrid, x: &[f64], y: &[f64], qx: &[f64], qy: &[f64], r_list: f64) {
        let n = qx.len();
        let nc = n.div_ceil(CHUNK);
        self.chunks.resize_with(nc, ListChunk::default);
        self.period = grid.period();
        self.len = n;
        self.indexed = x.len();
        let r2 = r_list * r_list;
        self.chunks.par_iter_mut().enumerate().for_each(|(c, ch)| {
            ch.start.clear();
            ch.j.clear();
            for i in c * CHUNK..((c + 1) * CHUNK).min(n) {
                ch.start.push(ch.j.len() as u32);
                grid.for_each_near(x, y, qx[i], qy[i], r2, |j, _, _, _| ch.j.push(j as u32));
            }
            ch.start.push(ch.j.len() as u32);
        });
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Total number of listed pairs.
    pub fn pairs(&self) -> usize {
        self.chunks.iter().map(|c| c.j.len()).sum()
    }

    /// Calls `f(j, dx, dy, r²)` for each listed neighbour j of query i (at `(xi, yi)`) with
    /// `r² < r2max`, `(dx, dy) = r_i − r_j` (minimum image): the same contract as
    /// `CellGrid::for_each_near`.
    #[inline(always)]
    pub fn for_each<F: FnMut(usize, f64, f64, f64)>(&self, i: usize, x: &[f64], y: &[f64], xi: f64, yi: f64, r2max: f64, f: F) {
        let ch = &self.chunks[i / CHUNK];
        let k = i % CHUNK;
        let js = &ch.j[ch.start[k] as usize..ch.start[k + 1] as usize];
        assert!(x.len() == self.indexed && y.len() == self.indexed, "positions do not match the indexed set");
        visit_list(js, x, y, xi, yi, r2max, self.period, f)
    }
}

#[cfg(test)]
mod list_tests {
    use super::*;

    #[test]
    fn list_matches_grid() {
        let mut s = crate::random::Lcg(3);
        let mut rnd = || s.next();
        for periodic in [[false, false], [true, true]] {
            let mut g = CellGrid::new([0.0, 0.0], [1.0, 1.0], 0.11, periodic).unwrap();
            let x: Vec<f64> = (0..2000).map(|_| rnd()).collect();
            let y: Vec<f64> = (0..2000).map(|_| rnd()).collect();
            g.build(&x, &y).unwrap();
            let mut l = NeighbourList::default();
            l.build(&g, &x, &y, &x, &y, 0.11);
            for i in 0..x.len() {
                let (mut a, mut b) = (Vec::new(), Vec::new());
                g.for_each_near(&x, &y, x[i], y[i], 0.01, |j, dx, dy, _| a.push((j, dx, dy)));
                l.for_each(i, &x, &y, x[i], y[i], 0.01, |j, dx, dy, _| b.push((j, dx, dy)));
                a.sort_by_key(|p| p.0);
                b.sort_by_key(|p| p.0);
                assert_eq!(a.len(), b.len());
                for (p, q) in a.iter().zip(&b) {
                    assert_eq!(p.0, q.0);
                    assert!((p.1 - q.1).abs() < 1e-12 && (p.2 - q.2).abs() < 1e-12);
                }
            }
        }
    }
}
