//! Command line: `run`, `check`, `list` (SPEC §5).

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;
use thermosph::{cases, run};

#[derive(Parser)]
#[command(name = "thermosph", version, about = "2D δ-SPH for non-isothermal liquid flows past heated obstacles")]
struct Cli {
    #[command(subcommand)]
    cmd: Option<Cmd>,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run a case (a TOML file or the name of a shipped case), or continue one with --resume.
    #[command(allow_negative_numbers = true)]
    Run {
        /// The case; with --resume it may be left out (the run's case.toml is used).
        #[arg(required_unless_present = "resume")]
        case: Option<String>,
        /// Continue the run in DIR from its last checkpoint (written at every frame time), to
        /// the case's t_end or --t-end; outputs after the checkpoint are written again.
        #[arg(long, value_name = "DIR", conflicts_with = "out")]
        resume: Option<PathBuf>,
        /// Start from the state of the run in DIR (same case but for numerics.dx and the
        /// [output] section): its checkpoint interpolated onto this run's particles, the clock at
        /// its time.
        #[arg(long, value_name = "DIR", conflicts_with = "resume")]
        init_from: Option<PathBuf>,
        /// Output directory (default: out/<case name>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Particle spacing, overriding numerics.dx.
        #[arg(long)]
        dx: Option<f64>,
        /// End time, overriding output.t_end.
        #[arg(long)]
        t_end: Option<f64>,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        /// No progress output.
        #[arg(long)]
        quiet: bool,
        /// Replace the outputs of an earlier run in the output directory.
        #[arg(long, conflicts_with = "resume")]
        overwrite: bool,
        /// Run even when the particles and output times would need more than half the
        /// machine's memory.
        #[arg(long)]
        allow_large: bool,
    },
    /// Validate a case and say what is wrong, naming the key; also its size (particles,
    /// output times, memory) against the machine's memory.
    Check {
        case: String,
        /// Accept a case that would need more than half the machine's memory.
        #[arg(long)]
        allow_large: bool,
    },
    /// List the shipped cases.
    List,
}

/// The case's size, held to the machine's memory unless `allow_large`.
fn sized(c: &thermosph::case::Case, allow_large: bool) -> Result<thermosph::size::Size, String> {
    if allow_large {
        Ok(thermosph::size::Size::of(c))
    } else {
        thermosph::size::check(c).map_err(|e| e.to_string())
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let cmd = cli.cmd.unwrap_or(Cmd::Run {
        case: Some(cases::DEFAULT.into()),
        resume: None,
        init_from: None,
        out: None,
        dx: None,
        t_end: None,
        threads: None,
        quiet: false,
        overwrite: false,
        allow_large: false,
    });
    match cmd {
        Cmd::List => {
            for (name, text) in cases::SHIPPED {
                let desc = thermosph::case::Case::parse(text).map(|c| c.case.description).unwrap_or_default();
                let first = desc.lines().next().unwrap_or("");
                println!("{name:<28} {first}");
            }
            ExitCode::SUCCESS
        }
        Cmd::Check { case, allow_large } => match run::load_case(&case).and_then(|c| sized(&c, allow_large).map(|s| (c, s)).map_err(|e| format!("{case}: {e}"))) {
            Ok((c, s)) => {
                println!(
                    "{case}: valid ({} fluid block(s), {} body(ies), dx = {}, h = {}, c0 = {}; about {:.0} particles ({:.0} fluid + {:.0} ghosts), {:.0} output times, {:.3} GB)",
                    c.fluid.len(),
                    c.body.len(),
                    c.numerics.dx,
                    c.h(),
                    c.c0(),
                    s.particles(),
                    s.fluid,
                    s.ghosts,
                    s.output_times,
                    s.bytes() / 1e9
                );
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::from(2)
            }
        },
        Cmd::Run { case, resume, init_from, out, dx, t_end, threads, quiet, overwrite, allow_large } => {
            if let Some(n) = threads {
                if n == 0 {
                    eprintln!("error: --threads must be at least 1");
                    return ExitCode::from(2);
                }
                rayon::ThreadPoolBuilder::new().num_threads(n).build_global().expect("thread pool set once");
            }
            let case = match (&case, &resume) {
                (Some(c), _) => c.clone(),
                (None, Some(dir)) => {
                    let stored = dir.join("case.toml");
                    if !stored.is_file() {
                        eprintln!("error: cannot resume: {} holds no run (no case.toml; a run writes it when it starts)", dir.display());
                        return ExitCode::from(2);
                    }
                    stored.display().to_string()
                }
                (None, None) => unreachable!("clap requires one"),
            };
            // validated once, after the overrides (a fixed dt is checked at the --dx it runs at)
            let mut c = match run::load_case_unvalidated(&case) {
                Ok(c) => c,
                Err(e) => {
                    eprintln!("error: {e}");
                    return ExitCode::from(2);
                }
            };
            if let Some(dx) = dx {
                c.numerics.dx = dx;
            }
            if let Some(t) = t_end {
                c.output.t_end = t;
            }
            let overridden = dx.is_some() || t_end.is_some();
            if let Err(e) = c.validate().map_err(|e| e.to_string()).and_then(|_| sized(&c, allow_large).map(|_| ())) {
                let with = if overridden { " with the command-line overrides" } else { "" };
                eprintln!("error: {case}{with}: {e}");
                return ExitCode::from(2);
            }
            let result = match (resume, init_from) {
                (Some(dir), _) => run::resume(&c, &run::RunOptions { out: dir, progress: !quiet, overwrite: false }, &mut |_, _| {}),
                (None, src) => {
                    let opts = run::RunOptions { out: out.unwrap_or_else(|| PathBuf::from("out").join(&c.case.name)), progress: !quiet, overwrite };
                    match src {
                        Some(src) => run::init_from(&c, &opts, &src, &mut |_, _| {}),
                        None => run::run(&c, &opts),
                    }
                }
            };
            match result {
                Ok(r) => {
                    let s = &r.summary;
                    println!(
                        "{}: {} fluid + {} wall particles, {} steps to t = {:.6}, {:.1} s, {:.3e} particle-steps/s on {} threads → {}",
                        s.case,
                        s.particles,
                        s.wall_particles,
                        s.steps,
                        s.t_end,
                        s.wall_seconds,
                        s.particle_steps_per_second,
                        s.threads,
                        r.out.display()
                    );
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("error: {e}");
                    ExitCode::from(1)
                }
            }
        }
    }
}
