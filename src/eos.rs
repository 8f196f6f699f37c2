//! Equation of state, eq. 4: `p = c0² (ρ − ρ0) + p0`.

#[derive(Clone, Copy, Debug)]
pub struct Eos {
    pub rho0: f64,
    pub c0: f64,
    pub p0: f64,
}

impl Eos {
    #[inline(always)]
    pub fn pressure(&self, rho: f64) -> f64 {
        self.c0 * self.c0 * (rho - self.rho0) + self.p0
    }

    #[inline(always)]
    pub fn density(&self, p: f64) -> f64 {
        self.rho0 + (p - self.p0) / (self.c0 * self.c0)
    }

    /// Elastic energy of a particle of mass m at density ρ, the work of eq. 4's pressure on
    /// its volume from ρ0: `m [c0² (ln r + 1/r − 1) + p0 (1/ρ0 − 1/ρ)]`, r = ρ/ρ0.
    #[inline]
    pub fn elastic_energy(&self, m: f64, rho: f64) -> f64 {
        let r = rho / self.rho0;
        m * (self.c0 * self.c0 * (r.ln() + 1.0 / r - 1.0) + self.p0 * (1.0 / self.rho0 - 1.0 / rho))
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn inverse() {
        let e = super::Eos { rho0: 1000.0, c0: 20.0, p0: 5.0 };
        assert_eq!(e.pressure(1000.0), 5.0);
        assert!((e.density(e.pressure(1003.7)) - 1003.7).abs() < 1e-9);
    }
}
