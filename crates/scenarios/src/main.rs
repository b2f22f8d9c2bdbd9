//! The `spindrift` program.

use clap::{Parser, Subcommand};
use scenarios::{bench, build, builtin, check, checkpoint, compare, runner, validate};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "spindrift",
    version,
    about = "SPH wave loads on offshore structures"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Option<Cmd>,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run a scene (a JSON file or a built-in name); with none, the built-in default scene.
    Run {
        scene: Option<String>,
        /// Run directory (default: runs/<scene name>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        /// Re-resolve the scene at this particle spacing (m).
        #[arg(long, value_parser = spacing)]
        dp: Option<f64>,
        /// Stop at this simulated time (s) instead of the scene's end_time.
        #[arg(long)]
        until: Option<f64>,
        /// Continue the run in this directory from its last checkpoint.
        #[arg(long, conflicts_with_all = ["scene", "dp", "out"])]
        resume: Option<PathBuf>,
        /// Write no VTK particle files.
        #[arg(long)]
        no_vtk: bool,
    },
    /// Validate a scene and print particle counts, h, the first dt, memory and runtime estimates.
    Check {
        scene: String,
        #[arg(long, value_parser = spacing)]
        dp: Option<f64>,
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Throughput benchmark: the 3-D dam break with an obstacle, or with --2d the 2-D dam break.
    Bench {
        #[arg(long = "2d")]
        two_d: bool,
        /// The 2-D case with mDBC and 6 wall layers.
        #[arg(long)]
        mdbc: bool,
        #[arg(long)]
        steps: Option<u64>,
        #[arg(long, default_value_t = 20)]
        warmup: u64,
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Compare a finished run with published data and write errors and plots.
    Compare {
        /// Which reference: kleefsman (MARIN data) or waves (the inlet's own wave theory).
        case: String,
        run_dir: PathBuf,
        /// Folder with the reference tables.
        #[arg(long, default_value = "data/reference")]
        reference: PathBuf,
        /// waves: also compare the run gauge by gauge with another run of the same wave
        /// (3-D against 2-D, one dp against another), over the same window.
        #[arg(long)]
        against: Option<PathBuf>,
    },
    /// Several runs of a scene and what they say together.
    Study {
        #[command(subcommand)]
        what: StudyCmd,
    },
    /// List the built-in scenes.
    Scenes,
}

#[derive(Subcommand)]
enum StudyCmd {
    /// The paper's cases on the fixed and the hinged cylinder: peak force, crest, spectra and
    /// the hinge response against MacCamy–Fuchs, as a table and the paper's figures.
    Cylinder {
        /// Particle spacing (m; the periodic 0.5 m width allows up to 0.06).
        #[arg(long, value_parser = spacing)]
        dp: Option<f64>,
        /// Cases of Table 1, comma separated, or all.
        #[arg(long, value_delimiter = ',')]
        cases: Vec<String>,
        /// fixed, hinged or both.
        #[arg(long, default_value = "both")]
        model: String,
        /// Inlet position (m; the paper: -3). Closer is cheaper.
        #[arg(long, default_value_t = -3.0, allow_negative_numbers = true)]
        inlet: f64,
        /// Outlet position (m; the paper: 3); the damping zone runs from 0 to here.
        #[arg(long, default_value_t = 3.0)]
        outlet: f64,
        /// Simulated time before the linear focus (s; default from the inlet distance).
        #[arg(long)]
        lead: Option<f64>,
        /// Simulated time after the focus (s).
        #[arg(long, default_value_t = 1.5)]
        after: f64,
        /// Speed of sound as a multiple of sqrt(g h) (the paper scenes: 20; the quick one: 10).
        #[arg(long)]
        coefsound: Option<f64>,
        /// Artificial-viscosity coefficient alpha (the scenes and the paper: 0.001).
        #[arg(long)]
        alpha: Option<f64>,
        /// Drive the inlet from this time-series CSV (times in scene time) instead of the
        /// second-order group.
        #[arg(long)]
        timeseries: Option<String>,
        /// Focus each case's group first with this many corrections (`study focus` on the
        /// case's fixed flume at the same knobs, under <out>/focus-<case>/, reused when it
        /// is there), and run the models with the correction; 0: the plain group.
        #[arg(long, default_value_t = 0)]
        focus: usize,
        /// The focusing's step (`study focus --relax`): in 3-D a full step overshoots.
        #[arg(long, default_value_t = 1.0)]
        focus_relax: f64,
        /// Study directory (default: runs/cylinder-study).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Start no run: tabulate and plot the runs of these knobs that have finished.
        #[arg(long)]
        report_only: bool,
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Iterative focusing of a focused-group inlet: runs the scene, corrects each component's
    /// input amplitude and phase from the crest record at the focus, and repeats; writes the
    /// corrected scene (scene_focused.json) and a table of each run's crest and timing.
    Focus {
        scene: String,
        /// Particle spacing (m; default: the scene's).
        #[arg(long, value_parser = spacing)]
        dp: Option<f64>,
        /// Corrections after the first run (each costs one run).
        #[arg(long, default_value_t = 3)]
        iterations: usize,
        /// Half-width of the analysis window about the focus time (s); each run goes to
        /// t_f + window.
        #[arg(long, default_value_t = 2.5)]
        window: f64,
        /// Fraction of each measured correction applied (0 < relax <= 1; below 1 steadier
        /// where the full step overshoots).
        #[arg(long, default_value_t = 1.0)]
        relax: f64,
        /// Study directory (default: runs/<scene name>-focus).
        #[arg(long)]
        out: Option<PathBuf>,
        #[arg(long)]
        threads: Option<usize>,
    },
    /// One scene at several particle spacings: runtime, particles, peak body force and gauge
    /// maxima, each against the finest run, with a plot of accuracy against runtime.
    Resolution {
        scene: String,
        /// Particle spacings (m), comma separated, e.g. 0.04,0.03,0.02.
        #[arg(long, value_delimiter = ',', required = true, value_parser = spacing)]
        dp: Vec<f64>,
        /// Stop every run at this simulated time (s).
        #[arg(long)]
        until: Option<f64>,
        /// Study directory (default: runs/<scene name>-resolution).
        #[arg(long)]
        out: Option<PathBuf>,
        #[arg(long)]
        threads: Option<usize>,
    },
}

/// Every `--dp`: a positive, finite spacing in metres (clap names the flag and exits with 2).
fn spacing(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(d) if d > 0.0 && d.is_finite() => Ok(d),
        Ok(d) => Err(format!("{d} is not a positive spacing (m)")),
        Err(e) => Err(format!("{s:?} is not a number: {e}")),
    }
}

fn threads(n: Option<usize>) {
    if let Some(n) = n {
        // Fails only if a pool already exists, which cannot happen this early.
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build_global();
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let cmd = cli.cmd.unwrap_or(Cmd::Run {
        scene: None,
        out: None,
        threads: None,
        dp: None,
        until: None,
        resume: None,
        no_vtk: false,
    });
    match cmd {
        Cmd::Run {
            scene,
            out,
            threads: t,
            dp,
            until,
            resume,
            no_vtk,
        } => {
            threads(t);
            run(scene, out, dp, until, resume, no_vtk)
        }
        Cmd::Check {
            scene,
            dp,
            threads: t,
        } => {
            threads(t);
            match builtin::resolve(&scene).and_then(|s| build::build(&s, dp)) {
                Ok(b) => {
                    print!("{}", check::report(&b, rayon::current_num_threads()));
                    ExitCode::SUCCESS
                }
                Err(e) => fail(2, &e.to_string()),
            }
        }
        Cmd::Bench {
            two_d,
            mdbc,
            steps,
            warmup,
            threads: t,
        } => {
            threads(t);
            let case = match (two_d || mdbc, mdbc) {
                (_, true) => "bench-2d-mdbc",
                (true, false) => "bench-2d",
                _ => "bench-3d",
            };
            let steps = steps.unwrap_or(if case == "bench-3d" { 100 } else { 400 });
            match bench::bench(case, warmup, steps) {
                Ok(r) => {
                    r.print();
                    ExitCode::SUCCESS
                }
                Err(e) => fail(3, &e),
            }
        }
        Cmd::Compare {
            case,
            run_dir,
            reference,
            against,
        } => {
            if case == "waves" {
                let code = finish(
                    scenarios::compare_waves::analyse(&run_dir),
                    |r| print!("{}", scenarios::compare_waves::markdown(&r)),
                    &run_dir.join("compare"),
                );
                let Some(other) = against else {
                    return code;
                };
                if code != ExitCode::SUCCESS {
                    return code;
                }
                return finish(
                    scenarios::compare_pair::against(&run_dir, &other),
                    |rs| {
                        let name = |d: &PathBuf| d.display().to_string();
                        print!(
                            "\n{}",
                            scenarios::compare_pair::markdown(&name(&run_dir), &name(&other), &rs)
                        )
                    },
                    &run_dir.join("compare"),
                );
            }
            if against.is_some() {
                return fail(2, "compare: --against is for `compare waves` only");
            }
            if case != "kleefsman" {
                return fail(
                    2,
                    &format!("compare: case `{case}` unknown; allowed: kleefsman, waves"),
                );
            }
            finish(
                compare::kleefsman(&run_dir, &reference),
                |errs| {
                    for e in errs {
                        println!(
                            "{}: rmse {:.4}, rmse/peak {:.3}, peak {:.4} vs {:.4}",
                            e.gauge, e.rmse, e.nrmse, e.peak_sim, e.peak_ref
                        );
                    }
                },
                &run_dir.join("compare"),
            )
        }
        Cmd::Study {
            what:
                StudyCmd::Focus {
                    scene,
                    dp,
                    iterations,
                    window,
                    relax,
                    out,
                    threads: t,
                },
        } => {
            threads(t);
            let scene = match builtin::resolve(&scene) {
                Ok(s) => s,
                Err(e) => return fail(2, &e.to_string()),
            };
            let out =
                out.unwrap_or_else(|| PathBuf::from("runs").join(format!("{}-focus", scene.name)));
            let o = scenarios::study::focus::Options {
                dp,
                iterations,
                window,
                relax,
            };
            finish(
                scenarios::study::focus::study(&scene, &o, &out),
                |_| {},
                &out.join("focus.md"),
            )
        }
        Cmd::Study {
            what:
                StudyCmd::Resolution {
                    scene,
                    dp,
                    until,
                    out,
                    threads: t,
                },
        } => {
            threads(t);
            let scene = match builtin::resolve(&scene) {
                Ok(s) => s,
                Err(e) => return fail(2, &e.to_string()),
            };
            let out = out.unwrap_or_else(|| {
                PathBuf::from("runs").join(format!("{}-resolution", scene.name))
            });
            finish(
                scenarios::study::resolution::study(&scene, &dp, until, &out),
                |_| {},
                &out.join("resolution.md"),
            )
        }
        Cmd::Study {
            what:
                StudyCmd::Cylinder {
                    dp,
                    cases,
                    model,
                    inlet,
                    outlet,
                    lead,
                    after,
                    coefsound,
                    alpha,
                    timeseries,
                    focus,
                    focus_relax,
                    out,
                    report_only,
                    threads: t,
                },
        } => {
            threads(t);
            use scenarios::study::{cylinder, flume::Flume};
            let (cases, models) = match cylinder::parse_cases(&cases)
                .and_then(|c| Ok((c, cylinder::parse_models(&model)?)))
            {
                Ok(v) => v,
                Err(e) => return fail(2, &e),
            };
            let mut base = Flume::paper(cases[0], models[0]);
            base.inlet_x = inlet;
            base.outlet_x = outlet;
            base.lead = lead.unwrap_or_else(|| Flume::default_lead(inlet));
            base.after = after;
            base.coefsound = coefsound;
            base.alpha = alpha;
            base.dp = dp;
            base.timeseries = timeseries;
            let out = out.unwrap_or_else(|| PathBuf::from("runs/cylinder-study"));
            let result = cylinder::study(
                &base,
                &cases,
                &models,
                &out,
                report_only,
                focus,
                focus_relax,
            );
            finish(
                result,
                |rows| print!("{}", scenarios::study::cylinder_table::markdown(&rows)),
                &out.join("cylinder.md"),
            )
        }
        Cmd::Scenes => {
            for (name, _) in builtin::SCENES {
                println!("{name}");
            }
            ExitCode::SUCCESS
        }
    }
}

fn fail(code: u8, msg: &str) -> ExitCode {
    eprintln!("error: {msg}");
    ExitCode::from(code)
}

/// A command's end: its report and the path it wrote, or its error (exit status 1).
fn finish<T>(result: Result<T, String>, report: impl FnOnce(T), wrote: &Path) -> ExitCode {
    match result {
        Ok(r) => {
            report(r);
            println!("wrote {}", wrote.display());
            ExitCode::SUCCESS
        }
        Err(e) => fail(1, &e),
    }
}

fn run(
    scene: Option<String>,
    out: Option<PathBuf>,
    dp: Option<f64>,
    until: Option<f64>,
    resume: Option<PathBuf>,
    no_vtk: bool,
) -> ExitCode {
    let (built, resume_state, out) = if let Some(dir) = resume {
        let scene = match validate::load(&dir.join("scene.json")) {
            Ok(s) => s,
            Err(e) => return fail(2, &format!("resume: {e}")),
        };
        let Some(ck) = checkpoint::latest(&dir) else {
            return fail(
                2,
                &format!(
                    "resume: no checkpoint in {}",
                    dir.join("checkpoints").display()
                ),
            );
        };
        let bytes = match std::fs::read(&ck) {
            Ok(b) => b,
            Err(e) => return fail(1, &format!("resume: {}: {e}", ck.display())),
        };
        let st = match checkpoint::decode(&bytes) {
            Ok(s) => s,
            Err(e) => return fail(2, &format!("resume: {}: {e}", ck.display())),
        };
        match build::build(&scene, None) {
            Ok(b) => (b, Some(st), dir),
            Err(e) => return fail(2, &e.to_string()),
        }
    } else {
        let name = scene.unwrap_or_else(|| builtin::DEFAULT.to_string());
        let b = match builtin::resolve(&name).and_then(|s| build::build(&s, dp)) {
            Ok(b) => b,
            Err(e) => return fail(2, &e.to_string()),
        };
        let out = out.unwrap_or_else(|| PathBuf::from("runs").join(&b.scene.name));
        (b, None, out)
    };
    eprintln!(
        "spindrift: {} ({}-D, dp = {} m, {} particles) -> {}",
        built.scene.name,
        built.scene.dim,
        built.model.dp,
        built.state.particles.len(),
        out.display()
    );
    let opts = runner::RunOptions {
        out: out.clone(),
        until,
        vtk: !no_vtk,
        progress: true,
    };
    match runner::run(built, resume_state, &opts) {
        Ok(r) => {
            let s = &r.summary;
            eprintln!(
                "done: t = {:.4} s, {} steps, {:.1} s wall, {:.3e} particle-steps/s, {:.3e} interactions/s",
                s.end_time, s.steps, s.wall_time_s, s.particle_steps_per_s, s.interactions_per_s
            );
            for w in &s.warnings {
                eprintln!("warning: {w}");
            }
            match r.instability {
                Some(e) => fail(
                    3,
                    &format!(
                        "{e}\nthe last good state is in {}",
                        out.join("checkpoints").display()
                    ),
                ),
                None => ExitCode::SUCCESS,
            }
        }
        Err(e) => fail(1, &e.to_string()),
    }
}
