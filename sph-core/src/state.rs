//! Everything that changes during a run. A checkpoint is exactly a `State`.

use crate::particles::Particles;
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct State {
    pub time: f64,
    pub step: u64,
    /// The time step the next step will take (from the previous step's estimates).
    pub dt_next: f64,
    pub particles: Particles,
    /// Particles removed because they left the domain.
    pub removed_out_of_domain: u64,
    /// Simulated time at which the first particle left the domain.
    pub first_removal_time: Option<f64>,
    /// Open-boundary bookkeeping (row phases, ids, mass balance); empty without open
    /// boundaries.
    #[serde(default)]
    pub open: crate::open::OpenState,
}
