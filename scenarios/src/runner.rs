//! The run loop: step the simulation until the end time; after each step the outputs take
//! what is due and the observers what they ask for; an instability stops the run cleanly with
//! the last good state kept.

use crate::build::Built;
use crate::checkpoint::{Counters, Saved};
use crate::observe::{Ended, Observer, Progressed};
use crate::outputs::{Outputs, Records};
use crate::simulation::Simulation;
use crate::summary::Summary;
use coupling::BodyRecord;
use sph_core::{Instability, State, StepReport};
use std::path::PathBuf;
use std::time::Instant;

pub use crate::outputs::Series;

pub struct RunOptions {
    pub out: PathBuf,
    /// Stop at this simulated time instead of the scene's end_time.
    pub until: Option<f64>,
    /// Write VTK particle files at the scene's interval.
    pub vtk: bool,
}

pub struct RunResult {
    pub summary: Summary,
    pub gauges: Vec<(String, Series)>,
    /// Each body's records at the gauge times.
    pub bodies: Vec<(String, Vec<BodyRecord>)>,
    pub state: State,
    pub instability: Option<Instability>,
}

#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error("output: {0}")]
    Io(#[from] std::io::Error),
    #[error(transparent)]
    Scene(#[from] crate::validate::SceneError),
    #[error("resume: {0}")]
    Resume(String),
}

/// Runs `built` (from its initial state, or from `resume`) until the end time.
pub fn run(built: Built, resume: Option<Saved>, opts: &RunOptions) -> Result<RunResult, RunError> {
    run_observed(built, resume, opts, &mut [])
}

/// [`run`] with a progress line on stderr where `show` (a bar on a terminal).
pub fn run_shown(
    built: Built,
    resume: Option<Saved>,
    opts: &RunOptions,
    show: bool,
) -> Result<RunResult, RunError> {
    let mut progress = crate::progress::Progress::new();
    let mut observers: Vec<&mut dyn Observer> = vec![];
    if show {
        observers.push(&mut progress);
    }
    run_observed(built, resume, opts, &mut observers)
}

/// [`run`] with observers that watch each step and the end of the run.
pub fn run_observed(
    mut built: Built,
    resume: Option<Saved>,
    opts: &RunOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<RunResult, RunError> {
    let mut sim = Simulation::of(&mut built)?;
    let resumed = resume.is_some();
    let notes = resume.as_ref().map_or(vec![], |s| s.notes.clone());
    let counters = match &resume {
        Some(saved) => {
            sim.restore(saved).map_err(RunError::Resume)?;
            saved.counters
        }
        None => Counters::default(),
    };
    let scene = &built.scene;
    let end = opts.until.unwrap_or(scene.end_time);
    std::fs::create_dir_all(&opts.out)?;
    if !resumed {
        std::fs::write(
            opts.out.join("scene.json"),
            serde_json::to_string_pretty(scene).expect("scene serialises"),
        )?;
    }
    let resume_at = resumed.then_some(sim.time());
    let mut outputs = Outputs::start(scene, &sim, &opts.out, opts.vtk, resume_at, counters)?;
    let mut stats = Stats::new(sim.time(), end, counters.wall_ms);
    if !resumed {
        outputs.emit(&mut sim, false, stats.wall_ms());
    }
    let mut instability = None;
    while sim.time() < end - 1e-12 {
        let n = sim.state().particles.len();
        match sim.step() {
            Ok(r) => stats.add(n, &r),
            Err(e) => {
                instability = Some(e);
                break;
            }
        }
        let last = sim.time() >= end - 1e-12;
        outputs.emit(&mut sim, last, stats.wall_ms());
        if outputs.stopped() {
            // The writer's error (a full disk, say) ends the run; `finish` returns it.
            break;
        }
        let so_far = stats.progressed();
        for o in observers.iter_mut() {
            o.stepped(&sim, &so_far);
        }
    }
    if instability.is_some() {
        // The state is the last good one (the start of the failed step): keep it.
        outputs.keep_last_good(&mut sim, stats.wall_ms());
    }
    let records = outputs.finish(&opts.out)?;
    let wall = stats.t0.elapsed().as_secs_f64();
    let ended = Ended {
        out: &opts.out,
        records: &records,
    };
    let mut warnings = notes;
    warnings.extend(observers.iter_mut().flat_map(|o| o.ended(&ended)));
    let summary = stats.summary(&built, &sim, &records, wall, warnings, instability.as_ref());
    std::fs::write(
        opts.out.join("summary.json"),
        serde_json::to_string_pretty(&summary).expect("summary serialises"),
    )?;
    let Records { gauges, bodies } = records;
    Ok(RunResult {
        summary,
        gauges,
        bodies,
        state: sim.into_state(),
        instability,
    })
}

/// Counts of one run segment, for progress and the summary.
struct Stats {
    t0: Instant,
    start_time: f64,
    end_time: f64,
    /// Wall time of earlier segments (ms), from the checkpoint resumed.
    wall_before_ms: u64,
    particle_steps: u128,
    pairs: u128,
    steps: u64,
    dt_min: f64,
    dt_max: f64,
}

impl Stats {
    fn new(start_time: f64, end_time: f64, wall_before_ms: u64) -> Self {
        Stats {
            t0: Instant::now(),
            start_time,
            end_time,
            wall_before_ms,
            particle_steps: 0,
            pairs: 0,
            steps: 0,
            dt_min: f64::INFINITY,
            dt_max: 0.0,
        }
    }

    fn add(&mut self, particles: usize, r: &StepReport) {
        self.steps += 1;
        self.particle_steps += particles as u128;
        self.pairs += r.pairs as u128;
        self.dt_min = self.dt_min.min(r.dt);
        self.dt_max = self.dt_max.max(r.dt);
    }

    /// The whole run's wall time (ms), earlier segments included.
    fn wall_ms(&self) -> u64 {
        self.wall_before_ms + self.t0.elapsed().as_millis() as u64
    }

    fn progressed(&self) -> Progressed {
        Progressed {
            start: self.start_time,
            end: self.end_time,
            steps: self.steps,
            particle_steps: self.particle_steps,
            wall_s: self.t0.elapsed().as_secs_f64(),
        }
    }

    fn summary(
        &self,
        built: &Built,
        sim: &Simulation,
        records: &Records,
        wall: f64,
        mut warnings: Vec<String>,
        instability: Option<&Instability>,
    ) -> Summary {
        let (scene, model, state) = (&built.scene, sim.model(), sim.state());
        warnings.extend(crate::advice::advice(scene));
        let thin = sim.bodies().map_or(vec![], |c| c.unwatched());
        if !thin.is_empty() && scene.coupling.energy_watch {
            warnings.push(format!(
                "the energy watch does not judge {}: thinner than the kernel's reach 2h = {:.4} m, \
                 so the water on both faces loads the same particles (a finer dp resolves it)",
                thin.join(", "),
                2.0 * model.h
            ));
        }
        if state.removed_out_of_domain > 0 {
            warnings.push(format!(
                "{} particles left the domain and were removed (first at t = {:.4} s)",
                state.removed_out_of_domain,
                state.first_removal_time.unwrap_or(f64::NAN)
            ));
        }
        Summary {
            scene: scene.name.clone(),
            program_version: env!("CARGO_PKG_VERSION").to_string(),
            backend: sim.backend(),
            dim: scene.dim,
            dp: model.dp,
            h: model.h,
            c0: model.c0(),
            particles_fluid_initial: built.n_fluid,
            particles_wall: built.n_wall,
            particles_final: state.particles.len(),
            start_time: self.start_time,
            end_time: state.time,
            steps: self.steps,
            steps_total: state.step,
            wall_time_s: wall,
            wall_time_total_s: wall + self.wall_before_ms as f64 * 1e-3,
            particle_steps_per_s: self.particle_steps as f64 / wall,
            interactions_per_s: self.pairs as f64 / wall,
            dt_min: self.dt_min,
            dt_max: self.dt_max,
            bytes_per_particle: sim.bytes_per_particle(),
            threads: rayon::current_num_threads(),
            removed_out_of_domain: state.removed_out_of_domain,
            open_boundaries: sim.open().map(|_| {
                crate::summary::OpenBalance::of(state, &crate::inflow::plane_names(scene))
            }),
            warnings,
            error: instability.map(|e| e.to_string()),
            bodies: records
                .bodies
                .iter()
                .enumerate()
                .map(|(k, (n, r))| crate::summary::BodySummary::of(n, k, r, sim.bodies()))
                .collect(),
        }
    }
}
