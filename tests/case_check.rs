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
        (GOOD.replace("cfl = 0.75", "cfl = 1.5"), "numerics.cfl"),
        (GOOD.replace("c0_factor = 10.0", "c0_factor = 3.0"), "numerics.c0_factor"),
        (GOOD.replace("c0_factor = 10.0", "c0_factor = 10.0\nvolume_relaxation_time = 0.5"), "numerics.volume_relaxation_time"),
        (GOOD.replace("c0_factor = 10.0", "c0_factor = 10.0\nvolume_tolerance = -0.01"), "numerics.volume_tolerance"),
        (GOOD.replace("interval = 0.1", "interval = 0.0"), "output.interval"),
        (GOOD.replace("walls = [\"left\", \"right\", \"bottom\"]", "walls = [\"left\", \"left\"]"), "domain.walls"),
        (GOOD.replace("\nviscosity = true", "\nheat = true\nviscosity = true"), "material.cp"),
        (GOOD.replace("c0_factor = 10.0", "c0_factor = 10.0\nwall_av = \"normal\"").replace("artificial_viscosity = true", "artificial_viscosity = false"), "numerics.wall_av"),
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
    let heated = good
        .replace("nu = 0.01", "nu = 0.01\ncp = 1.0\nconductivity = 0.01")
        .replace("shifting = true", "shifting = true\nheat = true")
        .replace("velocity = [1.0, 0.0]\n\n[[open_boundary]]\nkind = \"inflow\"", "velocity = [1.0, 0.0]\ntemperature = 300.0\n\n[[open_boundary]]\nkind = \"inflow\"");
    let e = err_of(&heated);
    assert!(e.contains("`open_boundary[0].temperature`") && e.contains("required for an inflow"), "{e}");
    Case::parse(&heated.replace(inflow, &format!("{inflow}\ntemperature = 300.0"))).unwrap();
}

/// Every float of a case finite, every temperature above 0 K: the error names the key.
#[test]
fn non_finite_values_and_temperatures_name_the_key() {
    let disk = thermosph::cases::shipped("heat_disk").unwrap();
    let slab = thermosph::cases::shipped("heat_slab").unwrap();
    let stream = thermosph::cases::shipped("uniform_stream").unwrap();
    let fluid_t = "exclude_bodies = true\ntemperature = 300.0";
    let body0 = "shape = \"circle\"\ncenter = [2.0, 2.0]\ndiameter = 1.0\ntemperature = 330.0";
    let cases = [
        (GOOD.replace("hydrostatic = true", "hydrostatic = true\nvelocity = [nan, 0.0]"), "fluid[0].velocity", "finite"),
        (GOOD.replace("max = [2.0, 1.0]", "max = [inf, 1.0]"), "fluid[0].max", "finite"),
        (GOOD.replace("wall_condition = \"no_slip\"", "wall_condition = \"no_slip\"\nwall_velocity = { bottom = [nan, 0.0] }"), "domain.wall_velocity.bottom", "finite"),
        (GOOD.replace("interval = 0.1", "interval = 0.1\nframe_times = [inf]"), "output.frame_times[0]", "≥ 0"),
        (disk.replace(fluid_t, "exclude_bodies = true\ntemperature = nan"), "fluid[0].temperature", "above 0 K"),
        (disk.replace(fluid_t, "exclude_bodies = true\ntemperature = inf"), "fluid[0].temperature", "above 0 K"),
        (disk.replace(fluid_t, "exclude_bodies = true\ntemperature = -5.0"), "fluid[0].temperature", "above 0 K"),
        (disk.replace(fluid_t, "exclude_bodies = true\ntemperature = 0.0"), "fluid[0].temperature", "above 0 K"),
        (disk.replace(body0, "shape = \"circle\"\ncenter = [2.0, 2.0]\ndiameter = 1.0\ntemperature = nan"), "body[0].temperature", "above 0 K"),
        (disk.replace(body0, "shape = \"circle\"\ncenter = [nan, 2.0]\ndiameter = 1.0\ntemperature = 330.0"), "body[0].center", "finite"),
        (disk.replace("annulus = { center = [2.0, 2.0]", "annulus = { center = [2.0, nan]"), "fluid[0].annulus.center", "finite"),
        (slab.replace("left = 310.0", "left = nan"), "domain.wall_temperature.left", "above 0 K"),
        (slab.replace("right = 300.0", "right = -1.0"), "domain.wall_temperature.right", "above 0 K"),
        (disk.replace("c0 = 0.1\n\n[physics]", "c0 = 0.1\nc0_factor = nan\n\n[physics]"), "numerics.c0_factor", "finite"),
    ];
    for (text, key, what) in cases {
        let e = err_of(&text);
        assert!(e.contains(&format!("`{key}`")) && e.contains(what), "expected `{key}` … {what}, got: {e}");
    }
    // the inflow temperature of a heated stream
    let heated = stream
        .replace("nu = 0.01", "nu = 0.01\ncp = 1.0\nconductivity = 0.01")
        .replace("shifting = true", "shifting = true\nheat = true")
        .replace("velocity = [1.0, 0.0]\n\n[[open_boundary]]\nkind = \"inflow\"", "velocity = [1.0, 0.0]\ntemperature = 300.0\n\n[[open_boundary]]\nkind = \"inflow\"");
    let inflow = "side = \"left\"\nvelocity = [1.0, 0.0]";
    Case::parse(&heated.replace(inflow, &format!("{inflow}\ntemperature = 300.0"))).unwrap();
    let e = err_of(&heated.replace(inflow, &format!("{inflow}\ntemperature = -inf")));
    assert!(e.contains("`open_boundary[0].temperature`") && e.contains("above 0 K"), "{e}");
}

