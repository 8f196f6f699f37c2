//! Energy, eq. 7 (passive temperature): `dT_i/dt = 2 (k/(c_p ρ_i)) Σ_j F_ij (T_i − T_j) V_j`.

/// One pair, with `kappa_i = k/(c_p ρ_i)`.
#[inline(always)]
pub fn conduction_pair(kappa_i: f64, fij: f64, ti: f64, tj: f64, vj: f64) -> f64 {
    2.0 * kappa_i * fij * (ti - tj) * vj
}
