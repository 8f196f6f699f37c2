//! Continuity, eq. 5, with the δ-SPH density diffusion of eqs. 8–9 (Antuono et al. 2010) in
//! the diffusive sign of SPEC §1.

/// `−ρ_i (u_j − u_i)·∇_i W_ij V_j` with `∇_i W_ij = gf·r_ij`.
#[inline(always)]
pub fn divergence_pair(rho_i: f64, du: [f64; 2], gf: f64, dx: f64, dy: f64, vj: f64) -> f64 {
    -rho_i * gf * (du[0] * dx + du[1] * dy) * vj
}

/// One pair of `D_i = 2 Σ_j ψ_ij F̃_ij V_j`, `ψ_ij = (ρ_j − ρ_i) − ½(⟨∇ρ⟩ᴸ_i + ⟨∇ρ⟩ᴸ_j)·(r_j − r_i)`,
/// `F̃_ij = −F_ij ≥ 0`; `(dx, dy) = r_i − r_j`. Multiplied by δ h c0 outside.
#[inline(always)]
pub fn delta_pair(rho_i: f64, rho_j: f64, gi: [f64; 2], gj: [f64; 2], fij: f64, dx: f64, dy: f64, vj: f64) -> f64 {
    let psi = (rho_j - rho_i) + 0.5 * ((gi[0] + gj[0]) * dx + (gi[1] + gj[1]) * dy);
    -2.0 * psi * fij * vj
}
