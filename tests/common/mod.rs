//! Helpers shared by the validation tests.
#![allow(dead_code)]

use thermosph::case::Case;
use thermosph::run::RunOptions;

/// A shipped case, parsed.
pub fn shipped(name: &str) -> Case {
    Case::parse(thermosph::cases::shipped(name).unwrap()).unwrap()
}

/// The uniform stream with a cylinder (D = 0.3, no-slip) at x = 0.8: buffers filled and emptied,
/// mass counters, reordering, and the Cd and Cl columns of a cylinder in a stream.
pub fn stream_past_cylinder() -> Case {
    let mut c = shipped("uniform_stream");
    c.fluid[0].exclude_bodies = true;
    c.body.push(thermosph::case::Body {
        shape: thermosph::case::Shape::Circle,
        center: [0.8, 0.5],
        diameter: Some(0.3),
        side: None,
        condition: thermosph::case::WallCondition::NoSlip,
        temperature: None,
    });
    c
}

/// Run options writing into `dir/run`, without progress output.
pub fn opts(dir: &tempfile::TempDir) -> RunOptions {
    RunOptions { out: dir.path().join("run"), progress: false, overwrite: false }
}

/// Relative L2 error of (computed, exact) pairs.
pub fn rel_l2(pairs: impl Iterator<Item = (f64, f64)>) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for (a, b) in pairs {
        num += (a - b) * (a - b);
        den += b * b;
    }
    (num / den).sqrt()
}

/// The column `name` of a series.csv text.
pub fn column(series: &str, name: &str) -> Vec<f64> {
    let mut lines = series.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let k = head.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no column {name}"));
    lines.map(|l| l.split(',').nth(k).unwrap().parse().unwrap()).collect()
}

/// Runs `c` to `t_end` with one output interval and no frames; the series.csv text.
pub fn series_to(mut c: Case, t_end: f64) -> String {
    c.output.t_end = t_end;
    c.output.interval = t_end;
    c.output.frame_every = 0;
    let dir = tempfile::tempdir().unwrap();
    thermosph::run::run(&c, &opts(&dir)).unwrap();
    std::fs::read_to_string(dir.path().join("run/series.csv")).unwrap()
}

/// Runs `full` uninterrupted into `a`, and into `b` up to `t_stop` (a frame time) then resumed
/// to its end; returns the directories' parent, a, b and the resumed run's report.
pub fn whole_and_resumed(full: &Case, t_stop: f64) -> (tempfile::TempDir, std::path::PathBuf, std::path::PathBuf, thermosph::run::RunReport) {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    let at = |d: &std::path::Path| RunOptions { out: d.to_path_buf(), progress: false, overwrite: false };
    thermosph::run::run(full, &at(&a)).unwrap();
    let mut first = full.clone();
    first.output.t_end = t_stop;
    thermosph::run::run(&first, &at(&b)).unwrap();
    let rep = thermosph::run::resume(full, &at(&b), &mut |_, _| {}).unwrap();
    (tmp, a, b, rep)
}

/// `{:.3e}`, or a round-off class below `floor` (tables that insta stores: no last-bit digits).
pub fn e3(v: f64, floor: f64) -> String {
    if v.abs() < floor {
        format!("<{floor:.0e}")
    } else {
        format!("{v:.3e}")
    }
}

/// Observed order between two errors at spacings a factor 2 apart.
pub fn order(coarse: f64, fine: f64) -> f64 {
    (coarse / fine).log2()
}
