//! The seam to rigid bodies: what a step asks of whoever moves the body particles.
//!
//! sph-core computes the fluid's pull on every body particle ([`Kind::Body`](crate::Kind)) and
//! hands the body particles, with those accelerations, to an implementation of [`BodyMotion`]
//! (the `coupling` crate, on `mbd`): it sums the loads per body, advances the bodies and puts
//! the particles where the bodies went. A scene with no bodies passes none and pays nothing.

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

/// The body particles of a run in the current particle order: what a body solver reads (id,
/// position, the fluid's acceleration on each) and writes (position and velocity). A
/// backend gathers them from its arrays and scatters the moved ones back.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BodyParticles {
    /// Where each one sits in the particle arrays.
    pub index: Vec<u32>,
    pub id: Vec<u32>,
    pub pos: Vec<[f64; 3]>,
    pub vel: Vec<[f32; 3]>,
    /// Acceleration the fluid exerts on each (m/s²); the load is the particle mass times it.
    pub ace: Vec<[f32; 3]>,
    /// Σ_b a_ab·(v_a − v_b) over each one's fluid neighbours b (W/kg): the particle mass times
    /// it is the power its pair forces create at the interface, what the body gains less what
    /// the fluid gives up (see [`Deriv::exchange`](crate::interact::Deriv::exchange)).
    pub exchange: Vec<f32>,
}

impl BodyParticles {
    pub fn len(&self) -> usize {
        self.id.len()
    }

    pub fn is_empty(&self) -> bool {
        self.id.is_empty()
    }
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

    /// Takes this stage's loads from the accelerations in `parts`, advances the bodies by the
    /// stage (dt is the whole step's length) and moves `parts` (position and velocity) with
    /// them.
    fn advance(
        &mut self,
        stage: Stage,
        dt: f64,
        parts: &mut BodyParticles,
    ) -> Result<(), BodyFailure>;

    /// The step is accepted at `time`; may still refuse it (energy made at a fluid–body
    /// interface).
    fn finish(&mut self, time: f64) -> Result<(), BodyFailure>;

    /// The step was refused: back to the state at its start.
    fn rollback(&mut self);
}
