//! What a checkpoint must keep of the open boundaries, and the particle balance.

use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OpenState {
    /// Per zone, per row: the lattice phase s ∈ [0, dp) (see the module documentation).
    pub phase: Vec<Vec<f64>>,
    /// Buffer lattice point i of the run has id `buffer_base + i`; ids from `next_id` on go
    /// to fluid created at an open boundary.
    pub buffer_base: u32,
    pub next_id: u32,
    pub balance: MassBalance,
    /// Per zone: (created, removed) through that zone's plane, in the zones' order.
    #[serde(default)]
    pub per_zone: Vec<[u64; 2]>,
    /// Per zone with a level control: the fluid deficit (particles), low-passed over the
    /// control's filter time (see `LevelControl`).
    #[serde(default)]
    pub deficit: Vec<f64>,
}

/// Fluid particles counted through the open boundaries. All particles have the same mass, so
/// this is the mass balance in units of one particle's mass.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct MassBalance {
    /// Fluid particles at the start of the run.
    pub initial: u64,
    /// Buffer particles that crossed a plane into the fluid.
    pub created: u64,
    /// Fluid particles that crossed a plane into a buffer.
    pub removed: u64,
}

impl MassBalance {
    /// The fluid the balance expects: initial + created − removed − what left the domain.
    pub fn expected(&self, out_of_domain: u64) -> i64 {
        self.initial as i64 + self.created as i64 - self.removed as i64 - out_of_domain as i64
    }

    /// (present − expected) / initial: zero when every particle is accounted for.
    pub fn closure_error(&self, present: u64, out_of_domain: u64) -> f64 {
        (present as i64 - self.expected(out_of_domain)) as f64 / self.initial.max(1) as f64
    }

    /// (present − initial) / initial: the net change of fluid mass.
    pub fn net_change(&self, present: u64) -> f64 {
        (present as f64 - self.initial as f64) / self.initial.max(1) as f64
    }
}
