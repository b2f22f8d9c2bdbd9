//! Rigid multibody dynamics for Spindrift, on rapier3d (double precision).
//!
//! # What this crate owns
//! - Bodies with exact mass properties ([`MassProps`]): mass, centre of mass and full inertia are
//!   given, never derived from collider density, because a coupled structure is specified by its
//!   mass and inertia (the paper's Eq. 16), not by a shape.
//! - A body graph ([`BodyGraph`]): bodies plus [`Element`]s, the plug-ins that hold, join, drive or
//!   load bodies. Shipped elements: [`Fixed`], [`Hinge`] (torsional spring and damper), [`Free`],
//!   [`Prescribed`] (kinematic motion from a function of time) and [`Mooring`] (a linear
//!   spring–damper line to a ground point).
//! - The coupling contract: per step the caller sets a [`Wrench`] per body, calls
//!   [`BodyGraph::step`], and reads [`BodyState`]s and [`JointState`]s back. [`Snapshot`]s let a
//!   predictor–corrector advance from the same state twice, bit for bit, and serialise for
//!   checkpoints.
//! - Natural-frequency helpers: composite inertia about an axis ([`composite`]), the stiffness for a
//!   target frequency and the frequency of a hinged body under gravity ([`frequency`]).
//!
//! # One coupled step
//! The fluid solver's symplectic scheme advances the bodies twice from the same state: by dt/2
//! under the loads at n (predictor), then by dt under the loads at n + ½ (corrector).
//! ```
//! use mbd::math::DVec3;
//! use mbd::{BodyGraph, BodySpec, GraphConfig, Hinge, Inertia, MassProps, Wrench};
//!
//! let mass = MassProps::new(28.6, DVec3::new(0.0, 0.0, -0.3), Inertia::diagonal(DVec3::new(3.0, 3.0, 0.1)));
//! let mut b = BodyGraph::builder(GraphConfig::default());
//! let cylinder = b.add_body(BodySpec::new("cylinder", mass))?;
//! let hinge = b.add(Hinge::new("hinge", cylinder, DVec3::new(0.0, 0.0, 0.345), DVec3::Y).spring(24_501.0, 0.0))?;
//! let mut graph = b.build();
//!
//! let dt = 1e-4;
//! let fluid = |t: f64| Wrench::new(DVec3::new(50.0 * t, 0.0, 0.0), DVec3::ZERO); // stands in for SPH
//! let start = graph.snapshot();
//! graph.set_wrench(cylinder, fluid(0.0));
//! graph.step(dt / 2.0)?;
//! let half = graph.body_state(cylinder); // move the boundary particles to n + ½ with this
//! graph.restore(&start)?;
//! graph.set_wrench(cylinder, fluid(0.5 * dt));
//! graph.step(dt)?;
//! let end = graph.body_state(cylinder); // pose and velocities at n + 1
//! let j = graph.joint_state(hinge).unwrap(); // hinge angle and reaction
//! assert!(half.position.is_finite() && end.linvel.is_finite() && j.angle.is_finite());
//! # Ok::<(), mbd::MbdError>(())
//! ```
//!
//! # What it must not know
//! Nothing of SPH, particles, fluids or scene files: loads arrive as plain force and torque, and
//! kinematics leave as plain poses and velocities. The `coupling` crate joins this crate to the
//! fluid; `scenarios` builds graphs from scene files.
//!
//! # Conventions
//! SI units; all positions, axes and vectors in the world frame unless a name says `local`.
//! Gravity is a vector ([`GraphConfig::gravity`]), by default −9.81 m/s² along z (z up, as the
//! paper's still-water level z = 0). Everything is `f64`: a hinged cylinder deflects by
//! milliradians, and its frequency is checked to 0.1%, which single precision would not resolve
//! over thousands of periods.

mod assembly;
mod body;
mod builder;
pub mod composite;
mod config;
mod contact;
mod context;
mod data;
mod element;
pub mod elements;
mod energy;
mod error;
pub mod frequency;
mod graph;
mod mass;
pub mod math;
mod snapshot;
mod state;
mod step;
mod view;
mod world;
mod wrench;

#[cfg(test)]
mod validation;

pub use assembly::Assembly;
pub use body::{BodyId, BodySpec};
pub use builder::GraphBuilder;
pub use config::GraphConfig;
pub use contact::{ContactMaterial, ContactShape, ContactSpec};
pub use context::{AfterStep, BeforeStep};
pub use data::SubstepStart;
pub use element::{Element, ElementId, Support};
pub use elements::{Fixed, Free, Hinge, Mooring, Motion, Prescribed, Sinusoid, SpringModel, Twist};
pub use energy::Energy;
pub use error::MbdError;
pub use graph::BodyGraph;
pub use mass::{Inertia, MassProps};
pub use snapshot::Snapshot;
pub use state::{BodyState, JointState};
pub use view::GraphView;
pub use wrench::Wrench;

/// The rapier build this crate runs on, for elements that need more than [`Assembly`] offers.
pub use rapier3d_f64 as rapier;
