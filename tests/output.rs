//! A written frame reads back in an independent reader (vtkio) with the right counts and fields.

use std::process::Command;
use vtkio::model::{Attribute, DataSet, IOBuffer, Piece};

fn values(buf: &IOBuffer) -> Vec<f64> {
    match buf {
        IOBuffer::F64(v) => v.clone(),
        IOBuffer::I32(v) => v.iter().map(|&x| x as f64).collect(),
        IOBuffer::I64(v) => v.iter().map(|&x| x as f64).collect(),
        IOBuffer::U8(v) => v.iter().map(|&x| x as f64).collect(),
        other => panic!("unexpected buffer type {other:?}"),
    }
}

/// `thermosph run CASE --t-end 0` (the start state only) into a fresh directory.
fn run_start_state(case: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join(case);
    let st = Command::new(env!("CARGO_BIN_EXE_thermosph")).args(["run", case, "--t-end", "0", "--quiet", "--out", out.to_str().unwrap()]).status().unwrap();
    assert!(st.success());
    (dir, out)
}

#[test]
fn frame_zero_reads_back() {
    let (_dir, out) = run_start_state("hydrostatic");
    for f in ["summary.json", "series.csv", "case.toml", "frames.pvd", "frames/frame_00000.vtu"] {
        assert!(out.join(f).is_file(), "missing {f}");
    }
    let summary: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let nf = summary["particles"].as_u64().unwrap() as usize;
    let nw = summary["wall_particles"].as_u64().unwrap() as usize;
    // hydrostatic: 2 m × 1 m at Δx = 0.025 → 80 × 40 fluid particles
    assert_eq!(nf, 3200);
    // left/right walls 4 layers × (40·1.2 + 4) rows, bottom 4 layers × 80
    assert_eq!(nw, 2 * 4 * 52 + 4 * 80);

    let vtk = vtkio::Vtk::import(out.join("frames/frame_00000.vtu")).expect("vtkio reads the frame");
    let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else { panic!("not an UnstructuredGrid") };
    let Piece::Inline(p) = &pieces[0] else { panic!("piece not inline") };
    assert_eq!(p.num_points(), nf + nw);
    assert_eq!(p.cells.types.len(), nf + nw);
    let mut names = Vec::new();
    let mut kind = Vec::new();
    let mut pressure = Vec::new();
    let mut body = Vec::new();
    for a in &p.data.point {
        if let Attribute::DataArray(d) = a {
            names.push(d.name.clone());
            let v = values(&d.data);
            let comps = d.elem.num_comp() as usize;
            assert_eq!(v.len(), comps * (nf + nw), "field {}", d.name);
            match d.name.as_str() {
                "kind" => kind = v,
                "pressure" => pressure = v,
                "body" => body = v,
                _ => {}
            }
        }
    }
    for f in ["velocity", "pressure", "density", "kind", "body", "free_surface"] {
        assert!(names.iter().any(|n| n == f), "field {f} missing from {names:?}");
    }
    assert!(!names.iter().any(|n| n == "temperature"), "an isothermal case writes no temperature");
    assert_eq!(kind.iter().filter(|&&k| k == 0.0).count(), nf);
    assert_eq!(kind.iter().filter(|&&k| k == 1.0).count(), nw);
    assert!(body.iter().all(|&b| b == -1.0));
    // hydrostatic start: the deepest fluid particle holds ρ0 g (H − Δx/2)
    let pmax = pressure[..nf].iter().cloned().fold(f64::MIN, f64::max);
    assert!((pmax - 1000.0 * 9.81 * (1.0 - 0.0125)).abs() < 1e-6 * pmax);
    let pvd = std::fs::read_to_string(out.join("frames.pvd")).unwrap();
    assert!(pvd.contains("frames/frame_00000.vtu") && pvd.contains("timestep=\"0.0\""));
}

#[test]
fn interior_kernel_sum_is_the_lattice_sum_at_the_start() {
    // Taylor–Green at t = 0: a periodic square lattice at ρ0, no free surface, so every
    // particle's Γ_i = Σ_j W_ij V_j is the lattice sum Σ_(a,b) Δx² W(|(a, b)| Δx)
    let (_dir, out) = run_start_state("taylor_green");
    let series = std::fs::read_to_string(out.join("series.csv")).unwrap();
    let mut lines = series.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<f64> = lines.next().unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    let col = head.iter().position(|&h| h == "kernel_sum_interior").expect("kernel_sum_interior column");
    let summary: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let (dx, h) = (summary["dx"].as_f64().unwrap(), summary["h"].as_f64().unwrap());
    let k = thermosph::kernel::Kernel::new(h);
    let n = (k.support() / dx).ceil() as i64 + 1;
    let mut lattice = 0.0;
    for a in -n..=n {
        for b in -n..=n {
            lattice += dx * dx * k.w(((a * a + b * b) as f64).sqrt() * dx);
        }
    }
    assert!((row[col] - lattice).abs() < 1e-12, "{} vs lattice {lattice}", row[col]);
    assert!((lattice - 1.0).abs() < 2e-3, "lattice sum {lattice}");
}

/// The outputs do not depend on the thread count, to the bit: the heated dam break past the
/// cylinder (free surface, bodies, heat, shifting, loads) on 1 and on 3 worker threads gives the
/// same series.csv and frames (every parallel sum is reduced in a fixed order).
#[test]
fn outputs_do_not_depend_on_the_thread_count() {
    let mut case = thermosph::run::load_case("dam_break_cylinder").unwrap();
    case.numerics.dx = 0.04;
    case.output.t_end = 0.1;
    let run_on = |threads: usize| {
        let dir = tempfile::tempdir().unwrap();
        let opts = thermosph::run::RunOptions { out: dir.path().join("run"), progress: false, overwrite: false };
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| thermosph::run::run(&case, &opts)).unwrap();
        let read = |name: &str| std::fs::read(opts.out.join(name)).unwrap();
        let mut frames: Vec<_> = std::fs::read_dir(opts.out.join("frames")).unwrap().map(|e| e.unwrap().path()).collect();
        frames.sort();
        (read("series.csv"), frames.iter().map(|f| std::fs::read(f).unwrap()).collect::<Vec<_>>())
    };
    let (s1, f1) = run_on(1);
    let (s3, f3) = run_on(3);
    assert!(f1.len() >= 2, "expected frames at the start and the end");
    assert!(s1 == s3, "series.csv differs between 1 and 3 threads");
    assert!(f1 == f3, "frames differ between 1 and 3 threads");
}
