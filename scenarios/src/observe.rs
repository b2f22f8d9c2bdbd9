//! Observers: what a caller hands the run loop to watch it (a progress bar, plots at the end).
//! The loop steps the simulation and gives each observer what it asks for; it draws nothing.

use crate::outputs::Records;
use crate::simulation::Simulation;
use std::path::Path;

/// The run's counts so far, for progress reports.
#[derive(Clone, Copy, Debug)]
pub struct Progressed {
    /// Simulated time at the start of this segment and at its end.
    pub start: f64,
    pub end: f64,
    pub steps: u64,
    pub particle_steps: u128,
    /// Wall time of this segment so far (s).
    pub wall_s: f64,
}

/// What a run leaves for its observers at the end.
pub struct Ended<'a> {
    pub out: &'a Path,
    pub records: &'a Records,
}

pub trait Observer {
    /// After each accepted step.
    fn stepped(&mut self, _sim: &Simulation, _so_far: &Progressed) {}

    /// The run ended, finished or stopped; returns warnings for `summary.json`.
    fn ended(&mut self, _end: &Ended) -> Vec<String> {
        vec![]
    }
}
