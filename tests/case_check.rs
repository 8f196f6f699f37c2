//! `thermosph check`: every faulty case gives a clear error that names the key; every shipped
//! case is valid.

use std::process::Command;
use thermosph::case::Case;

const GOOD: &str = include_str!("../cases/hydrostatic.toml");

fn err_of(text: &str) -> String {
    Case::parse(text).expect_err("this case must be rejected").to_string()
}

#[test]
fn shipped_cases_are_valid() {
    for (name, text) in thermosph::cases::SHIPPED {
        let c = Case::parse(text).unwrap_or_else(|e| panic!("shipped case {name}: {e}"));
        assert_eq!(&c.case.name, name, "a shipped case is named after its file");
        // the resolved case reads back the same
        let again = Case::parse(&c.to_toml()).unwrap();
        assert_eq!(again.to_toml(), c.to_toml());
    }
}

#[test]
fn unknown_key_is_named() {
    let e = err_of(&GOOD.replace("h_over_dx = 2.0", "h_over_dx = 2.0\nsmoothing = 3"));
    assert!(e.contains("numerics") && e.contains("unknown field `smoothing`"), "{e}");
}

#[test]
fn missing_required_key_is_named() {
    let e = err_of(&GOOD.replace("rho0 = 1000.0", ""));
    assert!(e.contains("material") && e.contains("missing field `rho0`"), "{e}");
}

#[test]
fn non_positive_h_over_dx_is_rejected_with_range() {
    for v in ["0.0", "-1.5"] {
        let e = err_of(&GOOD.replace("h_over_dx = 2.0", &format!("h_over_dx = {v}")));
        assert!(e.contains("`numerics.h_over_dx`") && e.contains("allowed range [1, 3]"), "{e}");
    }
}

#[test]
fn body_overlapping_fluid_is_rejected() {
    let text = format!("{GOOD}\n[[body]]\nshape = \"circle\"\ncenter = [1.0, 0.5]\ndiameter = 0.2\n");
    let e = err_of(&text);
    assert!(e.contains("`body[0]`") && e.contains("overlaps fluid[0]"), "{e}");
    // allowed when the block is told to fill around bodies
    let ok = text.replace("hydrostatic = true", "hydrostatic = true\nexclude_bodies = true");
    Case::parse(&ok).unwrap();
}

#[test]
fn not_toml_is_rejected() {
    let e = err_of("this is { not toml");
    assert!(e.contains("TOML parse error"), "{e}");
}

#[test]
fn impossible_values_are_rejected() {
    let cases = [
        (GOOD.replace("width = 2.0\nheight", "width = -2.0\nheight"), "domain.width"),
        (GOOD.replace("max = [2.0, 1.0]", "max = [2.0, 0.0]"), "fluid[0].max"),
        (GOOD.replace("max = [2.0, 1.0]", "max = [2.5, 1.0]"), "fluid[0]"),
        (GOOD.replace("dx = 0.025", "dx = 0.0"), "numerics.dx"),
        (GOOD.replace("cfl = 0.25", "cfl = 1.5"), "numerics.cfl"),
        (GOOD.replace("c0_factor = 10.0", "c0_factor = 3.0"), "numerics.c0_factor"),
        (GOOD.replace("c0_factor = 10.0", "c0_factor = 10.0\nvolume_relaxation_time = 0.5"), "numerics.volume_relaxation_time"),
        (GOOD.replace("c0_factor = 10.0", "c0_factor = 10.0\nvolume_tolerance = -0.01"), "numerics.volume_tolerance"),
        (GOOD.replace("interval = 0.1", "interval = 0.0"), "output.interval"),
        (GOOD.replace("walls = [\"left\", \"right\", \"bottom\"]", "walls = [\"left\", \"left\"]"), "domain.walls"),
        (GOOD.replace("\nviscosity = true", "\nheat = true\nviscosity = true"), "material.cp"),
    ];
    for (text, key) in cases {
        let e = err_of(&text);
        assert!(e.contains(&format!("`{key}`")), "expected an error naming `{key}`, got: {e}");
    }
}

#[test]
fn check_command_exit_codes() {
    let exe = env!("CARGO_BIN_EXE_thermosph");
    let ok = Command::new(exe).args(["check", "hydrostatic"]).output().unwrap();
    assert!(ok.status.success());
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, GOOD.replace("h_over_dx = 2.0", "h_over_dx = -1.0")).unwrap();
    let out = Command::new(exe).args(["check", bad.to_str().unwrap()]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(msg.contains("numerics.h_over_dx"), "{msg}");
    let none = Command::new(exe).args(["check", "no_such_case"]).output().unwrap();
    assert_eq!(none.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&none.stderr).contains("shipped:"));
}

