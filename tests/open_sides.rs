//! Open sides of the domain (`domain.open_sides`, module `boundary::escape`): fluid past an
//! open side is removed and counted, so that mass and energy still balance; on a side that is
//! not open, leaving the domain stops the run; a resumed run keeps the counts.

mod common;
use common::{column, whole_and_resumed};
use thermosph::case::Case;
use thermosph::run::{run, RunOptions};

/// A block 0.4 m × 0.3 m moving up at 1 m/s, without gravity, in a tank 1 m × 1 m with walls
/// on the left, right and bottom; `open` lists the open sides.
fn rising_block(open: &str) -> Case {
    let text = format!(
        r#"
[case]
name = "rising_block"
[domain]
width = 1.0
height = 1.0
walls = ["left", "right", "bottom"]
{open}
[[fluid]]
min = [0.3, 0.6]
max = [0.7, 0.9]
velocity = [0.0, 1.0]
[material]
rho0 = 1000.0
nu = 1.0e-3
gravity = [0.0, 0.0]
[numerics]
dx = 0.02
h_over_dx = 2.0
c0 = 20.0
[physics]
viscosity = true
free_surface = true
delta_sph = true
shifting = true
[output]
t_end = 0.25
interval = 0.025
frame_every = 5
"#
    );
    Case::parse(&text).unwrap()
}

fn opts(dir: &std::path::Path) -> RunOptions {
    RunOptions { out: dir.to_path_buf(), progress: false, overwrite: false }
}

/// After 0.25 s the rows that started above y = 0.75 have crossed the top (1 m/s): 8 of the 15
/// rows of 20, give or take the row the free surface's expansion moves. The fluid's mass plus
/// the escaped mass is the initial mass to round-off, and the energy that left is counted.
#[test]
fn fluid_past_an_open_side_is_removed_and_counted() {
    let case = rising_block("open_sides = [\"top\"]");
    let tmp = tempfile::tempdir().unwrap();
    let rep = run(&case, &opts(tmp.path())).unwrap();
    let m = &rep.summary.json()["metrics"];
    let n = m["escaped_particles"].as_u64().unwrap();
    let per_row = 20;
    eprintln!("escaped {n} particles, mass balance {}", m["mass_balance_error_relative"]);
    assert!((7 * per_row..=9 * per_row).contains(&n), "{n} particles escaped");
    assert!(m["mass_balance_error_relative"].as_f64().unwrap().abs() < 1e-13);
    let series = std::fs::read_to_string(tmp.path().join("series.csv")).unwrap();
    let (em, ee, ke) = (column(&series, "escaped_mass"), column(&series, "escaped_energy"), column(&series, "kinetic_energy"));
    // mass and kinetic energy of a particle: 0.4 kg and 0.2 J per metre at 1 m/s
    let pm = 1000.0 * 0.02 * 0.02;
    assert!((em.last().unwrap() - n as f64 * pm).abs() < 1e-12, "escaped mass {}", em.last().unwrap());
    let e_left = ee.last().unwrap() / (n as f64 * 0.5 * pm);
    assert!((e_left - 1.0).abs() < 0.05, "escaped energy per particle over ½ m u²: {e_left}");
    // what stays plus what left: the block's energy, up to the viscous and δ losses
    let total = ke.last().unwrap() + ee.last().unwrap();
    assert!((total / ke[0] - 1.0).abs() < 0.02, "kinetic + escaped energy {total} against {}", ke[0]);
}

/// Without an open side the same block stops the run when it leaves the domain (and the
/// margin of two kernel supports the grid keeps around it).
#[test]
fn fluid_past_a_closed_side_stops_the_run() {
    let mut case = rising_block("");
    case.output.t_end = 0.5;
    let tmp = tempfile::tempdir().unwrap();
    let e = run(&case, &opts(tmp.path())).unwrap_err();
    assert!(e.contains("left the domain"), "{e}");
}

/// The escaped counts are part of the checkpoint: stopped at t = 0.125 and resumed, the run
/// gives the uninterrupted run's series.csv, byte for byte.
#[test]
fn resumed_run_keeps_the_escaped_counts() {
    let full = rising_block("open_sides = [\"top\"]");
    let (_tmp, a, b, _) = whole_and_resumed(&full, 0.125);
    let read = |d: &std::path::Path| std::fs::read_to_string(d.join("series.csv")).unwrap();
    assert_eq!(read(&a), read(&b));
}

/// An open side must not hold a wall or be periodic.
#[test]
fn open_side_on_a_wall_is_an_error() {
    let text = thermosph::cases::shipped("dam_break").unwrap().replace("[domain]", "[domain]\nopen_sides = [\"left\"]");
    let e = Case::parse(&text).unwrap_err().to_string();
    assert!(e.contains("domain.open_sides"), "{e}");
}
