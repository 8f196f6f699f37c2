//! Checkpoints of a run: the fluid state and the run's bookkeeping, written at every frame time
//! (after the particles are reordered by cell, so that an uninterrupted run and a resumed one
//! continue from the same state in the same order and give the same numbers). Two files in the
//! run directory: `checkpoint_<step>.bin` (the fluid arrays, little-endian f64), written first,
//! and `checkpoint.json` (time, step, counters, output positions, the name of its bin and the
//! bin's FNV-1a checksum), whose rename is the one commit point: an interruption at any moment
//! leaves the previous checkpoint whole (its bin is removed only after the new json is in
//! place), and a bin that does not match its json is refused.

use crate::output::write_atomic;
use crate::particles::Particles;
use serde::{Deserialize, Serialize};
use std::fs;
use std::io;
use std::path::Path;

/// The run's bookkeeping at a checkpoint.
/// Where an initialised run started: the source directory, its checkpoint time and spacing.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Origin {
    pub dir: String,
    pub t: f64,
    pub dx: f64,
}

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
    /// −∞ before the first output row, +∞ where the initial energy is 0 (a stream from rest).
    #[serde(with = "extended")]
    pub max_energy_rise: f64,
    pub max_penetration: f64,
    /// Where and when the two maxima above were reached (None from older checkpoints).
    #[serde(default)]
    pub max_rho_dev_at: Option<crate::diagnostics::At>,
    #[serde(default)]
    pub max_penetration_at: Option<crate::diagnostics::At>,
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
    /// Σ m T of the same (heat on); None from a checkpoint written before they were counted
    /// (the advected heat of that run is then unknown, and stays so).
    #[serde(default)]
    pub open_mt: Option<[f64; 2]>,
    /// Cylinder in a stream: Σ of the local wall heat flux per angular bin over the output times
    /// of the statistics window, and their number (for nu_local.csv).
    #[serde(default)]
    pub flux_sum: Vec<f64>,
    #[serde(default)]
    pub flux_rows: usize,
    /// Start of the statistics window those sums were taken for (None before the first, and
    /// from older checkpoints). A resume whose `t_end` moves the window checks it.
    #[serde(default)]
    pub flux_from: Option<f64>,
    /// Open sides of the domain: what left through them (module `boundary::escape`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub escaped: Option<crate::boundary::escape::Escaped>,
    /// A run initialised from another (module `remap`): the source and its time, where this
    /// run's clock started.
    #[serde(default)]
    pub initialised_from: Option<Origin>,
}

impl RunState {
    /// Start of the run's own segment: 0, or the source's time of an initialised run.
    pub fn t_start(&self) -> f64 {
        self.initialised_from.as_ref().map_or(0.0, |o| o.t)
    }
}

/// An f64 that may be non-finite: JSON has no such number, so it is written as a string
/// ("inf", "-inf", "NaN"). A `null`, written for it by earlier versions, reads as NaN, which the
/// running maxima (`f64::max`) ignore: as −∞ before the first row, and +∞ comes back at the next.
mod extended {
    use serde::{de::Error, Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        if v.is_finite() {
            s.serialize_f64(*v)
        } else {
            s.serialize_str(&v.to_string())
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Value {
            Number(f64),
            Text(String),
            Null(()),
        }
        match Value::deserialize(d)? {
            Value::Number(v) => Ok(v),
            Value::Text(t) => t.parse().map_err(|_| D::Error::custom(format!("`{t}` is not a number"))),
            Value::Null(()) => Ok(f64::NAN),
        }
    }
}

const ARRAYS: usize = 9;

/// FNV-1a, 64 bits, of `bytes`.
fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}

/// The bin of a checkpoint at `step`.
fn bin_name(step: u64) -> String {
    format!("checkpoint_{step:012}.bin")
}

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
    let bin = bin_name(st.step);
    write_atomic(&dir.join(&bin), &bytes, true)?;
    let mut meta = serde_json::to_value(st).expect("a run state serialises");
    meta["bin"] = bin.clone().into();
    meta["checksum"] = format!("{:016x}", checksum(&bytes)).into();
    // the commit point
    write_atomic(&dir.join("checkpoint.json"), (serde_json::to_string_pretty(&meta).unwrap() + "\n").as_bytes(), true)?;
    for old in crate::output::checkpoint_bins(dir) {
        if old.file_name().is_some_and(|n| n != bin.as_str()) {
            fs::remove_file(&old).map_err(crate::output::named(&old))?;
        }
    }
    Ok(())
}

