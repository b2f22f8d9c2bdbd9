//! # sph-core
//!
//! The weakly compressible SPH fluid of Spindrift: particles (struct of arrays), the quintic
//! Wendland kernel, cell-range neighbour search, equations of state, continuity with density
//! diffusion, momentum with artificial (and optional laminar) viscosity, DBC and mDBC walls, the
//! symplectic predictor–corrector with a variable time step, an instability guard, and gauges.
//!
//! It knows nothing of rapier, scene files or wave theory: a [`Model`] is built by the caller
//! (the `scenarios` crate), and the changing [`State`] is advanced by [`step()`], written once
//! over the [`Compute`] seam. [`Cpu`] is its rayon implementation; it owns every buffer the
//! step needs, so the step loop never allocates and two simulations can share a process.
//!
//! Equations and conventions follow `shared/PHYSICS.md` (DualSPHysics v5 conventions).

// Index loops over vector components read like the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod bodies;
pub mod columns;
pub mod compute;
mod corrected;
pub mod cpu;
pub mod damping;
pub mod energy;
pub mod eos;
pub mod gauges;
pub mod grid;
pub mod guard;
pub mod interact;
pub mod isa;
pub mod kernel;
pub mod lanes;
pub mod mdbc;
pub mod model;
pub mod open;
pub mod particles;
pub mod profile;
pub mod rigid;
pub mod state;
pub mod step;
pub mod transducer;
#[cfg(target_arch = "x86_64")]
mod v16;
mod v8;
pub mod wall_law;

pub use bodies::{BodyFailure, BodyMotion, Stage};
pub use compute::{Compute, Forces};
pub use cpu::Cpu;
pub use damping::DampingZone;
pub use eos::Eos;
pub use gauges::{ElevationGauge, PointProbe};
pub use grid::Grid;
pub use guard::{Instability, InstabilityKind};
pub use isa::Isa;
pub use kernel::Wendland;
pub use model::{Aabb, Diffusion, Dim, Model, WallLaw, WallSlip, WallTreatment};
pub use open::{
    BufferPoint, Inflow, LevelControl, MassBalance, OpenBoundaries, OpenState, PointSums, Requests,
    Zone, ZoneReads,
};
pub use particles::{Kind, Particles};
pub use rigid::{BodyLoads, RigidLayout, RigidPose, RigidSlot};
pub use state::State;
pub use step::{step, StepReport};
pub use transducer::Transducer;
