//! SPH operators at a point outside the scheme's passes (SPEC §1 notation: `r_ij = r_i − r_j`,
//! `V_j = m_j/ρ_j`): the Shepard interpolation of eq. 14 over one or more neighbour sets (fluid,
//! wall ghosts), each with its own grid (`remap`), and the 2×2 matrix algebra of pass 1 (L_i and
//! λ_i, `scheme`).

use crate::kernel::Kernel;
use crate::neighbours::CellGrid;
use nalgebra::Matrix2;

/// A set of particles seen as neighbours.
#[derive(Clone, Copy)]
pub struct Source<'a> {
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub vol: &'a [f64],
    pub grid: &'a CellGrid,
}

impl<'a> Source<'a> {
    /// Calls `f(j, dx, dy, r²)` for each neighbour j of the point within the kernel support.
    #[inline(always)]
    pub fn for_each<F: FnMut(usize, f64, f64, f64)>(&self, k: &Kernel, xi: f64, yi: f64, f: F) {
        self.grid.for_each_near(self.x, self.y, xi, yi, k.support2(), f)
    }
}

/// Shepard interpolation Σ f_j W_ij V_j / Σ W_ij V_j (eq. 14); None with no neighbours.
pub fn shepard(k: &Kernel, xi: f64, yi: f64, srcs: &[Source], fields: &[&[f64]]) -> Option<f64> {
    let (mut num, mut den) = (0.0, 0.0);
    for (src, f) in srcs.iter().zip(fields) {
        src.for_each(k, xi, yi, |j, _, _, r2| {
            let wv = k.w(r2.sqrt()) * src.vol[j];
            num += f[j] * wv;
            den += wv;
        });
    }
    (den > 0.0).then(|| num / den)
}

/// `L_i` with a fallback to the identity where B_i is singular (isolated particles).
pub fn invert_or_identity(b: &Matrix2<f64>) -> Matrix2<f64> {
    let det = b.determinant();
    if det.abs() > 1e-6 * b.norm_squared().max(1e-300) && det.abs() > 1e-12 {
        Matrix2::new(b[(1, 1)], -b[(0, 1)], -b[(1, 0)], b[(0, 0)]) / det
    } else {
        Matrix2::identity()
    }
}

/// Smallest eigenvalue of a symmetric 2×2 matrix.
pub fn min_eigenvalue(b: &Matrix2<f64>) -> f64 {
    let (a, c, d) = (b[(0, 0)], 0.5 * (b[(0, 1)] + b[(1, 0)]), b[(1, 1)]);
    let m = 0.5 * (a + d);
    let r = (0.25 * (a - d) * (a - d) + c * c).sqrt();
    m - r
}
