//! The run loop: steps the simulation, samples gauges, hands outputs to the writer thread,
//! checkpoints, reports progress, and stops cleanly on an instability.

use crate::build::Built;
use crate::checkpoint::{self, Counters, Saved};
use crate::gauges;
use crate::progress::Progress;
use crate::summary::Summary;
use crate::vtk::Frame;
use crate::writer::{Msg, Writer};
use coupling::{BodyRecord, Coupler};
use sph_core::{step_with, BodyMotion, Instability, Kind, Scratch, State};
use std::path::PathBuf;
use std::time::Instant;

pub struct RunOptions {
    pub out: PathBuf,
    /// Stop at this simulated time instead of the scene's end_time.
    pub until: Option<f64>,
    /// Write VTK particle files at the scene's interval.
    pub vtk: bool,
    /// Print progress (a bar on a terminal, plain lines otherwise).
    pub progress: bool,
}

/// A gauge's samples: (time, values).
pub type Series = Vec<(f64, Vec<f64>)>;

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
    let mut coupler = crate::bodies::coupler(&built)?;
    let Built {
        scene,
        model,
        state: initial,
        n_fluid,
        n_wall,
        bodies: _,
        open,
    } = built;
    let resumed = resume.is_some();
    let saved = resume.unwrap_or(Saved {
        state: initial,
        counters: Counters::default(),
        bodies: None,
    });
    let (mut state, mut counters) = (saved.state, saved.counters);
    if let Some(c) = coupler.as_mut() {
        match (&saved.bodies, resumed) {
            (Some(b), true) => c.load(b).map_err(|e| RunError::Resume(e.to_string()))?,
            (None, true) => {
                return Err(RunError::Resume(
                    "the checkpoint holds no body state but the scene has bodies".into(),
                ))
            }
            _ => c.place(&mut state.particles),
        }
    }
    let body_names = coupler.as_ref().map_or(vec![], |c| c.names());
    let end = opts.until.unwrap_or(scene.end_time);
    std::fs::create_dir_all(&opts.out)?;
    if !resumed {
        std::fs::write(
            opts.out.join("scene.json"),
            serde_json::to_string_pretty(&scene).expect("scene serialises"),
        )?;
    }
    // Profiles are not time series: they go to their own files at the end.
    let in_series: Vec<bool> = scene
        .gauges
        .iter()
        .map(|g| !matches!(g, crate::scene::Gauge::Profile { .. }))
        .collect();
    let specs: Vec<(String, &'static str)> = scene
        .gauges
        .iter()
        .zip(&in_series)
        .filter(|g| *g.1)
        .map(|(g, _)| (g.name().to_string(), gauges::header(g)))
        .collect();
    let mut profiles = crate::profiles::Recorder::for_scene(&scene.gauges, model.dp);
    let body_files: Vec<(String, String)> = coupler.as_ref().map_or(vec![], |c| {
        let mut files = vec![];
        for (k, name) in body_names.iter().enumerate() {
            files.extend(body_outputs(c, k).map(|o| match o {
                BodyOutput::Record => (name.clone(), BodyRecord::HEADER.to_string()),
                BodyOutput::Bands(edges, _) => {
                    (format!("{name}_bands"), coupling::bands_header(edges))
                }
            }));
        }
        files
    });
    let writer = Writer::start(
        &opts.out,
        &specs,
        &body_files,
        resumed.then_some(state.time),
    )?;
    let mut series: Vec<(String, Series)> = specs.iter().map(|s| (s.0.clone(), vec![])).collect();
    let mut body_series: Vec<(String, Vec<BodyRecord>)> =
        body_names.iter().map(|n| (n.clone(), vec![])).collect();
    let mut scratch = Scratch::new(&model);
    let out = &scene.output;
    let (gi, vi, ci) = (
        out.gauge_interval,
        out.vtk_interval,
        out.checkpoint_interval,
    );

    let start_time = state.time;
    let t0 = Instant::now();
    let wall_before_ms = counters.wall_ms;
    let wall_ms_now = |t0: Instant| wall_before_ms + t0.elapsed().as_millis() as u64;
    let mut particle_steps = 0u128;
    let mut pairs = 0u128;
    let mut steps = 0u64;
    let (mut dt_min, mut dt_max) = (f64::INFINITY, 0.0f64);
    let mut progress = Progress::new(opts.progress, start_time, end);
    let mut instability = None;

    let mut emit = |state: &mut State,
                    scratch: &mut Scratch,
                    counters: &mut Counters,
                    coupler: Option<&Coupler>,
                    force_ckpt: bool| {
        if state.time >= counters.next_gauge as f64 * gi - 1e-12 {
            if let Some(c) = coupler {
                let recs = c.records(state.time);
                for (s, r) in body_series.iter_mut().zip(&recs) {
                    s.1.push(*r);
                }
                let mut rows = vec![];
                for (k, r) in recs.iter().enumerate() {
                    rows.extend(body_outputs(c, k).map(|o| match o {
                        BodyOutput::Record => r.csv_row(),
                        BodyOutput::Bands(_, forces) => coupling::bands_row(state.time, forces),
                    }));
                }
                writer.send(Msg::Bodies { rows });
            }
            scratch.ensure_sorted(state);
            let all: Vec<Vec<f64>> = scene
                .gauges
                .iter()
                .map(|g| gauges::sample(g, &model, &scratch.grid, state, open.as_ref()))
                .collect();
            for r in profiles.iter_mut() {
                r.sample(state.time, &all, &model, &scratch.grid, &state.particles);
            }
            let rows: Vec<Vec<f64>> = all
                .into_iter()
                .zip(&in_series)
                .filter(|r| *r.1)
                .map(|r| r.0)
                .collect();
            for (s, r) in series.iter_mut().zip(&rows) {
                s.1.push((state.time, r.clone()));
            }
            writer.send(Msg::Gauges {
                time: state.time,
                rows,
            });
            counters.next_gauge = (state.time / gi + 1e-9).floor() as u64 + 1;
        }
        if opts.vtk && vi > 0.0 && state.time >= counters.next_vtk as f64 * vi - 1e-12 {
            let index = counters.next_vtk;
            counters.next_vtk = (state.time / vi + 1e-9).floor() as u64 + 1;
            writer.send(Msg::Vtk {
                index,
                frame: Frame::capture(&model, state),
            });
        }
        let due = ci > 0.0
            && state.time >= counters.next_checkpoint as f64 * ci - 1e-12
            && state.time > 0.0;
        if due || force_ckpt {
            let index = counters.next_checkpoint.max(1);
            counters.next_checkpoint = if ci > 0.0 {
                (state.time / ci + 1e-9).floor() as u64 + 1
            } else {
                index + 1
            };
            counters.wall_ms = wall_ms_now(t0);
            let c = *counters;
            writer.send(Msg::Checkpoint {
                index,
                bytes: checkpoint::encode(state, c, coupler.map(|c| c.save())),
            });
        }
    };

    if !resumed {
        emit(
            &mut state,
            &mut scratch,
            &mut counters,
            coupler.as_ref(),
            false,
        );
    }
    while state.time < end - 1e-12 {
        let n = state.particles.len();
        let bodies = coupler.as_mut().map(|c| c as &mut dyn BodyMotion);
        let stepped = step_with(&model, &mut state, &mut scratch, bodies);
        if let (Ok(r), Some(ob)) = (&stepped, &open) {
            ob.after_step(&model, &mut state, &scratch, r.dt);
        }
        match stepped {
            Ok(r) => {
                steps += 1;
                particle_steps += n as u128;
                pairs += r.pairs as u128;
                dt_min = dt_min.min(r.dt);
                dt_max = dt_max.max(r.dt);
            }
            Err(e) => {
                instability = Some(e);
                break;
            }
        }
        let last = state.time >= end - 1e-12;
        emit(
            &mut state,
            &mut scratch,
            &mut counters,
            coupler.as_ref(),
            last,
        );
        progress.update(
            state.time,
            state.step,
            state.particles.len(),
            particle_steps,
            t0,
        );
    }
    if instability.is_some() {
        // The state is the last good one (the start of the failed step): keep it.
        counters.wall_ms = wall_ms_now(t0);
        let c = counters;
        writer.send(Msg::Checkpoint {
            index: c.next_checkpoint.max(1),
            bytes: checkpoint::encode(&state, c, coupler.as_ref().map(|c| c.save())),
        });
    }
    progress.finish();
    writer.finish()?;
    for r in &profiles {
        r.write(&opts.out)?;
    }
    let wall = t0.elapsed().as_secs_f64();
    let mut warnings = vec![];
    for (name, rec) in &body_series {
        if let Err(e) = crate::body_plot::write(&opts.out, name, rec) {
            warnings.push(format!("no force plot: {e}"));
        }
    }
    if state.removed_out_of_domain > 0 {
        warnings.push(format!(
            "{} particles left the domain and were removed (first at t = {:.4} s)",
            state.removed_out_of_domain,
            state.first_removal_time.unwrap_or(f64::NAN)
        ));
    }
    let summary = Summary {
        scene: scene.name.clone(),
        program_version: env!("CARGO_PKG_VERSION").to_string(),
        dim: scene.dim,
        dp: model.dp,
        h: model.h,
        c0: model.c0(),
        particles_fluid_initial: n_fluid,
        particles_wall: n_wall,
        particles_final: state.particles.len(),
        start_time,
        end_time: state.time,
        steps,
        steps_total: state.step,
        wall_time_s: wall,
        wall_time_total_s: wall + wall_before_ms as f64 * 1e-3,
        particle_steps_per_s: particle_steps as f64 / wall,
        interactions_per_s: pairs as f64 / wall,
        dt_min,
        dt_max,
        bytes_per_particle: scratch.bytes_per_particle(state.particles.len()),
        threads: rayon::current_num_threads(),
        removed_out_of_domain: state.removed_out_of_domain,
        open_boundaries: open
            .as_ref()
            .map(|_| crate::summary::OpenBalance::of(&state, &crate::inflow::plane_names(&scene))),
        warnings,
        error: instability.as_ref().map(|e| e.to_string()),
        bodies: body_series
            .iter()
            .map(|(n, r)| crate::summary::BodySummary::of(n, r, coupler.as_ref()))
            .collect(),
    };
    std::fs::write(
        opts.out.join("summary.json"),
        serde_json::to_string_pretty(&summary).expect("summary serialises"),
    )?;
    debug_assert!(
        state
            .particles
            .kind
            .iter()
            .filter(|k| **k == Kind::Wall)
            .count()
            == n_wall
    );
    Ok(RunResult {
        summary,
        gauges: series,
        bodies: body_series,
        state,
        instability,
    })
}

/// One of a body's output files.
enum BodyOutput<'a> {
    /// Its kinematics and loads (`bodies/NAME.csv`).
    Record,
    /// Its loads per band, with the band edges (`bodies/NAME_bands.csv`).
    Bands(&'a [f64], &'a [mbd::math::DVec3]),
}

/// Body `k`'s output files in the one order the writer's files and each row set share: the
/// record, then the bands where the body has any.
fn body_outputs(c: &Coupler, k: usize) -> impl Iterator<Item = BodyOutput<'_>> {
    let (edges, forces) = c.bands(k);
    std::iter::once(BodyOutput::Record)
        .chain((!edges.is_empty()).then_some(BodyOutput::Bands(edges, forces)))
}
