//! Checkpoints of a run: the fluid state and the run's bookkeeping, written at every frame time
//! (after the particles are reordered by cell, so that an uninterrupted run and a resumed one
//! continue from the same state in the same order and give the same numbers). Two files in the
//! run directory: `checkpoint.json` (time, step, counters, output positions) and
//! `checkpoint.bin` (the fluid arrays, little-endian f64), each written to a temporary name and
//! renamed, so that an interruption never leaves a half-written checkpoint.

use crate::particles::Particles;
use serde::{Deserialize, Serialize};
use std::fs;
use std::io;
use std::path::Path;

/// The run's bookkeeping at a checkpoint.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RunState {
    pub t: f64,
    pub step: u64,
    /// Fluid particles at the start of the run.
    pub n_fluid0: usize,
    pub mass0: f64,
    pub energy0: f64,
    pub heat0: Option<f64>,
    pub max_rho_dev: f64,
    pub max_energy_rise: f64,
    pub max_penetration: f64,
    pub t_violation: f64,
    pub wall_seconds: f64,
    pub phase_seconds: [f64; 5],
    pub list_builds: u64,
    /// Particle-steps at which the impermeability guard removed an inward velocity.
    #[serde(default)]
    pub wall_corrections: u64,
    /// ∫ q dt per body (tank walls last).
    pub heat_integral: Vec<f64>,
    /// Frames written so far (time, file), and rows of series.csv.
    pub frames: Vec<(f64, String)>,
    pub series_rows: usize,
    /// Fluid particle count of the binary part, and whether it holds temperatures.
    pub n: usize,
    pub with_temperature: bool,
    /// Open boundaries: cumulative mass in and out (the buffers themselves are in the arrays,
    /// kind 2).
    #[serde(default)]
    pub open_mass: [f64; 2],
    /// Cylinder in a stream: Σ of the local wall heat flux per angular bin over the output times
    /// of the statistics window, and their number (for nu_local.csv).
    #[serde(default)]
    pub flux_sum: Vec<f64>,
    #[serde(default)]
    pub flux_rows: usize,
}

const ARRAYS: usize = 9;

pub fn write(dir: &Path, st: &RunState, f: &Particles) -> io::Result<()> {
    let n = f.len();
    let mut bytes = Vec::with_capacity(8 * n * (ARRAYS + 1));
    let mut put = |v: &mut dyn Iterator<Item = f64>| {
        for x in v {
            bytes.extend_from_slice(&x.to_le_bytes());
        }
    };
    for a in [&f.x, &f.y, &f.vx, &f.vy, &f.rho, &f.p, &f.mass] {
        put(&mut a.iter().copied());
    }
    put(&mut f.kind.iter().map(|&k| k as f64));
    put(&mut f.body.iter().map(|&b| b as f64));
    if let Some(t) = &f.temperature {
        put(&mut t.iter().copied());
    }
    let tmp = dir.join("checkpoint.bin.tmp");
    fs::write(&tmp, &bytes)?;
    fs::rename(&tmp, dir.join("checkpoint.bin"))?;
    let tmp = dir.join("checkpoint.json.tmp");
    fs::write(&tmp, serde_json::to_string_pretty(st).unwrap() + "\n")?;
    fs::rename(&tmp, dir.join("checkpoint.json"))
}

/// Reads the checkpoint of `dir`; Err says what is missing or inconsistent.
pub fn read(dir: &Path) -> Result<(RunState, Particles), String> {
    let meta = dir.join("checkpoint.json");
    let text = fs::read_to_string(&meta).map_err(|e| format!("no checkpoint to resume from in {} ({e})", dir.display()))?;
    let st: RunState = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", meta.display()))?;
    let bytes = fs::read(dir.join("checkpoint.bin")).map_err(|e| format!("{}: {e}", dir.join("checkpoint.bin").display()))?;
    let arrays = ARRAYS + st.with_temperature as usize;
    if bytes.len() != 8 * st.n * arrays {
        return Err(format!("checkpoint.bin holds {} bytes, expected {} for {} particles: the checkpoint is damaged", bytes.len(), 8 * st.n * arrays, st.n));
    }
    let col = |k: usize| -> Vec<f64> { (0..st.n).map(|i| f64::from_le_bytes(bytes[8 * (k * st.n + i)..8 * (k * st.n + i + 1)].try_into().unwrap())).collect() };
    let mut f = Particles::new(st.with_temperature);
    f.x = col(0);
    f.y = col(1);
    f.vx = col(2);
    f.vy = col(3);
    f.rho = col(4);
    f.p = col(5);
    f.mass = col(6);
    f.kind = col(7).into_iter().map(|k| k as u8).collect();
    f.body = col(8).into_iter().map(|b| b as i32).collect();
    if st.with_temperature {
        f.temperature = Some(col(9));
    }
    Ok((st, f))
}
