//! The seam to rigid bodies: what a step asks of whoever moves the body particles.
//!
//! sph-core computes the fluid's pull on every body particle ([`Kind::Body`](crate::Kind)) and
//! leaves the rest to an implementation of [`BodyMotion`] (the `coupling` crate, on `mbd`): sum
//! the loads per body, advance the bodies, put their particles where the bodies went. A scene with
//! no bodies passes none and pays nothing.

use crate::interact::Deriv;
use crate::model::Model;
use crate::particles::Particles;

/// Which half of the symplectic step is ending.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Loads at n; the bodies go from n to n + ½ (by dt/2).
    Predictor,
    /// Loads at n + ½; the bodies go from n to n + 1 (by dt), from the same start.
    Corrector,
}

/// Why the bodies stopped a run.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyFailure {
    pub body: String,
    /// What went wrong, with the numbers.
    pub what: String,
    pub cause: String,
    /// Where the body is (its centre of mass).
    pub position: [f64; 3],
    pub value: f64,
    pub limit: f64,
}

/// Moves the body particles of a run. The step calls, in order: [`advance`](Self::advance)
/// for the predictor and for the corrector, then [`finish`](Self::finish) once the fluid is
/// accepted, or [`rollback`](Self::rollback) when the step is refused.
pub trait BodyMotion {
    /// The largest time step the bodies allow (for example a fraction of the shortest natural
    /// period of a spring).
    fn dt_limit(&self) -> f64;

    /// mDBC mirror vectors by particle id: the model's, with body particles' turned with their
    /// bodies.
    fn ghosts(&self) -> &[[f32; 3]];

    /// Takes the loads of this stage from `deriv` (the fluid acceleration of each body particle,
    /// listed in `body_idx`) and moves those particles (position and velocity) to the stage's end.
    /// `t0` and `dt` are the step's start and length.
    #[allow(clippy::too_many_arguments)]
    fn advance(
        &mut self,
        stage: Stage,
        model: &Model,
        t0: f64,
        dt: f64,
        p: &mut Particles,
        body_idx: &[u32],
        deriv: &[Deriv],
    ) -> Result<(), BodyFailure>;

    /// The step is accepted at `time`; may still refuse it (energy that grew without input).
    fn finish(&mut self, model: &Model, time: f64, p: &Particles) -> Result<(), BodyFailure>;

    /// The step was refused: back to the state at its start.
    fn rollback(&mut self);
}
