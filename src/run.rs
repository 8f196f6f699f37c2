//! The run driver: case → scene → time loop with outputs, health checks and a progress bar.

use crate::case::Case;
use crate::cases;
use crate::checkpoint::{self, RunState};
use crate::diagnostics::{check_health, front_x, totals};
use crate::integrator::Integrator;
use crate::output::{FrameData, RunOutput};
use crate::scene::Scene;
use crate::scheme::Scheme;
use serde_json::json;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

/// Angular bins of nu_local.csv (10° each).
const NU_BINS: usize = 36;

/// Reads a case from a TOML file path or the name of a shipped case.
pub fn load_case(arg: &str) -> Result<Case, String> {
    let path = std::path::Path::new(arg);
    let text = if path.is_file() {
        std::fs::read_to_string(path).map_err(|e| format!("cannot read {arg}: {e}"))?
    } else if let Some(t) = cases::shipped(arg) {
        t.to_string()
    } else {
        let names: Vec<&str> = cases::SHIPPED.iter().map(|(n, _)| *n).collect();
        return Err(format!("no case file or shipped case named `{arg}` (shipped: {})", names.join(", ")));
    };
    Case::parse(&text).map_err(|e| format!("{arg}: {e}"))
}

#[derive(Clone, Debug)]
pub struct RunOptions {
    pub out: PathBuf,
    pub progress: bool,
    /// A new run may replace the outputs of an earlier run in `out` (else it is refused).
    pub overwrite: bool,
}

/// What a finished run reports.
#[derive(Debug)]
pub struct RunReport {
    pub summary: serde_json::Value,
    pub out: PathBuf,
}

/// Output times from `t0` (the run's start, with a frame) on: series rows every `interval`,
/// frames every `frame_every` rows and at the listed frame times; all are hit exactly by the
/// time step.
struct Schedule {
    times: Vec<(f64, bool)>,
    next: usize,
}

impl Schedule {
    fn new(c: &Case, t0: f64) -> Schedule {
        let o = &c.output;
        let mut v: Vec<(f64, bool)> = Vec::new();
        let n = (o.t_end / o.interval + 1e-9).floor() as usize;
        for k in 0..=n {
            let frame = o.frame_every > 0 && k % o.frame_every as usize == 0;
            v.push((k as f64 * o.interval, frame || k == 0));
        }
        if o.t_end - n as f64 * o.interval > 1e-9 * o.interval {
            v.push((o.t_end, true));
        }
        if let Some(last) = v.last_mut() {
            last.1 = true;
        }
        let scale = match (o.frame_times_are_t_star, o.t_star_length) {
            (true, Some(l)) => (l / c.material.gravity[0].hypot(c.material.gravity[1])).sqrt(),
            _ => 1.0,
        };
        for &ft in &o.frame_times {
            let t = ft * scale;
            if t > o.t_end {
                continue;
            }
            match v.iter_mut().find(|(s, _)| (s - t).abs() < 1e-9 * o.interval.max(1e-300)) {
                Some(e) => e.1 = true,
                None => v.push((t, true)),
            }
        }
        v.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
        v.retain(|&(t, _)| t > t0 + 1e-9 * o.interval);
        v.insert(0, (t0, true));
        Schedule { times: v, next: 0 }
    }
}

/// Runs a case to `output.t_end`, writing into `opts.out`.
pub fn run(case: &Case, opts: &RunOptions) -> Result<RunReport, String> {
    run_observed(case, opts, &mut |_, _| {})
}

/// As `run`, calling `observe(scene, scheme)` at every output time (after the row is written):
/// validation tests compute their errors from the state itself.
pub fn run_observed(case: &Case, opts: &RunOptions, observe: &mut dyn FnMut(&Scene, &Scheme)) -> Result<RunReport, String> {
    run_from(case, opts, Start::New, observe)
}

/// Runs a case from the state of the run in `dir` (its checkpoint, interpolated onto this case's
/// particles, module `remap`), from that state's time to `output.t_end`.
pub fn init_from(case: &Case, opts: &RunOptions, dir: &std::path::Path, observe: &mut dyn FnMut(&Scene, &Scheme)) -> Result<RunReport, String> {
    run_from(case, opts, Start::From(dir), observe)
}