#[test]
fn heat_and_round_geometry_errors_name_the_key() {
    let disk = thermosph::cases::shipped("heat_disk").unwrap();
    let e = err_of(&disk.replace("inner_diameter = 1.0, outer_diameter = 4.0", "inner_diameter = 4.0, outer_diameter = 1.0"));
    assert!(e.contains("`fluid[0].annulus`") && e.contains("inner_diameter < outer_diameter"), "{e}");
    let e = err_of(&disk.replace("center = [2.0, 2.0], inner_diameter", "center = [3.0, 2.0], inner_diameter"));
    assert!(e.contains("`fluid[0].annulus`") && e.contains("outside the block"), "{e}");
    let e = err_of(&disk.replace("shape = \"ring\"\ncenter = [2.0, 2.0]\ndiameter = 4.0", "shape = \"ring\"\ncenter = [2.0, 2.0]\nside = 4.0"));
    assert!(e.contains("`body[1].side`") && e.contains("takes `diameter`"), "{e}");
    let e = err_of(&disk.replace("c0 = 0.1\n\n[physics]", "c0 = 0.1\nheat_laplacian = \"exact\"\n\n[physics]"));
    assert!(e.contains("numerics.heat_laplacian") && e.contains("unknown variant"), "{e}");
    let e = err_of(&disk.replace("conductivity = 0.01\n", ""));
    assert!(e.contains("`material.conductivity`") && e.contains("required when physics.heat is on"), "{e}");
}

#[test]
fn open_boundary_errors_name_the_key() {
    let good = thermosph::cases::shipped("uniform_stream").unwrap();
    Case::parse(good).unwrap();
    let inflow = "kind = \"inflow\"\nside = \"left\"\nvelocity = [1.0, 0.0]";
    let cases = [
        (good.replace(inflow, &format!("{inflow}\nspeed = 2.0")), "open_boundary[0]", "unknown field `speed`"),
        (good.replace(inflow, "kind = \"inflow\"\nside = \"left\""), "open_boundary[0].velocity", "an inflow needs its velocity"),
        (good.replace(inflow, "kind = \"inflow\"\nside = \"left\"\nvelocity = [-1.0, 0.0]"), "open_boundary[0].velocity", "point into the domain"),
        (good.replace(inflow, "kind = \"sink\"\nside = \"left\"\nvelocity = [1.0, 0.0]"), "open_boundary[0].kind", "unknown variant"),
        (good.replace("walls = [\"bottom\", \"top\"]", "walls = [\"bottom\", \"top\", \"left\"]"), "open_boundary[0].side", "has a wall"),
        (good.replace(inflow, "kind = \"inflow\"\nside = \"right\"\nvelocity = [-1.0, 0.0]"), "open_boundary[1].side", "a second open boundary"),
        (good.replace(inflow, "kind = \"inflow\"\nside = \"top\"\nvelocity = [0.0, -1.0]"), "open_boundary[0].side", "left and right sides only"),
        (good.replace(inflow, &format!("{inflow}\nlayers = 2")), "open_boundary[0].layers", "less than a kernel support"),
        (good.replace(inflow, &format!("{inflow}\nlayers = 4")), "open_boundary[0].layers", "plus the neighbour-list skin travel: at least ⌈(2 + 0.1)h/Δx⌉ = 5"),
        (good.replace(inflow, &format!("{inflow}\ntemperature = 300.0")), "open_boundary[0].temperature", "physics.heat is off"),
        (good.replace(inflow, &format!("{inflow}\nramp_time = -1.0")), "open_boundary[0].ramp_time", "must be ≥ 0"),
        (good.replace("kind = \"outflow\"\nside = \"right\"", "kind = \"outflow\"\nside = \"right\"\nvelocity = [1.0, 0.0]"), "open_boundary[1].velocity", "not allowed for an outflow"),
        (good.replace("shifting = true", "shifting = true\nfree_surface = true"), "physics.free_surface", "must be off with open boundaries"),
        (good.replace("walls = [\"bottom\", \"top\"]", "walls = []\nperiodic = [\"x\"]"), "open_boundary[0].side", "x is periodic"),
    ];
    for (text, key, what) in cases {
        let e = err_of(&text);
        assert!(e.contains(&format!("`{key}")) && e.contains(what), "expected `{key}` … {what}, got: {e}");
    }
    // heat on: an inflow needs its temperature
    let heated = good.replace("nu = 0.01", "nu = 0.01\ncp = 1.0\nconductivity = 0.01").replace("shifting = true", "shifting = true\nheat = true").replace("velocity = [1.0, 0.0]\n\n[[open_boundary]]\nkind = \"inflow\"", "velocity = [1.0, 0.0]\ntemperature = 300.0\n\n[[open_boundary]]\nkind = \"inflow\"");
    let e = err_of(&heated);
    assert!(e.contains("`open_boundary[0].temperature`") && e.contains("required for an inflow"), "{e}");
    Case::parse(&heated.replace(inflow, &format!("{inflow}\ntemperature = 300.0"))).unwrap();
}
