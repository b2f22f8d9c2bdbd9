//! Wave theory for Spindrift.
//!
//! This crate owns everything about the *incident* waves of a wave–structure study, and
//! nothing about how they are simulated:
//!
//! - the linear dispersion relation ω² = g k tanh(kh) and phase/group speeds ([`dispersion`]);
//! - regular waves, linear (Airy) and Stokes second order ([`regular`]);
//! - any unidirectional sum of linear components with its full second-order
//!   (Sharma & Dean 1981) sum- and difference-frequency corrections ([`spectral`],
//!   transfer functions in [`second_order`]);
//! - the paper's focused wave groups (Gaussian amplitude spectrum, Yang et al. 2024
//!   Eq. 11–12) and its six Table 1 cases ([`focused`], [`paper_cases`]);
//! - kinematics above the still-water level ([`stretching`]);
//! - any of these long-crested fields written out as a flat sum of modes, for a consumer
//!   that evaluates it itself, such as the GPU inlet ([`modes`]);
//! - the paper-style inlet time series: η and u at a few heights in several vertical
//!   sections, parabolic in z, linear in time and x ([`timeseries`]);
//! - analytic reference loads on a vertical bottom-mounted surface-piercing cylinder:
//!   Morison and MacCamy–Fuchs ([`loads`], with the Bessel functions in [`bessel`]).
//!
//! Every model implements [`WaveModel`] (object-safe, `Send + Sync`), which is the only
//! thing a consumer needs to turn a wave into an SPH inflow or a reference load.
//!
//! What this crate must not know: SPH (particles, kernels, buffers, the inlet's own
//! trait), rapier or any multibody code, and scene files. `sph-core` defines the small
//! inflow trait it needs, and `scenarios` adapts a [`WaveModel`] to it. Keep it that way:
//! the crate has no dependencies at all.
//!
//! Conventions (all SI): x along the direction of propagation unless a heading is set,
//! z up, z = 0 at the still-water level (SWL), bed at z = −h. Phases are
//! ψ = k·(x cos β + y sin β) − ωt + φ, so a crest travels towards +x for β = 0.

pub mod bessel;
pub mod dispersion;
mod error;
pub mod focused;
pub mod loads;
mod model;
pub mod modes;
pub mod paper_cases;
mod profile;
pub mod quadrature;
pub mod regular;
pub mod second_order;
pub mod spectral;
pub mod stretching;
pub mod timeseries;

pub use error::WaveError;
pub use focused::{gaussian_spectrum, FocusedGroup, FocusedGroupBuilder, PAPER_SIGMA};
pub use loads::{Cylinder, DiffractionTransfer, MacCamyFuchs, Morison, MorisonLoad, SurfaceLimit};
pub use model::WaveModel;
pub use modes::{Mode, Modes};
pub use paper_cases::PaperCase;
pub use regular::RegularWave;
pub use spectral::{Component, DiagonalDifference, SpectralOptions, SpectralWave};
pub use stretching::Stretching;
pub use timeseries::{TimeSeriesError, TimeSeriesWave};

/// Default gravitational acceleration (m/s²). Every model takes its own `g` so that it can
/// match the SPH scene exactly; this is only the default (the value DualSPHysics uses).
pub const GRAVITY: f64 = 9.81;

/// Order of a wave theory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Order {
    /// Linear (Airy) theory.
    Linear,
    /// Second-order (Stokes / Sharma & Dean) theory.
    #[default]
    Second,
}
