//! Free-surface detection (Marrone et al. 2010). λ_i, the smallest eigenvalue of
//! `B_i = Σ_j (r_j − r_i) ⊗ ∇_i W_ij V_j` (fluid and ghosts), is ≈ 1 inside and falls towards 0
//! at a surface: λ ≤ 0.2 marks a surface particle, λ > 0.75 an interior one, and in between
//! the umbrella-shaped scan region around the normal `n = −L_i Σ ∇_i W_ij V_j / |…|` decides:
//! i is a surface particle when no neighbour lies in the cone above it.
//! The free-surface region F_s (where AV acts and shifting loses its normal part) holds the
//! surface particles and every fluid particle within one kernel support (2h) of one.

pub const LAMBDA_SURFACE: f64 = 0.2;
pub const LAMBDA_INTERIOR: f64 = 0.75;

/// Whether neighbour j (at `r_j − r_i = (-dx, -dy)`) lies in the scan region of i.
#[inline(always)]
pub fn in_scan_region(h: f64, n: [f64; 2], dx: f64, dy: f64, r2: f64) -> bool {
    // point T = r_i + h n; r_jT = r_j − T
    let (jx, jy) = (-dx - h * n[0], -dy - h * n[1]);
    if r2 >= 2.0 * h * h {
        jx * jx + jy * jy < h * h
    } else {
        let tn = jx * n[0] + jy * n[1];
        let tt = -jx * n[1] + jy * n[0];
        tn.abs() + tt.abs() < h
    }
}