/// How a run starts: from the case's initial state, from its own checkpoint, or from another run.
#[derive(Clone, Copy)]
enum Start<'a> {
    New,
    Resume,
    From(&'a std::path::Path),
}

/// Continues the run in `opts.out` from its last checkpoint (module `checkpoint`) to
/// `case.output.t_end`. The case must be the run's own (`case.toml` there) up to `t_end`.
pub fn resume(case: &Case, opts: &RunOptions, observe: &mut dyn FnMut(&Scene, &Scheme)) -> Result<RunReport, String> {
    let stored = std::fs::read_to_string(opts.out.join("case.toml")).map_err(|e| format!("cannot resume: no case.toml in {} ({e})", opts.out.display()))?;
    let stored = Case::parse(&stored).map_err(|e| format!("cannot resume: {}/case.toml: {e}", opts.out.display()))?;
    if !case.same_setup(&stored, false) {
        return Err(format!("cannot resume: the case differs from the run's case.toml in {} (only output.t_end may change)", opts.out.display()));
    }
    run_from(case, opts, Start::Resume, observe)
}

fn run_from(case: &Case, opts: &RunOptions, start: Start, observe: &mut dyn FnMut(&Scene, &Scheme)) -> Result<RunReport, String> {
    let mut scene = Scene::new(case)?;
    let mut scheme = Scheme::new(&scene);
    let mut integ = Integrator::default();
    let resuming = matches!(start, Start::Resume);
    let t_end = case.output.t_end;
    let g = case.material.gravity;
    let t_star_scale = case.output.t_star_length.map(|l| (g[0].hypot(g[1]) / l).sqrt());
    let heat_cols = case.physics.heat;
    // reference temperature of heat_content: the coldest initial fluid temperature
    let t_ref = case.fluid.iter().filter_map(|b| b.temperature).fold(f64::INFINITY, f64::min);
    let t_bounds = crate::diagnostics::temperature_bounds(case);
    let (mut st, mut out) = if resuming {
        let (st, fluid) = checkpoint::read(&opts.out).map_err(|e| format!("cannot resume: {e}"))?;
        if fluid.temperature.is_some() != heat_cols {
            return Err("cannot resume: the checkpoint and the case disagree on heat".into());
        }
        scene.fluid = fluid;
        scene.t = st.t;
        scene.step = st.step;
        scene.rebuild_fluid_grid()?;
        scheme.heat_integral = st.heat_integral.clone();
        scheme.phase_seconds = st.phase_seconds;
        scheme.list_builds = st.list_builds;
        integ.wall_corrections = st.wall_corrections;
        if let (Some(os), Some(e)) = (&mut scene.open_sides, st.escaped) {
            os.escaped = e;
        }
        if let Some(ob) = &mut scene.open {
            [ob.mass_in, ob.mass_out] = st.open_mass;
            // a checkpoint from before the heat through the buffers was counted: unknown
            [ob.mt_in, ob.mt_out] = st.open_mt.unwrap_or([f64::NAN; 2]);
        }
        let out = RunOutput::reopen(&opts.out, st.frames.clone(), st.series_rows).map_err(|e| format!("cannot resume from {}: {e}", opts.out.display()))?;
        (st, out)
    } else {
        let origin = match start {
            Start::From(dir) => {
                let canonical = |d: &std::path::Path| std::fs::canonicalize(d).ok();
                if canonical(dir).is_some_and(|d| canonical(&opts.out) == Some(d)) {
                    return Err(format!("cannot initialise from {}: it is the output directory (give another --out)", dir.display()));
                }
                Some(crate::remap::from_run(dir, case, &mut scene)?)
            }
            _ => None,
        };
        let out = RunOutput::create(&opts.out, opts.overwrite)?;
        out.write_case(&case.to_toml()).map_err(|e| e.to_string())?;
        let tot0 = totals(&scene);
        let st = RunState {
            t: scene.t,
            step: 0,
            n_fluid0: crate::boundary::open::fluid_count(&scene.fluid),
            mass0: tot0.mass,
            energy0: tot0.kinetic_energy + tot0.potential_energy + tot0.elastic_energy,
            heat0: crate::diagnostics::heat(&scene, t_ref).map(|h| h.content),
            max_rho_dev: 0.0,
            max_energy_rise: f64::NEG_INFINITY,
            max_penetration: 0.0,
            t_violation: 0.0,
            wall_seconds: 0.0,
            phase_seconds: [0.0; 5],
            list_builds: 0,
            wall_corrections: 0,
            heat_integral: Vec::new(),
            frames: Vec::new(),
            series_rows: 0,
            n: 0,
            with_temperature: heat_cols,
            open_mass: [0.0; 2],
            open_mt: Some([0.0; 2]),
            flux_sum: Vec::new(),
            flux_rows: 0,
            escaped: scene.open_sides.as_ref().map(|o| o.escaped),
            initialised_from: origin,
        };
        (st, out)
    };
    let mut sched = Schedule::new(case, st.t_start());
    // a resumed run writes the outputs from its checkpoint's time on again
    sched.next = sched.times.iter().position(|&(t, _)| t >= st.t - 1e-9 * case.output.interval).unwrap_or(sched.times.len());
    let window_start = crate::diagnostics::CylinderCoefficients::window_start(st.t_start(), t_end);
    if resuming {
        out.write_case(&case.to_toml()).map_err(|e| e.to_string())?;
    }
    let e0 = st.energy0;
    let has_tank_heat = case.domain.wall_temperatures().next().is_some();
    let coefficients = crate::diagnostics::CylinderCoefficients::of(case);
    let body_cols: Vec<[String; 3]> = (0..case.body.len()).map(|b| [format!("fx_{b}"), format!("fy_{b}"), format!("q_{b}")]).collect();
    let wall0 = st.wall_seconds;
    let start = Instant::now();
    let step0 = scene.step; // a resumed run's rate counts this segment's steps only
    let bar = progress_bar(opts.progress, t_end);
    let mut last_line = Instant::now();
    let mut failure: Option<String> = None;
    let ckpt_tol = 1e-9 * case.output.interval;
    loop {
        if let Some(&(tf, frame)) = sched.times.get(sched.next) {
            let now = (tf - scene.t).abs() <= ckpt_tol;
            if let (true, Some(ob)) = (now, &mut scene.open) {
                // the state written at an output time has its buffers flushed (module open)
                match ob.pending(&scene.fluid) {
                    Ok(true) => scheme.invalidate_lists(),
                    Ok(false) => {}
                    Err(e) => {
                        failure = Some(e);
                        break;
                    }
                }
            }
            // a checkpoint at every frame time, before the rates of the new step are evaluated
            if now && frame && !(resuming && scene.step == st.step) {
                if let Err(e) = scene.sort_fluid() {
                    failure = Some(e);
                    break;
                }
                scheme.invalidate_lists();
                st.t = scene.t;
                st.step = scene.step;
                st.wall_seconds = wall0 + start.elapsed().as_secs_f64();
                st.phase_seconds = scheme.phase_seconds;
                st.list_builds = scheme.list_builds;
                st.wall_corrections = integ.wall_corrections;
                st.heat_integral = scheme.heat_integral.clone();
                st.frames = out.frames().to_vec();
                st.series_rows = out.rows();
                st.n = scene.fluid.len();
                st.escaped = scene.open_sides.as_ref().map(|o| o.escaped);
                if let Some(ob) = &scene.open {
                    st.open_mass = [ob.mass_in, ob.mass_out];
                    st.open_mt = (ob.mt_in.is_finite() && ob.mt_out.is_finite()).then_some([ob.mt_in, ob.mt_out]);
                }
                // the rows the checkpoint counts are on the disk before it is committed
                out.sync().map_err(|e| e.to_string())?;
                checkpoint::write(&opts.out, &st, &scene.fluid).map_err(|e| format!("cannot write the checkpoint in {}: {e}", opts.out.display()))?;
            }
        }
        // a failure here still writes the row of an output time now (dt unknown: nan)
        let (dt, unstable) = match integ.prepare(&mut scene, &mut scheme) {
            Ok(dt) => (dt, None),
            Err(e) => (f64::NAN, Some(e)),
        };
        let t = scene.t;
        let tol = if dt.is_finite() { 1e-9 * dt } else { ckpt_tol };
        while sched.next < sched.times.len() && sched.times[sched.next].0 <= t + tol {
            let (_, frame) = sched.times[sched.next];
            sched.next += 1;
            let health = check_health(&scene);
            // deepest at any step (the guard measures it), and at this output time
            st.max_penetration = st.max_penetration.max(integ.max_penetration).max(crate::diagnostics::wall_penetration(&scene).1);
            let tot = totals(&scene);
            let rho_dev = scene.fluid.rho.iter().map(|r| ((r - scene.eos.rho0) / scene.eos.rho0).abs()).fold(0.0, f64::max);
            st.max_rho_dev = st.max_rho_dev.max(rho_dev);
            // what left through open sides still counts (module boundary::escape)
            let escaped = scene.open_sides.as_ref().map(|o| o.escaped);
            let e = tot.kinetic_energy + tot.potential_energy + tot.elastic_energy + escaped.map_or(0.0, |x| x.energy);
            st.max_energy_rise = st.max_energy_rise.max((e - e0) / e0.abs().max(f64::MIN_POSITIVE));
            let mut row: Vec<(&str, f64)> = vec![("t", t)];
            if let Some(s) = t_star_scale {
                row.push(("t_star", t * s));
            }
            row.extend([
                ("kinetic_energy", tot.kinetic_energy),
                ("potential_energy", tot.potential_energy),
                ("elastic_energy", tot.elastic_energy),
                ("mass", tot.mass),
                ("max_speed", tot.max_speed),
                ("max_density_deviation", rho_dev),
                ("dt", dt),
                ("dt_acoustic", integ.last.acoustic),
                ("dt_viscous", integ.last.viscous),
                ("dt_force", integ.last.force),
            ]);
            if let Some(ks) = crate::diagnostics::interior_kernel_sum(&scene, &scheme) {
                row.push(("kernel_sum_interior", ks));
            }
            if heat_cols {
                row.push(("dt_thermal", integ.last.thermal));
                if let Some(hc) = crate::diagnostics::heat(&scene, t_ref) {
                    row.extend([("heat_content", hc.content), ("t_mean", hc.mean), ("t_min", hc.min), ("t_max", hc.max)]);
                }
                // ∫ Σ q dt over bodies and heated tank walls: the heat balance's other side
                row.push(("heat_supplied", scheme.heat_integral.iter().sum()));
                if let Some((hin, hout)) = advected_heat(&scene, t_ref) {
                    row.extend([("heat_in", hin), ("heat_out", hout)]);
                }
            }
            for (names, l) in body_cols.iter().zip(&scheme.body_loads) {
                row.push((&names[0], l.fx()));
                row.push((&names[1], l.fy()));
                if heat_cols {
                    row.push((&names[2], l.heat));
                }
            }
            if heat_cols && has_tank_heat {
                row.push(("q_walls", scheme.body_loads[case.body.len()].heat));
            }
            if let Some(c) = &coefficients {
                let l = &scheme.body_loads[0];
                row.extend([("cd", l.fx() / c.force), ("cl", l.fy() / c.force), ("cd_pressure", l.fx_pressure / c.force), ("cd_viscous", l.fx_viscous / c.force)]);
                if let Some(q) = c.heat {
                    row.push(("nu_mean", l.heat / q));
                    if t >= window_start - 1e-9 * case.output.interval {
                        if let Ok(flux) = crate::diagnostics::surface_heat_flux(&scene, &scheme, 0, NU_BINS) {
                            st.flux_sum.resize(flux.len(), 0.0);
                            for (acc, (_, q)) in st.flux_sum.iter_mut().zip(&flux) {
                                *acc += q;
                            }
                            st.flux_rows += 1;
                        }
                    }
                }
            }
            if case.physics.free_surface {
                row.push(("front_x", front_x(&scene)));
            }
            if let Some(ob) = &scene.open {
                row.extend([("mass_in", ob.mass_in), ("mass_out", ob.mass_out), ("n_fluid", crate::boundary::open::fluid_count(&scene.fluid) as f64)]);
            }
            if let Some(e) = escaped {
                row.extend([("escaped_mass", e.mass), ("escaped_energy", e.energy), ("escaped_particles", e.particles as f64)]);
            }
            row.push(("steps", scene.step as f64));
            out.write_series(&row).map_err(|e| e.to_string())?;
            // the row of a failing state is kept (its frame is the failure's, written below)
            if let Some(e) = unstable.clone().or(health.err()) {
                failure = Some(e);
                break;
            }
            if frame {
                let fsf = case.physics.free_surface.then_some(&scheme.surface[..]);
                out.write_frame(t, &FrameData { scene: &scene, free_surface: fsf }).map_err(|e| e.to_string())?;
            }
            observe(&scene, &scheme);
        }
        if let (None, Some(e)) = (&failure, unstable) {
            failure = Some(e);
        }
        if failure.is_some() || t >= t_end - 1e-12 * t_end.max(1.0) {
            break;
        }
        let next_out = sched.times.get(sched.next).map_or(t_end, |x| x.0);
        let mut dt = dt;
        if t + dt > next_out {
            dt = next_out - t;
        } else if t + 1.5 * dt > next_out {
            dt = 0.5 * (next_out - t); // avoid a sliver step before an output time
        }
        if let Err(e) = integ.step(&mut scene, &mut scheme, dt) {
            failure = Some(e);
            break;
        }
        if let Some((lo, hi)) = crate::diagnostics::temperature_range(&scene) {
            st.t_violation = st.t_violation.max(t_bounds.0 - lo).max(hi - t_bounds.1);
        }
        if scene.step % 50 == 0 {
            if let Err(e) = scene.sort_fluid() {
                failure = Some(e);
                break;
            }
            scheme.invalidate_lists();
        }
        if let Some(b) = &bar {
            b.set_position((1000.0 * scene.t / t_end.max(1e-300)) as u64);
            b.set_message(format!("t = {:.4e}, step {}, {:.0} steps/s", scene.t, scene.step, (scene.step - step0) as f64 / start.elapsed().as_secs_f64()));
        } else if opts.progress && last_line.elapsed().as_secs() >= 30 {
            last_line = Instant::now();
            eprintln!("t = {:.4e} / {:.4e}, step {}, {:.0} steps/s", scene.t, t_end, scene.step, (scene.step - step0) as f64 / start.elapsed().as_secs_f64());
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let wall = wall0 + start.elapsed().as_secs_f64();
    let n_total = (scene.fluid.len() + scene.walls.len()) as f64;
    let tot = totals(&scene);
    let n_fluid0 = st.n_fluid0;
    let mut summary = json!({
        "case": case.case.name,
        "dx": scene.dx,
        "h": scene.kernel.h,
        "c0": scene.eos.c0,
        "particles": n_fluid0,
        "wall_particles": scene.walls.len(),
        "steps": scene.step,
        "t_end": scene.t,
        "wall_seconds": wall,
        "particle_steps_per_second": if wall > 0.0 { n_total * scene.step as f64 / wall } else { 0.0 },
        "threads": rayon::current_num_threads(),
        "status": if failure.is_some() { "unstable" } else { "ok" },
        "neighbour_list_builds": scheme.list_builds,
        "phase_seconds": {
            "grid": scheme.phase_seconds[0],
            "ghosts": scheme.phase_seconds[1],
            "geometry": scheme.phase_seconds[2],
            "free_surface": scheme.phase_seconds[3],
            "rates": scheme.phase_seconds[4],
        },
        "metrics": {
            "mass_change_relative": (tot.mass - st.mass0) / st.mass0,
            "max_density_deviation": st.max_rho_dev,
            "max_mechanical_energy_rise_relative": st.max_energy_rise,
            "max_wall_penetration_dx": st.max_penetration / scene.dx,
            "wall_velocity_corrections": integ.wall_corrections,
        },
    });
    if let Some(o) = &st.initialised_from {
        summary["initialised_from"] = json!(o);
    }
    if let Some(os) = &scene.open_sides {
        let e = os.escaped;
        let m = &mut summary["metrics"];
        m["escaped_particles"] = json!(e.particles);
        m["escaped_mass"] = json!(e.mass);
        m["escaped_energy"] = json!(e.energy);
        // the fluid's mass plus what left through the open sides, against the start
        m["mass_balance_error_relative"] = json!((tot.mass + e.mass - st.mass0) / st.mass0);
    }
    if let (Some(h0), Some(h1)) = (st.heat0, crate::diagnostics::heat(&scene, t_ref)) {
        let supplied: f64 = scheme.heat_integral.iter().sum();
        let m = &mut summary["metrics"];
        m["heat_content_change"] = json!(h1.content - h0);
        m["heat_supplied"] = json!(supplied);
        // open boundaries: the heat carried in and out through the buffers closes the balance
        let advected = advected_heat(&scene, t_ref);
        if let Some((hin, hout)) = advected {
            m["heat_advected_in"] = json!(hin);
            m["heat_advected_out"] = json!(hout);
        }
        let (hin, mut hout) = advected.unwrap_or((0.0, 0.0));
        // open sides: the heat of the liquid that left through them
        if let (Some(os), Some(cp)) = (&scene.open_sides, case.material.cp) {
            let e = os.escaped;
            let q = cp * (e.mt - t_ref * e.mass);
            m["heat_escaped"] = json!(q);
            hout += q;
        }
        let scale = supplied.abs().max(hin.abs()).max(hout.abs()).max(f64::MIN_POSITIVE);
        let err = (h1.content - h0 - supplied - hin + hout) / scale;
        // null when the advected heat is unknown (a run resumed from an older checkpoint)
        m["heat_balance_error_relative"] = if err.is_finite() { json!(err) } else { serde_json::Value::Null };
        m["temperature_bounds"] = json!([t_bounds.0, t_bounds.1]);
        m["max_temperature_bound_violation"] = json!(st.t_violation);
    }
    if let Some(c) = &coefficients {
        let path = opts.out.join("series.csv");
        let series = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let stats = crate::diagnostics::wake_statistics(&series, window_start, c);
        let m = &mut summary["metrics"];
        for (k, v) in stats {
            m[k] = json!(v);
        }
        if let (Some(q), true) = (c.heat, st.flux_rows > 0) {
            // Nu = q'' D/(k ΔT) and q = π k ΔT: Nu = q'' π D/q
            let scale = std::f64::consts::PI * c.diameter / q / st.flux_rows as f64;
            let bw = 360.0 / NU_BINS as f64;
            let rows = st.flux_sum.iter().enumerate().map(|(k, s)| vec![(k as f64 + 0.5) * bw, s * scale]);
            out.write_table("nu_local.csv", &["theta_deg", "nu"], rows).map_err(|e| e.to_string())?;
        }
    }
    if let Some(e) = &failure {
        summary["error"] = json!(e);
        let fsf = case.physics.free_surface.then_some(&scheme.surface[..]);
        let _ = out.write_frame(scene.t, &FrameData { scene: &scene, free_surface: fsf.filter(|s| s.len() == scene.fluid.len()) });
    }
    out.write_summary(&summary).map_err(|e| e.to_string())?;
    match failure {
        Some(e) => Err(format!("{e}\n(outputs so far, and the state at the failure as the last frame, are in {})", opts.out.display())),
        None => Ok(RunReport { summary, out: opts.out.clone() }),
    }
}

/// Heat carried into and out of the domain through the open boundaries since the run (segment)
/// started, Σ m c_p (T − T_ref) of the crossings (the reference of `heat_content`).
fn advected_heat(scene: &Scene, t_ref: f64) -> Option<(f64, f64)> {
    let ob = scene.open.as_ref()?;
    let cp = scene.case.material.cp?;
    Some((cp * (ob.mt_in - t_ref * ob.mass_in), cp * (ob.mt_out - t_ref * ob.mass_out)))
}

fn progress_bar(on: bool, t_end: f64) -> Option<indicatif::ProgressBar> {
    if !on || !std::io::stderr().is_terminal() || t_end <= 0.0 {
        return None;
    }
    let b = indicatif::ProgressBar::new(1000);
    b.set_style(indicatif::ProgressStyle::with_template("{bar:40} {percent:>3}% ETA {eta} {msg}").unwrap());
    Some(b)
}
