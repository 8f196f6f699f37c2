//! `summary.json` (SPEC §5): what a run was, what it cost, and its metrics. Keys that do not
//! apply to a case are left out; a quantity that applies but is unknown is null.

use crate::checkpoint::Origin;
use crate::diagnostics::{At, WakeStatistics};
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Summary {
    pub case: String,
    pub dx: f64,
    pub h: f64,
    pub c0: f64,
    /// Fluid particles at the start.
    pub particles: usize,
    pub wall_particles: usize,
    pub steps: u64,
    /// The time reached.
    pub t_end: f64,
    pub wall_seconds: f64,
    /// (fluid + wall particles) × steps / wall seconds.
    pub particle_steps_per_second: f64,
    pub threads: usize,
    pub status: Status,
    pub neighbour_list_builds: u64,
    pub phase_seconds: PhaseSeconds,
    pub metrics: Metrics,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initialised_from: Option<Origin>,
    /// Why an unstable run stopped.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

impl Summary {
    /// As summary.json holds it.
    pub fn json(&self) -> serde_json::Value {
        serde_json::to_value(self).expect("a summary is plain data")
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    Ok,
    Unstable,
}

/// Seconds spent in the phases of an evaluation (`Scheme::phase_seconds`).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct PhaseSeconds {
    pub grid: f64,
    pub ghosts: f64,
    pub geometry: f64,
    pub free_surface: f64,
    pub rates: f64,
}

impl From<[f64; 5]> for PhaseSeconds {
    fn from(s: [f64; 5]) -> PhaseSeconds {
        PhaseSeconds { grid: s[0], ghosts: s[1], geometry: s[2], free_surface: s[3], rates: s[4] }
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Metrics {
    pub mass_change_relative: f64,
    pub max_density_deviation: f64,
    /// The output time and the particle's position (none before a sample).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_density_deviation_at: Option<At>,
    /// Largest rise of the mechanical energy over its start, relative (null before a sample).
    pub max_mechanical_energy_rise_relative: Option<f64>,
    pub max_wall_penetration_dx: f64,
    /// The step's end time and the particle's position (none if no particle went behind a
    /// surface).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_wall_penetration_at: Option<At>,
    pub wall_velocity_corrections: u64,
    /// Open sides (module `boundary::escape`).
    #[serde(flatten, default, skip_serializing_if = "Option::is_none")]
    pub escaped: Option<EscapedMetrics>,
    /// Heat on.
    #[serde(flatten, default, skip_serializing_if = "Option::is_none")]
    pub heat: Option<HeatMetrics>,
    /// A cylinder in a channel.
    #[serde(flatten, default, skip_serializing_if = "Option::is_none")]
    pub wake: Option<WakeStatistics>,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct EscapedMetrics {
    pub escaped_particles: u64,
    pub escaped_mass: f64,
    pub escaped_energy: f64,
    /// The fluid's mass plus what left through the open sides, against the start.
    pub mass_balance_error_relative: f64,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct HeatMetrics {
    pub heat_content_change: f64,
    /// ∫ Σ q dt over bodies and heated walls.
    pub heat_supplied: f64,
    /// Through the open boundaries' buffers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heat_advected_in: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heat_advected_out: Option<f64>,
    /// The heat of the liquid that left through open sides.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heat_escaped: Option<f64>,
    /// Null when the advected heat is unknown (a run resumed from an older checkpoint).
    pub heat_balance_error_relative: Option<f64>,
    pub temperature_bounds: [f64; 2],
    pub max_temperature_bound_violation: f64,
}
