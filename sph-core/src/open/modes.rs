//! An imposed inflow written out as a sum of long-crested modes, for a backend that evaluates
//! the buffer points' velocities itself (the GPU's inlet). sph-core only carries the data;
//! the scenarios crate fills it from a wave model (whose `modes` documentation gives the
//! formulas), and the backend sums it.

/// What a mode's depth profile does above the still-water level.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModeStretching {
    /// The profiles as they stand.
    None,
    /// Held at their z = 0 values.
    Vertical,
    /// First-order modes continued linearly from z = 0, second-order modes held there.
    Extrapolation,
    /// Wheeler's z' = h (z − η)/(h + η) at every depth.
    Wheeler,
}

/// One mode: u = U C(κ, z') cos ψ along the heading, w = U S(κ, z') sin ψ, with
/// ψ = κ(ξ − ξ_ref) − ω(t − t_ref) + φ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InflowMode {
    pub kappa: f64,
    pub omega: f64,
    pub phase: f64,
    pub velocity: f64,
    /// Second order (held at z = 0 above the still-water level by Vertical and Extrapolation).
    pub second: bool,
}

/// The velocity f(t) [Σ u dir + current, Σ u dir_y, Σ w] of an inflow, f the start-up ramp
/// (`open::ramp_factor`), z measured from the still-water level `swl`.
#[derive(Clone, Debug, PartialEq)]
pub struct InflowModes {
    pub swl: f64,
    pub depth: f64,
    /// (cos β, sin β) of the heading β.
    pub dir: [f64; 2],
    pub xi_ref: f64,
    pub reference_time: f64,
    pub stretching: ModeStretching,
    pub modes: Vec<InflowMode>,
    /// The ramp's duration (s).
    pub ramp: f64,
    /// A uniform current along +x (m/s), ramped with the waves.
    pub current: f64,
}

impl InflowModes {
    /// ψ − κ(ξ − ξ0) of every mode at time t: its phase at ξ0, reduced to [0, 2π) in f64 so
    /// that a consumer in f32 adds only κ times a short distance from ξ0.
    pub fn phases_at(&self, xi0: f64, t: f64) -> impl Iterator<Item = f64> + '_ {
        let tau = t - self.reference_time;
        self.modes.iter().map(move |m| {
            (m.kappa * (xi0 - self.xi_ref) - m.omega * tau + m.phase)
                .rem_euclid(std::f64::consts::TAU)
        })
    }
}
