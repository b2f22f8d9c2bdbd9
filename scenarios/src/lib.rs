//! # scenarios
//!
//! Scene files (JSON) and their validation, geometry → particles, building a `Model` and
//! `State`, and the run: a `Simulation` stepped until the end time while observers (gauges, the
//! writer thread with VTK, checkpoints and `summary.json`, progress) read it at their output
//! times. Also the throughput benchmark and the cost estimate of `spindrift check`.

// Index loops over vector components read like the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod advice;
pub mod backend;
pub mod bench;
pub mod bodies;
pub mod build;
pub mod builtin;
pub mod check;
pub mod checkpoint;
mod contact;
pub mod estimate;
pub mod gauges;
pub mod geometry;
pub mod inflow;
pub mod joints;
pub mod lowpass;
pub mod mesh;
pub mod observe;
pub mod outputs;
pub mod profiles;
pub mod progress;
pub mod runner;
pub mod scene;
pub mod scene_open;
pub mod simulation;
pub mod summary;
pub mod validate;
pub mod validate_bodies;
mod validate_mesh;
pub mod validate_open;
pub mod vtk;
pub mod wall_support;
pub mod writer;
