//! Loads of the fluid on walls and bodies: the reactions of the fluid–ghost pairs of eqs. 6–7,
//! written by each term's `PairTerm::ghost` beside the rate it gives the fluid particle f:
//! - force on the body `−m_f a_fw`, a_fw the pair's acceleration of f (pressure; viscous and
//!   the artificial viscosity of eq. 11 as the viscous part);
//! - heat into the fluid `m_f c_p (dT_f/dt)_fw` (W per metre span in 2D).
//!
//! They are the exact discrete exchanges of the scheme: the heat a fluid particle gains from
//! ghost j is what ghost j's body gives, so Δ heat_content = ∫ Σ_b q_b dt to round-off.

/// Loads on one ghost (or, summed, on one body).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Load {
    pub fx_pressure: f64,
    pub fy_pressure: f64,
    pub fx_viscous: f64,
    pub fy_viscous: f64,
    /// Heat flow into the fluid (W per metre).
    pub heat: f64,
}

impl Load {
    pub fn fx(&self) -> f64 {
        self.fx_pressure + self.fx_viscous
    }
    pub fn fy(&self) -> f64 {
        self.fy_pressure + self.fy_viscous
    }
    pub fn add(&mut self, o: &Load) {
        self.fx_pressure += o.fx_pressure;
        self.fy_pressure += o.fy_pressure;
        self.fx_viscous += o.fx_viscous;
        self.fy_viscous += o.fy_viscous;
        self.heat += o.heat;
    }
}
