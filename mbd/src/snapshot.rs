//! The full dynamic state of a graph, to step twice from one state or to checkpoint a run.

use crate::data::SubstepStart;
use crate::error::MbdError;
use crate::graph::BodyGraph;
use crate::world::World;
use crate::wrench::Wrench;
use serde::{Deserialize, Serialize};

/// A copy of everything in a [`BodyGraph`] that stepping changes: rapier's sets (bodies, joints
/// with their impulses, islands), the time, and the last step's loads and start of its last
/// substep (so that reactions read the same after a restore).
///
/// What a graph is made of (which bodies, which elements and their parameters) is not in it:
/// restore a snapshot into the graph it came from, or into one built the same way (for a
/// checkpoint, rebuild the graph from its scene, then restore). Serialisable with serde.
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot {
    layout: u64,
    time: f64,
    steps: u64,
    last_h: f64,
    applied: Vec<Wrench>,
    last: Vec<SubstepStart>,
    world: World,
}

impl Snapshot {
    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn steps(&self) -> u64 {
        self.steps
    }
}

impl std::fmt::Debug for Snapshot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Snapshot")
            .field("time", &self.time)
            .field("steps", &self.steps)
            .finish_non_exhaustive()
    }
}

impl BodyGraph {
    pub fn snapshot(&self) -> Snapshot {
        let c = &self.core;
        Snapshot {
            layout: self.layout,
            time: c.time,
            steps: c.steps,
            last_h: c.last_h,
            applied: c.applied.clone(),
            last: c.last.clone(),
            world: c.world.clone(),
        }
    }

    /// Puts the graph back in the snapshot's state. Wrenches set since are dropped: the caller
    /// sets the loads for the step it takes next.
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), MbdError> {
        if s.layout != self.layout || s.applied.len() != self.core.bodies.len() {
            return Err(MbdError::SnapshotMismatch);
        }
        let c = &mut self.core;
        c.time = s.time;
        c.steps = s.steps;
        c.last_h = s.last_h;
        c.applied.copy_from_slice(&s.applied);
        c.last.copy_from_slice(&s.last);
        c.world.clone_from(&s.world);
        c.pending.fill(Wrench::ZERO);
        Ok(())
    }
}
