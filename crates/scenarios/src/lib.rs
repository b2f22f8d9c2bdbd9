//! # scenarios
//!
//! Everything between a user and the solver: scene files (JSON) and their validation,
//! geometry → particles, building a `Model` and `State`, the run loop with its writer thread
//! (gauges, VTK, checkpoints, `summary.json`), the benchmark, comparisons with published data,
//! plots, and the `spindrift` command-line program.

// Index loops over vector components read like the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod bench;
pub mod bodies;
pub mod body_bands;
pub mod body_plot;
pub mod build;
pub mod builtin;
pub mod check;
pub mod checkpoint;
pub mod compare;
pub mod compare_pair;
pub mod compare_waves;
pub mod gauges;
pub mod geometry;
pub mod inflow;
pub mod plot;
pub mod profiles;
pub mod progress;
pub mod runner;
pub mod scene;
pub mod scene_open;
pub mod study;
pub mod summary;
pub mod validate;
pub mod validate_bodies;
pub mod validate_open;
pub mod vtk;
pub mod wall_support;
pub mod wave_analysis;
pub mod writer;