/// A declared speed must stay below c0/10 (eq. 4: c0 ≥ 10 |u|); the error names the key, the
/// rule and the speed that would do.
#[test]
fn speeds_breaking_the_acoustic_limit_name_the_key() {
    let stream = thermosph::cases::shipped("uniform_stream").unwrap();
    // hydrostatic: c0 = 10 · 3.132 = 31.32, so |u| ≤ 3.132
    let cases = [
        (GOOD.replace("hydrostatic = true", "hydrostatic = true\nvelocity = [1e300, 0.0]"), "fluid[0].velocity"),
        (GOOD.replace("hydrostatic = true", "hydrostatic = true\nvelocity = [3.0, 1.0]"), "fluid[0].velocity"),
        (GOOD.replace("wall_condition = \"no_slip\"", "wall_condition = \"no_slip\"\nwall_velocity = { bottom = [5.0, 0.0] }"), "domain.wall_velocity.bottom"),
        (stream.replace("side = \"left\"\nvelocity = [1.0, 0.0]", "side = \"left\"\nvelocity = [2.0, 0.0]"), "open_boundary[0].velocity"),
    ];
    for (text, key) in cases {
        let e = err_of(&text);
        assert!(e.contains(&format!("`{key}`")) && e.contains("c0 ≥ 10·|u|"), "expected `{key}` and the rule, got: {e}");
    }
    let e = err_of(&GOOD.replace("hydrostatic = true", "hydrostatic = true\nvelocity = [0.0, 4.0]"));
    assert!(e.contains("c0 = 31.32") && e.contains("|u| ≤ 3.132") && e.contains("c0 ≥ 40"), "{e}");
    // at the limit it is accepted
    Case::parse(&GOOD.replace("hydrostatic = true", "hydrostatic = true\nvelocity = [3.132, 0.0]")).unwrap();
}

