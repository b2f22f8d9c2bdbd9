//! The validation cases of Spindrift, each at two resolutions: the fast tier runs them from
//! `cargo test` (`tests/tests/fast_tier.rs`), the full tier from the `validate` program
//! (`src/bin/validate.rs`), which writes a report. Also the helpers they share: running a
//! scene into a scratch directory, and the dam-break surge-front comparison with the digitised
//! experiments.

pub mod bodies;
pub mod cases;
pub mod report;
pub mod suite;

pub use report::{Bound, CaseReport, Check, Tier};

use scenarios::build::build;
use scenarios::runner::{run_shown, RunOptions, RunResult, Series};
use scenarios::scene::Scene;
use scenarios::simulation::Simulation;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

static PROGRESS: AtomicBool = AtomicBool::new(false);
static RUN_ROOT: OnceLock<PathBuf> = OnceLock::new();

/// Runs print a progress line (the `validate` suite turns it on; tests keep their logs short).
pub fn set_progress(on: bool) {
    PROGRESS.store(on, Ordering::Relaxed);
}

pub fn progress() -> bool {
    PROGRESS.load(Ordering::Relaxed)
}

/// Where runs go: set once by the `validate` suite (its output folder), a temporary folder
/// per process otherwise.
pub fn set_run_root(dir: PathBuf) {
    let _ = RUN_ROOT.set(dir);
}

fn run_root() -> PathBuf {
    RUN_ROOT
        .get_or_init(|| {
            std::env::temp_dir().join(format!("spindrift-tests-{}", std::process::id()))
        })
        .clone()
}

/// The repository's reference data folder (copies of shared/reference, with their sources).
pub fn reference_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../data/reference")
}

/// A fresh scratch directory for one test run.
pub fn scratch_dir(tag: &str) -> PathBuf {
    let d = run_root().join(tag);
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Options for a run into a fresh scratch directory, without VTK or progress, to `until`.
pub fn scratch_options(tag: &str, until: f64) -> RunOptions {
    RunOptions {
        out: scratch_dir(tag),
        until: Some(until),
        vtk: false,
    }
}

pub fn builtin(name: &str) -> Scene {
    scenarios::validate::parse(scenarios::builtin::get(name).expect("built-in scene"))
        .expect("valid scene")
}

/// Runs a scene (optionally at another dp and to another end time) without VTK output.
pub fn run_scene(scene: &Scene, dp: Option<f64>, until: Option<f64>, tag: &str) -> RunResult {
    let b = build(scene, dp).expect("scene builds");
    let opts = RunOptions {
        out: scratch_dir(tag),
        until,
        vtk: false,
    };
    run_shown(b, None, &opts, progress()).expect("run completes its I/O")
}

/// As `run_scene`, also returning the run directory (for `compare waves` analyses).
pub fn run_scene_dir(
    scene: &Scene,
    dp: Option<f64>,
    until: Option<f64>,
    tag: &str,
) -> (RunResult, PathBuf) {
    let r = run_scene(scene, dp, until, tag);
    (r, run_root().join(tag))
}

pub fn series<'a>(r: &'a RunResult, name: &str) -> &'a Series {
    &r.gauges
        .iter()
        .find(|g| g.0 == name)
        .unwrap_or_else(|| panic!("gauge {name}"))
        .1
}

/// Error of a simulated surge front against a digitised experiment, for reference points
/// with T ≤ t_max: (mean |ΔZ|/Z, max |ΔZ|/Z, mean signed ΔZ/Z). `front` is (t, x_front) in
/// seconds and metres, `l` the column width.
pub fn front_error(front: &Series, l: f64, g: f64, file: &str, t_max: f64) -> (f64, f64, f64) {
    let rows = studies::compare::read_table(&reference_dir().join(file)).expect("reference table");
    let s = (2.0 * g / l).sqrt();
    let sim: Vec<(f64, f64)> = front.iter().map(|(t, v)| (t * s, v[0] / l)).collect();
    let mut errs = vec![];
    for r in rows.iter().filter(|r| r[0] <= t_max) {
        let z = studies::compare::interp(&sim, r[0])
            .expect("simulated front covers the reference window");
        errs.push((z - r[1]) / r[1]);
    }
    let n = errs.len() as f64;
    (
        errs.iter().map(|e| e.abs()).sum::<f64>() / n,
        errs.iter().fold(0.0f64, |m, e| m.max(e.abs())),
        errs.iter().sum::<f64>() / n,
    )
}

pub const KOSHIZUKA: &str = "dambreak_koshizuka_oka_1996_front.csv";
pub const MARTIN_MOYCE: &str = "dambreak_martin_moyce_1952_a2.25in_front.csv";

/// Outcome of one stability case: the simulated time reached and the instability, if any.
pub struct Survival {
    pub reached: f64,
    pub steps: u64,
    pub failure: Option<sph_core::Instability>,
    /// The state after the failure: must be the last good one (finite everywhere).
    pub state_finite: bool,
    /// Surge front Z = x/L at T = t√(2g/L) = 2 (Koshizuka & Oka measured 2.24), if reached.
    pub front_at_t2: Option<f64>,
}

/// Runs the dam-break column (L = 0.146 m) at `ratio` = L/dp with the given CFL, α and δ until
/// `until` seconds, stepping directly (no outputs).
pub fn dam_break_survival(ratio: f64, cfl: f64, alpha: f64, delta: f64, until: f64) -> Survival {
    dam_break_survival_c(ratio, cfl, alpha, delta, 20.0, until)
}

/// As `dam_break_survival`, with the speed-of-sound coefficient too (c0 = coefsound·√(gH)).
pub fn dam_break_survival_c(
    ratio: f64,
    cfl: f64,
    alpha: f64,
    delta: f64,
    coefsound: f64,
    until: f64,
) -> Survival {
    let mut scene = builtin("dambreak-column-2d");
    scene.physics.coefsound = coefsound;
    scene.physics.cfl = cfl;
    scene.physics.alpha = alpha;
    scene.physics.delta = delta;
    let mut b = build(&scene, Some(0.146 / ratio)).expect("scene builds");
    let dp = b.model.dp;
    let mut sim = Simulation::of(&mut b).expect("a scene without bodies");
    let mut failure = None;
    let l: f64 = 0.146;
    let t2 = 2.0 / (2.0 * 9.81 / l).sqrt();
    let mut front_at_t2 = None;
    while sim.time() < until {
        if let Err(e) = sim.step() {
            failure = Some(e);
            break;
        }
        if front_at_t2.is_none() && sim.time() >= t2 {
            sim.read_back();
            let p = &sim.state().particles;
            let x = (0..p.len())
                .filter(|&i| p.kind[i] == sph_core::Kind::Fluid)
                .map(|i| p.pos[i][0])
                .fold(f64::NEG_INFINITY, f64::max);
            front_at_t2 = Some((x + 0.5 * dp) / l);
        }
    }
    let state = sim.into_state();
    let p = &state.particles;
    let state_finite = p.pos.iter().all(|x| x.iter().all(|v| v.is_finite()))
        && p.vel.iter().all(|x| x.iter().all(|v| v.is_finite()))
        && p.rho.iter().all(|r| r.is_finite());
    Survival {
        reached: state.time,
        steps: state.step,
        failure,
        state_finite,
        front_at_t2,
    }
}