/// Reads the checkpoint of `dir`; Err says what is missing or inconsistent, naming the file.
pub fn read(dir: &Path) -> Result<(RunState, Particles), String> {
    let meta = dir.join("checkpoint.json");
    let text = fs::read_to_string(&meta).map_err(|e| format!("no checkpoint in {} ({}: {e})", dir.display(), meta.display()))?;
    let value: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", meta.display()))?;
    let st: RunState = serde_json::from_value(value.clone()).map_err(|e| format!("{}: {e}", meta.display()))?;
    // a checkpoint of an earlier version has a fixed bin name and no checksum
    let name = value.get("bin").map_or(Some("checkpoint.bin"), |b| b.as_str());
    let Some(name) = name.filter(|n| n.starts_with("checkpoint") && n.ends_with(".bin") && !n.contains(['/', '\\']) && !n.contains("..")) else {
        return Err(format!("{}: `bin` must name a checkpoint_<step>.bin of the directory, got {}", meta.display(), value["bin"]));
    };
    let path = dir.join(name);
    let bytes = fs::read(&path).map_err(|e| format!("{}: {e} (named by {})", path.display(), meta.display()))?;
    let arrays = ARRAYS + st.with_temperature as usize;
    if bytes.len() != 8 * st.n * arrays {
        return Err(format!("{} holds {} bytes, expected {} for {} particles: the checkpoint is damaged", path.display(), bytes.len(), 8 * st.n * arrays, st.n));
    }
    if let Some(want) = value.get("checksum") {
        let got = format!("{:016x}", checksum(&bytes));
        if want.as_str() != Some(got.as_str()) {
            return Err(format!("{} does not match {} (checksum {got}, expected {want}): the checkpoint is damaged and the run cannot be resumed from it", path.display(), meta.display()));
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A checkpoint.json as a cylinder run at rest at t = 0 writes it (before the first row).
    const STATE: &str = r#"{"t": 0.0, "step": 0, "n_fluid0": 4, "mass0": 179.12, "energy0": 0.0, "heat0": 0.0,
        "max_rho_dev": 0.0, "max_energy_rise": "-inf", "max_penetration": 0.0, "t_violation": 0.0,
        "wall_seconds": 0.5, "phase_seconds": [0.1, 0.2, 0.3, 0.4, 0.5], "list_builds": 0,
        "wall_corrections": 0, "heat_integral": [0.0, 0.0], "frames": [], "series_rows": 0, "n": 0,
        "with_temperature": false, "open_mass": [0.0, 0.0], "flux_sum": [], "flux_rows": 0}"#;

    fn state(max_energy_rise: f64) -> RunState {
        RunState { max_energy_rise, ..serde_json::from_str(STATE).unwrap() }
    }

    /// Every value comes back bit for bit, non-finite ones too (a resumed run must continue
    /// from exactly the state written).
    #[test]
    fn state_round_trips() {
        let dir = tempfile::tempdir().unwrap();
        for v in [f64::INFINITY, f64::NEG_INFINITY, 0.1 + 0.2, 0.20369440414365433] {
            let mut st = state(v);
            st.open_mass = [0.20369440414365433, 0.3055202308415218];
            st.open_mt = Some([61.10832124309, 91.6560692524]);
            write(dir.path(), &st, &Particles::new(false)).unwrap();
            let (back, _) = read(dir.path()).unwrap();
            assert_eq!(back.max_energy_rise, v);
            assert_eq!(back.open_mass, st.open_mass);
            assert_eq!(serde_json::to_string(&back).unwrap(), serde_json::to_string(&st).unwrap());
        }
        let nan = state(f64::NAN);
        write(dir.path(), &nan, &Particles::new(false)).unwrap();
        assert!(read(dir.path()).unwrap().0.max_energy_rise.is_nan());
    }

    /// A checkpoint of an earlier version holds `null` for a non-finite maximum: it reads.
    #[test]
    fn null_maximum_reads_as_nan() {
        assert_eq!(state(0.0).max_energy_rise, 0.0);
        let text = STATE.replace(r#""max_energy_rise": "-inf""#, r#""max_energy_rise": null"#);
        assert!(text.contains("null"));
        let st: RunState = serde_json::from_str(&text).unwrap();
        assert!(st.max_energy_rise.is_nan());
        assert_eq!(st.max_energy_rise.max(0.5), 0.5);
    }
}
