//! Energy of fluid and bodies, to stop a run whose energy grows with no work put in.
//!
//! An explicit fluid–body coupling is only conditionally stable: a body light against the
//! water it must push (its added mass), or a spring too stiff for dt, gains energy each step
//! from a phase lag of the loads. The fluid's mechanical energy (kinetic, potential and the
//! elastic energy of compression) plus the bodies' (kinetic, potential, springs) can only fall
//! in a closed tank (viscosity and damping zones remove energy) unless a prescribed body works
//! on the fluid, and that work is counted.

use serde::{Deserialize, Serialize};

/// Watches E(t) − E(0) − W_in(t), the energy gained that no prescribed body put in.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnergyWatch {
    /// Steps between checks (each costs one pass over the particles).
    pub every: u64,
    /// The run stops when the gain exceeds this (J; J/m in 2-D).
    pub tolerance: f64,
    /// Off where energy enters in a way the watch cannot count (an open-boundary inlet).
    pub enabled: bool,
    pub start: Option<f64>,
    /// Work done on the fluid by prescribed bodies since the start (J).
    pub work_in: f64,
    /// The largest gain seen so far (J), for the summary.
    pub max_gain: f64,
    steps: u64,
}

impl EnergyWatch {
    pub fn new(every: u64, tolerance: f64, enabled: bool) -> Self {
        EnergyWatch {
            every: every.max(1),
            tolerance,
            enabled,
            start: None,
            work_in: 0.0,
            max_gain: 0.0,
            steps: 0,
        }
    }

    /// True when this step is one the watch looks at.
    pub fn due(&mut self) -> bool {
        self.steps += 1;
        self.enabled && (self.start.is_none() || self.steps.is_multiple_of(self.every))
    }

    /// Records the energy now; returns the gain when it exceeds the tolerance.
    pub fn observe(&mut self, energy: f64) -> Option<f64> {
        let e0 = *self.start.get_or_insert(energy);
        let gain = energy - e0 - self.work_in;
        self.max_gain = self.max_gain.max(gain);
        (gain > self.tolerance).then_some(gain)
    }
}
