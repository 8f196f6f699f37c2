//! The run driver: case → scene → time loop with outputs, health checks and a progress bar.

use crate::boundary::open::fluid_count;
use crate::case::Case;
use crate::cases;
use crate::checkpoint::{self, RunState};
use crate::diagnostics::{check_health, front_x, raise, totals, wake_statistics, At, CylinderCoefficients};
use crate::integrator::Integrator;
use crate::output::{FrameData, RunOutput};
use crate::scene::Scene;
use crate::scheme::Scheme;
use crate::summary::{EscapedMetrics, HeatMetrics, Metrics, Status, Summary};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

/// Angular bins of nu_local.csv (10° each).
const NU_BINS: usize = 36;

/// Reads a case from a TOML file path or the name of a shipped case.
pub fn load_case(arg: &str) -> Result<Case, String> {
    let case = load_case_unvalidated(arg)?;
    case.validate().map_err(|e| format!("{arg}: {e}"))?;
    Ok(case)
}

/// `load_case` without `Case::validate`, for a caller that overrides keys and validates after.
pub fn load_case_unvalidated(arg: &str) -> Result<Case, String> {
    let path = std::path::Path::new(arg);
    let text = if path.is_file() {
        std::fs::read_to_string(path).map_err(|e| format!("cannot read {arg}: {e}"))?
    } else if let Some(t) = cases::shipped(arg) {
        t.to_string()
    } else {
        let names: Vec<&str> = cases::SHIPPED.iter().map(|(n, _)| *n).collect();
        return Err(format!("no case file or shipped case named `{arg}` (shipped: {})", names.join(", ")));
    };
    Case::parse_unvalidated(&text).map_err(|e| format!("{arg}: {e}"))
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
    pub summary: Summary,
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
pub fn run_observed(case: &Case, opts: &RunOptions, observe: &mut Observer) -> Result<RunReport, String> {
    run_from(case, opts, Start::New, observe)
}

/// Runs a case from the state of the run in `dir` (its checkpoint, interpolated onto this case's
/// particles, module `remap`), from that state's time to `output.t_end`.
pub fn init_from(case: &Case, opts: &RunOptions, dir: &std::path::Path, observe: &mut Observer) -> Result<RunReport, String> {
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
pub fn resume(case: &Case, opts: &RunOptions, observe: &mut Observer) -> Result<RunReport, String> {
    let stored = std::fs::read_to_string(opts.out.join("case.toml")).map_err(|e| format!("cannot resume: no case.toml in {} ({e})", opts.out.display()))?;
    let stored = Case::parse(&stored).map_err(|e| format!("cannot resume: {}/case.toml: {e}", opts.out.display()))?;
    if !case.same_setup(&stored, false) {
        return Err(format!("cannot resume: the case differs from the run's case.toml in {} (only output.t_end may change)", opts.out.display()));
    }
    run_from(case, opts, Start::Resume, observe)
}

/// What a run calls at every output time (`run_observed`).
pub type Observer<'a> = dyn FnMut(&Scene, &Scheme) + Send + 'a;

fn run_from(case: &Case, opts: &RunOptions, start: Start, observe: &mut Observer) -> Result<RunReport, String> {
    // the run on a worker thread of the pool: each parallel loop it calls is then split among
    // the workers from inside the pool, not handed to it from outside and waited for
    rayon::scope(|_| {
        let mut run = Run::start(case, opts, start)?;
        let failure = run.time_loop(observe)?;
        run.finish(failure)
    })
}

/// What the rows of `series.csv` hold beyond the fixed columns, decided by the case once.
struct Columns {
    /// t* = t √(g/L).
    t_star_scale: Option<f64>,
    heat: bool,
    /// Reference temperature of `heat_content`: the coldest initial fluid temperature.
    t_ref: f64,
    t_bounds: (f64, f64),
    tank_heat: bool,
    coefficients: Option<CylinderCoefficients>,
    body: Vec<[String; 3]>,
    /// Start of the window of the wake statistics and of nu_local.csv.
    window_start: f64,
}

/// One run: its scene, scheme and integrator, its outputs and the state a checkpoint keeps,
/// from `start` through the time loop (`step`, `sample`, `checkpoint`) to `finish`.
struct Run<'a> {
    case: &'a Case,
    opts: &'a RunOptions,
    scene: Scene,
    scheme: Scheme,
    integ: Integrator,
    st: RunState,
    out: RunOutput,
    sched: Schedule,
    cols: Columns,
    /// Resumed: the checkpoint it resumed from is not written again.
    resuming: bool,
    /// Wall seconds before this segment, its start, and its first step.
    wall0: f64,
    clock: Instant,
    step0: u64,
    bar: Option<indicatif::ProgressBar>,
    last_line: Instant,
}

impl<'a> Run<'a> {
    /// The scene at the run's start: the case's initial state, the run's own checkpoint, or
    /// another run's state interpolated onto this case's particles.
    fn start(case: &'a Case, opts: &'a RunOptions, start: Start) -> Result<Run<'a>, String> {
        let mut scene = Scene::new(case)?;
        let mut scheme = Scheme::new(&scene);
        let mut integ = Integrator::default();
        let resuming = matches!(start, Start::Resume);
        let g = case.material.gravity;
        let t_ref = case.fluid.iter().filter_map(|b| b.temperature).fold(f64::INFINITY, f64::min);
        let (st, out) = if resuming { Self::resumed(case, opts, &mut scene, &mut scheme, &mut integ)? } else { Self::created(case, opts, start, &mut scene, t_ref)? };
        let mut sched = Schedule::new(case, st.t_start());
        // a resumed run writes the outputs from its checkpoint's time on again
        sched.next = sched.times.iter().position(|&(t, _)| t >= st.t - 1e-9 * case.output.interval).unwrap_or(sched.times.len());
        if resuming {
            out.write_case(&case.to_toml()).map_err(|e| e.to_string())?;
        }
        let cols = Columns {
            t_star_scale: case.output.t_star_length.map(|l| (g[0].hypot(g[1]) / l).sqrt()),
            heat: case.physics.heat,
            t_ref,
            t_bounds: case.temperature_bounds(),
            tank_heat: case.domain.wall_temperatures().next().is_some(),
            coefficients: CylinderCoefficients::of(case),
            body: (0..case.body.len()).map(|b| [format!("fx_{b}"), format!("fy_{b}"), format!("q_{b}")]).collect(),
            window_start: CylinderCoefficients::window_start(st.t_start(), case.output.t_end),
        };
        let (wall0, step0) = (st.wall_seconds, scene.step);
        Ok(Run {
            case,
            opts,
            scene,
            scheme,
            integ,
            st,
            out,
            sched,
            cols,
            resuming,
            wall0,
            clock: Instant::now(),
            step0,
            bar: progress_bar(opts.progress, case.output.t_end),
            last_line: Instant::now(),
        })
    }

    /// The state and outputs of the run in `opts.out`, from its last checkpoint.
    fn resumed(case: &Case, opts: &RunOptions, scene: &mut Scene, scheme: &mut Scheme, integ: &mut Integrator) -> Result<(RunState, RunOutput), String> {
        let (mut st, fluid) = checkpoint::read(&opts.out).map_err(|e| format!("cannot resume: {e}"))?;
        if fluid.temperature.is_some() != case.physics.heat {
            return Err("cannot resume: the checkpoint and the case disagree on heat".into());
        }
        Self::move_flux_window(case, &mut st)?;
        scene.fluid = fluid;
        scene.t = st.t;
        scene.step = st.step;
        scene.rebuild_fluid_grid()?;
        scheme.heat_integral = st.heat_integral.clone();
        scheme.phase_seconds = st.phase_seconds;
        scheme.lists.builds = st.list_builds;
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
        Ok((st, out))
    }

    /// A resume whose `t_end` moves the statistics window (its second half) from the one the
    /// checkpoint's local heat-flux sums (nu_local.csv) were taken for: sums that lie wholly
    /// before the new window are dropped; if the new window starts before the checkpoint, the
    /// sums cannot be redone for it, and the resume is refused before anything is written.
    fn move_flux_window(case: &Case, st: &mut RunState) -> Result<(), String> {
        let tol = 1e-9 * case.output.interval;
        let (t0, t) = (st.t_start(), st.t);
        let from = CylinderCoefficients::window_start(t0, case.output.t_end);
        if let Some(f) = st.flux_from.filter(|f| st.flux_rows > 0 && (f - from).abs() > tol) {
            if from < t - tol {
                return Err(format!(
                    "cannot resume to t_end = {}: its statistics window would start at t = {from}, before the checkpoint's t = {t}, and the local heat-flux sums of nu_local.csv, taken from t = {f}, cannot be redone for it; a t_end of at least {} starts the window at the checkpoint",
                    case.output.t_end,
                    2.0 * t - t0
                ));
            }
            st.flux_sum.clear();
            st.flux_rows = 0;
            st.flux_from = None;
        }
        Ok(())
    }

    /// A new run's outputs and start state (from the case, or from another run's state).
    fn created(case: &Case, opts: &RunOptions, start: Start, scene: &mut Scene, t_ref: f64) -> Result<(RunState, RunOutput), String> {
        let origin = match start {
            Start::From(dir) => {
                let canonical = |d: &std::path::Path| std::fs::canonicalize(d).ok();
                if canonical(dir).is_some_and(|d| canonical(&opts.out) == Some(d)) {
                    return Err(format!("cannot initialise from {}: it is the output directory (give another --out)", dir.display()));
                }
                Some(crate::remap::from_run(dir, case, scene)?)
            }
            _ => None,
        };
        let out = RunOutput::create(&opts.out, opts.overwrite)?;
        out.write_case(&case.to_toml()).map_err(|e| e.to_string())?;
        let tot0 = totals(scene);
        let st = RunState {
            t: scene.t,
            step: 0,
            n_fluid0: fluid_count(&scene.fluid),
            mass0: tot0.mass,
            energy0: tot0.kinetic_energy + tot0.potential_energy + tot0.elastic_energy,
            heat0: crate::diagnostics::heat(scene, t_ref).map(|h| h.content),
            max_rho_dev: 0.0,
            max_energy_rise: f64::NEG_INFINITY,
            max_penetration: 0.0,
            max_rho_dev_at: None,
            max_penetration_at: None,
            t_violation: 0.0,
            wall_seconds: 0.0,
            phase_seconds: [0.0; 5],
            list_builds: 0,
            wall_corrections: 0,
            heat_integral: Vec::new(),
            frames: Vec::new(),
            series_rows: 0,
            n: 0,
            with_temperature: case.physics.heat,
            open_mass: [0.0; 2],
            open_mt: Some([0.0; 2]),
            flux_sum: Vec::new(),
            flux_rows: 0,
            flux_from: None,
            escaped: scene.open_sides.as_ref().map(|o| o.escaped),
            initialised_from: origin,
        };
        Ok((st, out))
    }

    /// Steps from the start to `output.t_end`, with the output times' samples and checkpoints.
    /// Ok(Some(e)): the run went unstable (what it wrote is kept); Err: an output failed.
    fn time_loop(&mut self, observe: &mut Observer) -> Result<Option<String>, String> {
        let t_end = self.case.output.t_end;
        let ckpt_tol = 1e-9 * self.case.output.interval;
        loop {
            if let Some(&(tf, frame)) = self.sched.times.get(self.sched.next) {
                if (tf - self.scene.t).abs() <= ckpt_tol {
                    if let Some(e) = self.at_output_time(frame)? {
                        return Ok(Some(e));
                    }
                }
            }
            // a failure here still writes the row of an output time now (dt unknown: nan)
            let (dt, unstable) = match self.integ.prepare(&mut self.scene, &mut self.scheme) {
                Ok(dt) => (dt, None),
                Err(e) => (f64::NAN, Some(e)),
            };
            let t = self.scene.t;
            let tol = if dt.is_finite() { 1e-9 * dt } else { ckpt_tol };
            while self.sched.next < self.sched.times.len() && self.sched.times[self.sched.next].0 <= t + tol {
                let (_, frame) = self.sched.times[self.sched.next];
                self.sched.next += 1;
                let health = check_health(&self.scene);
                self.sample(dt)?;
                // the row of a failing state is kept (its frame is the failure's, written by finish)
                if let Some(e) = unstable.clone().or(health.err()) {
                    return Ok(Some(e));
                }
                if frame {
                    let fsf = self.case.physics.free_surface.then_some(&self.scheme.surface[..]);
                    self.out.write_frame(t, &FrameData { scene: &self.scene, free_surface: fsf }).map_err(|e| e.to_string())?;
                }
                observe(&self.scene, &self.scheme);
            }
            if unstable.is_some() {
                return Ok(unstable);
            }
            if t >= t_end - 1e-12 * t_end.max(1.0) {
                return Ok(None);
            }
            let next_out = self.sched.times.get(self.sched.next).map_or(t_end, |x| x.0);
            let mut dt = dt;
            if t + dt > next_out {
                dt = next_out - t;
            } else if t + 1.5 * dt > next_out {
                dt = 0.5 * (next_out - t); // avoid a sliver step before an output time
            }
            if let Err(e) = self.step(dt) {
                return Ok(Some(e));
            }
        }
    }

    /// At an output time, before the rates of the new step are evaluated: the buffers flushed
    /// (the state written has them, module `open`), and at a frame time the checkpoint.
    /// Ok(Some(e)): the state failed; Err: the checkpoint could not be written.
    fn at_output_time(&mut self, frame: bool) -> Result<Option<String>, String> {
        if let Some(ob) = &mut self.scene.open {
            match ob.pending(&self.scene.fluid) {
                Ok(true) => self.scheme.lists.invalidate(),
                Ok(false) => {}
                Err(e) => return Ok(Some(e)),
            }
        }
        if frame && !(self.resuming && self.scene.step == self.st.step) {
            if let Err(e) = self.scene.sort_fluid() {
                return Ok(Some(e));
            }
            self.scheme.lists.invalidate();
            self.checkpoint()?;
        }
        Ok(None)
    }

    /// Writes the checkpoint of the current state (module `checkpoint`).
    fn checkpoint(&mut self) -> Result<(), String> {
        let (st, scene, scheme) = (&mut self.st, &self.scene, &self.scheme);
        st.t = scene.t;
        st.step = scene.step;
        st.wall_seconds = self.wall0 + self.clock.elapsed().as_secs_f64();
        st.phase_seconds = scheme.phase_seconds;
        st.list_builds = scheme.lists.builds;
        st.wall_corrections = self.integ.wall_corrections;
        st.heat_integral = scheme.heat_integral.clone();
        st.frames = self.out.frames().to_vec();
        st.series_rows = self.out.rows();
        st.n = scene.fluid.len();
        st.escaped = scene.open_sides.as_ref().map(|o| o.escaped);
        if let Some(ob) = &scene.open {
            st.open_mass = [ob.mass_in, ob.mass_out];
            st.open_mt = (ob.mt_in.is_finite() && ob.mt_out.is_finite()).then_some([ob.mt_in, ob.mt_out]);
        }
        // the rows the checkpoint counts are on the disk before it is committed
        self.out.sync().map_err(|e| e.to_string())?;
        checkpoint::write(&self.opts.out, st, &scene.fluid).map_err(|e| format!("cannot write the checkpoint in {}: {e}", self.opts.out.display()))
    }

    /// One row of `series.csv` (SPEC §5), and the running extremes of the summary's metrics.
    fn sample(&mut self, dt: f64) -> Result<(), String> {
        let (scene, scheme, integ, st, c) = (&self.scene, &self.scheme, &self.integ, &mut self.st, &self.cols);
        let t = scene.t;
        // deepest at any step (the guard measures it), and at this output time
        raise(&mut st.max_penetration, &mut st.max_penetration_at, integ.max_penetration, || integ.max_penetration_at);
        let (deepest, depth) = crate::diagnostics::wall_penetration(scene);
        raise(&mut st.max_penetration, &mut st.max_penetration_at, depth, || Some(At::of(scene, deepest)));
        let tot = totals(scene);
        let rho0 = scene.eos.rho0;
        let (densest, rho_dev) = scene.fluid.rho.iter().map(|r| ((r - rho0) / rho0).abs()).enumerate().fold((0, 0.0), crate::diagnostics::first_max);
        raise(&mut st.max_rho_dev, &mut st.max_rho_dev_at, rho_dev, || Some(At::of(scene, densest)));
        // what left through open sides still counts (module boundary::escape)
        let escaped = scene.open_sides.as_ref().map(|o| o.escaped);
        let e = tot.kinetic_energy + tot.potential_energy + tot.elastic_energy + escaped.map_or(0.0, |x| x.energy);
        let e0 = st.energy0;
        st.max_energy_rise = st.max_energy_rise.max((e - e0) / e0.abs().max(f64::MIN_POSITIVE));
        let mut row: Vec<(&str, f64)> = vec![("t", t)];
        if let Some(s) = c.t_star_scale {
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
        if let Some(ks) = crate::diagnostics::interior_kernel_sum(scene, scheme) {
            row.push(("kernel_sum_interior", ks));
        }
        if c.heat {
            row.push(("dt_thermal", integ.last.thermal));
            if let Some(hc) = crate::diagnostics::heat(scene, c.t_ref) {
                row.extend([("heat_content", hc.content), ("t_mean", hc.mean), ("t_min", hc.min), ("t_max", hc.max)]);
            }
            // ∫ Σ q dt over bodies and heated tank walls: the heat balance's other side
            row.push(("heat_supplied", scheme.heat_integral.iter().sum()));
            if let Some((hin, hout)) = advected_heat(scene, c.t_ref) {
                row.extend([("heat_in", hin), ("heat_out", hout)]);
            }
        }
        for (names, l) in c.body.iter().zip(&scheme.body_loads) {
            row.push((&names[0], l.fx()));
            row.push((&names[1], l.fy()));
            if c.heat {
                row.push((&names[2], l.heat));
            }
        }
        if c.heat && c.tank_heat {
            row.push(("q_walls", scheme.body_loads[self.case.body.len()].heat));
        }
        if let Some(cc) = &c.coefficients {
            let l = &scheme.body_loads[0];
            row.extend([("cd", l.fx() / cc.force), ("cl", l.fy() / cc.force), ("cd_pressure", l.fx_pressure / cc.force), ("cd_viscous", l.fx_viscous / cc.force)]);
            if let Some(q) = cc.heat {
                row.push(("nu_mean", l.heat / q));
                if t >= c.window_start - 1e-9 * self.case.output.interval {
                    if let Ok(flux) = crate::diagnostics::surface_heat_flux(scene, scheme, 0, NU_BINS) {
                        st.flux_sum.resize(flux.len(), 0.0);
                        for (acc, (_, q)) in st.flux_sum.iter_mut().zip(&flux) {
                            *acc += q;
                        }
                        st.flux_rows += 1;
                        st.flux_from = Some(c.window_start);
                    }
                }
            }
        }
        if self.case.physics.free_surface {
            row.push(("front_x", front_x(scene)));
        }
        if let Some(ob) = &scene.open {
            row.extend([("mass_in", ob.mass_in), ("mass_out", ob.mass_out), ("n_fluid", fluid_count(&scene.fluid) as f64)]);
        }
        if let Some(e) = escaped {
            row.extend([("escaped_mass", e.mass), ("escaped_energy", e.energy), ("escaped_particles", e.particles as f64)]);
        }
        row.push(("steps", scene.step as f64));
        self.out.write_series(&row).map_err(|e| e.to_string())
    }

    /// One time step of `dt`, then the bound check, the periodic reordering and the progress.
    fn step(&mut self, dt: f64) -> Result<(), String> {
        self.integ.step(&mut self.scene, &mut self.scheme, dt)?;
        let (lo, hi) = self.cols.t_bounds;
        if let Some((tmin, tmax)) = crate::diagnostics::temperature_range(&self.scene) {
            self.st.t_violation = self.st.t_violation.max(lo - tmin).max(tmax - hi);
        }
        if self.scene.step.is_multiple_of(50) {
            self.scene.sort_fluid()?;
            self.scheme.lists.invalidate();
        }
        let (t, t_end, step) = (self.scene.t, self.case.output.t_end, self.scene.step);
        let rate = (step - self.step0) as f64 / self.clock.elapsed().as_secs_f64();
        if let Some(b) = &self.bar {
            b.set_position((1000.0 * t / t_end.max(1e-300)) as u64);
            b.set_message(format!("t = {t:.4e}, step {step}, {rate:.0} steps/s"));
        } else if self.opts.progress && self.last_line.elapsed().as_secs() >= 30 {
            self.last_line = Instant::now();
            eprintln!("t = {t:.4e} / {t_end:.4e}, step {step}, {rate:.0} steps/s");
        }
        Ok(())
    }

    /// The summary (and nu_local.csv), and at a failure the state as the last frame.
    fn finish(mut self, failure: Option<String>) -> Result<RunReport, String> {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
        let (scene, scheme, st, c) = (&self.scene, &self.scheme, &self.st, &self.cols);
        let wall = self.wall0 + self.clock.elapsed().as_secs_f64();
        let n_total = (scene.fluid.len() + scene.walls.len()) as f64;
        let tot = totals(scene);
        let wake = c.coefficients.as_ref().and_then(|cc| wake_statistics(self.out.series(), c.window_start, cc));
        let summary = Summary {
            case: self.case.case.name.clone(),
            dx: scene.dx,
            h: scene.kernel.h,
            c0: scene.eos.c0,
            particles: st.n_fluid0,
            wall_particles: scene.walls.len(),
            steps: scene.step,
            t_end: scene.t,
            wall_seconds: wall,
            particle_steps_per_second: if wall > 0.0 { n_total * scene.step as f64 / wall } else { 0.0 },
            threads: rayon::current_num_threads(),
            status: if failure.is_some() { Status::Unstable } else { Status::Ok },
            neighbour_list_builds: scheme.lists.builds,
            phase_seconds: scheme.phase_seconds.into(),
            metrics: Metrics {
                mass_change_relative: (tot.mass - st.mass0) / st.mass0,
                max_density_deviation: st.max_rho_dev,
                max_density_deviation_at: st.max_rho_dev_at,
                max_mechanical_energy_rise_relative: st.max_energy_rise.is_finite().then_some(st.max_energy_rise),
                max_wall_penetration_dx: st.max_penetration / scene.dx,
                max_wall_penetration_at: st.max_penetration_at,
                wall_velocity_corrections: self.integ.wall_corrections,
                escaped: scene.open_sides.as_ref().map(|os| {
                    let e = os.escaped;
                    EscapedMetrics { escaped_particles: e.particles, escaped_mass: e.mass, escaped_energy: e.energy, mass_balance_error_relative: (tot.mass + e.mass - st.mass0) / st.mass0 }
                }),
                heat: self.heat_metrics(),
                wake,
            },
            initialised_from: st.initialised_from.clone(),
            error: failure.clone(),
        };
        if let (Some(cc), Some(q), true) = (&c.coefficients, c.coefficients.as_ref().and_then(|cc| cc.heat), st.flux_rows > 0) {
            // Nu = q'' D/(k ΔT) and q = π k ΔT: Nu = q'' π D/q
            let scale = std::f64::consts::PI * cc.diameter / q / st.flux_rows as f64;
            let bw = 360.0 / NU_BINS as f64;
            let rows = st.flux_sum.iter().enumerate().map(|(k, s)| vec![(k as f64 + 0.5) * bw, s * scale]);
            self.out.write_table("nu_local.csv", &["theta_deg", "nu"], rows).map_err(|e| e.to_string())?;
        }
        if failure.is_some() {
            let fsf = self.case.physics.free_surface.then_some(&scheme.surface[..]);
            let _ = self.out.write_frame(scene.t, &FrameData { scene, free_surface: fsf.filter(|s| s.len() == scene.fluid.len()) });
        }
        self.out.write_summary(&summary).map_err(|e| e.to_string())?;
        match failure {
            Some(e) => Err(format!("{e}\n(outputs so far, and the state at the failure as the last frame, are in {})", self.opts.out.display())),
            None => Ok(RunReport { summary, out: self.opts.out.clone() }),
        }
    }

    /// The heat balance of the run (heat on): content change, heat supplied through walls and
    /// bodies, carried through the open boundaries and out through open sides.
    fn heat_metrics(&self) -> Option<HeatMetrics> {
        let (scene, st, c) = (&self.scene, &self.st, &self.cols);
        let (h0, h1) = (st.heat0?, crate::diagnostics::heat(scene, c.t_ref)?);
        let supplied: f64 = self.scheme.heat_integral.iter().sum();
        let advected = advected_heat(scene, c.t_ref);
        let (hin, mut hout) = advected.unwrap_or((0.0, 0.0));
        let escaped = match (&scene.open_sides, self.case.material.cp) {
            (Some(os), Some(cp)) => Some(cp * (os.escaped.mt - c.t_ref * os.escaped.mass)),
            _ => None,
        };
        hout += escaped.unwrap_or(0.0);
        let scale = supplied.abs().max(hin.abs()).max(hout.abs()).max(f64::MIN_POSITIVE);
        let err = (h1.content - h0 - supplied - hin + hout) / scale;
        Some(HeatMetrics {
            heat_content_change: h1.content - h0,
            heat_supplied: supplied,
            heat_advected_in: advected.map(|a| a.0),
            heat_advected_out: advected.map(|a| a.1),
            heat_escaped: escaped,
            heat_balance_error_relative: err.is_finite().then_some(err),
            temperature_bounds: [c.t_bounds.0, c.t_bounds.1],
            max_temperature_bound_violation: st.t_violation,
        })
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
