//! Checkpoint and resume (`thermosph run --resume DIR`): a run stopped at a checkpoint and
//! continued gives the same numbers, bit for bit, as the uninterrupted run.

mod common;
use thermosph::case::Case;
use thermosph::run::{resume, run, RunOptions};

fn opts(dir: &std::path::Path) -> RunOptions {
    RunOptions { out: dir.to_path_buf(), progress: false }
}

/// Runs `full` uninterrupted into `a`, and into `b` up to `t_stop` (a frame time) then resumed
/// to its end; returns the directories' parent, a, b and the resumed run's report.
fn whole_and_resumed(full: &Case, t_stop: f64) -> (tempfile::TempDir, std::path::PathBuf, std::path::PathBuf, thermosph::run::RunReport) {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    run(full, &opts(&a)).unwrap();
    let mut first = full.clone();
    first.output.t_end = t_stop;
    run(&first, &opts(&b)).unwrap();
    let rep = resume(full, &opts(&b), &mut |_, _| {}).unwrap();
    (tmp, a, b, rep)
}

fn read(d: &std::path::Path, f: &str) -> String {
    std::fs::read_to_string(d.join(f)).unwrap()
}

/// The first three frames of two runs are byte-identical.
fn same_frames(a: &std::path::Path, b: &std::path::Path) {
    for k in 0..3 {
        let f = format!("frames/frame_{k:05}.vtu");
        assert!(read(a, &f) == read(b, &f), "{f} differs");
    }
}

#[test]
fn resumed_run_matches_uninterrupted_run() {
    // the dam break at a/Δx = 20 (flow, shifting, free surface, list rebuilds and reordering)
    let mut full = Case::parse(thermosph::cases::shipped("dam_break").unwrap()).unwrap();
    full.numerics.dx = 0.0073;
    full.output.t_end = 0.1;
    // "interrupted" at t = 0.05, a frame time of the full run (frames every 10 × 0.005); the
    // resumed run drops the later row and frame and writes them again
    let (tmp, a, b, rep) = whole_and_resumed(&full, 0.05);
    assert_eq!(read(&a, "series.csv"), read(&b, "series.csv"), "series.csv differs");
    assert_eq!(read(&a, "frames.pvd"), read(&b, "frames.pvd"));
    same_frames(&a, &b);
    let sa: serde_json::Value = serde_json::from_str(&read(&a, "summary.json")).unwrap();
    assert_eq!(sa["steps"], rep.summary["steps"]);
    assert_eq!(sa["metrics"], rep.summary["metrics"]);
    // a different case cannot resume this run
    let mut other = full.clone();
    other.numerics.delta = 0.05;
    let e = resume(&other, &opts(&b), &mut |_, _| {}).unwrap_err();
    assert!(e.contains("differs"), "{e}");
    // nor can a directory without a checkpoint
    let e = resume(&full, &opts(&tmp.path().join("none")), &mut |_, _| {}).unwrap_err();
    assert!(e.contains("cannot resume"), "{e}");
}

#[test]
fn resumed_run_with_open_boundaries_matches() {
    // a cylinder in the uniform stream: buffers filled and emptied, mass counters, reordering
    let mut full = common::stream_past_cylinder();
    full.output.t_end = 0.6;
    full.output.frame_every = 3;
    let (_tmp, a, b, _) = whole_and_resumed(&full, 0.3);
    let series = read(&a, "series.csv");
    assert!(series.lines().next().unwrap().contains("mass_in,mass_out,n_fluid"));
    // the drag's pressure and viscous parts add up to it, and cd = 2 fx_0/(ρ0 U² D)
    let head: Vec<&str> = series.lines().next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let (fx, cd, cdp, cdv) = (col("fx_0"), col("cd"), col("cd_pressure"), col("cd_viscous"));
    let q = 0.5 * full.material.rho0 * 1.0 * 0.3;
    for line in series.lines().skip(2) {
        let r: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        assert!((r[cdp] + r[cdv] - r[cd]).abs() <= 1e-12 * r[cd].abs().max(1.0), "{line}");
        assert!((r[fx] / q - r[cd]).abs() <= 1e-12 * r[cd].abs().max(1.0), "{line}");
        assert!(r[cdv] != 0.0 && r[cdp] != 0.0, "{line}");
    }
    assert_eq!(series, read(&b, "series.csv"), "series.csv differs");
    same_frames(&a, &b);
}

/// A heated stream: the heat carried through the buffers is in the checkpoint, so the resumed
/// run's heat balance is the uninterrupted run's; from a checkpoint written before those
/// counters existed it is unknown, and reported as null rather than as a wrong number.
#[test]
fn resumed_heat_through_the_buffers() {
    let mut full = common::shipped("uniform_stream");
    full.physics.heat = true;
    full.material.cp = Some(1.0);
    full.material.conductivity = Some(0.01);
    full.fluid[0].temperature = Some(310.0);
    full.open_boundary[0].temperature = Some(300.0);
    full.output.t_end = 0.6;
    full.output.frame_every = 3;
    full.validate().unwrap();
    let (_tmp, a, b, rep) = whole_and_resumed(&full, 0.3);
    assert_eq!(read(&a, "series.csv"), read(&b, "series.csv"), "series.csv differs");
    let sa: serde_json::Value = serde_json::from_str(&read(&a, "summary.json")).unwrap();
    assert_eq!(sa["metrics"], rep.summary["metrics"]);
    assert!(sa["metrics"]["heat_advected_in"].as_f64().unwrap() < 0.0);
    assert!(sa["metrics"]["heat_balance_error_relative"].as_f64().unwrap().abs() < 1e-2);
    // the same stop, its checkpoint stripped of the counters as an older version wrote it
    let c = _tmp.path().join("c");
    let mut first = full.clone();
    first.output.t_end = 0.3;
    run(&first, &opts(&c)).unwrap();
    let mut j: serde_json::Value = serde_json::from_str(&read(&c, "checkpoint.json")).unwrap();
    assert!(j.as_object_mut().unwrap().remove("open_mt").is_some());
    std::fs::write(c.join("checkpoint.json"), serde_json::to_string(&j).unwrap()).unwrap();
    let rc = resume(&full, &opts(&c), &mut |_, _| {}).unwrap();
    let m = &rc.summary["metrics"];
    assert!(m["heat_advected_in"].is_null() && m["heat_balance_error_relative"].is_null(), "{m}");
    assert_eq!(m["heat_content_change"], sa["metrics"]["heat_content_change"]);
}
