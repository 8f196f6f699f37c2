//! Checkpoint and resume (`thermosph run --resume DIR`): a run stopped at a checkpoint and
//! continued gives the same numbers, bit for bit, as the uninterrupted run.

mod common;
use common::whole_and_resumed;
use thermosph::case::Case;
use thermosph::run::{resume, run, RunOptions};

fn opts(dir: &std::path::Path) -> RunOptions {
    RunOptions { out: dir.to_path_buf(), progress: false, overwrite: false }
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
    assert_eq!(sa["steps"], rep.summary.json()["steps"]);
    assert_eq!(sa["metrics"], rep.summary.json()["metrics"]);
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

/// Heat on in a stream case: fluid at `t_fluid`, inflow at 300.
fn with_heat(mut c: Case, t_fluid: f64) -> Case {
    c.physics.heat = true;
    c.material.cp = Some(1.0);
    c.material.conductivity = Some(0.01);
    c.fluid[0].temperature = Some(t_fluid);
    c.open_boundary[0].temperature = Some(300.0);
    c
}

/// A heated stream: the heat carried through the buffers is in the checkpoint, so the resumed
/// run's heat balance is the uninterrupted run's; from a checkpoint written before those
/// counters existed it is unknown, and reported as null rather than as a wrong number.
/// The uniform stream with heat on: fluid at `t_fluid` replaced by inflow at 300, to t = 0.6
/// with a frame (and checkpoint) every third row.
fn heated_stream(t_fluid: f64) -> Case {
    let mut c = with_heat(common::shipped("uniform_stream"), t_fluid);
    c.output.t_end = 0.6;
    c.output.frame_every = 3;
    c.validate().unwrap();
    c
}

#[test]
fn resumed_heat_through_the_buffers() {
    let full = heated_stream(310.0);
    let (_tmp, a, b, rep) = whole_and_resumed(&full, 0.3);
    assert_eq!(read(&a, "series.csv"), read(&b, "series.csv"), "series.csv differs");
    let sa: serde_json::Value = serde_json::from_str(&read(&a, "summary.json")).unwrap();
    assert_eq!(sa["metrics"], rep.summary.json()["metrics"]);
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
    let m = &rc.summary.json()["metrics"];
    assert!(m["heat_advected_in"].is_null() && m["heat_balance_error_relative"].is_null(), "{m}");
    assert_eq!(m["heat_content_change"], sa["metrics"]["heat_content_change"]);
}

/// A `series.csv` written by an earlier version, with fewer columns: the resumed run rewrites
/// it to its own columns, the rows before the checkpoint reading `nan` in the new ones, and
/// its later rows equal the uninterrupted run's. A column the version no longer writes is an
/// error that names it.
#[test]
fn resumed_series_of_an_earlier_version_gains_the_new_columns() {
    let full = heated_stream(300.0);
    let tmp = tempfile::tempdir().unwrap();
    let (a, b, c) = (tmp.path().join("a"), tmp.path().join("b"), tmp.path().join("c"));
    run(&full, &opts(&a)).unwrap();
    let mut first = full.clone();
    first.output.t_end = 0.3;
    run(&first, &opts(&b)).unwrap();
    run(&first, &opts(&c)).unwrap();
    // b: drop the columns heat_in and heat_out, as a version before them wrote the file
    let text = read(&b, "series.csv");
    let head: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let keep: Vec<usize> = (0..head.len()).filter(|&k| head[k] != "heat_in" && head[k] != "heat_out").collect();
    assert_eq!(keep.len(), head.len() - 2);
    let old: String = text
        .lines()
        .map(|l| {
            let v: Vec<&str> = l.split(',').collect();
            keep.iter().map(|&k| v[k]).collect::<Vec<_>>().join(",") + "\n"
        })
        .collect();
    std::fs::write(b.join("series.csv"), old).unwrap();
    let ck: serde_json::Value = serde_json::from_str(&read(&b, "checkpoint.json")).unwrap();
    let rows_before = ck["series_rows"].as_u64().unwrap() as usize;
    assert!(rows_before > 1);
    resume(&full, &opts(&b), &mut |_, _| {}).unwrap();
    let (sa, sb) = (read(&a, "series.csv"), read(&b, "series.csv"));
    assert_eq!(sa.lines().next(), sb.lines().next(), "header");
    let ih = head.iter().position(|h| *h == "heat_in").unwrap();
    for (k, (la, lb)) in sa.lines().zip(sb.lines()).enumerate().skip(1) {
        let (va, vb): (Vec<&str>, Vec<&str>) = (la.split(',').collect(), lb.split(',').collect());
        if k <= rows_before {
            assert_eq!(vb[ih], "nan", "row {k}");
            let same = |v: &Vec<&str>| v.iter().enumerate().filter(|(j, _)| keep.contains(j)).map(|(_, s)| s.to_string()).collect::<Vec<_>>();
            assert_eq!(same(&va), same(&vb), "row {k}");
        } else {
            assert_eq!(la, lb, "row {k}");
        }
    }
    assert_eq!(sa.lines().count(), sb.lines().count());
    // c: a column this version does not write
    let text = read(&c, "series.csv");
    let extra: String = text.lines().enumerate().map(|(k, l)| format!("{l},{}\n", if k == 0 { "gone" } else { "1" })).collect();
    std::fs::write(c.join("series.csv"), extra).unwrap();
    let e = resume(&full, &opts(&c), &mut |_, _| {}).unwrap_err();
    assert!(e.contains("gone"), "{e}");
}

/// A heated cylinder in the stream (body at 310, stream at 300): its nu_local.csv sums the
/// local heat flux over the statistics window, the second half of [0, t_end], with a frame
/// (and checkpoint) every 0.2.
fn heated_cylinder() -> Case {
    let mut c = with_heat(common::stream_past_cylinder(), 300.0);
    c.body[0].temperature = Some(310.0);
    c.output.frame_every = 2;
    c.output.t_end = 0.8;
    c.validate().unwrap();
    c
}

/// A resume to a later t_end moves the statistics window. Sums taken wholly before the new
/// window are dropped: run to 0.4 (window 0.2–0.4, checkpoint at 0.4) and resumed to 0.8
/// (window 0.4–0.8), nu_local.csv is the uninterrupted run's to 0.8, bit for bit. A window
/// that would start before the checkpoint cannot be summed again: that resume is refused,
/// naming the shortest t_end that works, and leaves the run as it was.
#[test]
fn resume_to_a_later_end_moves_the_nu_window() {
    let full = heated_cylinder();
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    run(&full, &opts(&a)).unwrap();
    let mut first = full.clone();
    first.output.t_end = 0.4;
    run(&first, &opts(&b)).unwrap();
    let before = read(&b, "series.csv");
    let mut short = full.clone();
    short.output.t_end = 0.6;
    let e = resume(&short, &opts(&b), &mut |_, _| {}).unwrap_err();
    assert!(e.contains("nu_local.csv") && e.contains("at least 0.8"), "{e}");
    assert_eq!(read(&b, "series.csv"), before, "a refused resume changed the run");
    resume(&full, &opts(&b), &mut |_, _| {}).unwrap();
    let nu = read(&a, "nu_local.csv");
    assert!(nu.lines().count() > 10, "{nu}");
    assert_eq!(read(&b, "nu_local.csv"), nu, "nu_local.csv differs");
    assert_eq!(read(&b, "series.csv"), read(&a, "series.csv"), "series.csv differs");
}

/// The hydrostatic tank at Δx = 0.05 with a frame (and checkpoint) every 0.05 s to t = 0.2.
fn small_tank() -> Case {
    let mut c = common::shipped("hydrostatic");
    c.numerics.dx = 0.05;
    c.output.interval = 0.05;
    c.output.frame_every = 1;
    c.output.t_end = 0.2;
    c.validate().unwrap();
    c
}

fn copy_dir(from: &std::path::Path, to: &std::path::Path) {
    std::fs::create_dir_all(to.join("frames")).unwrap();
    for sub in ["", "frames"] {
        for e in std::fs::read_dir(from.join(sub)).unwrap() {
            let p = e.unwrap().path();
            if p.is_file() {
                std::fs::copy(&p, to.join(sub).join(p.file_name().unwrap())).unwrap();
            }
        }
    }
}

fn bin_of(d: &std::path::Path) -> std::path::PathBuf {
    let j: serde_json::Value = serde_json::from_str(&read(d, "checkpoint.json")).unwrap();
    d.join(j["bin"].as_str().unwrap())
}

/// A kill between the two files of a checkpoint: the next checkpoint's bin (and its json, not
/// yet renamed into place) lie beside the committed pair. The resume continues from the
/// committed checkpoint and equals the uninterrupted run bit for bit. A bin that does not match
/// its json (as the fixed-name bin of an earlier version could, overwritten before its json) is
/// refused, never resumed.
#[test]
fn kill_between_the_checkpoint_files() {
    let full = small_tank();
    let tmp = tempfile::tempdir().unwrap();
    let (a, b, c) = (tmp.path().join("a"), tmp.path().join("b"), tmp.path().join("c"));
    run(&full, &opts(&a)).unwrap();
    let mut first = full.clone();
    first.output.t_end = 0.1;
    run(&first, &opts(&b)).unwrap();
    let mut later = full.clone();
    later.output.t_end = 0.15;
    run(&later, &opts(&c)).unwrap();
    let (bin_b, bin_c) = (bin_of(&b), bin_of(&c));
    assert_ne!(bin_b.file_name(), bin_c.file_name(), "the later checkpoint has another step");
    assert_ne!(std::fs::read(&bin_b).unwrap(), std::fs::read(&bin_c).unwrap(), "and another state");
    let only_bins = |d: &std::path::Path| thermosph::output::checkpoint_bins(d);
    assert_eq!(only_bins(&b), std::slice::from_ref(&bin_b), "one bin after a commit");

    // killed after the new bin, and after its json.tmp, before the rename of the json
    for with_json_tmp in [false, true] {
        let d = tmp.path().join(format!("killed_{with_json_tmp}"));
        copy_dir(&b, &d);
        std::fs::copy(&bin_c, d.join(bin_c.file_name().unwrap())).unwrap();
        if with_json_tmp {
            std::fs::copy(c.join("checkpoint.json"), d.join("checkpoint.json.tmp")).unwrap();
        }
        let rep = resume(&full, &opts(&d), &mut |_, _| {}).unwrap();
        assert_eq!(rep.summary.json()["status"], "ok");
        assert_eq!(read(&a, "series.csv"), read(&d, "series.csv"), "series.csv differs");
        assert_eq!(read(&a, "frames.pvd"), read(&d, "frames.pvd"));
        for k in 0..5 {
            let f = format!("frames/frame_{k:05}.vtu");
            assert!(read(&a, &f) == read(&d, &f), "{f} differs");
        }
        assert_eq!(only_bins(&d).len(), 1, "the stray bin is gone after the next commit");
    }

    // the json's bin holding another state (same size): refused, naming the file
    let d = tmp.path().join("mismatched");
    copy_dir(&b, &d);
    std::fs::copy(&bin_c, d.join(bin_b.file_name().unwrap())).unwrap();
    let e = resume(&full, &opts(&d), &mut |_, _| {}).unwrap_err();
    assert!(e.contains("does not match") && e.contains(bin_b.file_name().unwrap().to_str().unwrap()), "{e}");
    // and a bin that is missing
    std::fs::remove_file(d.join(bin_b.file_name().unwrap())).unwrap();
    let e = resume(&full, &opts(&d), &mut |_, _| {}).unwrap_err();
    assert!(e.contains("cannot resume") && e.contains(bin_b.file_name().unwrap().to_str().unwrap()), "{e}");
}

/// A kill while a resume rewrites series.csv: before the rename (a partial series.csv.tmp beside
/// the old file) or after it (the file cut to the checkpoint's rows). Either way the next resume
/// equals the uninterrupted run. An empty series.csv (what an in-place rewrite could leave) is
/// refused with the file's name.
#[test]
fn kill_during_the_series_rewrite() {
    let full = small_tank();
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    run(&full, &opts(&a)).unwrap();
    let mut first = full.clone();
    first.output.t_end = 0.1;
    run(&first, &opts(&b)).unwrap();
    let series = read(&b, "series.csv");
    let rows: usize = serde_json::from_str::<serde_json::Value>(&read(&b, "checkpoint.json")).unwrap()["series_rows"].as_u64().unwrap() as usize;
    assert!(series.lines().count() > rows + 1, "the run wrote rows after its checkpoint");
    let cut: String = series.lines().take(rows + 1).map(|l| l.to_string() + "\n").collect();
    for (name, tmp_file, file) in [("before_rename", Some(&cut[..cut.len() / 2]), series.as_str()), ("after_rename", None, cut.as_str())] {
        let d = tmp.path().join(name);
        copy_dir(&b, &d);
        std::fs::write(d.join("series.csv"), file).unwrap();
        if let Some(t) = tmp_file {
            std::fs::write(d.join("series.csv.tmp"), t).unwrap();
        }
        resume(&full, &opts(&d), &mut |_, _| {}).unwrap();
        assert_eq!(read(&a, "series.csv"), read(&d, "series.csv"), "{name}: series.csv differs");
        assert!(!d.join("series.csv.tmp").exists());
    }
    let d = tmp.path().join("emptied");
    copy_dir(&b, &d);
    std::fs::write(d.join("series.csv"), "").unwrap();
    let e = resume(&full, &opts(&d), &mut |_, _| {}).unwrap_err();
    assert!(e.contains("series.csv") && e.contains("empty"), "{e}");
}

/// A new run into a folder holding another run's outputs is refused; with `overwrite` the old
/// outputs go (no frame of the longer run stays beside the new ones).
#[test]
fn fresh_run_refuses_an_earlier_runs_folder() {
    let full = small_tank();
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    let mut short = full.clone();
    short.output.t_end = 0.1;
    run(&short, &opts(&a)).unwrap();
    run(&full, &opts(&b)).unwrap();
    let e = run(&short, &opts(&b)).unwrap_err();
    assert!(e.contains("holds the outputs of an earlier run") && e.contains("--overwrite"), "{e}");
    assert!(b.join("frames/frame_00004.vtu").exists(), "a refused run touches nothing");
    // files that are not the run's stay
    std::fs::write(b.join("notes.txt"), "mine").unwrap();
    std::fs::write(b.join("frames/notes.txt"), "mine").unwrap();
    run(&short, &RunOptions { overwrite: true, ..opts(&b) }).unwrap();
    assert_eq!(read(&b, "notes.txt"), "mine");
    assert_eq!(read(&b, "frames/notes.txt"), "mine");
    std::fs::remove_file(b.join("frames/notes.txt")).unwrap();
    assert_eq!(read(&a, "series.csv"), read(&b, "series.csv"));
    assert_eq!(read(&a, "frames.pvd"), read(&b, "frames.pvd"));
    let frames = |d: &std::path::Path| std::fs::read_dir(d.join("frames")).unwrap().count();
    assert_eq!(frames(&a), 3);
    assert_eq!(frames(&b), 3);
}

/// A run that fails at its first output time keeps a series.csv with that row, and its summary.
#[test]
fn failure_at_t0_leaves_a_series() {
    let mut c = small_tank();
    // the hydrostatic start has |ρ/ρ0 − 1| up to g H/c0² = 0.01
    c.numerics.density_tolerance = 0.005;
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().join("f");
    let e = run(&c, &opts(&d)).unwrap_err();
    assert!(e.contains("unstable at t = 0"), "{e}");
    let series = read(&d, "series.csv");
    assert_eq!(series.lines().count(), 2, "{series}");
    assert!(series.lines().nth(1).unwrap().starts_with("0.0,"), "{series}");
    let s: serde_json::Value = serde_json::from_str(&read(&d, "summary.json")).unwrap();
    assert_eq!(s["status"], "unstable");
}

/// An output that cannot be written stops the run with an error naming the file.
#[test]
fn io_errors_name_the_file() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().join("d");
    std::fs::create_dir_all(d.join("frames.pvd.tmp")).unwrap(); // a directory where a file goes
    let e = run(&small_tank(), &opts(&d)).unwrap_err();
    assert!(e.contains("frames.pvd.tmp") && e.contains("directory"), "{e}");
}
