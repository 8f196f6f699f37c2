//! The size of a run, from its case alone, before anything is allocated: particle count (fluid,
//! ghosts, buffers), output times, the memory they need, and the limit they are held to (the
//! machine's memory; `--allow-large` lifts it).

use crate::case::{Case, CaseError, Shape, Side};
use std::f64::consts::PI;

/// Peak resident memory per particle (fluid and ghost) of a run, bytes: particle arrays, cell
/// grids, neighbour lists (about 50 neighbours at h = 2Δx), rates and integrator copies.
/// Measured: the peak RSS (`/usr/bin/time -v`, "Maximum resident set size") of
/// `thermosph run dam_break_cylinder --dx DX --t-end 0.002 --threads 1` (a copy with
/// `integrator = "midpoint"`, `cfl = 0.25`) is 10.9, 25.5 and 82.4 MB at DX = 0.01, 0.005,
/// 0.0025 (10 265, 32 517, 113 019 particles): 0.66 and 0.71 kB per added particle; rounded up
/// to 1 kB.
pub const BYTES_PER_PARTICLE: f64 = 1000.0;

/// Memory per output time, bytes: its schedule entry, and the frame index held twice (run
/// state and output writer), file name included.
pub const BYTES_PER_OUTPUT: f64 = 128.0;

/// Share of the machine's memory a run may plan to use without `--allow-large`.
pub const MEMORY_SHARE: f64 = 0.5;

/// Estimated size of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Size {
    pub fluid: f64,
    /// Wall and body ghosts, and open-boundary buffers.
    pub ghosts: f64,
    /// Rows of series.csv (output times), frame times included.
    pub output_times: f64,
}

impl Size {
    /// From areas over Δx² (an upper bound for the fluid: bodies inside blocks are not
    /// subtracted), ghost layers along walls and body surfaces, buffer layers across the channel.
    pub fn of(c: &Case) -> Size {
        let dx = c.numerics.dx;
        let a = dx * dx;
        let fluid: f64 = c
            .fluid
            .iter()
            .map(|b| match &b.annulus {
                Some(r) => 0.25 * PI * (r.outer_diameter.powi(2) - r.inner_diameter.powi(2)) / a,
                None => (b.max[0] - b.min[0]) * (b.max[1] - b.min[1]) / a,
            })
            .sum();
        let layers = c.wall_layers() as f64;
        let depth = layers * dx;
        let d = &c.domain;
        let mut ghosts: f64 = d
            .walls
            .iter()
            .map(|s| {
                // bottom and top walls run on under the open-boundary buffers
                let buffers = c.buffer_depth(Side::Left) + c.buffer_depth(Side::Right);
                let len = if matches!(s, Side::Left | Side::Right) { d.height } else { d.width + buffers };
                (len / dx + 2.0 * layers) * layers
            })
            .sum();
        for b in &c.body {
            let r = 0.5 * b.diameter.unwrap_or(0.0);
            let s = b.side.unwrap_or(0.0);
            ghosts += match b.shape {
                Shape::Circle => PI * (r * r - (r - depth).max(0.0).powi(2)) / a,
                Shape::Ring => PI * ((r + depth).powi(2) - r * r) / a,
                Shape::Square => (s * s - (s - 2.0 * depth).max(0.0).powi(2)) / a,
            };
        }
        for i in 0..c.open_boundary.len() {
            ghosts += c.buffer_layers(i) as f64 * d.height / dx;
        }
        let o = &c.output;
        let output_times = (o.t_end / o.interval).floor() + 2.0 + o.frame_times.len() as f64;
        Size { fluid, ghosts, output_times }
    }

    pub fn particles(&self) -> f64 {
        self.fluid + self.ghosts
    }

    /// Memory the run needs, bytes.
    pub fn bytes(&self) -> f64 {
        self.particles() * BYTES_PER_PARTICLE + self.output_times * BYTES_PER_OUTPUT
    }

    /// Err, naming the key that sets the size, when the run needs more than `MEMORY_SHARE` of
    /// `memory` bytes.
    pub fn check(&self, c: &Case, memory: f64) -> Result<(), CaseError> {
        let limit = MEMORY_SHARE * memory;
        if self.bytes() <= limit {
            return Ok(());
        }
        let gb = |b: f64| b / 1e9;
        let parts = self.particles() * BYTES_PER_PARTICLE;
        let what = if parts >= self.output_times * BYTES_PER_OUTPUT {
            let dx_ok = c.numerics.dx * (parts / (limit - self.output_times * BYTES_PER_OUTPUT).max(1.0)).sqrt();
            let what = format!("{:.3e} particles ({:.3e} fluid + {:.3e} ghosts) at {BYTES_PER_PARTICLE} bytes each", self.particles(), self.fluid, self.ghosts);
            ("numerics.dx", what, format!("a dx of about {dx_ok:.3e} or more fits"))
        } else {
            let o = &c.output;
            let what = format!("{:.3e} output times (output.t_end = {:e} over output.interval = {:e}) at {BYTES_PER_OUTPUT} bytes each", self.output_times, o.t_end, o.interval);
            ("output.interval", what, format!("an interval of about {:.3e} or more fits", o.t_end * BYTES_PER_OUTPUT / limit))
        };
        let fits = what.2;
        Err(CaseError {
            key: what.0.into(),
            message: format!(
                "the run would need about {:.3} GB, above {MEMORY_SHARE} of this machine's memory ({:.3} GB), for {}: {fits}, or give --allow-large to run it anyway",
                gb(self.bytes()),
                gb(memory),
                what.1
            ),
        })
    }
}

/// The memory the run may use, bytes: `MemTotal` of /proc/meminfo, or the control group's
/// `memory.max` where that is smaller; None where neither can be read.
pub fn machine_memory() -> Option<f64> {
    let total = std::fs::read_to_string("/proc/meminfo").ok().and_then(|t| {
        let line = t.lines().find(|l| l.starts_with("MemTotal:"))?;
        let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
        Some(kb * 1024.0)
    });
    let cgroup = std::fs::read_to_string("/sys/fs/cgroup/memory.max").ok().and_then(|t| t.trim().parse::<f64>().ok());
    match (total, cgroup) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    }
}

/// `Size::of(c).check` against this machine's memory (no limit where it cannot be read).
pub fn check(c: &Case) -> Result<Size, CaseError> {
    let s = Size::of(c);
    if let Some(m) = machine_memory() {
        s.check(c, m)?;
    }
    Ok(s)
}