/// `numerics.dt`: positive, finite and within every limit the case decides; the error states
/// the limit and the largest stable dt.
#[test]
fn fixed_time_step_is_checked_against_the_limits() {
    let with_dt = |text: &str, dt: &str| text.replace("h_over_dx = 2.0", &format!("h_over_dx = 2.0\ndt = {dt}"));
    for dt in ["0.0", "-1.0", "nan", "inf"] {
        let e = err_of(&with_dt(GOOD, dt));
        assert!(e.contains("`numerics.dt`") && e.contains("positive"), "{dt}: {e}");
    }
    // hydrostatic: acoustic cfl h/(c0 + U) = 0.75 · 0.05/(31.32 + 3.132)
    let acoustic = 0.75 * 0.05 / (31.32 + 3.132);
    let e = err_of(&with_dt(GOOD, "1.0"));
    assert!(e.contains("`numerics.dt`") && e.contains("acoustic") && e.contains(&format!("a stable dt here is ≤ {acoustic:e}")), "{e}");
    let c = Case::parse(&with_dt(GOOD, &format!("{acoustic:e}"))).unwrap();
    assert_eq!(c.numerics.dt, Some(acoustic));
    // heat_disk: acoustic 0.25 · 0.1/0.1 = 0.25, thermal 0.125 h²/κ = 0.125 · 0.01/0.01 = 0.125
    let disk = thermosph::cases::shipped("heat_disk").unwrap();
    let e = err_of(&with_dt(disk, "0.2"));
    let stable: f64 = e.split("a stable dt here is ≤ ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!(e.contains("thermal 0.125 h²/κ") && (stable - 0.125).abs() < 1e-15, "{e}");
    Case::parse(&with_dt(disk, "0.125")).unwrap();
    // taylor_green: viscous 0.125 h²/ν = 0.125 · 0.04²/0.01 = 0.02 above acoustic 0.25 · 0.04/11;
    // with position Verlet the viscous limit is half that
    let tg = thermosph::cases::shipped("taylor_green").unwrap();
    let mut c = Case::parse(tg).unwrap();
    let lim = c.dt_limits();
    assert_eq!(lim.iter().map(|l| l.0).collect::<Vec<_>>(), ["acoustic cfl h/(c0 + U)", "viscous 0.125 h²/ν"]);
    assert_eq!(lim[1].1, 0.125 * 0.04 * 0.04 / 0.01);
    c.numerics.integrator = thermosph::case::TimeIntegration::PositionVerlet;
    let lim = c.dt_limits();
    assert_eq!(lim[1], ("viscous 0.0625 h²/ν (verlet)", 0.0625 * 0.04 * 0.04 / 0.01));
}

/// A fixed dt the case accepts but the flow outgrows stops the run with a diagnosis.
#[test]
fn fixed_time_step_above_a_limit_of_the_flow_stops() {
    let mut c = Case::parse(GOOD).unwrap();
    c.numerics.dt = Some(1.0); // past validation, as a run that outgrew it
    let mut s = thermosph::scene::Scene::new(&c).unwrap();
    let mut sc = thermosph::scheme::Scheme::new(&s);
    let e = thermosph::integrator::Integrator::default().prepare(&mut s, &mut sc).unwrap_err();
    assert!(e.contains("numerics.dt = 1 exceeds a stability limit") && e.contains("acoustic"), "{e}");
    // the largest dt `check` accepts is the one the run's own limits give at rest (heat_disk)
    let mut c = Case::parse(thermosph::cases::shipped("heat_disk").unwrap()).unwrap();
    let stable = c.dt_limits().iter().map(|l| l.1).fold(f64::INFINITY, f64::min);
    c.numerics.dt = Some(stable);
    c.validate().unwrap();
    let mut s = thermosph::scene::Scene::new(&c).unwrap();
    let mut sc = thermosph::scheme::Scheme::new(&s);
    assert_eq!(thermosph::integrator::Integrator::default().prepare(&mut s, &mut sc), Ok(stable));
}

#[test]
fn periodic_length_needs_three_grid_cells() {
    let tg = thermosph::cases::shipped("taylor_green").unwrap();
    // dx = 0.1: cells of 2h(1 + 0.1) = 0.44, two fit across 1.0
    let e = err_of(&tg.replace("dx = 0.02", "dx = 0.1"));
    assert!(e.contains("`domain.width`") && e.contains("shorter than 3 cells") && e.contains("use dx ≤"), "{e}");
    // the largest dx it states is accepted (3 cells of 0.44·dx/0.1 = 1.0)
    let dx = 1.0 / (3.0 * 2.0 * 2.0 * 1.1);
    let mut c = Case::parse(tg).unwrap();
    c.numerics.dx = dx * (1.0 - 1e-12);
    c.validate().unwrap();
    thermosph::scene::Scene::new(&c).unwrap();
}

#[test]
fn case_name_is_a_plain_file_name() {
    for name in ["../escape", "/tmp/abs", "a/b", "..", ".", "a\\\\b", " padded"] {
        let e = err_of(&GOOD.replace("name = \"hydrostatic\"", &format!("name = \"{name}\"")));
        assert!(e.contains("`case.name`") && e.contains("plain file name"), "{name}: {e}");
    }
    Case::parse(&GOOD.replace("name = \"hydrostatic\"", "name = \"tank-2.v3\"")).unwrap();
}

/// The size from areas over Δx² and ghost layers (hydrostatic: 2 × 1 m / 0.025² fluid, three
/// walls of 4 layers with corners), close to the scene's own counts; runs above the memory
/// limit are refused before anything is built, naming the key that sets the size.
#[test]
fn size_is_estimated_and_limited() {
    use thermosph::size::{Size, BYTES_PER_OUTPUT, BYTES_PER_PARTICLE};
    let c = Case::parse(GOOD).unwrap();
    let s = Size::of(&c);
    assert_eq!(s.fluid, 2.0 * 1.0 / (0.025 * 0.025));
    assert_eq!(s.ghosts, 2.0 * (48.0 + 8.0) * 4.0 + (80.0 + 8.0) * 4.0);
    assert_eq!(s.output_times, 63.0 + 2.0);
    for name in ["hydrostatic", "heat_disk", "uniform_stream", "dam_break_cylinder", "dam_break_cylinder_square", "heat_slab"] {
        let c = Case::parse(thermosph::cases::shipped(name).unwrap()).unwrap();
        let (est, scene) = (Size::of(&c), thermosph::scene::Scene::new(&c).unwrap());
        let (nf, ng) = (scene.fluid.len() as f64, scene.walls.len() as f64);
        assert!(est.particles() >= nf + ng && est.particles() <= 1.3 * (nf + ng), "{name}: estimated {est:?}, scene {nf} + {ng}");
    }
    let gb = 1e9;
    assert!(s.check(&c, 16.0 * gb).is_ok());
    let need = s.bytes();
    assert_eq!(need, s.particles() * BYTES_PER_PARTICLE + s.output_times * BYTES_PER_OUTPUT);
    assert!(s.check(&c, 2.0 * need).is_ok() && s.check(&c, 1.999 * need).is_err());
    let mut fine = c.clone();
    fine.numerics.dx = 1e-5;
    let e = Size::of(&fine).check(&fine, 16.0 * gb).unwrap_err().to_string();
    assert!(e.contains("`numerics.dx`") && e.contains("--allow-large") && e.contains("a dx of about"), "{e}");
    let mut dense = c.clone();
    dense.output.interval = 1e-12;
    let e = Size::of(&dense).check(&dense, 16.0 * gb).unwrap_err().to_string();
    assert!(e.contains("`output.interval`") && e.contains("output times") && e.contains("--allow-large"), "{e}");
    // the dx it names fits
    let e = Size::of(&fine).check(&fine, 16.0 * gb).unwrap_err();
    let dx: f64 = e.message.split("a dx of about ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    fine.numerics.dx = dx * 1.01;
    assert!(Size::of(&fine).check(&fine, 16.0 * gb).is_ok());
}

/// The command line: sizes far above any machine's memory, a negative or zero spacing, a zero
/// time step, are refused at once with exit code 2 and the key; `--allow-large` lets `check` pass.
#[test]
fn command_line_refuses_bad_sizes_and_steps() {
    let exe = env!("CARGO_BIN_EXE_thermosph");
    let dir = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| {
        let o = Command::new(exe).args(args).current_dir(dir.path()).output().unwrap();
        (o.status.code(), String::from_utf8_lossy(&o.stderr).to_string())
    };
    for (args, key) in [
        (&["run", "hydrostatic", "--dx", "1e-6", "--quiet"][..], "numerics.dx"),
        (&["run", "hydrostatic", "--dx", "-1", "--quiet"][..], "numerics.dx"),
        (&["run", "hydrostatic", "--t-end", "1e15", "--quiet"][..], "output.interval"),
        (&["run", "hydrostatic", "--t-end", "nan", "--quiet"][..], "output.t_end"),
    ] {
        let (code, msg) = run(args);
        assert_eq!(code, Some(2), "{args:?}: {msg}");
        assert!(msg.contains(&format!("`{key}`")), "{args:?}: {msg}");
    }
    assert!(!dir.path().join("out").exists(), "nothing is written for a refused run");
    let dense = dir.path().join("dense.toml");
    std::fs::write(&dense, GOOD.replace("interval = 0.1", "interval = 1e-12")).unwrap();
    let (code, msg) = run(&["check", dense.to_str().unwrap()]);
    assert_eq!(code, Some(2));
    assert!(msg.contains("`output.interval`") && msg.contains("--allow-large"), "{msg}");
    let (code, msg) = run(&["check", dense.to_str().unwrap(), "--allow-large"]);
    assert_eq!(code, Some(0), "{msg}");
    let zero = dir.path().join("zero.toml");
    std::fs::write(&zero, GOOD.replace("h_over_dx = 2.0", "h_over_dx = 2.0\ndt = 0.0")).unwrap();
    let (code, msg) = run(&["run", zero.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, Some(2));
    assert!(msg.contains("`numerics.dt`"), "{msg}");
    // a fixed dt is checked at the spacing the run uses: above the limit at the file's dx
    // (acoustic 9.1e-4 at Δx = 0.02), within it at --dx 0.05 (2.3e-3)
    let fixed = dir.path().join("fixed.toml");
    std::fs::write(&fixed, thermosph::cases::shipped("taylor_green").unwrap().replace("cfl = 0.25", "cfl = 0.25\ndt = 0.002")).unwrap();
    let (code, msg) = run(&["run", fixed.to_str().unwrap(), "--t-end", "0.004", "--quiet", "--out", "fixed_dx"]);
    assert_eq!(code, Some(2));
    assert!(msg.contains("`numerics.dt`") && msg.contains("command-line overrides"), "{msg}");
    let (code, msg) = run(&["run", fixed.to_str().unwrap(), "--dx", "0.05", "--t-end", "0.004", "--quiet", "--out", "fixed_dx"]);
    assert_eq!(code, Some(0), "{msg}");
    // --resume of a folder without a run
    std::fs::create_dir(dir.path().join("empty")).unwrap();
    let (code, msg) = run(&["run", "--resume", "empty", "--quiet"]);
    assert_eq!(code, Some(2));
    assert!(msg.contains("empty holds no run") && msg.contains("case.toml"), "{msg}");
}

#[test]
fn heated_strip_errors_name_the_key() {
    let good = thermosph::cases::shipped("heated_plate").unwrap();
    Case::parse(good).unwrap();
    let strip = "side = \"bottom\"\nfrom = 0.2\nto = 1.2";
    let cases = [
        (good.replace(strip, "side = \"left\"\nfrom = 0.2\nto = 1.2"), "domain.heated_strip[0].side", "has no wall"),
        (good.replace(strip, "side = \"bottom\"\nfrom = 1.2\nto = 0.2"), "domain.heated_strip[0]", "0 ≤ from < to ≤ 1.5"),
        (good.replace(strip, "side = \"bottom\"\nfrom = 0.2\nto = 1.6"), "domain.heated_strip[0]", "the wall's length"),
        (
            good.replace("temperature = 1000.0\n\n[[fluid]]", "temperature = 1000.0\n\n[[domain.heated_strip]]\nside = \"bottom\"\nfrom = 1.0\nto = 1.4\ntemperature = 900.0\n\n[[fluid]]"),
            "domain.heated_strip[1]",
            "overlaps domain.heated_strip[0]",
        ),
        (good.replace("wall_condition = \"free_slip\"", "wall_condition = \"free_slip\"\nwall_temperature = { bottom = 400.0 }"), "domain.heated_strip[0].side", "give either, not both"),
        (good.replace("to = 1.2\ntemperature = 1000.0", "to = 1.2\ntemperature = -5.0"), "domain.heated_strip[0].temperature", "above 0 K"),
        (good.replace(strip, &format!("{strip}\nwidth = 0.1")), "domain.heated_strip", "unknown field `width`"),
    ];
    for (text, key, what) in cases {
        let e = err_of(&text);
        assert!(e.contains(&format!("`{key}")) && e.contains(what), "expected `{key}` … {what}, got: {e}");
    }
    // heat off: a strip is a thermal input
    let cold = good.replace("heat = true", "heat = false").replace("cp = 4180.0\nconductivity = 2786.7\n", "").replace("temperature = 300.0\n", "");
    let e = err_of(&cold);
    assert!(e.contains("`physics.heat`") && e.contains("wall temperatures"), "{e}");
}
